/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file test_pcd_reader.cpp
 *  \brief pcl_frontier::io::readPcdFile (io/pcd_reader.h) agrees with pcl::PCDReader on every file PCL
 *  writes, and rejects broken files with a reason and an empty cloud.
 */
#include "cli_test_helpers.h"
#include <pcl_frontier/io/pcd_reader.h>

#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

namespace
{
  using pcl_frontier_test::ScratchFolder;

  enum class Encoding
  {
    ascii,
    binary,
    binary_compressed
  };

  const char*
  encodingName (Encoding e)
  {
    return (e == Encoding::ascii    ? "ascii"
            : e == Encoding::binary ? "binary"
                                    : "binary_compressed");
  }

  /** Writes \a blob with PCL's own writer. */
  void
  writeWithPcl (const std::string& file, const pcl::PCLPointCloud2& blob, Encoding encoding,
                const Eigen::Vector4f& origin, const Eigen::Quaternionf& orientation)
  {
    pcl::PCDWriter writer;
    int result = -1;
    if (encoding == Encoding::ascii)
      result = writer.writeASCII (file, blob, origin, orientation, 8);
    else if (encoding == Encoding::binary)
      result = writer.writeBinary (file, blob, origin, orientation);
    else
      result = writer.writeBinaryCompressed (file, blob, origin, orientation);
    ASSERT_EQ (result, 0) << file;
  }

  /** Reads \a file with ours and with pcl::PCDReader and checks that every part agrees. */
  void
  expectSameAsPcl (const std::string& file)
  {
    pcl::PCLPointCloud2 ours, theirs;
    Eigen::Vector4f our_origin, their_origin;
    Eigen::Quaternionf our_orientation, their_orientation;
    int version = 0;
    ASSERT_EQ (pcl::PCDReader ().read (file, theirs, their_origin, their_orientation, version), 0)
      << file;
    const std::string problem =
      pcl_frontier::io::readPcdFile (file, ours, our_origin, our_orientation);
    ASSERT_TRUE (problem.empty ()) << file << ": " << problem;
    EXPECT_EQ (ours.width, theirs.width);
    EXPECT_EQ (ours.height, theirs.height);
    EXPECT_EQ (ours.point_step, theirs.point_step);
    EXPECT_EQ (ours.row_step, theirs.row_step);
    EXPECT_EQ (ours.is_dense, theirs.is_dense);
    EXPECT_EQ (ours.is_bigendian, theirs.is_bigendian);
    ASSERT_EQ (ours.fields.size (), theirs.fields.size ());
    for (std::size_t f = 0; f < ours.fields.size (); ++f)
    {
      EXPECT_EQ (ours.fields[f].name, theirs.fields[f].name) << f;
      EXPECT_EQ (ours.fields[f].offset, theirs.fields[f].offset) << f;
      EXPECT_EQ (ours.fields[f].datatype, theirs.fields[f].datatype) << f;
      EXPECT_EQ (ours.fields[f].count, theirs.fields[f].count) << f;
    }
    ASSERT_EQ (ours.data.size (), theirs.data.size ());
    // Padding ("_" fields) is not data: PCL leaves it as it finds it, so compare the fields only.
    std::size_t differing = 0;
    for (std::size_t i = 0; i < static_cast<std::size_t> (ours.width) * ours.height; ++i)
      for (const auto& field : ours.fields)
      {
        if (field.name == "_")
          continue;
        const std::size_t at = i * ours.point_step + field.offset;
        const std::size_t bytes = field.count * pcl::getFieldSize (field.datatype);
        differing += std::memcmp (&ours.data[at], &theirs.data[at], bytes) != 0;
      }
    EXPECT_EQ (differing, 0u) << file;
    EXPECT_EQ (our_origin, their_origin);
    EXPECT_EQ (our_orientation.coeffs (), their_orientation.coeffs ());
  }

  /** A blob with one field of every type PCL's PCD writer handles, some with several values,
    * random values over each type's range, organized as 7 x 5. */
  pcl::PCLPointCloud2
  everyTypeCloud (bool with_nan)
  {
    using F = pcl::PCLPointField;
    const std::vector<std::tuple<const char*, std::uint8_t, std::uint32_t> > layout = {
      {"x", F::FLOAT32, 1},  {"y", F::FLOAT32, 1},   {"z", F::FLOAT32, 1},    {"i8", F::INT8, 2},
      {"u8", F::UINT8, 3},   {"i16", F::INT16, 1},   {"u16", F::UINT16, 1},   {"i32", F::INT32, 1},
      {"u32", F::UINT32, 2}, {"f64", F::FLOAT64, 2}, {"hist", F::FLOAT32, 33}};
    pcl::PCLPointCloud2 blob;
    for (const auto& [name, type, count] : layout)
    {
      F field;
      field.name = name;
      field.datatype = type;
      field.count = count;
      field.offset = blob.point_step;
      blob.point_step += count * pcl::getFieldSize (type);
      blob.fields.push_back (field);
    }
    blob.width = 7;
    blob.height = 5;
    blob.row_step = blob.point_step * blob.width;
    blob.is_dense = !with_nan;
    blob.data.resize (static_cast<std::size_t> (blob.row_step) * blob.height);
    std::mt19937 random (42);
    std::uniform_real_distribution<double> unit (-1.0, 1.0);
    for (std::size_t i = 0; i < blob.width * blob.height; ++i)
      for (const auto& field : blob.fields)
        for (std::uint32_t c = 0; c < field.count; ++c)
        {
          std::uint8_t* at =
            &blob.data[i * blob.point_step + field.offset + c * pcl::getFieldSize (field.datatype)];
          const double u = unit (random);
          auto put = [at] (auto v)
          {
            std::memcpy (at, &v, sizeof (v));
          };
          switch (field.datatype)
          {
            case F::INT8:
              put (static_cast<std::int8_t> (std::lround (127 * u)));
              break;
            case F::UINT8:
              put (static_cast<std::uint8_t> (std::lround (127.5 + 127.5 * u)));
              break;
            case F::INT16:
              put (static_cast<std::int16_t> (std::lround (32767 * u)));
              break;
            case F::UINT16:
              put (static_cast<std::uint16_t> (std::lround (32767.5 + 32767.5 * u)));
              break;
            case F::INT32:
              put (static_cast<std::int32_t> (std::lround (2147483647.0 * u)));
              break;
            case F::UINT32:
              put (static_cast<std::uint32_t> (std::llround (2147483647.5 + 2147483647.5 * u)));
              break;
            case F::FLOAT64:
              put (1e5 * u);
              break;
            default:
              put (with_nan && i % 6 == 3 ? std::numeric_limits<float>::quiet_NaN ()
                                          : static_cast<float> (20.0 * u));
          }
        }
    return (blob);
  }

  std::string
  slurp (const std::string& file)
  {
    std::ifstream in (file, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf ();
    return (out.str ());
  }

  void
  spit (const std::string& file, const std::string& bytes)
  {
    std::ofstream (file, std::ios::binary | std::ios::trunc) << bytes;
  }

  /** readPcdFile rejects \a file: a reason and an empty cloud. */
  void
  expectRejected (const std::string& file, const std::string& reason_part)
  {
    pcl::PCLPointCloud2 cloud;
    Eigen::Vector4f origin;
    Eigen::Quaternionf orientation;
    const std::string problem = pcl_frontier::io::readPcdFile (file, cloud, origin, orientation);
    EXPECT_NE (problem.find (reason_part), std::string::npos) << file << ": '" << problem << "'";
    EXPECT_TRUE (cloud.data.empty ());
    EXPECT_TRUE (cloud.fields.empty ());
  }

  const char* kXyzHeader =
    "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
    "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\n";
} // namespace

TEST (PcdReader, AgreesWithPclOnEveryEncodingAndFieldType)
{
  ScratchFolder dir;
  const Eigen::Vector4f origin (1.5f, -2.25f, 3.0f, 0.0f);
  const Eigen::Quaternionf orientation (0.5f, 0.5f, -0.5f, 0.5f);
  for (const Encoding encoding : {Encoding::ascii, Encoding::binary, Encoding::binary_compressed})
    for (const bool with_nan : {false, true})
    {
      SCOPED_TRACE (std::string (encodingName (encoding)) + (with_nan ? " with NaN" : ""));
      const std::string file =
        dir / (std::string (encodingName (encoding)) + (with_nan ? "_nan" : "") + ".pcd");
      writeWithPcl (file, everyTypeCloud (with_nan), encoding, origin, orientation);
      expectSameAsPcl (file);
    }
}

TEST (PcdReader, AgreesWithPclOnPaddedPointTypes)
{
  // PointXYZRGBNormal and PointXYZI carry padding that PCL writes as "_" fields.
  ScratchFolder dir;
  pcl::PointCloud<pcl::PointXYZRGBNormal> normals;
  pcl::PointCloud<pcl::PointXYZI> intensities;
  std::mt19937 random (7);
  std::uniform_real_distribution<float> unit (-5.0f, 5.0f);
  for (int i = 0; i < 300; ++i)
  {
    pcl::PointXYZRGBNormal p;
    p.x = unit (random);
    p.y = unit (random);
    p.z = unit (random);
    p.rgba = static_cast<std::uint32_t> (random ());
    p.normal_x = unit (random);
    p.normal_y = unit (random);
    p.normal_z = unit (random);
    p.curvature = unit (random);
    normals.push_back (p);
    pcl::PointXYZI q;
    q.x = p.x;
    q.y = p.y;
    q.z = p.z;
    q.intensity = unit (random);
    intensities.push_back (q);
  }
  pcl::PCLPointCloud2 normal_blob, intensity_blob;
  pcl::toPCLPointCloud2 (normals, normal_blob);
  pcl::toPCLPointCloud2 (intensities, intensity_blob);
  // toPCLPointCloud2 lists rgb (offset 32) before normal_x (16); PCL 1.13's writer then writes
  // the padding before normal_x as COUNT -20, on which PCL's own reader loops forever (our
  // reader rejects the negative COUNT). Fields in offset order give well-formed "_" padding.
  std::sort (normal_blob.fields.begin (), normal_blob.fields.end (),
             [] (const pcl::PCLPointField& a, const pcl::PCLPointField& b)
             {
               return (a.offset < b.offset);
             });
  for (const Encoding encoding : {Encoding::ascii, Encoding::binary, Encoding::binary_compressed})
  {
    SCOPED_TRACE (encodingName (encoding));
    const std::string a = dir / (std::string ("normals_") + encodingName (encoding) + ".pcd");
    const std::string b = dir / (std::string ("intensity_") + encodingName (encoding) + ".pcd");
    writeWithPcl (a, normal_blob, encoding, Eigen::Vector4f::Zero (),
                  Eigen::Quaternionf::Identity ());
    writeWithPcl (b, intensity_blob, encoding, Eigen::Vector4f::Zero (),
                  Eigen::Quaternionf::Identity ());
    expectSameAsPcl (a);
    expectSameAsPcl (b);
  }
}

TEST (PcdReader, ReadsPcd06HeaderWithPointsOnly)
{
  // PCD 0.6 gives POINTS and no WIDTH / HEIGHT: an unorganized cloud of POINTS points.
  ScratchFolder dir;
  const std::string file = dir / "v06.pcd";
  spit (file,
        "VERSION .6\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nPOINTS 3\nDATA ascii\n"
        "1 2 3\n\n4 5 6\n7 8 nan\n");
  pcl::PCLPointCloud2 cloud;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  ASSERT_EQ (pcl_frontier::io::readPcdFile (file, cloud, origin, orientation), "");
  EXPECT_EQ (cloud.width, 3u);
  EXPECT_EQ (cloud.height, 1u);
  EXPECT_FALSE (cloud.is_dense);
  pcl::PointCloud<pcl::PointXYZ> xyz;
  pcl::fromPCLPointCloud2 (cloud, xyz);
  EXPECT_EQ (xyz[1].y, 5.0f);
  EXPECT_TRUE (std::isnan (xyz[2].z));
}

TEST (PcdReader, RejectsBrokenFilesWithAReasonAndAnEmptyCloud)
{
  ScratchFolder dir;
  const std::string header = kXyzHeader;
  struct Case
  {
      const char* name;
      std::string bytes;
      const char* reason;
  };
  std::string two_points (24, '\0');
  const std::vector<Case> cases = {
    {"no_data", header, "no DATA line"},
    {"unknown_line", header + "COLOR red\nDATA ascii\n1 2 3\n4 5 6\n", "unknown line 'COLOR'"},
    {"bad_pair", "FIELDS x y z\nSIZE 4 4 2\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n",
     "SIZE 2 and TYPE F"},
    {"negative_count",
     "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 -1 1\nWIDTH 1\nDATA ascii\n1 2 3\n",
     "COUNT line has an invalid value"},
    {"points_mismatch",
     "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 2\nPOINTS 3\nDATA ascii\n",
     "POINTS (3) is not WIDTH x HEIGHT (4)"},
    {"short_line", header + "DATA ascii\n1.5 2.5 3.5\n4.5 5.5\n",
     "has 2 values where the header announces 3"},
    {"not_a_number", header + "DATA ascii\n1 2 3\n4 five 6\n", "'five', not a value of field 'y'"},
    {"ascii_too_few", header + "DATA ascii\n1.25 2.25 3.25\n", "truncated"},
    {"int_out_of_range",
     "FIELDS x y z n\nSIZE 4 4 4 1\nTYPE F F F U\nWIDTH 1\nDATA ascii\n1 2 3 256\n",
     "'256', not a value of field 'n'"},
    {"binary_truncated", header + "DATA binary\n" + two_points.substr (0, 20),
     "more than the 20 bytes"},
    {"claims_billions",
     "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 100000\nHEIGHT 40000\nDATA binary\n" + two_points,
     "announces 4000000000 points"},
    {"compressed_no_sizes", header + "DATA binary_compressed\n" + std::string (3, '\0'),
     "no size words"},
  };
  for (const Case& c : cases)
  {
    SCOPED_TRACE (c.name);
    const std::string file = dir / (std::string (c.name) + ".pcd");
    spit (file, c.bytes);
    expectRejected (file, c.reason);
  }
}

TEST (PcdReader, RejectsCompressedBodiesThatDisagreeWithTheHeader)
{
  ScratchFolder dir;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int i = 0; i < 500; ++i)
    cloud.push_back (pcl::PointXYZ (0.01f * i, 0.0f, 1.0f));
  const std::string good = dir / "good.pcd";
  ASSERT_EQ (pcl::PCDWriter ().writeBinaryCompressed (good, cloud), 0);
  expectSameAsPcl (good);
  const std::string bytes = slurp (good);
  const std::size_t body =
    bytes.find ("DATA binary_compressed\n") + std::strlen ("DATA binary_compressed\n");
  std::uint32_t sizes[2];
  std::memcpy (sizes, &bytes[body], sizeof (sizes));
  ASSERT_EQ (sizes[1], 500u * 12u);

  // The uncompressed size word disagrees with WIDTH x HEIGHT x the point's bytes.
  std::string wrong_size = bytes;
  const std::uint32_t other = sizes[1] + 12;
  std::memcpy (&wrong_size[body + 4], &other, sizeof (other));
  spit (dir / "wrong_size.pcd", wrong_size);
  expectRejected (dir / "wrong_size.pcd", "compressed body holds 6012 bytes");

  // The compressed size word points beyond the end of the file.
  std::string beyond = bytes;
  const std::uint32_t huge = static_cast<std::uint32_t> (bytes.size ());
  std::memcpy (&beyond[body], &huge, sizeof (huge));
  spit (dir / "beyond.pcd", beyond);
  expectRejected (dir / "beyond.pcd", "truncated");

  // The compressed stream is cut short: it no longer decompresses to the announced size.
  std::string cut = bytes;
  const std::uint32_t shorter = sizes[0] / 2;
  std::memcpy (&cut[body], &shorter, sizeof (shorter));
  spit (dir / "cut.pcd", cut);
  expectRejected (dir / "cut.pcd", "does not decompress");
}
