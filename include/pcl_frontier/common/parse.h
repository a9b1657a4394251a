/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file parse.h
 *  \brief Reading user text: checked numbers (std::strtod, out of range and non-finite values
 *  told apart), comma-separated number lists, and the names of enumerators through one table per
 *  enum, so that every front end reads and writes the same names.
 */
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace pcl_frontier
{
  namespace parse
  {
    /** \brief What readNumber() found in a text. */
    enum class NumberText
    {
      /** A finite number, the whole text. */
      Finite,
      /** NaN or an infinity, written as such ("nan", "inf"). */
      NotFinite,
      /** A number beyond the range of a double, or too close to 0 to hold (strtod's ERANGE). */
      OutOfRange,
      /** No number, or characters after it. */
      NotANumber
    };

    /** \brief Read the whole of \a text as one number with std::strtod (leading white space is
      * skipped, as strtod does; nothing may follow the number).
      * \param[in] text the text, read up to its first NUL
      * \param[out] value the number when the result is Finite or NotFinite, else unchanged
      * \return what the text holds */
    NumberText
    readNumber (const std::string& text, double& value);

    /** \brief Read \a text as one finite number (readNumber() gives NumberText::Finite).
      * \return false, with \a value unchanged, on anything else */
    bool
    parseNumber (const std::string& text, double& value);

    /** \brief Read the whole of \a text as one decimal integer with std::strtol (leading white
      * space is skipped; nothing may follow). \return false, with \a value unchanged, when the
      * text holds no integer, more than one token, or one beyond the range of long */
    bool
    parseInteger (const std::string& text, long& value);

    /** \brief Read a comma-separated list of finite numbers, "1,2.5,-3" (parseNumber() for each
      * field; spaces, tabs and a CR around a field are allowed, as in "1, 2.5,\t-3\r").
      * \return false, with \a values unchanged, on an empty text, an empty or blank field (also
      * a trailing comma) or a field that is not a finite number */
    bool
    parseNumberList (const std::string& text, std::vector<double>& values);

    /** \brief One row of an enum's name table: an enumerator and the name users type for it. */
    template <typename Enum>
    struct EnumName
    {
        Enum value;
        const char* name;
    };

    /** \brief The name of \a value in \a table, or \a missing when the table does not hold it. */
    template <typename Enum, std::size_t N>
    const char*
    enumName (const EnumName<Enum> (&table)[N], Enum value, const char* missing = "")
    {
      for (const EnumName<Enum>& row : table)
        if (row.value == value)
          return (row.name);
      return (missing);
    }

    /** \brief The enumerator that \a table names \a name. \return false, with \a value
      * unchanged, when no row has that name */
    template <typename Enum, std::size_t N>
    bool
    enumFromName (const EnumName<Enum> (&table)[N], const std::string& name, Enum& value)
    {
      for (const EnumName<Enum>& row : table)
        if (name == row.name)
        {
          value = row.value;
          return (true);
        }
      return (false);
    }

    /** \brief The names of \a table in order for a message: "a, b or c" with the default
      * \a last_separator, "a, b, c" with ", ". */
    template <typename Enum, std::size_t N>
    std::string
    enumNames (const EnumName<Enum> (&table)[N], const char* last_separator = " or ")
    {
      std::string names;
      for (std::size_t i = 0; i < N; ++i)
      {
        if (i > 0)
          names += i + 1 == N ? last_separator : ", ";
        names += table[i].name;
      }
      return (names);
    }
  } // namespace parse
} // namespace pcl_frontier
