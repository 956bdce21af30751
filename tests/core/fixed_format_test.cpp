// AppendFixed against fmt's "{:.Nf}" itself: the same bytes for random values across the range
// the files hold, for exact halves (k / 2^j, where printf's round-half-even decides), values a
// hair either side of a half, signed zeros, and values too large for the integer path.
#include "core/fixed_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace vox {
namespace {

std::string Fixed(double x, int decimals) {
  std::string s;
  AppendFixed(s, x, decimals);
  return s;
}

TEST(FixedFormat, WritesFmtsBytes) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<double> values = {0.0, -0.0, 1e-300, -1e-300, 0.0005, -0.0005, 0.0625, -0.0625, 2.5, 0.125, 1e15,
                                -3e17, 123456789.987654321, 5e-324, 0.9999995, 1.0005, 99.9995};
  for (int i = 0; i < 200000; ++i) {
    const double magnitude = std::pow(10.0, std::floor(unit(rng) * 6.0));  // 1e-6 .. 1e5
    values.push_back(unit(rng) * magnitude);
  }
  for (int j = 1; j <= 12; ++j)
    for (int k = -4000; k <= 4000; k += 7) {
      const double half = k / std::ldexp(1.0, j);  // exact binary fractions: ties in decimal
      values.push_back(half);
      values.push_back(std::nextafter(half, 1e9));
      values.push_back(std::nextafter(half, -1e9));
    }
  for (int decimals = 1; decimals <= 9; ++decimals)
    for (const double x : values) ASSERT_EQ(Fixed(x, decimals), fmt::format("{:.{}f}", x, decimals)) << x << " " << decimals;
}

TEST(FixedFormat, Appends) {
  std::string s = "[";
  AppendFixed(s, 1.5, 2);
  s += ", ";
  AppendFixed(s, -12.3456, 3);
  EXPECT_EQ(s, "[1.50, -12.346");
}

}  // namespace
}  // namespace vox
