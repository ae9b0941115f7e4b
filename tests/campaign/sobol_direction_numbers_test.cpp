// The Sobol' direction numbers (campaign/sampling/src/sobol.cpp, transcribed from Joe & Kuo's
// new-joe-kuo-6.21201) against an independent generator: Boost.Random's sobol_engine, whose table
// comes from the same file by another hand and whose points come from another implementation
// (ACM TOMS 659, Bratley & Fox). Every one of the 32 dimensions, over the first 2^12 points.
#include <gtest/gtest.h>

#include <boost/random/sobol.hpp>
#include <cstdint>
#include <vector>

#include "fdi/sampling/sobol.hpp"

namespace fdi {
namespace sobol_direction_numbers_test {

TEST(SobolDirectionNumbers, UnscrambledPointsOfAll32DimensionsAreBoosts) {
  constexpr std::uint32_t kPoints = 1u << 12;
  const SobolSequence ours(kSobolMaxDimensions, false, 0);
  // 32-bit integers: our points are those integers times 2^-32, exactly.
  boost::random::sobol_engine<std::uint32_t, 32> boost_sobol(kSobolMaxDimensions);
  for (double x : ours.point(0)) EXPECT_EQ(x, 0.0);
  // Boost starts at point 1: it skips the origin, our point 0.
  for (std::uint32_t i = 1; i < kPoints; ++i) {
    const std::vector<double> p = ours.point(i);
    for (int j = 0; j < kSobolMaxDimensions; ++j) {
      const std::uint32_t expected = boost_sobol();
      ASSERT_EQ(static_cast<std::uint32_t>(p[j] * 0x1.0p32), expected) << "point " << i << ", dimension " << j + 1;
    }
  }
}

}  // namespace sobol_direction_numbers_test
}  // namespace fdi
