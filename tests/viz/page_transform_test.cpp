#include "viscon/viz/page_transform.h"

#include <gtest/gtest.h>

#include "viscon/common/error.h"

namespace viscon {
namespace {

constexpr double kTol = 1e-9;

void expectNear(const Vec2& a, const Vec2& b) {
  EXPECT_NEAR(a.x(), b.x(), kTol);
  EXPECT_NEAR(a.y(), b.y(), kTol);
}

TEST(PageTransform, WorldCornersMapToDrawingAreaCornersWithYFlipped) {
  // A 4 m x 2 m world on a page whose drawing area (500 - 20 - 80) x (300 - 40 - 60) =
  // 400 x 200 points has the same aspect: both axes constrain, s = 100 points/m.
  const Box world(Vec2(-1, 0.5), Vec2(3, 2.5));
  const PageTransform tf(world, 500, 300, Margins{20, 80, 40, 60});
  EXPECT_NEAR(tf.scale(), 100, kTol);
  expectNear(tf.toPage(Vec2(-1, 2.5)), Vec2(20, 40));   // top-left
  expectNear(tf.toPage(Vec2(3, 2.5)), Vec2(420, 40));   // top-right
  expectNear(tf.toPage(Vec2(-1, 0.5)), Vec2(20, 240));  // bottom-left: y grows down
  expectNear(tf.toPage(Vec2(3, 0.5)), Vec2(420, 240));  // bottom-right
  expectNear(tf.toPage(Vec2(1, 1.5)), Vec2(220, 140));  // centre
  expectNear(tf.worldTopLeft(), Vec2(20, 40));
  expectNear(tf.worldSize(), Vec2(400, 200));
}

TEST(PageTransform, PreservesAspectAndCentresOnTheLooseAxis) {
  // A square world on a wide drawing area (600 x 200): height constrains, s = 200, and the
  // 200-point-wide image is centred horizontally: x from 10 + 200 to 10 + 400.
  const Box world(Vec2(0, 0), Vec2(1, 1));
  const PageTransform tf(world, 620, 220, Margins{10, 10, 10, 10});
  EXPECT_NEAR(tf.scale(), 200, kTol);
  expectNear(tf.toPage(Vec2(0, 1)), Vec2(210, 10));
  expectNear(tf.toPage(Vec2(1, 0)), Vec2(410, 210));
  // Equal world lengths along x and y have equal page lengths (no distortion).
  const Vec2 dx = tf.toPage(Vec2(0.3, 0.2)) - tf.toPage(Vec2(0.1, 0.2));
  const Vec2 dy = tf.toPage(Vec2(0.1, 0.4)) - tf.toPage(Vec2(0.1, 0.2));
  EXPECT_NEAR(dx.norm(), dy.norm(), kTol);
  EXPECT_NEAR(dx.norm(), tf.toPageLength(0.2), kTol);
}

TEST(PageTransform, InverseAndVectors) {
  const PageTransform tf(Box(Vec2(-2, -1), Vec2(5, 3)), 700, 500, Margins{30, 40, 50, 60});
  for (const Vec2& w : {Vec2(-2, -1), Vec2(0.25, 2.75), Vec2(5, 3), Vec2(7, -4)})
    expectNear(tf.toWorld(tf.toPage(w)), w);
  expectNear(tf.toPageVector(Vec2(1, 1)), Vec2(tf.scale(), -tf.scale()));
}

TEST(PageTransform, FitWidthChoosesTheHeightThatMatchesTheAspect) {
  const Box world(Vec2(0, 0), Vec2(2, 1.5));
  const PageTransform tf = PageTransform::fitWidth(world, 440, Margins{20, 20, 30, 10});
  EXPECT_NEAR(tf.scale(), 200, kTol);
  EXPECT_NEAR(tf.pageHeight(), 30 + 300 + 10, kTol);
  expectNear(tf.toPage(Vec2(0, 1.5)), Vec2(20, 30));
  expectNear(tf.toPage(Vec2(2, 0)), Vec2(420, 330));
}

TEST(PageTransform, RejectsMarginsThatLeaveNoDrawingArea) {
  const Box world(Vec2(0, 0), Vec2(1, 1));
  EXPECT_THROW(PageTransform(world, 100, 100, Margins{60, 60, 10, 10}), InputError);
  EXPECT_THROW(PageTransform::fitWidth(world, 50, Margins{30, 30, 0, 0}), InputError);
}

}  // namespace
}  // namespace viscon
