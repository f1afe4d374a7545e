#include "viscon/surfaces/surface_options.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "viscon/common/error.h"

namespace viscon {
namespace {

using ::testing::HasSubstr;

TEST(SurfaceOptions, ValidatesLambdaRange) {
  std::string why;
  EXPECT_TRUE(SurfaceOptions{}.isValid(&why));
  EXPECT_TRUE(why.empty());
  EXPECT_FALSE((SurfaceOptions{1.0, 1.0, "f"}.isValid(&why)));
  EXPECT_THAT(why, HasSubstr("lambda_min < lambda_max"));
  EXPECT_FALSE((SurfaceOptions{0.0, std::numeric_limits<double>::infinity(), "f"}.isValid(&why)));
  EXPECT_THAT(why, HasSubstr("finite"));
  EXPECT_FALSE((SurfaceOptions{0.5, 0.2, "f"}.isValid(nullptr)));
}

TEST(SurfaceOptions, VisualPxMustBeNonNegative) {
  EXPECT_NO_THROW(requireVisualPx(0.0));
  EXPECT_NO_THROW(requireVisualPx(1.5));
  try {
    requireVisualPx(-1.0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("visual_px"));
  }
  EXPECT_THROW(requireVisualPx(std::nan("")), InputError);
}

}  // namespace
}  // namespace viscon
