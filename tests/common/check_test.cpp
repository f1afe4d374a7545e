#include "viscon/common/check.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "viscon/common/error.h"

namespace viscon {
namespace {

using ::testing::HasSubstr;

TEST(Check, PositiveRejectsZeroNegativeAndNonFinite) {
  EXPECT_NO_THROW(requirePositive(1e-300, "x"));
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::quiet_NaN()}) {
    try {
      requirePositive(bad, "focal length");
      FAIL() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("focal length"));
      EXPECT_THAT(e.what(), HasSubstr("> 0"));
    }
  }
}

TEST(Check, FiniteVectors) {
  EXPECT_NO_THROW(requireFinite(Vec3(1, 2, 3), "p"));
  EXPECT_THROW(requireFinite(Vec2(1, std::numeric_limits<double>::quiet_NaN()), "p"),
               InputError);
  EXPECT_EQ(format(Vec2(1.5, -2)), "(1.5, -2)");
}

TEST(Check, InternalCheckThrowsWithLocation) {
  try {
    VISCON_CHECK(1 + 1 == 3, "arithmetic");
    FAIL();
  } catch (const InternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("check_test.cpp"));
    EXPECT_THAT(e.what(), HasSubstr("arithmetic"));
  }
}

}  // namespace
}  // namespace viscon
