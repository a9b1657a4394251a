/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/io/cloud_io.h>
#include <pcl_frontier/io/pcd_reader.h>

#include <pcl/PCLPointField.h>
#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <vector>
#include <sys/stat.h>
#include <unistd.h>

namespace pcl_frontier
{
  namespace io
  {
    namespace
    {
      /** A printf-formatted message as a string, whatever its length. */
      std::string
      message (const char* format, ...)
      {
        std::va_list args, copy;
        va_start (args, format);
        va_copy (copy, args);
        const int length = std::vsnprintf (nullptr, 0, format, copy);
        va_end (copy);
        std::string text (length > 0 ? static_cast<std::size_t> (length) : 0, '\0');
        std::vsnprintf (&text[0], text.size () + 1, format, args);
        va_end (args);
        return (text);
      }

      /** Silences PCL's own console messages for its lifetime: the caller reports what went wrong,
        * in one line. */
      class QuietPcl
      {
        public:
          QuietPcl () : level_ (pcl::console::getVerbosityLevel ())
          {
            pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS);
          }
          ~QuietPcl ()
          {
            pcl::console::setVerbosityLevel (level_);
          }

        private:
          pcl::console::VERBOSITY_LEVEL level_;
      };

      std::string
      temporaryName (const std::string& file)
      {
        return (file + ".tmp" + std::to_string (static_cast<long> (::getpid ())));
      }

      std::string
      commit (const std::string& temporary, const std::string& file)
      {
        if (std::rename (temporary.c_str (), file.c_str ()) != 0)
        {
          const int error = errno;
          std::remove (temporary.c_str ());
          return (message ("cannot write '%s': %s", file.c_str (), std::strerror (error)));
        }
        return (std::string ());
      }

      /** The byte offsets of x, y and z in \a blob and whether they are doubles; "" or why the
        * cloud is not a map. */
      std::string
      findXyz (const std::string& file, const pcl::PCLPointCloud2& blob, int (&offsets)[3],
               bool& is_double)
      {
        for (int axis = 0; axis < 3; ++axis)
        {
          const char* name = axis == 0 ? "x" : (axis == 1 ? "y" : "z");
          const int index = pcl::getFieldIndex (blob, name);
          if (index < 0)
          {
            return (message ("'%s' has no %s field: a map needs x y z.", file.c_str (), name));
          }
          const auto& field = blob.fields[index];
          const bool f32 = field.datatype == pcl::PCLPointField::FLOAT32;
          const bool f64 = field.datatype == pcl::PCLPointField::FLOAT64;
          if ((!f32 && !f64) || field.count != 1 || (axis > 0 && f64 != is_double))
          {
            return (message ("'%s': x y z must all be single floats (SIZE 4 TYPE F) or all doubles "
                             "(SIZE 8 TYPE F).",
                             file.c_str ()));
          }
          is_double = f64;
          offsets[axis] = static_cast<int> (field.offset);
        }
        return (std::string ());
      }

      /** Double coordinates: shift to a local origin before going to float. */
      void
      shiftToLocalOrigin (const int (&offsets)[3], LoadedCloud& cloud)
      {
        const std::size_t n = static_cast<std::size_t> (cloud.blob.width) * cloud.blob.height;
        auto coordinate = [&] (std::size_t i, int axis)
        {
          double v;
          std::memcpy (&v, &cloud.blob.data[i * cloud.blob.point_step + offsets[axis]], sizeof (v));
          return (v);
        };
        bool origin_set = false;
        cloud.xyz->resize (n);
        cloud.xyz->width = cloud.blob.width;
        cloud.xyz->height = cloud.blob.height;
        cloud.xyz->is_dense = true;
        for (std::size_t i = 0; i < n; ++i)
        {
          const Eigen::Vector3d p (coordinate (i, 0), coordinate (i, 1), coordinate (i, 2));
          if (!p.allFinite ())
          {
            const float nan = std::numeric_limits<float>::quiet_NaN ();
            (*cloud.xyz)[i] = pcl::PointXYZ (nan, nan, nan);
            cloud.xyz->is_dense = false;
            continue;
          }
          if (!origin_set)
          {
            cloud.local_origin =
              Eigen::Vector3d (std::round (p.x ()), std::round (p.y ()), std::round (p.z ()));
            origin_set = true;
          }
          const Eigen::Vector3d local = p - cloud.local_origin;
          (*cloud.xyz)[i] =
            pcl::PointXYZ (static_cast<float> (local.x ()), static_cast<float> (local.y ()),
                           static_cast<float> (local.z ()));
        }
      }
    } // namespace

    std::string
    loadCloud (const std::string& file, LoadedCloud& cloud)
    {
      struct stat info;
      if (::stat (file.c_str (), &info) != 0)
      {
        return (message ("cannot read '%s': %s", file.c_str (), std::strerror (errno)));
      }
      if (!S_ISREG (info.st_mode))
      {
        return (message ("cannot read '%s': not a regular file.", file.c_str ()));
      }
      if (info.st_size == 0)
      {
        return (message ("cannot read '%s': the file is empty.", file.c_str ()));
      }
      const std::string problem = readPcdFile (file, cloud.blob, cloud.origin, cloud.orientation);
      if (!problem.empty ())
      {
        return (
          message ("cannot read '%s': not a valid PCD file: %s.", file.c_str (), problem.c_str ()));
      }
      int offsets[3];
      bool is_double = false;
      const std::string layout = findXyz (file, cloud.blob, offsets, is_double);
      if (!layout.empty ())
        return (layout);
      cloud.xyz.reset (new pcl::PointCloud<pcl::PointXYZ>);
      if (!is_double)
      {
        // PCL 1.13's fromPCLPointCloud2 binds a reference to element 0 of an empty cloud when the
        // header gives no points (undefined behaviour), so an empty map is made here.
        if (static_cast<std::size_t> (cloud.blob.width) * cloud.blob.height > 0)
          pcl::fromPCLPointCloud2 (cloud.blob, *cloud.xyz);
        return (std::string ());
      }
      shiftToLocalOrigin (offsets, cloud);
      return (std::string ());
    }

    pcl::PCLPointCloud2
    xyzFields (const LoadedCloud& cloud)
    {
      pcl::PCLPointCloud2 out;
      out.header = cloud.blob.header;
      out.width = cloud.blob.width;
      out.height = cloud.blob.height;
      out.is_bigendian = cloud.blob.is_bigendian;
      out.is_dense = cloud.blob.is_dense;
      std::vector<const pcl::PCLPointField*> sources;
      for (const char* name : {"x", "y", "z"})
      {
        const auto& field = cloud.blob.fields[pcl::getFieldIndex (cloud.blob, name)];
        pcl::PCLPointField copy = field;
        copy.offset = out.point_step;
        out.point_step += pcl::getFieldSize (field.datatype);
        out.fields.push_back (copy);
        sources.push_back (&field);
      }
      const std::size_t n = static_cast<std::size_t> (out.width) * out.height;
      out.row_step = out.point_step * out.width;
      out.data.resize (n * out.point_step);
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t f = 0; f < 3; ++f)
          std::memcpy (&out.data[i * out.point_step + out.fields[f].offset],
                       &cloud.blob.data[i * cloud.blob.point_step + sources[f]->offset],
                       pcl::getFieldSize (sources[f]->datatype));
      return (out);
    }

    std::string
    saveCloud (const std::string& file, const pcl::PCLPointCloud2& blob, const LoadedCloud& frame)
    {
      const std::string temporary = temporaryName (file);
      int result = -1;
      {
        QuietPcl quiet;
        pcl::PCDWriter writer;
        try
        {
          result = writer.writeBinary (temporary, blob, frame.origin, frame.orientation);
        }
        catch (const std::exception&)
        {
          result = -1;
        }
      }
      if (result != 0)
      {
        std::remove (temporary.c_str ());
        return (message ("cannot write '%s'.", file.c_str ()));
      }
      return (commit (temporary, file));
    }

    std::string
    saveText (const std::string& file, const std::string& text)
    {
      const std::string temporary = temporaryName (file);
      {
        std::ofstream out (temporary, std::ios::binary | std::ios::trunc);
        out << text;
        out.close ();
        if (!out)
        {
          std::remove (temporary.c_str ());
          return (message ("cannot write '%s'.", file.c_str ()));
        }
      }
      return (commit (temporary, file));
    }
  } // namespace io
} // namespace pcl_frontier
