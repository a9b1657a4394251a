/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The checked reading of numbers, number lists and enum names that every front end uses, and
// the name tables of the core's enums, which must name every enumerator once and read back.
#include <pcl_frontier/common/parse.h>
#include <pcl_frontier/filters/filter_chain.h>
#include <pcl_frontier/filters/frontier_defaults.h>

#ifdef PCL_FRONTIER_TEST_WITH_SIM
#include <pcl_frontier/evaluation/autonomous_exploration.h>
#include <pcl_frontier/sim/depth_sensor_model.h>
#include <pcl_frontier/sim/scene_generator.h>
#include <pcl_frontier/sim/shape_generator.h>
#include <pcl_frontier/sim/world_generator.h>
#endif

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

using namespace pcl_frontier::parse;

TEST (Parse, FiniteNumbers)
{
  double value = -1.0;
  EXPECT_EQ (readNumber ("0.35", value), NumberText::Finite);
  EXPECT_EQ (value, 0.35);
  EXPECT_TRUE (parseNumber ("-2e3", value));
  EXPECT_EQ (value, -2000.0);
  EXPECT_TRUE (parseNumber (" 7", value)); // strtod skips leading white space
  EXPECT_EQ (value, 7.0);
}

TEST (Parse, OutOfRangeIsRejected)
{
  double value = 3.0;
  EXPECT_EQ (readNumber ("1e400", value), NumberText::OutOfRange);
  EXPECT_EQ (readNumber ("-1e400", value), NumberText::OutOfRange);
  EXPECT_EQ (readNumber ("1e-400", value), NumberText::OutOfRange);
  EXPECT_FALSE (parseNumber ("1e400", value));
  EXPECT_EQ (value, 3.0); // unchanged
}

TEST (Parse, NotFiniteIsToldApart)
{
  double value = 3.0;
  EXPECT_EQ (readNumber ("nan", value), NumberText::NotFinite);
  EXPECT_TRUE (std::isnan (value));
  EXPECT_EQ (readNumber ("-inf", value), NumberText::NotFinite);
  EXPECT_TRUE (std::isinf (value) && value < 0.0);
  value = 3.0;
  EXPECT_FALSE (parseNumber ("nan", value));
  EXPECT_FALSE (parseNumber ("inf", value));
  EXPECT_EQ (value, 3.0);
}

TEST (Parse, TrailingGarbageAndEmptyTextAreRejected)
{
  double value = 3.0;
  for (const char* text : {"", " ", "0.1m", "1 ", "1,2", "abc", "0x", "--1"})
  {
    EXPECT_EQ (readNumber (text, value), NumberText::NotANumber) << "'" << text << "'";
    EXPECT_FALSE (parseNumber (text, value)) << "'" << text << "'";
  }
  EXPECT_EQ (value, 3.0);
}

TEST (Parse, Integers)
{
  long value = -1;
  EXPECT_TRUE (parseInteger ("42", value));
  EXPECT_EQ (value, 42);
  EXPECT_TRUE (parseInteger ("-7", value));
  EXPECT_EQ (value, -7);
  for (const char* text : {"", "1.5", "1e3", "12x", "99999999999999999999999"})
    EXPECT_FALSE (parseInteger (text, value)) << text;
  EXPECT_EQ (value, -7);
}

TEST (Parse, NumberLists)
{
  std::vector<double> values;
  ASSERT_TRUE (parseNumberList ("1,2,3", values));
  EXPECT_EQ (values, (std::vector<double>{1.0, 2.0, 3.0}));
  ASSERT_TRUE (parseNumberList (" 1 ,\t2.5\t, 3\r", values));
  EXPECT_EQ (values, (std::vector<double>{1.0, 2.5, 3.0}));
  ASSERT_TRUE (parseNumberList ("-0.5", values));
  EXPECT_EQ (values, std::vector<double>{-0.5});
  for (const char* text :
       {"", ",", "1,", ",1", "1,,2", "1, ,2", " ", "1,2x", "1 2", "1,nan", "1,1e400", "1;2"})
  {
    EXPECT_FALSE (parseNumberList (text, values)) << "'" << text << "'";
    EXPECT_EQ (values, std::vector<double>{-0.5}) << "'" << text << "' changed the list";
  }
}

namespace
{
  enum class Colour
  {
    Red,
    Green,
    Blue
  };

  constexpr EnumName<Colour> kColourNames[] = {
    {Colour::Red, "red"}, {Colour::Green, "green"}, {Colour::Blue, "blue"}};

  /** Every row's name reads back as its enumerator, and no name or enumerator appears twice. */
  template <typename Enum, std::size_t N>
  void
  expectRoundTrip (const EnumName<Enum> (&table)[N])
  {
    std::set<std::string> names;
    for (std::size_t i = 0; i < N; ++i)
    {
      const EnumName<Enum>& row = table[i];
      Enum value = table[(i + 1) % N].value; // another enumerator, unless the table has one
      EXPECT_TRUE (enumFromName (table, row.name, value)) << row.name;
      EXPECT_TRUE (value == row.value) << row.name;
      EXPECT_EQ (std::string (enumName (table, row.value)), row.name);
      EXPECT_TRUE (names.insert (row.name).second) << row.name << " twice";
    }
    Enum value = table[0].value;
    EXPECT_FALSE (enumFromName (table, std::string (table[0].name) + "x", value));
    EXPECT_FALSE (enumFromName (table, "", value));
  }
} // namespace

TEST (Parse, EnumNames)
{
  expectRoundTrip (kColourNames);
  Colour colour = Colour::Red;
  EXPECT_TRUE (enumFromName (kColourNames, "blue", colour));
  EXPECT_EQ (colour, Colour::Blue);
  EXPECT_FALSE (enumFromName (kColourNames, "Blue", colour)); // names are case-sensitive
  EXPECT_EQ (colour, Colour::Blue);
  EXPECT_STREQ (enumName (kColourNames, static_cast<Colour> (7), "unknown"), "unknown");
  EXPECT_EQ (enumNames (kColourNames), "red, green or blue");
  EXPECT_EQ (enumNames (kColourNames, ", "), "red, green, blue");
}

TEST (Parse, TheCoresNameTablesRoundTrip)
{
  expectRoundTrip (pcl_frontier::kFalsePositiveFilterNames);
  expectRoundTrip (pcl_frontier::kFrontierDecisionNames);
  // The default chain and the default decision have names in them.
  for (const std::string& name :
       pcl_frontier::splitFilterChain (pcl_frontier::FrontierDefaults::filter_chain))
  {
    pcl_frontier::FalsePositiveFilterKind filter;
    EXPECT_TRUE (enumFromName (pcl_frontier::kFalsePositiveFilterNames, name, filter)) << name;
  }
  EXPECT_STRNE (
    enumName (pcl_frontier::kFrontierDecisionNames, pcl_frontier::FrontierDefaults::decision), "");
}

#ifdef PCL_FRONTIER_TEST_WITH_SIM
namespace
{
  /** Every value's name reads back as the value, and the names are distinct. */
  template <typename Enum, typename NameOf, typename Parse>
  void
  expectNamesRoundTrip (const std::vector<Enum>& values, NameOf name_of, Parse parse)
  {
    std::set<std::string> names;
    for (std::size_t i = 0; i < values.size (); ++i)
    {
      const Enum value = values[i];
      const std::string name = name_of (value);
      Enum parsed = values[(i + 1) % values.size ()];
      EXPECT_TRUE (parse (name, parsed)) << name;
      EXPECT_TRUE (parsed == value) << name;
      EXPECT_TRUE (names.insert (name).second) << name << " twice";
    }
    Enum parsed = values[0];
    EXPECT_FALSE (parse ("no such name", parsed));
  }
} // namespace

TEST (Parse, TheSimulatorsNamesRoundTrip)
{
  using namespace pcl_frontier;
  expectNamesRoundTrip (allShapes (), shapeName, parseShape);
  expectNamesRoundTrip (allSceneFamilies (), sceneFamilyName, parseSceneFamily);
  expectNamesRoundTrip (std::vector<WorldType>{WorldType::Tunnel, WorldType::Cave, WorldType::Urban,
                                               WorldType::Mine, WorldType::Labyrinth},
                        worldTypeName, parseWorldType);
  expectNamesRoundTrip (std::vector<ExplorationMethod>{ExplorationMethod::PointCloud,
                                                       ExplorationMethod::Voxel,
                                                       ExplorationMethod::VoxelNearest},
                        methodName, parseExplorationMethod);
  std::set<std::string> sensors;
  for (const DepthSensorType type :
       {DepthSensorType::Ideal, DepthSensorType::StructuredLight, DepthSensorType::TimeOfFlight})
  {
    DepthSensorModel model;
    ASSERT_TRUE (parseDepthSensor (depthSensorName (type), model)) << depthSensorName (type);
    EXPECT_TRUE (model.type == type) << depthSensorName (type);
    EXPECT_TRUE (sensors.insert (depthSensorName (type)).second);
  }
}
#endif
