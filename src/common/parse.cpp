/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/common/parse.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <utility>

namespace pcl_frontier
{
  namespace parse
  {
    NumberText
    readNumber (const std::string& text, double& value)
    {
      const char* begin = text.c_str ();
      char* end = nullptr;
      errno = 0;
      const double parsed = std::strtod (begin, &end);
      if (end == begin || *end != '\0')
        return (NumberText::NotANumber);
      if (errno == ERANGE)
        return (NumberText::OutOfRange);
      value = parsed;
      return (std::isfinite (parsed) ? NumberText::Finite : NumberText::NotFinite);
    }

    bool
    parseNumber (const std::string& text, double& value)
    {
      double parsed = 0.0;
      if (readNumber (text, parsed) != NumberText::Finite)
        return (false);
      value = parsed;
      return (true);
    }

    bool
    parseInteger (const std::string& text, long& value)
    {
      const char* begin = text.c_str ();
      char* end = nullptr;
      errno = 0;
      const long parsed = std::strtol (begin, &end, 10);
      if (end == begin || *end != '\0' || errno == ERANGE)
        return (false);
      value = parsed;
      return (true);
    }

    bool
    parseNumberList (const std::string& text, std::vector<double>& values)
    {
      std::vector<double> parsed;
      std::size_t begin = 0;
      while (true)
      {
        const std::size_t comma = text.find (',', begin);
        std::string field =
          text.substr (begin, comma == std::string::npos ? std::string::npos : comma - begin);
        // strtod skips leading white space; trailing white space (aligned columns, a CR line
        // end) is cut here.
        field.erase (field.find_last_not_of (" \t\r") + 1);
        double value = 0.0;
        if (field.find_first_not_of (" \t\r") == std::string::npos || !parseNumber (field, value))
          return (false);
        parsed.push_back (value);
        if (comma == std::string::npos)
          break;
        begin = comma + 1;
      }
      values = std::move (parsed);
      return (true);
    }
  } // namespace parse
} // namespace pcl_frontier
