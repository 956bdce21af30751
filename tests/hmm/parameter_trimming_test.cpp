// Parameter extinction (algorithms.md §1.7): hand-computed rows, the last-entry guard, Z <= 0,
// and the all-or-none behaviour at an exact entropic fixed point.
#include "hmm/parameter_trimming.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/error.h"
#include "hmm/entropic_map.h"

namespace vox::hmm {
namespace {

Eigen::VectorXd V(std::initializer_list<double> v) {
  Eigen::VectorXd out(Eigen::Index(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out(i++) = x;
  return out;
}

TEST(TrimParameters, TrimsSmallWeaklySupportedEntry) {
  // Thresholds exp(-g): 4.5e-5, 6.7e-3, 0.368 -> only 0.1 < 0.368 goes; row renormalised.
  Eigen::VectorXd theta = V({0.6, 0.3, 0.1});
  EXPECT_EQ(TrimParameters(theta, V({10, 5, 1}), 1.0), 1);
  EXPECT_DOUBLE_EQ(theta(0), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(theta(1), 1.0 / 3.0);
  EXPECT_EQ(theta(2), 0.0);
}

TEST(TrimParameters, StrongerPriorTrimsMore) {
  // Z = 1: exp(-3) = 0.050 < 0.2, exp(-4) = 0.018 < 0.1: nothing goes.
  Eigen::VectorXd a = V({0.7, 0.2, 0.1});
  EXPECT_EQ(TrimParameters(a, V({5, 3, 4}), 1.0), 0);
  EXPECT_EQ(a, V({0.7, 0.2, 0.1}));  // untouched, not even renormalised
  // Z = 2: exp(-1.5) = 0.223 > 0.2 and exp(-2) = 0.135 > 0.1 go; exp(-2.5) = 0.082 < 0.7 stays.
  Eigen::VectorXd b = V({0.7, 0.2, 0.1});
  EXPECT_EQ(TrimParameters(b, V({5, 3, 4}), 2.0), 2);
  EXPECT_EQ(b, V({1, 0, 0}));
}

TEST(TrimParameters, NeverTrimsTheLastLiveEntry) {
  // Both qualify (exp(0) = 1 > 0.5); equal gains -> lowest index survives.
  Eigen::VectorXd a = V({0.5, 0.5});
  EXPECT_EQ(TrimParameters(a, V({0, 0}), 1.0), 1);
  EXPECT_EQ(a, V({1, 0}));
  // Gains 0.6(0.511-0.1) = 0.247 and 0.4(0.916-0.2) = 0.287: entry 0 gains least, survives.
  Eigen::VectorXd b = V({0.4, 0.6});
  EXPECT_EQ(TrimParameters(b, V({0.2, 0.1}), 1.0), 1);
  EXPECT_EQ(b, V({0, 1}));
  // A single live entry is never touched.
  Eigen::VectorXd c = V({0, 1, 0});
  EXPECT_EQ(TrimParameters(c, V({0, 0, 0}), 5.0), 0);
  EXPECT_EQ(c, V({0, 1, 0}));
}

TEST(TrimParameters, NonPositiveZIsNoOp) {
  for (double z : {0.0, -1.0}) {
    Eigen::VectorXd theta = V({0.98, 0.01, 0.01});
    EXPECT_EQ(TrimParameters(theta, V({0, 0, 0}), z), 0);
    EXPECT_EQ(theta, V({0.98, 0.01, 0.01}));
  }
}

TEST(TrimParameters, IgnoresExtinctEntries) {
  Eigen::VectorXd theta = V({0.0, 0.9, 0.1});
  EXPECT_EQ(TrimParameters(theta, V({NAN, 10, 0.5}), 1.0), 1);  // exp(-0.5) = 0.61 > 0.1
  EXPECT_EQ(theta, V({0, 1, 0}));
}

TEST(TrimParameters, TinyEntryDecidedWithoutUnderflow) {
  // theta = 1e-320 with a gradient of 700: log theta = -736.8 < -700 -> trims, though the net
  // gain theta * 36.8 is subnormal and exp(-700) is nearly so.
  Eigen::VectorXd theta = V({1.0 - 1e-300, 1e-320});
  EXPECT_EQ(TrimParameters(theta, V({1, 700}), 1.0), 1);
  EXPECT_EQ(theta(1), 0.0);
}

TEST(TrimParameters, AllOrNoneAtEntropicFixedPoint) {
  // §1.7: with gradient omega/theta at theta = MAP(omega), the test reduces to 1 + lambda/Z > 0
  // (Z H(theta) > sum omega): the 8-cell row has 1 + lambda/Z = 0.365, the others are negative.
  int all = 0, none = 0;
  for (const auto& [omega, z] : {std::pair{V({4, 2, 1, 0.5, 0.1}), 1.0},
                                 std::pair{V({0.3, 0.33, 0.36, 0.39, 0.42, 0.45, 0.48, 0.51}), 2.0},
                                 std::pair{V({0.5, 0.3, 0.2}), 2.0}}) {
    const EntropicMapResult map = EntropicMap(omega, z);
    Eigen::VectorXd theta = map.theta;
    const Eigen::VectorXd gradient = omega.cwiseQuotient(map.theta);
    const int trimmed = TrimParameters(theta, gradient, z);
    EXPECT_EQ(trimmed, 1.0 + map.lambda / z > 0 ? omega.size() - 1 : 0) << omega.transpose();
    (trimmed == 0 ? none : all) += 1;
  }
  EXPECT_GT(all, 0);  // both outcomes occur among the rows above
  EXPECT_GT(none, 0);
}

TEST(TrimParameters, RejectsBadInput) {
  Eigen::VectorXd theta = V({0.5, 0.5});
  EXPECT_THROW(TrimParameters(theta, V({1, 2, 3}), 1.0), Error);
  EXPECT_THROW(TrimParameters(theta, V({1, NAN}), 1.0), Error);
  Eigen::VectorXd bad = V({0.5, -0.1});
  EXPECT_THROW(TrimParameters(bad, V({1, 1}), 1.0), Error);
  EXPECT_THROW(TrimParameters(theta, V({1, 1}), NAN), Error);
}

}  // namespace
}  // namespace vox::hmm
