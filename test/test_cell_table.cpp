/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/common/cell_table.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

using pcl_frontier::CellTable;

namespace
{
  /** The definition: floor (value * inverse), accepted when it fits into 32 bits. */
  bool
  referenceCellIndex (double value, double inverse, std::int32_t& index)
  {
    const double c = std::floor (value * inverse);
    if (!(c >= -2147483648.0 && c <= 2147483647.0))
      return (false);
    index = static_cast<std::int32_t> (c);
    return (true);
  }

  void
  expectAsReference (double value, double inverse)
  {
    std::int32_t got = 7, want = 7;
    const bool ok = CellTable::cellIndex (value, inverse, got);
    ASSERT_EQ (ok, referenceCellIndex (value, inverse, want)) << value << " * " << inverse;
    if (ok)
      ASSERT_EQ (got, want) << value << " * " << inverse;
  }
} // namespace

TEST (CellTable, CellIndexIsTheFloorOfTheScaledValueWhereItFitsInto32Bits)
{
  // Integers, their float neighbours, the ends of the 32-bit range, zero of both signs, and
  // values that are not finite: each accepted or refused as floor () says, with its cell.
  const double inf = std::numeric_limits<double>::infinity ();
  std::vector<double> values = {0.0,
                                -0.0,
                                inf,
                                -inf,
                                std::numeric_limits<double>::quiet_NaN (),
                                2147483647.0,
                                2147483648.0,
                                -2147483648.0,
                                -2147483649.0,
                                1e300,
                                -1e300,
                                std::numeric_limits<double>::denorm_min ()};
  for (double v = -5.0; v <= 5.0; v += 1.0)
    values.push_back (v);
  for (const double edge : {0.0, 1.0, -1.0, 3.0, -3.0, 2147483647.0, 2147483648.0, -2147483648.0,
                            4503599627370496.0, -4503599627370496.0})
  {
    values.push_back (std::nextafter (edge, inf));
    values.push_back (std::nextafter (edge, -inf));
  }
  for (const double v : values)
  {
    expectAsReference (v, 1.0);
    expectAsReference (v, -1.0);
  }
  // Coordinates of maps and of far-away points, at the cell sizes the classes use.
  std::mt19937 rng (5);
  std::uniform_real_distribution<double> near (-1000.0, 1000.0);
  std::uniform_real_distribution<double> far (-1e9, 1e9);
  for (int k = 0; k < 100000; ++k)
    for (const double inverse : {1.0 / 0.7, 1.0 / 0.35, 1.0 / 0.4, 10.0})
    {
      expectAsReference (static_cast<float> (near (rng)), inverse);
      expectAsReference (far (rng), inverse);
    }
}
