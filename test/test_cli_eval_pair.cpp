/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "cli_test_helpers.h"
#include "two_view_scene.h"

#include <pcl/io/pcd_io.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <regex>

using pcl_frontier_test::lineCount;
using pcl_frontier_test::run;
using pcl_frontier_test::ScratchFolder;

namespace
{
  const std::string kEval = PCL_FRONTIER_EVAL_EXE;
  const std::string kDetect = PCL_FRONTIER_DETECT_EXE;

  /** Views A and B of the room corner in \a dir, as a.pcd and b.pcd. */
  void
  writeViews (const ScratchFolder& dir)
  {
    pcl::io::savePCDFileBinary (dir / "a.pcd", *pcl_frontier_test::viewA ());
    pcl::io::savePCDFileBinary (dir / "b.pcd", *pcl_frontier_test::viewB ());
  }

  std::string
  pair (const ScratchFolder& dir, const std::string& options)
  {
    return (kEval + " --pair " + dir / "a.pcd" + " " + dir / "b.pcd" + " --threads 1 " + options);
  }

  void
  writeText (const std::string& file, const std::string& text)
  {
    std::ofstream (file) << text;
  }

  const std::string kHeader = "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
} // namespace

// The registration, the class shares and a row per score and chain, with the report in --out.
TEST (CliEvalPair, PrintsTheRegistrationTheSharesAndTheTable)
{
  ScratchFolder dir;
  writeViews (dir);
  const auto result = run (pair (dir, "--out " + dir / "report"));
  ASSERT_EQ (result.exit_code, 0) << result.output;
  for (const char* line :
       {"Registration of ", "converged, fitness ", "RMSE ", "Transform B -> A: x ",
        "Two-view truth of ", " frontier ", " covered ", " physical_edge ", " unknown ",
        "| plain | score |", "| projected | score |", "| confidence | score |",
        "| pcl_boundary | score |", "| detector, filter none | labels |",
        "| detector, filter count |", "| detector, filter density_relative |",
        "| detector, filter plane_distance |", "| detector, filter plane_projection |",
        "| detector, filter hole |"})
    EXPECT_NE (result.output.find (line), std::string::npos) << line << "\n" << result.output;
  for (const char* file : {"summary.md", "table.csv", "labelled.pcd", "classified.png"})
    EXPECT_TRUE (std::filesystem::is_regular_file (dir / ("report/" + std::string (file)))) << file;
  pcl::PointCloud<pcl::PointXYZRGB> labelled;
  ASSERT_EQ (pcl::io::loadPCDFile (dir / "report/labelled.pcd", labelled), 0);
  EXPECT_GT (labelled.size (), 1000u);
}

// The default detector's labels are pcl_frontier_detect's on A thinned with -voxel MPD.
TEST (CliEvalPair, DefaultDetectorIsTheDetectCli)
{
  ScratchFolder dir;
  writeViews (dir);
  const auto result = run (pair (dir, ""));
  ASSERT_EQ (result.exit_code, 0) << result.output;
  std::smatch match;
  ASSERT_TRUE (std::regex_search (result.output, match,
                                  std::regex ("labels ([0-9]+) of the ([0-9]+) points")));
  const auto detect =
    run (kDetect + " " + dir / "a.pcd" + " " + dir / "f.pcd" + " -voxel 0.1 -threads 1");
  ASSERT_EQ (detect.exit_code, 0) << detect.output;
  EXPECT_NE (detect.output.find ("Found " + match[1].str () + " frontier points of " +
                                 match[2].str () + " "),
             std::string::npos)
    << detect.output << "\n"
    << match[0];
}

// --guess as x,y,z,yaw near the true pose gives the same transform as from the identity, to
// within a tenth of MPD.
TEST (CliEvalPair, GuessStartsTheRegistration)
{
  ScratchFolder dir;
  writeViews (dir);
  const auto transformOf = [] (const std::string& output)
  {
    std::smatch m;
    std::regex_search (output, m, std::regex ("Transform B -> A: x (\\S+) y (\\S+) z (\\S+) m"));
    return (Eigen::Vector3d (std::stod (m[1]), std::stod (m[2]), std::stod (m[3])));
  };
  const auto plain = run (pair (dir, ""));
  const auto guessed = run (pair (dir, "--guess 0.1,-0.05,0,3.5"));
  ASSERT_EQ (plain.exit_code, 0) << plain.output;
  ASSERT_EQ (guessed.exit_code, 0) << guessed.output;
  EXPECT_LT ((transformOf (plain.output) - transformOf (guessed.output)).norm (), 0.01);
}

// Bad input: one line naming the file or the value, a non-zero exit, and no file written.
TEST (CliEvalPair, BadInputIsOneLineAndNoOutput)
{
  ScratchFolder dir;
  writeViews (dir);
  writeText (dir / "empty.pcd",
             kHeader + "WIDTH 0\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 0\nDATA ascii\n");
  writeText (dir / "nan.pcd", kHeader + "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\n"
                                        "DATA ascii\nnan nan nan\nnan nan nan\n");
  const std::string a = dir / "a.pcd", b = dir / "b.pcd", out = " --out " + dir / "out";
  const std::vector<std::pair<std::string, std::string>> cases = {
    {kEval + " --pair " + dir / "missing.pcd" + " " + b + out, "missing.pcd"},
    {kEval + " --pair " + a + " " + dir / "empty.pcd" + out, "empty.pcd"},
    {kEval + " --pair " + dir / "nan.pcd" + " " + b + out, "nan.pcd"},
    {kEval + " --pair " + a + " " + b + " --mpd abc" + out, "abc"},
    {kEval + " --pair " + a + " " + b + " --ratio 1" + out, "--ratio"},
    {kEval + " --pair " + a + " " + b + " --guess 1,2" + out, "1,2"},
    {kEval + " --pair " + a + " " + b + " --threads -1" + out, "-1"},
    {kEval + " --pair " + a + " " + b + " --range-min 5 --range-max 2" + out, "--range-max"},
    {kEval + " --pair " + a + " " + b + " --colour red" + out, "--colour"},
    {kEval + " --pair " + a + out, "two PCD files"}};
  for (const auto& [command, named] : cases)
  {
    const auto result = run (command);
    EXPECT_NE (result.exit_code, 0) << command;
    EXPECT_EQ (lineCount (result.output), 1u) << command << "\n" << result.output;
    EXPECT_NE (result.output.find (named), std::string::npos) << command << "\n" << result.output;
    EXPECT_FALSE (std::filesystem::exists (dir / "out")) << command;
  }
}

// A second view that is A with noise of several MPD is refused, in one line, with no output.
TEST (CliEvalPair, RegistrationAboveHalfMpdIsRefused)
{
  ScratchFolder dir;
  auto noisy = pcl_frontier_test::viewA ();
  pcl::io::savePCDFileBinary (dir / "a.pcd", *noisy);
  std::mt19937 random (9);
  std::normal_distribution<float> noise (0.0f, 0.3f);
  for (auto& p : *noisy)
    p.getVector3fMap () += Eigen::Vector3f (noise (random), noise (random), noise (random));
  pcl::io::savePCDFileBinary (dir / "b.pcd", *noisy);
  const auto result = run (pair (dir, "--out " + dir / "out"));
  EXPECT_NE (result.exit_code, 0);
  EXPECT_EQ (lineCount (result.output), 1u) << result.output;
  EXPECT_NE (result.output.find ("refused"), std::string::npos) << result.output;
  EXPECT_FALSE (std::filesystem::exists (dir / "out"));
}
