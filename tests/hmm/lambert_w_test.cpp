// Lambert W on both real branches, direct and in log form (algorithms.md §1.5 test values).
#include <cmath>

#include <gtest/gtest.h>

#include "core/error.h"
#include "hmm/entropic_map.h"

namespace vox::hmm {
namespace {

void ExpectRel(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * std::fabs(want)); }

TEST(LambertW, PrincipalBranchValues) {
  ExpectRel(LambertW0(1.0), 0.5671432904097838);
  ExpectRel(LambertW0(2.0), 0.8526055020137254);
  ExpectRel(LambertW0(-0.1), -0.11183255915896297);
  EXPECT_EQ(LambertW0(0.0), 0.0);
  EXPECT_NEAR(LambertW0(-std::exp(-1.0)), -1.0, 1e-7);  // branch point: sqrt-conditioned
}

TEST(LambertW, LowerBranchValues) {
  ExpectRel(LambertWm1(-0.1), -3.577152063957297);
  ExpectRel(LambertWm1(-1e-5), -14.163600815810183);
  EXPECT_NEAR(LambertWm1(-std::exp(-1.0)), -1.0, 1e-7);
  ExpectRel(LambertWm1OfNegExp(std::log(0.1)), -3.577152063957297);
  ExpectRel(LambertWm1OfNegExp(std::log(1e-5)), -14.163600815810183);
  EXPECT_EQ(LambertWm1OfNegExp(-1.0), -1.0);
}

TEST(LambertW, LogFormBeyondUnderflow) {
  ExpectRel(LambertWm1OfNegExp(-1000.0), -1006.9146461285786);  // §1.5 [V]
  // w + log(-w) = x for arguments far below double underflow, and across the switch at -700.
  for (double x : {-699.9, -700.1, -745.0, -5000.0, -1e6, -1e300}) {
    const double w = LambertWm1OfNegExp(x);
    EXPECT_NEAR(w + std::log(-w), x, 1e-14 * std::fabs(x)) << x;
  }
  // Subnormal direct argument goes through the log form.
  ExpectRel(LambertWm1(-1e-310), LambertWm1OfNegExp(std::log(1e-310)));
}

TEST(LambertW, PrincipalBranchLogForms) {
  for (double x : {-3.0, 0.0, 5.0, 699.0, 701.0, 1e4, 1e300}) {
    const double w = LambertW0OfExp(x);
    EXPECT_NEAR(w + std::log(w), x, 1e-14 * std::max(1.0, std::fabs(x))) << x;
  }
  ExpectRel(LambertW0OfExp(0.0), 0.5671432904097838);
  ExpectRel(LambertW0OfNegExp(std::log(0.1)), -0.11183255915896297);
  EXPECT_EQ(LambertW0OfNegExp(-1e4), 0.0);  // -exp(x) underflows; callers use the log identity
  ExpectRel(LambertW0OfNegExp(-710.0), -std::exp(-710.0));
}

TEST(LambertW, DefiningIdentity) {
  for (double z : {-0.36, -0.2, -1e-3, 1e-3, 0.5, 10.0, 1e10}) {
    const double w = LambertW0(z);
    EXPECT_NEAR(w * std::exp(w), z, 1e-14 * std::max(1.0, std::fabs(z))) << z;
    if (z < 0) {
      const double v = LambertWm1(z);
      EXPECT_LE(v, -1.0);
      EXPECT_NEAR(v * std::exp(v), z, 1e-14) << z;
    }
  }
}

TEST(LambertW, RejectsArgumentsOutsideTheRealDomain) {
  EXPECT_THROW(LambertW0(-0.5), Error);
  EXPECT_THROW(LambertWm1(-0.5), Error);
  EXPECT_THROW(LambertWm1(0.0), Error);
  EXPECT_THROW(LambertWm1(0.3), Error);
  EXPECT_THROW(LambertWm1OfNegExp(-0.5), Error);
  EXPECT_THROW(LambertW0OfNegExp(0.0), Error);
  EXPECT_THROW(LambertW0(NAN), Error);
}

}  // namespace
}  // namespace vox::hmm
