/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/io/pcd_reader.h>
#include <pcl_frontier/common/parse.h>

#include <pcl/io/lzf.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

namespace pcl_frontier
{
  namespace io
  {
    namespace
    {
      /** Header lines read before DATA at most: a PCL header has eleven. */
      constexpr int kMaxHeaderLines = 4096;
      /** Largest COUNT of one field (PCL's largest descriptor, ShapeContext1980, has 1980). */
      constexpr std::uint64_t kMaxCount = 1u << 20;
      /** LZF turns 3 bytes into at most 264 (a back reference of the longest length). */
      constexpr double kLzfMaxExpansion = 88.0;

      struct Field
      {
          std::string name;
          std::uint64_t size = 0;
          char type = '?';
          std::uint64_t count = 1;
          int datatype = -1;
      };

      std::vector<std::string>
      tokens (const std::string& line)
      {
        std::vector<std::string> words;
        std::size_t i = 0;
        while (i < line.size ())
        {
          while (i < line.size () && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
            ++i;
          const std::size_t start = i;
          while (i < line.size () && line[i] != ' ' && line[i] != '\t' && line[i] != '\r')
            ++i;
          if (i > start)
            words.push_back (line.substr (start, i - start));
        }
        return (words);
      }

      /** A whole decimal number in [0, most], digits only. */
      bool
      wholeNumber (const std::string& token, std::uint64_t most, std::uint64_t& value)
      {
        if (token.empty () || token.size () > 19)
          return (false);
        std::uint64_t v = 0;
        for (const char c : token)
        {
          if (c < '0' || c > '9')
            return (false);
          v = v * 10 + static_cast<std::uint64_t> (c - '0');
        }
        if (v > most)
          return (false);
        value = v;
        return (true);
      }

      /** PCL's datatype for a SIZE and TYPE pair, -1 for none. */
      int
      datatypeOf (std::uint64_t size, char type)
      {
        using F = pcl::PCLPointField;
        switch (type)
        {
          case 'I':
            return (size == 1   ? F::INT8
                    : size == 2 ? F::INT16
                    : size == 4 ? F::INT32
                    : size == 8 ? F::INT64
                                : -1);
          case 'U':
            return (size == 1   ? F::UINT8
                    : size == 2 ? F::UINT16
                    : size == 4 ? F::UINT32
                    : size == 8 ? F::UINT64
                                : -1);
          case 'F':
            return (size == 4 ? F::FLOAT32 : size == 8 ? F::FLOAT64 : -1);
          case 'B':
            return (size == sizeof (bool) ? F::BOOL : -1);
          default:
            return (-1);
        }
      }

      template <typename T>
      void
      store (std::uint8_t* at, T value)
      {
        std::memcpy (at, &value, sizeof (T));
      }

      /** Store \a v as a signed integer of \a size bytes; false when it is out of that range. */
      bool
      storeSigned (long long v, std::uint64_t size, std::uint8_t* at)
      {
        switch (size)
        {
          case 1:
            if (v < INT8_MIN || v > INT8_MAX)
              return (false);
            store (at, static_cast<std::int8_t> (v));
            return (true);
          case 2:
            if (v < INT16_MIN || v > INT16_MAX)
              return (false);
            store (at, static_cast<std::int16_t> (v));
            return (true);
          case 4:
            if (v < INT32_MIN || v > INT32_MAX)
              return (false);
            store (at, static_cast<std::int32_t> (v));
            return (true);
          default:
            store (at, static_cast<std::int64_t> (v));
            return (true);
        }
      }

      /** Store \a v as an unsigned integer of \a size bytes; false when it is out of that range. */
      bool
      storeUnsigned (unsigned long long v, std::uint64_t size, std::uint8_t* at)
      {
        switch (size)
        {
          case 1:
            if (v > UINT8_MAX)
              return (false);
            store (at, static_cast<std::uint8_t> (v));
            return (true);
          case 2:
            if (v > UINT16_MAX)
              return (false);
            store (at, static_cast<std::uint16_t> (v));
            return (true);
          case 4:
            if (v > UINT32_MAX)
              return (false);
            store (at, static_cast<std::uint32_t> (v));
            return (true);
          default:
            store (at, static_cast<std::uint64_t> (v));
            return (true);
        }
      }

      /** Parse one ASCII value of \a field into \a at; false when it is not a value of that type. */
      bool
      parseValue (const std::string& token, const Field& field, std::uint8_t* at)
      {
        using F = pcl::PCLPointField;
        const char* text = token.c_str ();
        char* end = nullptr;
        errno = 0;
        if (field.datatype == F::FLOAT32)
        {
          const float v = std::strtof (text, &end);
          // ERANGE on underflow still gives the nearest value (a denormal or zero), as PCL reads it.
          if (end == text || *end != '\0' || (errno == ERANGE && std::isinf (v)))
            return (false);
          store (at, v);
          return (true);
        }
        if (field.datatype == F::FLOAT64)
        {
          const double v = std::strtod (text, &end);
          if (end == text || *end != '\0' || (errno == ERANGE && std::isinf (v)))
            return (false);
          store (at, v);
          return (true);
        }
        const bool is_signed = field.type == 'I';
        if (is_signed)
        {
          const long long v = std::strtoll (text, &end, 10);
          if (end == text || *end != '\0' || errno == ERANGE)
            return (false);
          return (storeSigned (v, field.size, at));
        }
        if (token[0] == '-')
          return (false);
        const unsigned long long v = std::strtoull (text, &end, 10);
        if (end == text || *end != '\0' || errno == ERANGE)
          return (false);
        if (field.type == 'B')
        {
          if (v > 1)
            return (false);
          store (at, v == 1);
          return (true);
        }
        return (storeUnsigned (v, field.size, at));
      }

      std::string
      number (double value)
      {
        std::ostringstream out;
        out.precision (15);
        out << value;
        return (out.str ());
      }

      /** The header up to and including its DATA line. */
      struct Header
      {
          std::vector<Field> fields;
          std::uint64_t width = 0, height = 1, points = 0;
          bool have_width = false, have_points = false;
          std::string format;
          Eigen::Vector4f origin = Eigen::Vector4f::Zero ();
          Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity ();
      };

      /** The header lines read so far, each of which may come once. */
      struct LinesSeen
      {
          bool fields = false, size = false, type = false, count = false;
          bool height = false, viewpoint = false;
      };

      /** True the first time \a seen is passed, which it then sets. */
      bool
      once (bool& seen)
      {
        const bool first = !seen;
        seen = true;
        return (first);
      }

      std::string
      readFieldsLine (const std::vector<std::string>& values, LinesSeen& seen, Header& header)
      {
        if (!once (seen.fields))
          return ("its header has two FIELDS lines");
        if (values.empty ())
          return ("its FIELDS line names no field");
        for (const std::string& name : values)
        {
          Field field;
          field.name = name;
          header.fields.push_back (field);
        }
        return ("");
      }

      /** A SIZE, TYPE or COUNT line: one entry per field. */
      std::string
      readColumnLine (const std::string& key, const std::vector<std::string>& values,
                      LinesSeen& seen, Header& header)
      {
        if (!seen.fields)
          return ("its " + key + " line comes before FIELDS");
        if (values.size () != header.fields.size ())
          return ("its " + key + " line has " + std::to_string (values.size ()) + " entries for " +
                  std::to_string (header.fields.size ()) + " fields");
        bool& seen_key = key == "SIZE" ? seen.size : key == "TYPE" ? seen.type : seen.count;
        if (!once (seen_key))
          return ("its header has two " + key + " lines");
        for (std::size_t i = 0; i < values.size (); ++i)
        {
          Field& field = header.fields[i];
          if (key == "TYPE")
          {
            if (values[i].size () != 1)
              return ("its TYPE line has an invalid value '" + values[i].substr (0, 16) + "'");
            field.type = values[i][0];
          }
          else if (!wholeNumber (values[i], key == "SIZE" ? 8 : kMaxCount,
                                 key == "SIZE" ? field.size : field.count) ||
                   (key == "COUNT" && field.count == 0))
            return ("its " + key + " line has an invalid value '" + values[i].substr (0, 16) + "'");
        }
        return ("");
      }

      /** A WIDTH, HEIGHT or POINTS line: one whole number. */
      std::string
      readSizeLine (const std::string& key, const std::vector<std::string>& values, LinesSeen& seen,
                    Header& header)
      {
        bool& seen_key = key == "WIDTH"    ? header.have_width
                         : key == "HEIGHT" ? seen.height
                                           : header.have_points;
        std::uint64_t& target = key == "WIDTH"    ? header.width
                                : key == "HEIGHT" ? header.height
                                                  : header.points;
        if (!once (seen_key))
          return ("its header has two " + key + " lines");
        if (values.size () != 1 ||
            !wholeNumber (values[0], std::numeric_limits<std::uint32_t>::max (), target))
          return ("its " + key + " line has an invalid value");
        return ("");
      }

      std::string
      readViewpointLine (const std::vector<std::string>& values, LinesSeen& seen, Header& header)
      {
        if (!once (seen.viewpoint))
          return ("its header has two VIEWPOINT lines");
        double v[7];
        if (values.size () != 7)
          return ("its VIEWPOINT line needs 7 values (tx ty tz qw qx qy qz)");
        for (int i = 0; i < 7; ++i)
          if (!parse::parseNumber (values[i], v[i]))
            return ("its VIEWPOINT line has an invalid value");
        header.origin = Eigen::Vector4f (static_cast<float> (v[0]), static_cast<float> (v[1]),
                                         static_cast<float> (v[2]), 0.0f);
        header.orientation =
          Eigen::Quaternionf (static_cast<float> (v[3]), static_cast<float> (v[4]),
                              static_cast<float> (v[5]), static_cast<float> (v[6]));
        return ("");
      }

      /** After DATA: every field has a PCL type and the point count is consistent. */
      std::string
      checkHeader (const LinesSeen& seen, Header& header)
      {
        if (!seen.fields)
          return ("it has no FIELDS line");
        if (!seen.size || !seen.type)
          return (std::string ("it has no ") + (seen.size ? "TYPE" : "SIZE") + " line");
        for (Field& field : header.fields)
        {
          field.datatype = datatypeOf (field.size, field.type);
          if (field.datatype < 0)
            return ("its field '" + field.name.substr (0, 32) + "' has SIZE " +
                    std::to_string (field.size) + " and TYPE " + std::string (1, field.type) +
                    ", which is no type PCL has");
        }
        if (!header.have_width)
        {
          if (!header.have_points || seen.height)
            return ("its header gives no WIDTH");
          header.width = header.points; // PCD 0.6: POINTS only
        }
        const std::uint64_t n = header.width * header.height;
        if (n > std::numeric_limits<std::uint32_t>::max ())
          return ("its WIDTH x HEIGHT is more points than PCL can index");
        if (header.have_points && header.points != n)
          return ("its POINTS (" + std::to_string (header.points) + ") is not WIDTH x HEIGHT (" +
                  std::to_string (n) + ")");
        return ("");
      }

      std::string
      readHeader (std::istream& in, Header& header)
      {
        LinesSeen seen;
        std::string line;
        for (int n = 0;; ++n)
        {
          if (n == kMaxHeaderLines)
            return ("its header has no DATA line within " + std::to_string (kMaxHeaderLines) +
                    " lines");
          if (!std::getline (in, line))
            return ("its header has no DATA line");
          const std::vector<std::string> words = tokens (line);
          if (words.empty () || words[0][0] == '#')
            continue;
          const std::string& key = words[0];
          const std::vector<std::string> values (words.begin () + 1, words.end ());
          std::string problem;
          if (key == "VERSION")
            continue;
          if (key == "FIELDS" || key == "COLUMNS")
            problem = readFieldsLine (values, seen, header);
          else if (key == "SIZE" || key == "TYPE" || key == "COUNT")
            problem = readColumnLine (key, values, seen, header);
          else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS")
            problem = readSizeLine (key, values, seen, header);
          else if (key == "VIEWPOINT")
            problem = readViewpointLine (values, seen, header);
          else if (key == "DATA")
          {
            if (values.size () != 1 ||
                (values[0] != "ascii" && values[0] != "binary" && values[0] != "binary_compressed"))
              return ("its DATA line names no known format");
            header.format = values[0];
            break;
          }
          else
            return ("its header has an unknown line '" + key.substr (0, 32) + "'");
          if (!problem.empty ())
            return (problem);
        }
        return (checkHeader (seen, header));
      }

      /** Decompress a binary_compressed body into \a cloud's data (sized and laid out already);
        * "" or the reason it failed. */
      std::string
      readCompressedBody (std::istream& in, const Header& header, double body,
                          const std::string& announced, pcl::PCLPointCloud2& cloud)
      {
        const std::size_t size = cloud.data.size ();
        const std::size_t n = static_cast<std::size_t> (header.width * header.height);
        std::uint32_t sizes[2] = {0, 0}; // compressed, uncompressed (little-endian, as PCL writes)
        if (!in.read (reinterpret_cast<char*> (sizes), sizeof (sizes)))
          return ("it is truncated: its compressed body has no size words");
        if (static_cast<double> (sizes[0]) + 8.0 > body)
          return ("it is truncated: its compressed body announces " + std::to_string (sizes[0]) +
                  " bytes, the file holds " + number (body - 8.0));
        if (sizes[1] != size)
          return ("its compressed body holds " + std::to_string (sizes[1]) + " bytes where " +
                  announced + " of " + std::to_string (cloud.point_step) + " bytes");
        if (size == 0)
          return ("");
        std::vector<char> compressed;
        std::vector<std::uint8_t> columns;
        try
        {
          compressed.resize (sizes[0]);
          columns.resize (size);
        }
        catch (const std::bad_alloc&)
        {
          return (announced + ", more memory than there is");
        }
        if (!in.read (compressed.data (), static_cast<std::streamsize> (compressed.size ())))
          return ("it is truncated");
        if (pcl::lzfDecompress (compressed.data (), sizes[0], columns.data (), sizes[1]) !=
            sizes[1])
          return ("its compressed body does not decompress to the points its header announces");
        // PCL stores the points field by field (all x, then all y, ...); put them back point by point.
        std::size_t column = 0;
        for (std::size_t f = 0; f < header.fields.size (); ++f)
        {
          const std::size_t field_bytes = header.fields[f].size * header.fields[f].count;
          for (std::size_t i = 0; i < n; ++i)
            std::memcpy (&cloud.data[i * cloud.point_step + cloud.fields[f].offset],
                         &columns[column + i * field_bytes], field_bytes);
          column += n * field_bytes;
        }
        return ("");
      }

      /** Parse an ascii body, one point a line, into \a cloud's data; "" or the reason it failed. */
      std::string
      readAsciiBody (std::istream& in, const Header& header, std::uint64_t values_per_point,
                     const std::string& announced, pcl::PCLPointCloud2& cloud)
      {
        const std::uint64_t n = header.width * header.height;
        std::string line;
        std::size_t line_number = 0;
        for (std::size_t i = 0; i < n;)
        {
          if (!std::getline (in, line))
            return ("it is truncated: " + announced + ", the file holds " + std::to_string (i));
          ++line_number;
          const std::vector<std::string> words = tokens (line);
          if (words.empty ())
            continue;
          if (words.size () != values_per_point)
            return ("its point line " + std::to_string (line_number) + " after DATA has " +
                    std::to_string (words.size ()) + " values where the header announces " +
                    std::to_string (values_per_point));
          std::size_t word = 0;
          for (std::size_t f = 0; f < header.fields.size (); ++f)
            for (std::size_t c = 0; c < header.fields[f].count; ++c, ++word)
              if (!parseValue (words[word], header.fields[f],
                               &cloud.data[i * cloud.point_step + cloud.fields[f].offset +
                                           c * header.fields[f].size]))
                return ("its point line " + std::to_string (line_number) + " after DATA has '" +
                        words[word].substr (0, 32) + "', not a value of field '" +
                        header.fields[f].name.substr (0, 32) + "'");
          ++i;
        }
        return ("");
      }

      /** is_dense as PCL sets it: no NaN or infinite float value anywhere. */
      bool
      isDense (const Header& header, const pcl::PCLPointCloud2& cloud)
      {
        const std::uint64_t n = header.width * header.height;
        for (std::size_t f = 0; f < header.fields.size (); ++f)
        {
          const Field& field = header.fields[f];
          if (field.type != 'F')
            continue;
          for (std::size_t i = 0; i < n; ++i)
            for (std::size_t c = 0; c < field.count; ++c)
            {
              const std::uint8_t* at =
                &cloud.data[i * cloud.point_step + cloud.fields[f].offset + c * field.size];
              double v;
              if (field.size == 4)
              {
                float x;
                std::memcpy (&x, at, sizeof (x));
                v = x;
              }
              else
                std::memcpy (&v, at, sizeof (v));
              if (!std::isfinite (v))
                return (false);
            }
        }
        return (true);
      }
      /** The layout, as pcl::PCDReader gives it: fields packed in header order. Stops early when
        * \a point_step outgrows 32 bits. */
      void
      layOutFields (const Header& header, pcl::PCLPointCloud2& cloud, std::uint64_t& point_step,
                    std::uint64_t& values_per_point)
      {
        for (const Field& field : header.fields)
        {
          pcl::PCLPointField out;
          out.name = field.name;
          out.offset = static_cast<pcl::uindex_t> (point_step);
          out.datatype = static_cast<std::uint8_t> (field.datatype);
          out.count = static_cast<pcl::uindex_t> (field.count);
          cloud.fields.push_back (out);
          point_step += field.size * field.count;
          values_per_point += field.count;
          if (point_step > std::numeric_limits<std::uint32_t>::max ())
            break;
        }
      }

      /** The bytes of points a body of \a body bytes can fill at most, known before anything is
        * allocated. */
      double
      mostBytes (const Header& header, double body, std::uint64_t point_step,
                 std::uint64_t values_per_point)
      {
        return (header.format == "binary" ? body
                : header.format == "binary_compressed"
                  ? kLzfMaxExpansion * body
                  // ascii: every value takes a character and a separator or the line's end
                  : (body + 1.0) / (2.0 * static_cast<double> (values_per_point)) *
                      static_cast<double> (point_step));
      }

      /** Read the body in the header's format into \a cloud's data (sized already); "" or the
        * reason it failed. */
      std::string
      readBody (std::istream& in, const Header& header, double body, std::uint64_t values_per_point,
                const std::string& announced, pcl::PCLPointCloud2& cloud)
      {
        if (header.format == "binary")
        {
          const std::size_t size = cloud.data.size ();
          if (size > 0 && !in.read (reinterpret_cast<char*> (cloud.data.data ()),
                                    static_cast<std::streamsize> (size)))
            return ("it is truncated");
          return ("");
        }
        return (header.format == "binary_compressed"
                  ? readCompressedBody (in, header, body, announced, cloud)
                  : readAsciiBody (in, header, values_per_point, announced, cloud));
      }
    } // namespace

    std::string
    readPcdFile (const std::string& file, pcl::PCLPointCloud2& cloud, Eigen::Vector4f& origin,
                 Eigen::Quaternionf& orientation)
    {
      cloud = pcl::PCLPointCloud2 ();
      std::ifstream in (file, std::ios::binary);
      if (!in)
        return ("it cannot be opened");
      in.seekg (0, std::ios::end);
      const std::streamoff file_size = in.tellg ();
      in.seekg (0, std::ios::beg);
      if (file_size <= 0)
        return ("the file is empty");

      Header header;
      const std::string problem = readHeader (in, header);
      if (!problem.empty ())
        return (problem);
      const std::streamoff body_begin = in.tellg ();
      const double body = body_begin < 0 ? 0.0 : static_cast<double> (file_size - body_begin);

      std::uint64_t point_step = 0, values_per_point = 0;
      layOutFields (header, cloud, point_step, values_per_point);
      if (point_step > std::numeric_limits<std::uint32_t>::max () ||
          point_step * header.width > std::numeric_limits<std::uint32_t>::max ())
      {
        cloud = pcl::PCLPointCloud2 ();
        return ("its rows are longer than PCL can index");
      }
      const std::uint64_t n = header.width * header.height;
      const double bytes = static_cast<double> (n) * static_cast<double> (point_step);
      const std::string announced = "its header announces " + std::to_string (n) + " points";

      if (bytes > mostBytes (header, body, point_step, values_per_point))
      {
        cloud = pcl::PCLPointCloud2 ();
        return (announced + ", more than the " + number (body) + " bytes after it can hold");
      }

      cloud.width = static_cast<pcl::uindex_t> (header.width);
      cloud.height = static_cast<pcl::uindex_t> (header.height);
      cloud.point_step = static_cast<pcl::uindex_t> (point_step);
      cloud.row_step = static_cast<pcl::uindex_t> (point_step * header.width);
      cloud.is_bigendian = false;
      const std::size_t size = static_cast<std::size_t> (bytes);
      try
      {
        cloud.data.resize (size);
      }
      catch (const std::bad_alloc&)
      {
        cloud = pcl::PCLPointCloud2 ();
        return (announced + " (" + number (bytes) + " bytes), more memory than there is");
      }

      auto failed = [&cloud] (const std::string& why)
      {
        cloud = pcl::PCLPointCloud2 ();
        return (why);
      };
      const std::string body_problem =
        readBody (in, header, body, values_per_point, announced, cloud);
      if (!body_problem.empty ())
        return (failed (body_problem));
      cloud.is_dense = isDense (header, cloud);
      origin = header.origin;
      orientation = header.orientation;
      return ("");
    }
  } // namespace io
} // namespace pcl_frontier
