/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "cli_test_helpers.h"
#include "dense_tunnel.h"

#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/features/mean_vector_estimation.h>
#include <pcl_frontier/filters/plane_projection_filter.h>
#include <pcl_frontier/sim/shape_generator.h>

#include <pcl/filters/voxel_grid.h>
#include <pcl/io/pcd_io.h>

#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

using pcl_frontier_test::run;
using pcl_frontier_test::ScratchFolder;

namespace
{
  const std::string kExe = PCL_FRONTIER_DETECT_EXE;

  pcl_frontier::LabelledCloud
  box ()
  {
    pcl_frontier::ShapeGenerator generator;
    generator.setSeed (11);
    return (generator.generate (pcl_frontier::Shape::Cube));
  }

  /** The frontiers the library finds on \a cloud with the plane-projection filter. */
  pcl::Indices
  libraryFrontiers (const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, double threshold)
  {
    pcl_frontier::FrontierDetection<pcl::PointXYZ> detector;
    detector.setInputCloud (cloud);
    detector.setThreshold (threshold);
    detector.addFalsePositiveFilter (
      pcl::make_shared<pcl_frontier::PlaneProjectionFilter<pcl::PointXYZ> > ());
    pcl::Indices indices;
    detector.filter (indices);
    return (indices);
  }
} // namespace

// -score selects the library's decision: the CLI keeps exactly the points FrontierDetection
// keeps with that decision and threshold; without it, the plain score decides.
TEST (CliDetect, ScoreOptionSelectsTheDecision)
{
  ScratchFolder dir;
  const auto shape = box ();
  const std::string in = dir / "box.pcd";
  pcl::io::savePCDFileBinary (in, *shape.cloud);
  struct Case
  {
      std::string option;
      pcl_frontier::FrontierDecision decision;
      double threshold;
  };
  const Case cases[] = {
    {"", pcl_frontier::FrontierDecision::PlainScore, 0.5},
    {"-score plain", pcl_frontier::FrontierDecision::PlainScore, 0.5},
    {"-score confidence", pcl_frontier::FrontierDecision::Confidence, 0.5},
    {"-score confidence -score_thresh 0.8", pcl_frontier::FrontierDecision::Confidence, 0.8}};
  for (const Case& c : cases)
  {
    const std::string out = dir / "frontiers.pcd";
    const auto result = run (kExe + " " + in + " " + out + " " + c.option);
    ASSERT_EQ (result.exit_code, 0) << c.option << "\n" << result.output;
    pcl::PointCloud<pcl::PointXYZ> frontiers;
    ASSERT_EQ (pcl::io::loadPCDFile (out, frontiers), 0);
    pcl_frontier::FrontierDetection<pcl::PointXYZ> detector;
    detector.setInputCloud (shape.cloud);
    detector.setDecision (c.decision, c.threshold);
    pcl::Indices expected;
    detector.filter (expected);
    ASSERT_FALSE (expected.empty ()) << c.option;
    ASSERT_EQ (frontiers.size (), expected.size ()) << c.option;
    for (std::size_t k = 0; k < expected.size (); ++k)
      EXPECT_EQ (frontiers[k].getVector3fMap (), (*shape.cloud)[expected[k]].getVector3fMap ())
        << c.option;
  }
}

TEST (CliDetect, RoundTripAgreesWithTheLibrary)
{
  ScratchFolder dir;
  const auto shape = box ();
  // The map carries an extra field, which the output must keep.
  pcl::PointCloud<pcl::PointXYZI> map;
  for (std::size_t i = 0; i < shape.cloud->size (); ++i)
  {
    pcl::PointXYZI p;
    p.getVector3fMap () = (*shape.cloud)[i].getVector3fMap ();
    p.intensity = static_cast<float> (i);
    map.push_back (p);
  }
  for (const std::string format : {"ascii", "binary", "binary_compressed"})
  {
    const std::string in = dir / ("map_" + format + ".pcd");
    if (format == "ascii")
      pcl::io::savePCDFileASCII (in, map);
    else if (format == "binary")
      pcl::io::savePCDFileBinary (in, map);
    else
      pcl::io::savePCDFileBinaryCompressed (in, map);
    const std::string out = dir / ("frontiers_" + format + ".pcd");
    const std::string scores = dir / ("scores_" + format + ".pcd");
    const auto result =
      run (kExe + " " + in + " " + out + " -filter plane_projection -thresh 0.25 -scores " +
           scores + " -threads 2");
    ASSERT_EQ (result.exit_code, 0) << result.output;
    EXPECT_NE (result.output.find ("ms"), std::string::npos) << "reports the time taken";

    // The reference is the library on the map as the file holds it (ascii rounds coordinates).
    pcl::PointCloud<pcl::PointXYZ>::Ptr loaded (new pcl::PointCloud<pcl::PointXYZ>);
    ASSERT_EQ (pcl::io::loadPCDFile (in, *loaded), 0);
    pcl::PointCloud<pcl::PointXYZI> frontiers;
    ASSERT_EQ (pcl::io::loadPCDFile (out, frontiers), 0);
    const pcl::Indices expected = libraryFrontiers (loaded, 0.25);
    ASSERT_EQ (frontiers.size (), expected.size ());
    for (std::size_t k = 0; k < expected.size (); ++k)
      EXPECT_EQ (frontiers[k].intensity, static_cast<float> (expected[k])) << format;

    // -scores: every input point in input order, with the detector's fields and no others (the
    // confidence's research variants are the evaluation library's).
    pcl::PCLPointCloud2 blob;
    ASSERT_EQ (pcl::io::loadPCDFile (scores, blob), 0);
    const std::set<std::string> fields = {"x",           "y",           "z",
                                          "score",       "neighbours",  "direction_x",
                                          "direction_y", "direction_z", "projected_score",
                                          "confidence",  "frontier"};
    std::set<std::string> written;
    for (const auto& field : blob.fields)
      if (field.name != "_") // padding
        written.insert (field.name);
    EXPECT_EQ (written, fields) << format;
    pcl::PointCloud<pcl_frontier::FrontierScore> score_cloud;
    pcl::fromPCLPointCloud2 (blob, score_cloud);
    ASSERT_EQ (score_cloud.size (), shape.cloud->size ());
    pcl_frontier::MeanVectorEstimation<pcl::PointXYZ> mve;
    mve.setInputCloud (loaded);
    mve.setRadiusSearch (0.35);
    pcl::PointCloud<pcl_frontier::FrontierScore> reference;
    mve.compute (reference);
    std::set<int> frontier_set (expected.begin (), expected.end ());
    const int frontier_field = pcl::getFieldIndex (blob, "frontier");
    const int projected_field = pcl::getFieldIndex (blob, "projected_score");
    mve.setPlaneProjection (true);
    pcl::PointCloud<pcl_frontier::FrontierScore> projected;
    mve.compute (projected);
    for (std::size_t i = 0; i < score_cloud.size (); ++i)
    {
      EXPECT_EQ (score_cloud[i].score, reference[i].score);
      EXPECT_EQ (score_cloud[i].neighbours, reference[i].neighbours);
      const std::uint8_t flag = blob.data[i * blob.point_step + blob.fields[frontier_field].offset];
      EXPECT_EQ (flag == 1, frontier_set.count (static_cast<int> (i)) == 1);
      float p;
      std::memcpy (&p, &blob.data[i * blob.point_step + blob.fields[projected_field].offset], 4);
      EXPECT_EQ (p, projected[i].score);
    }
  }
}

TEST (CliDetect, KdTreeAndCellHashSearchesWriteTheSameFiles)
{
  // -search kdtree (PCL's KdTreeFLANN, what PCL users pass) and the default cell_hash give the
  // same frontiers and the same scores, to the byte, with every filter chain.
  ScratchFolder dir;
  const auto shape = box ();
  pcl::io::savePCDFileBinary (dir / "map.pcd", *shape.cloud);
  auto slurp = [] (const std::string& file)
  {
    std::ifstream in (file, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf ();
    return (bytes.str ());
  };
  for (const std::string filter :
       {"none", "count", "plane_distance", "plane_projection", "count,plane_projection"})
  {
    std::array<std::string, 2> frontiers, scores;
    const std::array<std::string, 2> searches = {"kdtree", "cell_hash"};
    for (std::size_t s = 0; s < 2; ++s)
    {
      const std::string out = dir / (searches[s] + "_out.pcd");
      const std::string score_file = dir / (searches[s] + "_scores.pcd");
      const auto result = run (kExe + " " + (dir / "map.pcd") + " " + out + " -filter " + filter +
                               " -search " + searches[s] + " -threads 2 -scores " + score_file);
      ASSERT_EQ (result.exit_code, 0) << result.output;
      frontiers[s] = slurp (out);
      scores[s] = slurp (score_file);
    }
    EXPECT_GT (frontiers[0].size (), 300u) << filter << ": the output holds frontier points";
    EXPECT_EQ (frontiers[0], frontiers[1]) << filter;
    EXPECT_EQ (scores[0], scores[1]) << filter;
  }
}

TEST (CliDetect, OrganizedInputKeepsItsShapeInTheScores)
{
  ScratchFolder dir;
  const auto shape = box ();
  pcl::PointCloud<pcl::PointXYZ> organized (*shape.cloud);
  organized.resize (organized.size () / 8 * 8);
  organized.width = 8;
  organized.height = static_cast<std::uint32_t> (organized.size () / 8);
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  organized[3] = pcl::PointXYZ (nan, nan, nan);
  organized.is_dense = false;
  pcl::io::savePCDFileBinary (dir / "organized.pcd", organized);
  const auto result = run (kExe + " " + (dir / "organized.pcd") + " " + (dir / "out.pcd") +
                           " -scores " + (dir / "scores.pcd"));
  ASSERT_EQ (result.exit_code, 0) << result.output;
  pcl::PCLPointCloud2 blob;
  ASSERT_EQ (pcl::io::loadPCDFile (dir / "scores.pcd", blob), 0);
  EXPECT_EQ (blob.width, 8u);
  EXPECT_EQ (blob.height, organized.height);
  pcl::PointCloud<pcl_frontier::FrontierScore> scores;
  pcl::fromPCLPointCloud2 (blob, scores);
  EXPECT_TRUE (std::isnan (scores[3].score));
}

TEST (CliDetect, BadInputExitsNonZeroWithOneLineAndNoFile)
{
  ScratchFolder dir;
  const auto shape = box ();
  const std::string good = dir / "good.pcd";
  pcl::io::savePCDFileBinary (good, *shape.cloud);
  pcl::PointCloud<pcl::Intensity> no_xyz;
  no_xyz.resize (10);
  pcl::io::savePCDFileASCII (dir / "no_xyz.pcd", no_xyz);
  {
    std::ofstream (dir / "empty.pcd");
  }
  {
    std::ofstream (dir / "garbage.pcd")
      << "ply\nformat ascii 1.0\nelement vertex 1\nend_header\n0 0 0\n";
  }
  std::filesystem::create_directory (dir / "folder.pcd");

  const std::string out = dir / "out.pcd";
  const std::string cases[] = {
    kExe + " " + (dir / "missing.pcd") + " " + out,
    kExe + " " + (dir / "empty.pcd") + " " + out,
    kExe + " " + (dir / "garbage.pcd") + " " + out,
    kExe + " " + (dir / "no_xyz.pcd") + " " + out,
    kExe + " " + (dir / "folder.pcd") + " " + out,
    kExe + " " + good + " " + out + " -thresh 1.5",
    kExe + " " + good + " " + out + " -thresh abc",
    kExe + " " + good + " " + out + " -radius 0.05",
    kExe + " " + good + " " + out + " -mpd -1",
    kExe + " " + good + " " + out + " -filter magic",
    kExe + " " + good + " " + out + " -score magic",
    kExe + " " + good + " " + out + " -score learned",
    kExe + " " + good + " " + out + " -score confidence -score_thresh abc",
    kExe + " " + good + " " + out + " -filter count -count_thresh -2",
    kExe + " " + good + " " + out + " -threads 1.5",
    kExe + " " + good + " " + out + " -voxel 0",
    kExe + " " + good + " " + out + " -voxel 1e-9",
    kExe + " " + good + " " + (dir / "no/such/folder/out.pcd"),
    kExe + " " + good,
  };
  for (const std::string& command : cases)
  {
    const auto result = run (command);
    EXPECT_NE (result.exit_code, 0) << command;
    EXPECT_EQ (pcl_frontier_test::lineCount (result.output), 1u) << command << "\n"
                                                                 << result.output;
    EXPECT_FALSE (std::filesystem::exists (out)) << command;
  }
  // Nothing but the inputs is left in the folder: no temporary or partial file.
  EXPECT_EQ (dir.entries (), 5u);
}

TEST (CliDetect, HelpWithoutArguments)
{
  const auto result = run (kExe);
  EXPECT_NE (result.exit_code, 0);
  for (const char* option : {"-radius", "-mpd", "-thresh", "-filter", "-scores", "-threads"})
    EXPECT_NE (result.output.find (option), std::string::npos) << option;
  EXPECT_NE (result.output.find ("0.35"), std::string::npos) << "help shows the defaults";
}

TEST (CliDetect, BrokenFilesExitNonZeroWithOneLine)
{
  ScratchFolder dir;
  const auto shape = box ();
  const std::string good = dir / "good.pcd";
  pcl::io::savePCDFileBinary (good, *shape.cloud);
  const auto size = std::filesystem::file_size (good);
  // A binary PCD cut in the middle of its points.
  std::filesystem::copy_file (good, dir / "truncated.pcd");
  std::filesystem::resize_file (dir / "truncated.pcd", size - 1000);
  // An ascii PCD whose header claims more points than it holds.
  pcl::PointCloud<pcl::PointXYZ> few;
  for (int i = 0; i < 5; ++i)
    few.push_back (pcl::PointXYZ (0.1f * i, 0.0f, 0.0f));
  pcl::io::savePCDFileASCII (dir / "few.pcd", few);
  {
    std::ifstream in (dir / "few.pcd");
    std::stringstream text;
    text << in.rdbuf ();
    std::string header = text.str ();
    for (const std::string key : {"WIDTH 5", "POINTS 5"})
      header.replace (header.find (key), key.size (), key.substr (0, key.size () - 1) + "50");
    std::ofstream (dir / "claims_more.pcd") << header;
  }
  const std::string out = dir / "out.pcd";
  for (const std::string input : {"truncated.pcd", "claims_more.pcd"})
  {
    const auto result = run (kExe + " " + (dir / input) + " " + out);
    EXPECT_NE (result.exit_code, 0) << input;
    EXPECT_EQ (pcl_frontier_test::lineCount (result.output), 1u) << input << "\n" << result.output;
    EXPECT_FALSE (std::filesystem::exists (out)) << input;
  }
}

TEST (CliDetect, DoubleCoordinatesAtUtmScaleRoundTrip)
{
  // The box placed at UTM-like coordinates, stored as doubles (SIZE 8): float32 alone would
  // resolve only 0.5 m at 5.4e6 m. The CLI works relative to a local origin and writes its
  // output back in the input's frame and type.
  ScratchFolder dir;
  const auto shape = box ();
  const Eigen::Vector3d offset (456789.0, 5432109.0, 312.0);
  pcl::PCLPointCloud2 blob;
  for (const char* name : {"x", "y", "z"})
  {
    pcl::PCLPointField field;
    field.name = name;
    field.offset = static_cast<std::uint32_t> (blob.fields.size () * 8);
    field.datatype = pcl::PCLPointField::FLOAT64;
    field.count = 1;
    blob.fields.push_back (field);
  }
  blob.point_step = 24;
  blob.width = static_cast<std::uint32_t> (shape.cloud->size ());
  blob.height = 1;
  blob.row_step = blob.point_step * blob.width;
  blob.is_dense = true;
  blob.data.resize (blob.row_step);
  for (std::size_t i = 0; i < shape.cloud->size (); ++i)
    for (int a = 0; a < 3; ++a)
    {
      const double v = static_cast<double> ((*shape.cloud)[i].data[a]) + offset[a];
      std::memcpy (&blob.data[i * 24 + a * 8], &v, 8);
    }
  pcl::PCDWriter writer;
  ASSERT_EQ (writer.writeBinary (dir / "utm.pcd", blob), 0);

  const auto result = run (kExe + " " + (dir / "utm.pcd") + " " + (dir / "out.pcd") + " -scores " +
                           (dir / "scores.pcd"));
  ASSERT_EQ (result.exit_code, 0) << result.output;
  pcl::PCLPointCloud2 out;
  ASSERT_EQ (pcl::io::loadPCDFile (dir / "out.pcd", out), 0);
  ASSERT_EQ (out.fields.size (), 3u);
  EXPECT_EQ (out.fields[0].datatype, pcl::PCLPointField::FLOAT64);

  // The same frontiers as the library finds on the box at the origin, up to points whose score
  // lies within 1e-4 of T: the local origin differs from the offset by whole metres, which
  // moves the float coordinates by at most 1 ulp of a few metres (0.5 um).
  pcl_frontier::FrontierDetection<pcl::PointXYZ> detector;
  detector.setInputCloud (shape.cloud);
  pcl::Indices expected;
  detector.filter (expected);
  std::set<std::array<long, 3> > expected_mm;
  for (const auto i : expected)
  {
    const auto& p = (*shape.cloud)[i];
    expected_mm.insert (
      {std::lround (p.x * 1e3), std::lround (p.y * 1e3), std::lround (p.z * 1e3)});
  }
  std::size_t matched = 0;
  for (std::size_t i = 0; i < out.width * out.height; ++i)
  {
    double v[3];
    std::memcpy (v, &out.data[i * out.point_step], 24);
    matched += expected_mm.count ({std::lround ((v[0] - offset[0]) * 1e3),
                                   std::lround ((v[1] - offset[1]) * 1e3),
                                   std::lround ((v[2] - offset[2]) * 1e3)});
  }
  std::size_t borderline = 0;
  for (const auto& s : detector.getScores ())
    borderline += std::abs (s.score - 0.22) < 1e-4;
  EXPECT_GE (matched + borderline, expected.size ());
  EXPECT_LE (out.width * out.height, expected.size () + borderline);

  pcl::PCLPointCloud2 scores;
  ASSERT_EQ (pcl::io::loadPCDFile (dir / "scores.pcd", scores), 0);
  EXPECT_EQ (scores.fields[pcl::getFieldIndex (scores, "x")].datatype, pcl::PCLPointField::FLOAT64);
  EXPECT_EQ (scores.width, blob.width);
}

TEST (CliDetect, DenseScanWarnsWithItsSpacingAndTheFixes)
{
  // A tunnel wall sampled every 5 mm, as a raw scan is, against the default MPD of 0.1 m.
  ScratchFolder dir;
  const auto tunnel = pcl_frontier_test::denseTunnel (0.005);
  pcl::io::savePCDFileBinary (dir / "tunnel.pcd", *tunnel);
  const auto result = run (kExe + " " + (dir / "tunnel.pcd") + " " + (dir / "out.pcd"));
  ASSERT_EQ (result.exit_code, 0) << result.output;
  for (const char* part : {"Warning: ", "median point spacing is 0.005 m", "-voxel at 0.1 m",
                           "-mpd 0.005", "-radius 0.0175"})
    EXPECT_NE (result.output.find (part), std::string::npos) << part << " in:\n" << result.output;
  EXPECT_EQ (result.output.find ("[pcl_frontier::"), std::string::npos)
    << "the library's own warning is not repeated:\n"
    << result.output;

  // The warning changes nothing: the output is the library's result on the same cloud.
  pcl::PointCloud<pcl::PointXYZ>::Ptr loaded (new pcl::PointCloud<pcl::PointXYZ>);
  ASSERT_EQ (pcl::io::loadPCDFile (dir / "tunnel.pcd", *loaded), 0);
  pcl_frontier::FrontierDetection<pcl::PointXYZ> detector;
  detector.setInputCloud (loaded);
  detector.setWarnOnUnfitData (false);
  pcl::Indices expected;
  detector.filter (expected);
  pcl::PointCloud<pcl::PointXYZ> frontiers;
  ASSERT_EQ (pcl::io::loadPCDFile (dir / "out.pcd", frontiers), 0);
  ASSERT_EQ (frontiers.size (), expected.size ());
  for (std::size_t k = 0; k < expected.size (); ++k)
    EXPECT_EQ (frontiers[k].getVector3fMap (), (*loaded)[expected[k]].getVector3fMap ());
}

TEST (CliDetect, VoxelOptionEqualsVoxelGridThenDetection)
{
  ScratchFolder dir;
  const auto tunnel = pcl_frontier_test::denseTunnel (0.005, 0.6, 0.6);
  pcl::io::savePCDFileBinary (dir / "tunnel.pcd", *tunnel);
  const auto result = run (kExe + " " + (dir / "tunnel.pcd") + " " + (dir / "out.pcd") +
                           " -voxel 0.1 -scores " + (dir / "scores.pcd"));
  ASSERT_EQ (result.exit_code, 0) << result.output;
  EXPECT_EQ (result.output.find ("Warning"), std::string::npos) << "thinned to MPD, the data fit:\n"
                                                                << result.output;
  EXPECT_NE (result.output.find ("voxelised at 0.1 m"), std::string::npos) << result.output;

  pcl::PointCloud<pcl::PointXYZ>::Ptr loaded (new pcl::PointCloud<pcl::PointXYZ>);
  ASSERT_EQ (pcl::io::loadPCDFile (dir / "tunnel.pcd", *loaded), 0);
  pcl::PointCloud<pcl::PointXYZ>::Ptr thinned (new pcl::PointCloud<pcl::PointXYZ>);
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setLeafSize (0.1f, 0.1f, 0.1f);
  grid.setInputCloud (loaded);
  grid.filter (*thinned);
  ASSERT_LT (thinned->size (), loaded->size () / 100);
  pcl_frontier::FrontierDetection<pcl::PointXYZ> detector;
  detector.setInputCloud (thinned);
  pcl::Indices expected;
  detector.filter (expected);
  ASSERT_FALSE (expected.empty ()) << "the tunnel's two rims are frontiers";

  // The outputs hold the voxelised cloud's points: the frontiers among them, and every one of
  // them in the scores.
  pcl::PCLPointCloud2 out;
  ASSERT_EQ (pcl::io::loadPCDFile (dir / "out.pcd", out), 0);
  EXPECT_EQ (out.fields.size (), 3u) << "x y z of the voxel centroids";
  pcl::PointCloud<pcl::PointXYZ> frontiers;
  pcl::fromPCLPointCloud2 (out, frontiers);
  ASSERT_EQ (frontiers.size (), expected.size ());
  for (std::size_t k = 0; k < expected.size (); ++k)
    EXPECT_EQ (frontiers[k].getVector3fMap (), (*thinned)[expected[k]].getVector3fMap ());
  pcl::PointCloud<pcl_frontier::FrontierScore> scores;
  ASSERT_EQ (pcl::io::loadPCDFile (dir / "scores.pcd", scores), 0);
  ASSERT_EQ (scores.size (), thinned->size ());
  for (std::size_t i = 0; i < scores.size (); ++i)
    EXPECT_EQ (scores[i].score, detector.getScores ()[i].score);
}

TEST (CliDetect, RadiusFarOutsideTheMethodsRangeWarns)
{
  ScratchFolder dir;
  const auto shape = box ();
  pcl::io::savePCDFileBinary (dir / "box.pcd", *shape.cloud);
  const auto warned =
    run (kExe + " " + (dir / "box.pcd") + " " + (dir / "out.pcd") + " -radius 5 -threads 2");
  ASSERT_EQ (warned.exit_code, 0) << warned.output;
  EXPECT_NE (warned.output.find ("Warning: LNR / MPD = 50 (LNR 5 m, MPD 0.1 m)"), std::string::npos)
    << warned.output;
  EXPECT_NE (warned.output.find ("-radius between 0.15 and 0.4 m"), std::string::npos)
    << warned.output;
  const auto fits = run (kExe + " " + (dir / "box.pcd") + " " + (dir / "out.pcd"));
  ASSERT_EQ (fits.exit_code, 0) << fits.output;
  EXPECT_EQ (fits.output.find ("Warning"), std::string::npos) << fits.output;
}
