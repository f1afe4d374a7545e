#include "viscon/viz/color.h"

#include <gtest/gtest.h>

#include "viscon/viz/style.h"

namespace viscon {
namespace {

TEST(Color, HexSplitsTheChannels) {
  constexpr Color c = Color::hex(0x264653, 0.5);
  EXPECT_DOUBLE_EQ(c.r, 0x26 / 255.0);
  EXPECT_DOUBLE_EQ(c.g, 0x46 / 255.0);
  EXPECT_DOUBLE_EQ(c.b, 0x53 / 255.0);
  EXPECT_DOUBLE_EQ(c.a, 0.5);
  EXPECT_DOUBLE_EQ(c.withAlpha(1.0).a, 1.0);
}

TEST(Color, OverIsSourceOverCompositing) {
  // 30 % red over white: 0.3 · (1, 0, 0) + 0.7 · (1, 1, 1).
  const Color c = Color{1, 0, 0, 0.3}.over(Color{1, 1, 1, 1});
  EXPECT_DOUBLE_EQ(c.r, 1.0);
  EXPECT_DOUBLE_EQ(c.g, 0.7);
  EXPECT_DOUBLE_EQ(c.b, 0.7);
  EXPECT_DOUBLE_EQ(c.a, 1.0);
}

TEST(Style, BuildersSetWhatTheyName) {
  const Style s = Style::outlined(Color::hex(0xffffff), Color::hex(0x000000), 2.0)
                      .dashed({4, 2})
                      .rounded();
  ASSERT_TRUE(s.fill && s.stroke);
  EXPECT_DOUBLE_EQ(s.line_width, 2.0);
  EXPECT_EQ(s.dash, (std::vector<double>{4, 2}));
  EXPECT_TRUE(s.round_caps);
  EXPECT_FALSE(Style::stroked(Color{}).fill);
  EXPECT_FALSE(Style::filled(Color{}).stroke);
}

}  // namespace
}  // namespace viscon
