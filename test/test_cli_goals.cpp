/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
// pcl_frontier_goals end to end: its CSV agrees with the library's FrontierClustering on the
// same map and options, its PCD holds the clusters and goals, and bad input gives one error
// line, a non-zero exit and no output file.
#include "junction_map.h"

#include <pcl_frontier/exploration/frontier_clustering.h>
#include <pcl_frontier/filters/frontier_detection.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>

#include <gtest/gtest.h>

#include <algorithm>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#ifndef PCL_FRONTIER_GOALS_EXE
#error "PCL_FRONTIER_GOALS_EXE must name the pcl_frontier_goals executable"
#endif

namespace
{
  const std::string kHeader =
    "rank,size,goal_x,goal_y,goal_z,dir_x,dir_y,dir_z,centroid_x,centroid_y,centroid_z,utility";

  class CliGoals : public ::testing::Test
  {
    protected:
      static void
      SetUpTestSuite ()
      {
        std::string pattern = ::testing::TempDir () + "pcl_frontier_goals_XXXXXX";
        std::vector<char> buffer (pattern.begin (), pattern.end ());
        buffer.push_back ('\0');
        ASSERT_NE (::mkdtemp (buffer.data ()), nullptr);
        dir_ = buffer.data ();
        junction_ = junction_map::makeJunction ();
        ASSERT_EQ (pcl::io::savePCDFileBinary (dir_ + "/junction.pcd", *junction_.cloud), 0);
        box_ = junction_map::makeClosedBox (Eigen::Vector3d (3.0, 2.5, 2.0));
        ASSERT_EQ (pcl::io::savePCDFileBinary (dir_ + "/box.pcd", *box_), 0);
      }

      static void
      TearDownTestSuite ()
      {
        if (!dir_.empty ())
          std::system (("rm -rf \"" + dir_ + "\"").c_str ());
      }

      /** Run the CLI with \a arguments; stderr into \a err. The exit status. */
      static int
      run (const std::string& arguments, std::string* err = nullptr)
      {
        const std::string err_file = dir_ + "/stderr.txt";
        const std::string command = std::string ("\"") + PCL_FRONTIER_GOALS_EXE + "\" " +
                                    arguments + " > \"" + dir_ + "/stdout.txt\" 2> \"" + err_file +
                                    "\"";
        const int status = std::system (command.c_str ());
        if (err)
          *err = readFile (err_file);
        return (WIFEXITED (status) ? WEXITSTATUS (status) : -1);
      }

      static std::string
      readFile (const std::string& file)
      {
        std::ifstream in (file);
        std::stringstream text;
        text << in.rdbuf ();
        return (text.str ());
      }

      static bool
      exists (const std::string& file)
      {
        struct stat info;
        return (::stat (file.c_str (), &info) == 0);
      }

      /** Files in the folder whose name starts with \a prefix (temporary files included). */
      static std::size_t
      countFiles (const std::string& prefix)
      {
        std::size_t count = 0;
        if (DIR* d = ::opendir (dir_.c_str ()))
        {
          while (const dirent* entry = ::readdir (d))
            count += std::string (entry->d_name).rfind (prefix, 0) == 0;
          ::closedir (d);
        }
        return (count);
      }

      /** The CSV rows (header excluded) as numbers; the header into \a header. */
      static std::vector<std::vector<double> >
      readCsv (const std::string& file, std::string& header)
      {
        std::ifstream in (file);
        std::getline (in, header);
        std::vector<std::vector<double> > rows;
        std::string line;
        while (std::getline (in, line))
        {
          std::vector<double> row;
          std::stringstream fields (line);
          std::string field;
          while (std::getline (fields, field, ','))
            row.push_back (std::stod (field));
          rows.push_back (row);
        }
        return (rows);
      }

      /** What the library gives with the CLI's defaults (no filter, tolerance LNR + MPD / 2)
        * and the given options. */
      static std::vector<pcl_frontier::FrontierCluster>
      library (const pcl::PointCloud<pcl::PointXYZ>::Ptr& map, const Eigen::Vector3f& robot,
               unsigned int min_size, double stand_off)
      {
        pcl_frontier::FrontierDetection<pcl::PointXYZ> detector;
        detector.setInputCloud (map);
        pcl::IndicesPtr frontiers (new pcl::Indices);
        detector.filter (*frontiers);
        pcl_frontier::FrontierClustering<pcl::PointXYZ> clustering;
        clustering.setInputCloud (map);
        clustering.setIndices (frontiers);
        clustering.setScores (detector);
        clustering.setClusterTolerance (detector.getRadiusSearch () +
                                        0.5 * detector.getMinPointDistance ());
        clustering.setMinClusterSize (min_size);
        clustering.setStandOff (stand_off);
        clustering.setRobotPosition (robot);
        std::vector<pcl_frontier::FrontierCluster> clusters;
        clustering.extract (clusters);
        return (clusters);
      }

      static void
      expectAgreement (const std::vector<std::vector<double> >& rows,
                       const std::vector<pcl_frontier::FrontierCluster>& clusters)
      {
        ASSERT_EQ (rows.size (), clusters.size ());
        for (std::size_t i = 0; i < rows.size (); ++i)
        {
          const auto& r = rows[i];
          const auto& c = clusters[i];
          ASSERT_EQ (r.size (), 12u);
          EXPECT_EQ (r[0], static_cast<double> (i + 1));
          EXPECT_EQ (r[1], static_cast<double> (c.size ()));
          for (int k = 0; k < 3; ++k)
          {
            EXPECT_NEAR (r[2 + k], c.goal[k], 2e-6);
            EXPECT_NEAR (r[5 + k], c.direction[k], 2e-6);
            EXPECT_NEAR (r[8 + k], c.centroid[k], 2e-6);
          }
          EXPECT_NEAR (r[11], c.utility, 2e-5);
        }
      }

      static std::string dir_;
      static junction_map::Junction junction_;
      static pcl::PointCloud<pcl::PointXYZ>::Ptr box_;
  };

  std::string CliGoals::dir_;
  junction_map::Junction CliGoals::junction_;
  pcl::PointCloud<pcl::PointXYZ>::Ptr CliGoals::box_;
} // namespace

TEST_F (CliGoals, JunctionGoalsAgreeWithTheLibrary)
{
  const std::string csv = dir_ + "/goals.csv", pcd = dir_ + "/goals.pcd";
  ASSERT_EQ (run ("\"" + dir_ + "/junction.pcd\" \"" + csv + "\" -goals \"" + pcd + "\""), 0);
  std::string header;
  const auto rows = readCsv (csv, header);
  EXPECT_EQ (header, kHeader);
  const auto clusters = library (junction_.cloud, Eigen::Vector3f::Zero (), 10, 1.0);
  ASSERT_EQ (clusters.size (), 3u); // one per branch (test_frontier_clustering checks where)
  expectAgreement (rows, clusters);

  // The PCD: every clustered frontier point, then the cluster's goal, rank by rank.
  pcl::PCLPointCloud2 blob;
  ASSERT_EQ (pcl::io::loadPCDFile (pcd, blob), 0);
  for (const char* field :
       {"x", "y", "z", "rgb", "rank", "goal", "direction_x", "direction_y", "direction_z"})
    EXPECT_GE (pcl::getFieldIndex (blob, field), 0) << field;
  pcl::PointCloud<pcl::PointXYZ> xyz;
  pcl::fromPCLPointCloud2 (blob, xyz);
  std::size_t expected = 0;
  for (const auto& c : clusters)
    expected += c.size () + 1;
  ASSERT_EQ (xyz.size (), expected);
  const int goal_field = pcl::getFieldIndex (blob, "goal");
  const int rank_field = pcl::getFieldIndex (blob, "rank");
  std::size_t at = 0;
  for (std::size_t i = 0; i < clusters.size (); ++i)
  {
    for (const auto index : clusters[i].indices)
    {
      EXPECT_EQ (xyz[at].getVector3fMap (), (*junction_.cloud)[index].getVector3fMap ());
      EXPECT_EQ (blob.data[at * blob.point_step + blob.fields[goal_field].offset], 0);
      ++at;
    }
    EXPECT_EQ (xyz[at].getVector3fMap (), clusters[i].goal);
    EXPECT_EQ (blob.data[at * blob.point_step + blob.fields[goal_field].offset], 1);
    std::uint32_t rank = 0;
    std::memcpy (&rank, &blob.data[at * blob.point_step + blob.fields[rank_field].offset], 4);
    EXPECT_EQ (rank, i + 1);
    ++at;
  }
}

TEST_F (CliGoals, RobotStandOffAndMinSizeOptions)
{
  const std::string csv = dir_ + "/goals_options.csv";
  ASSERT_EQ (run ("\"" + dir_ + "/junction.pcd\" \"" + csv +
                  "\" -robot 0.5,-6,1.25 -standoff 2.5 -min_size 20"),
             0);
  std::string header;
  auto rows = readCsv (csv, header);
  EXPECT_EQ (header, kHeader);
  const auto clusters = library (junction_.cloud, Eigen::Vector3f (0.5f, -6.0f, 1.25f), 20, 2.5);
  expectAgreement (rows, clusters);
  for (const auto& c : clusters)
    EXPECT_NEAR ((c.goal - c.centroid).norm (), 2.5f, 1e-4f);

  // A minimum size above every cluster: the header alone.
  std::size_t largest = 0;
  for (const auto& c : clusters)
    largest = std::max (largest, c.size ());
  ASSERT_EQ (
    run ("\"" + dir_ + "/junction.pcd\" \"" + csv + "\" -min_size " + std::to_string (largest + 1)),
    0);
  rows = readCsv (csv, header);
  EXPECT_EQ (header, kHeader);
  EXPECT_TRUE (rows.empty ());
}

// A UTM-scale map with double x y z: the CLI works relative to a local origin, and its goals
// and centroids come back in the file's frame.
TEST_F (CliGoals, DoubleCoordinatesComeBackInTheFilesFrame)
{
  const Eigen::Vector3d offset (500000.0, 6000000.0, 120.0);
  pcl::PCLPointCloud2 blob;
  const char* names[] = {"x", "y", "z"};
  for (std::uint32_t k = 0; k < 3; ++k)
  {
    pcl::PCLPointField field;
    field.name = names[k];
    field.offset = 8 * k;
    field.datatype = pcl::PCLPointField::FLOAT64;
    field.count = 1;
    blob.fields.push_back (field);
  }
  blob.point_step = 24;
  blob.height = 1;
  blob.width = static_cast<std::uint32_t> (junction_.cloud->size ());
  blob.row_step = blob.width * blob.point_step;
  blob.is_dense = true;
  blob.data.resize (blob.row_step);
  for (std::size_t i = 0; i < junction_.cloud->size (); ++i)
    for (int k = 0; k < 3; ++k)
    {
      const double v = static_cast<double> ((*junction_.cloud)[i].getVector3fMap ()[k]) + offset[k];
      std::memcpy (&blob.data[i * 24 + 8 * k], &v, 8);
    }
  const std::string map = dir_ + "/junction_utm.pcd", csv = dir_ + "/goals_utm.csv";
  ASSERT_EQ (pcl::PCDWriter ().writeBinary (map, blob), 0);
  const Eigen::Vector3d robot = offset + Eigen::Vector3d (0.5, 2.0, 0.0);
  char robot_text[128];
  std::snprintf (robot_text, sizeof (robot_text), "%.3f,%.3f,%.3f", robot.x (), robot.y (),
                 robot.z ());
  ASSERT_EQ (run ("\"" + map + "\" \"" + csv + "\" -robot " + robot_text), 0);
  std::string header;
  const auto rows = readCsv (csv, header);
  EXPECT_EQ (header, kHeader);
  const auto clusters = library (junction_.cloud, Eigen::Vector3f (0.5f, 2.0f, 0.0f), 10, 1.0);
  ASSERT_EQ (rows.size (), clusters.size ());
  for (std::size_t i = 0; i < rows.size (); ++i)
  {
    EXPECT_EQ (rows[i][1], static_cast<double> (clusters[i].size ()));
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR (rows[i][2 + k], clusters[i].goal[k] + offset[k], 1e-4);
      EXPECT_NEAR (rows[i][8 + k], clusters[i].centroid[k] + offset[k], 1e-4);
      EXPECT_NEAR (rows[i][5 + k], clusters[i].direction[k], 1e-4);
    }
    EXPECT_NEAR (rows[i][11], clusters[i].utility, 1e-3);
  }
}

// A closed box's edges are object edges, not frontiers: the plane projection filter removes them
// (the default chain, no filter, does not).
TEST_F (CliGoals, ClosedBoxHasNoGoalsWithPlaneProjection)
{
  const std::string csv = dir_ + "/box_goals.csv";
  ASSERT_EQ (run ("\"" + dir_ + "/box.pcd\" \"" + csv + "\" -filter plane_projection"), 0);
  std::string header;
  const auto rows = readCsv (csv, header);
  EXPECT_EQ (header, kHeader);
  EXPECT_TRUE (rows.empty ());
}

TEST_F (CliGoals, BadInputGivesOneLineAndNoFile)
{
  const std::string map = "\"" + dir_ + "/junction.pcd\" ";
  const std::vector<std::string> bad = {
    "\"" + dir_ + "/missing.pcd\" ",
    map + "-robot 1,2",
    map + "-robot 1,2,x",
    map + "-min_size 0",
    map + "-min_size 2.5",
    map + "-standoff -1",
    map + "-standoff abc",
    map + "-filter bogus",
    map + "-radius 0.05", // LNR below MPD: the detector's one-line PCL_ERROR
  };
  for (const auto& arguments : bad)
  {
    const std::string csv = dir_ + "/bad.csv";
    std::string err;
    EXPECT_NE (run (arguments + "\"" + csv + "\" -goals \"" + dir_ + "/bad.pcd\"", &err), 0)
      << arguments;
    EXPECT_EQ (std::count (err.begin (), err.end (), '\n'), 1) << arguments << ": " << err;
    EXPECT_EQ (countFiles ("bad."), 0u) << arguments;
  }
  EXPECT_EQ (run ("-h"), 0);
  EXPECT_NE (run (map), 0); // no output file named
}
