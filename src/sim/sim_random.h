/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file sim_random.h
 *  \brief Private helpers of the simulation library: portable random variates, so that a seed
 *  gives the same world, scan and ground truth with every standard library and thread count.
 */
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace pcl_frontier
{
  namespace sim_detail
  {
    /** Uniform and normal variates from mt19937, whose output sequence the standard fixes. */
    class Random
    {
      public:
        explicit Random (std::uint32_t seed) : engine_ (seed)
        {
        }

        double
        uniform ()
        {
          return ((static_cast<double> (engine_ ()) + 0.5) / 4294967296.0);
        }

        double
        uniform (double low, double high)
        {
          return (low + (high - low) * uniform ());
        }

        double
        normal ()
        {
          const double u1 = uniform (), u2 = uniform ();
          return (std::sqrt (-2.0 * std::log (u1)) * std::cos (2.0 * M_PI * u2));
        }

      private:
        std::mt19937 engine_;
    };

    /** SplitMix64: a counter-based generator, for per-beam noise that does not depend on the
      * order in which threads visit the beams. */
    inline std::uint64_t
    splitMix64 (std::uint64_t x)
    {
      x += 0x9E3779B97F4A7C15ull;
      x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
      x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
      return (x ^ (x >> 31));
    }

    /** A standard normal variate that depends only on \a key (Box-Muller on two hashes). */
    inline double
    hashedNormal (std::uint64_t key)
    {
      const std::uint64_t a = splitMix64 (key), b = splitMix64 (a ^ 0xD1B54A32D192ED03ull);
      const double u1 = (static_cast<double> (a >> 11) + 0.5) / 9007199254740992.0;
      const double u2 = (static_cast<double> (b >> 11) + 0.5) / 9007199254740992.0;
      return (std::sqrt (-2.0 * std::log (u1)) * std::cos (2.0 * M_PI * u2));
    }
  } // namespace sim_detail
} // namespace pcl_frontier
