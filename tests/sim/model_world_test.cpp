#include "viscon/sim/model_world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/random_polygons.h"
#include "sim/sim_scenes.h"
#include "viscon/common/error.h"

namespace viscon {
namespace {

using namespace sim_test;

// ---------------------------------------------------------------------------------------
// The damper at one contact (ModelWorld::respond), closed form.

// BlockScene (sim_scenes.h): the block [2, 8] × [1, 3] in [0, 10]².

TEST(ModelWorld, AdjacencyAndCornerTurns) {
  const BlockScene s;
  ASSERT_GE(s.top, 0);
  ASSERT_GE(s.right, 0);
  EXPECT_EQ(s.world.nextEdge(s.top), s.right);
  EXPECT_EQ(s.world.previousEdge(s.right), s.top);
  EXPECT_EQ(s.world.cornerTurn(s.top), -1);  // the block's corner: convex
  for (std::size_t e = 0; e < s.world.edges().size(); ++e) {
    const int i = static_cast<int>(e);
    EXPECT_EQ(s.world.edges()[e].b, s.world.edges()[s.world.nextEdge(i)].a);
    EXPECT_EQ(s.world.previousEdge(s.world.nextEdge(i)), i);
  }
  // The bounds' corners are concave for the free space.
  const int bottom = edgeFromTo(s.world.edges(), Vec2(0, 0), Vec2(10, 0));
  ASSERT_GE(bottom, 0);
  EXPECT_EQ(s.world.cornerTurn(bottom), 1);
  EXPECT_TRUE(s.world.touchesBounds({bottom, -1}));
  EXPECT_FALSE(s.world.touchesObstacle({bottom, -1}));
  EXPECT_EQ(s.world.locate({5, 5}), Containment::kInside);
  EXPECT_EQ(s.world.locate({5, 2}), Containment::kOutside);
  EXPECT_EQ(s.world.locate({5, 3}), Containment::kBoundary);
  const Contact c = s.world.contactAt({5, 3});
  EXPECT_EQ(c.edge, s.top);
  EXPECT_FALSE(c.atVertex());
  const Contact v = s.world.contactAt({8, 3});
  EXPECT_EQ(v.edge, s.top);
  EXPECT_EQ(v.next, s.right);
}

TEST(ModelWorld, EdgeResponseSticksExactlyInsideTheFrictionCone) {
  const BlockScene s;
  const Contact on_top{s.top, -1};
  for (const double mu : {0.0, 0.2, 1.0}) {
    const double phi = std::atan(mu);
    for (const double sign : {-1.0, 1.0}) {
      // ψ: angle of d from −n; stick iff |tan ψ| ≤ μ.
      const ContactResponse inside =
          s.world.respond(on_top, rotated(Vec2(0, -1), sign * phi * (1 - 1e-9)), mu);
      EXPECT_EQ(inside.kind, ContactResponse::kStick) << "mu " << mu;
      const double psi = sign * (phi + 1e-6);
      const ContactResponse outside = s.world.respond(on_top, rotated(Vec2(0, -1), psi), mu);
      ASSERT_EQ(outside.kind, ContactResponse::kSlide) << "mu " << mu;
      EXPECT_EQ(outside.edge, s.top);
      // d = R(ψ)(0, −1) = (sin ψ, −cos ψ): d·t = sin ψ, −d·n = cos ψ.
      EXPECT_EQ(outside.sense, sign > 0 ? 1 : -1);
      EXPECT_NEAR(outside.speed, std::abs(std::sin(psi)) - mu * std::cos(psi), 1e-15);
    }
  }
  // Leaving: d·n ≥ 0, including grazing along the edge.
  EXPECT_EQ(s.world.respond(on_top, Vec2(1, 0), 0.5).kind, ContactResponse::kFree);
  EXPECT_EQ(s.world.respond(on_top, Vec2(0.6, 0.8), 0.5).kind, ContactResponse::kFree);
}

TEST(ModelWorld, ConvexCornerLeavesOrContinuesOnTheNextEdge) {
  const BlockScene s;
  const Contact corner{s.top, s.right};
  // Past the corner d no longer pushes into the side: free.
  EXPECT_EQ(s.world.respond(corner, Vec2(0.8, -0.6), 0.0).kind, ContactResponse::kFree);
  // d pushes into both: the side takes over (d·t_B > 0 always there), sliding down it.
  const ContactResponse down = s.world.respond(corner, Vec2(-0.28, -0.96), 0.0);
  ASSERT_EQ(down.kind, ContactResponse::kSlide);
  EXPECT_EQ(down.edge, s.right);
  EXPECT_EQ(down.sense, 1);
  EXPECT_NEAR(down.speed, 0.96, 1e-15);
  // Both slides possible (back along the top, down the side): the faster one wins.
  const ContactResponse back = s.world.respond(corner, Vec2(-0.8, -0.6), 0.2);
  ASSERT_EQ(back.kind, ContactResponse::kSlide);
  EXPECT_EQ(back.edge, s.top);
  EXPECT_EQ(back.sense, -1);
  EXPECT_NEAR(back.speed, 0.8 - 0.2 * 0.6, 1e-15);
  // Neither slide overcomes friction: it sticks at the corner.
  EXPECT_EQ(s.world.respond(corner, Vec2(-0.8, -0.6), 2.0).kind, ContactResponse::kStick);
}

// Floor y = 1 for x ≤ 5, then a ramp rising to (10, 2): a shallow concave corner at (5, 1).
TEST(ModelWorld, ConcaveCornerSlidesUpARampOrJams) {
  const CSpace cs =
      pointSpace(Box({-1, -1}, {11, 11}), {Polygon({{0, 0}, {10, 0}, {10, 2}, {5, 1}, {0, 1}})});
  const ModelWorld world(cs);
  const int floor = edgeFromTo(world.edges(), Vec2(0, 1), Vec2(5, 1));
  const int ramp = edgeFromTo(world.edges(), Vec2(5, 1), Vec2(10, 2));
  ASSERT_GE(floor, 0);
  ASSERT_GE(ramp, 0);
  EXPECT_EQ(world.cornerTurn(floor), 1);
  const Contact corner{floor, ramp};
  // Pushing right and slightly down into both edges: up the ramp (μ = 0), or stuck when
  // the ramp's friction holds it.
  const Vec2 d = Vec2(1, -0.01).normalized();
  const Vec2 t_ramp = Vec2(5, 1).normalized(), n_ramp = Vec2(-1, 5).normalized();
  const ContactResponse up = world.respond(corner, d, 0.0);
  ASSERT_EQ(up.kind, ContactResponse::kSlide);
  EXPECT_EQ(up.edge, ramp);
  EXPECT_EQ(up.sense, 1);
  EXPECT_NEAR(up.speed, d.dot(t_ramp), 1e-15);
  const double mu_hold = d.dot(t_ramp) / -d.dot(n_ramp);
  EXPECT_EQ(world.respond(corner, d, mu_hold * 1.001).kind, ContactResponse::kStick);
  EXPECT_EQ(world.respond(corner, d, mu_hold * 0.999).kind, ContactResponse::kSlide);
  // Pushing left and down: back along the floor, away from the corner.
  const ContactResponse back = world.respond(corner, Vec2(-1, -0.01).normalized(), 0.5);
  ASSERT_EQ(back.kind, ContactResponse::kSlide);
  EXPECT_EQ(back.edge, floor);
  EXPECT_EQ(back.sense, -1);
  // Straight down into the corner: jammed.
  EXPECT_EQ(world.respond(corner, Vec2(0, -1), 0.0).kind, ContactResponse::kStick);
  // Up and away: free.
  EXPECT_EQ(world.respond(corner, Vec2(-0.1, 1).normalized(), 0.0).kind, ContactResponse::kFree);
}

// A steep V: sliding down the left wall with d pushing into it but away from the right wall
// still jams (the corner's free cone opens upward).
TEST(ModelWorld, SteepVeeJamsEvenWhenDNotPushingIntoTheSecondWall) {
  const CSpace cs =
      pointSpace(Box({-1, -1}, {11, 11}),
                 {Polygon({{0, 0}, {10, 0}, {10, 9}, {5.5, 9}, {5, 0.5}, {4.5, 9}, {0, 9}})});
  const ModelWorld world(cs);
  const int left = edgeFromTo(world.edges(), Vec2(4.5, 9), Vec2(5, 0.5));
  ASSERT_GE(left, 0);
  const Contact corner{left, world.nextEdge(left)};
  const Vec2 d = Vec2(-0.1, -1).normalized();
  const BoundaryEdge& A = world.edges()[static_cast<std::size_t>(left)];
  const BoundaryEdge& B = world.edges()[static_cast<std::size_t>(corner.next)];
  ASSERT_LT(d.dot(A.normal), 0.0);
  ASSERT_GT(d.dot(A.tangent), 0.0);  // it slides in along the left wall
  ASSERT_GE(d.dot(B.normal), 0.0);   // and does not push into the right wall
  EXPECT_EQ(world.respond(corner, d, 0.0).kind, ContactResponse::kStick);
}

// ---------------------------------------------------------------------------------------
// Runs, closed form.

TEST(MotionTask, FreeFlightHitsAHorizontalGoalEdgeAtThePredictedPoint) {
  const BlockScene s;
  const MotionModel m = motionOf({0.3, -1}, 0.2);
  const MotionTask task(s.world, m, stopOn(StopOn::kContact), goalSegments({{{2, 3}, {8, 3}}}));
  for (const double c : {-1.0, 0.0, 0.5, 1.0}) {
    ConstantPolicy policy(c);
    const Vec2 start(4, 8);
    const Outcome out = task.run(start, policy);
    const Vec2 d = rotated(m.velocity.normalized(), c * m.cone_half_angle);
    const double t = (start.y() - 3.0) / -d.y();
    ASSERT_EQ(out.status, RunStatus::kGoal) << out.briefReport();
    EXPECT_NEAR((out.point - (start + t * d)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(out.time, t, 1e-12);
    EXPECT_EQ(out.contact.edge, s.top);
    EXPECT_EQ(out.events, 1u);
  }
  // The same flight with a goal elsewhere on the top terminates outside it.
  const MotionTask elsewhere(s.world, m, stopOn(StopOn::kContact),
                             goalSegments({{{7, 3}, {8, 3}}}));
  ConstantPolicy centre(0.0);
  EXPECT_EQ(elsewhere.run({4, 8}, centre).status, RunStatus::kOutsideGoal);
}

TEST(MotionTask, FrictionlessSlideEndsAtThePredictedConvexCorner) {
  // Triangle with hypotenuse from (2, 4) down to (8, 1); a floor y = 0.5 below.
  const CSpace cs = pointSpace(Box({0, 0}, {10, 10}), {Polygon({{2, 1}, {8, 1}, {2, 4}}),
                                                       Polygon::rectangle(Box({0, 0}, {10, 0.5}))});
  const ModelWorld world(cs);
  const MotionTask task(world, motionOf({0, -1}, 0.1), stopOn(StopOn::kStick),
                        goalSegments({{{0, 0.5}, {10, 0.5}}}));
  std::vector<PolicyEvent> events;
  ReactivePolicy policy([&](const PolicyEvent& e) {
    events.push_back(e);
    return 0.0;
  });
  RunOptions options;
  options.record_path = true;
  const Outcome out = task.run({5, 8}, policy, options);
  ASSERT_EQ(out.status, RunStatus::kGoal) << out.briefReport();
  ASSERT_EQ(out.path.size(), 4u);
  EXPECT_NEAR((out.path[1] - Vec2(5, 2.5)).norm(), 0.0, 1e-12);  // onto the hypotenuse
  EXPECT_EQ(out.path[2], Vec2(8, 1));                            // exactly the corner
  EXPECT_NEAR((out.path[3] - Vec2(8, 0.5)).norm(), 0.0, 1e-12);  // dropped off it
  // 5.5 falling, 3√1.25 sliding at |d·t| = 1/√5, 0.5 falling.
  EXPECT_NEAR(out.time, 5.5 + 7.5 + 0.5, 1e-12);
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events[0].kind, PolicyEvent::kStart);
  EXPECT_EQ(events[1].kind, PolicyEvent::kTouch);
  EXPECT_EQ(events[2].kind, PolicyEvent::kCorner);
  EXPECT_EQ(events[2].position, Vec2(8, 1));
  EXPECT_GE(events[2].next_edge, 0);
  EXPECT_EQ(events[3].kind, PolicyEvent::kTouch);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(events[static_cast<std::size_t>(k)].decision, k);
  EXPECT_EQ(out.decisions, 4);
}

TEST(MotionTask, FrictionSticksExactlyWhenTanPsiIsAtMostMu) {
  for (const double beta : {10 * kDeg, 30 * kDeg, 50 * kDeg}) {
    for (const bool rising : {true, false}) {
      // An incline at β from the horizontal, falling to the left or to the right.
      const double h = 6.0 * std::tan(beta);
      const Polygon wedge =
          rising ? Polygon({{2, 1}, {8, 1}, {8, 1 + h}}) : Polygon({{2, 1}, {8, 1}, {2, 1 + h}});
      const Segment incline = rising ? Segment{{2, 1}, {8, 1 + h}} : Segment{{2, 1 + h}, {8, 1}};
      const CSpace cs =
          pointSpace(Box({0, 0}, {10, 12}), {wedge, Polygon::rectangle(Box({0, 0}, {10, 0.5}))});
      const ModelWorld world(cs);
      const Vec2 start(5, 11);
      const Vec2 hit(5, 1 + h / 2);
      for (const double factor : {1.0 + 1e-6, 1.0 - 1e-6}) {
        const MotionTask task(world, motionOf({0, -1}, 0.0, std::tan(beta) * factor),
                              stopOn(StopOn::kStick), goalSegments({incline}));
        ConstantPolicy policy(0.0);
        const Outcome out = task.run(start, policy);
        if (factor > 1.0) {
          ASSERT_EQ(out.status, RunStatus::kGoal) << out.briefReport();
          EXPECT_NEAR((out.point - hit).norm(), 0.0, 1e-12);
          EXPECT_NEAR(out.time, start.y() - hit.y(), 1e-12);
        } else {
          // It slides off the incline and sticks on the floor, outside the goal.
          EXPECT_EQ(out.status, RunStatus::kOutsideGoal) << out.briefReport();
          EXPECT_NEAR(out.point.y(), 0.5, 1e-12);
          EXPECT_NEAR(out.point.x(), rising ? 2.0 : 8.0, 1e-12);
        }
      }
    }
  }
}

TEST(MotionTask, JamsInAVeeShapedConcaveCorner) {
  const CSpace cs =
      pointSpace(Box({-1, -1}, {11, 11}),
                 {Polygon({{0, 0}, {10, 0}, {10, 5}, {6, 5}, {5, 2}, {4, 5}, {0, 5}})});
  const ModelWorld world(cs);
  const MotionModel m = motionOf({0, -1}, 0.1);
  const MotionTask task(world, m, stopOn(StopOn::kStick), goalSegments({{{4.9, 2.3}, {5, 2}}}));
  ConstantPolicy policy(0.0);
  const Outcome out = task.run({4.6, 9}, policy);
  ASSERT_EQ(out.status, RunStatus::kGoal) << out.briefReport();
  EXPECT_EQ(out.point, Vec2(5, 2));
  EXPECT_TRUE(out.contact.atVertex());
  // Falls 5.8 onto the wall at y = 3.2, slides √(0.4² + 1.2²) at 3/√10.
  EXPECT_NEAR(out.time, 5.8 + std::sqrt(0.4 * 0.4 + 1.2 * 1.2) / (3 / std::sqrt(10.0)), 1e-12);
  // Under another predicate the jam is a failure; every direction of the cone jams there, so
  // even a policy that keeps switching is stuck for good at once.
  const MotionTask crossing(world, m, stopOn(StopOn::kCrossing),
                            goalSegments({{{-0.5, 10}, {-0.5, 0}}}));
  RandomPolicy random(3, 0.5);
  const Outcome stuck = crossing.run({4.6, 9}, random);
  EXPECT_EQ(stuck.status, RunStatus::kStuck);
  EXPECT_EQ(stuck.point, Vec2(5, 2));
  EXPECT_LT(stuck.events, 40u);
}

TEST(MotionTask, LeavesAtAConvexCornerAndStopsWhereItCrossesAWatchedSegment) {
  const BlockScene s;
  const Segment watched{{9, 0.5}, {9, 5}};
  const MotionTask task(s.world, motionOf({1, -0.5}, 0.1), stopOn(StopOn::kCrossing),
                        goalSegments({watched}));
  ConstantPolicy policy(0.0);
  RunOptions options;
  options.record_path = true;
  const Outcome out = task.run({3, 4}, policy, options);
  ASSERT_EQ(out.status, RunStatus::kGoal) << out.briefReport();
  ASSERT_EQ(out.path.size(), 4u);
  EXPECT_NEAR((out.path[1] - Vec2(5, 3)).norm(), 0.0, 1e-12);
  EXPECT_EQ(out.path[2], Vec2(8, 3));
  EXPECT_NEAR((out.point - Vec2(9, 2.5)).norm(), 0.0, 1e-12);
  const double d = std::sqrt(1.25);
  // Flight of length √5, slide of 3 at speed 1/d·1, flight of √1.25.
  EXPECT_NEAR(out.time, std::sqrt(5.0) + 3.0 * d + d, 1e-12);
}

TEST(MotionTask, CrossingTerminatesAtTheIntersectionAndTouchingCounts) {
  const CSpace cs = pointSpace(Box({0, 0}, {10, 10}), {});
  const ModelWorld world(cs);
  const MotionModel m = motionOf({1, -2}, 0.0);
  Termination term = stopOn(StopOn::kCrossing);
  term.crossings = {{{0, 4}, {10, 6}}};  // not a goal: crossing it first fails
  const Goal goal = goalSegments({{{0, 2}, {10, 2}}});
  ConstantPolicy policy(0.0);
  const Outcome out = MotionTask(world, m, term, goal).run({1, 9}, policy);
  // (1 + t, 9 − 2t) on y = 4 + 0.2 x: 9 − 2t = 4.2 + 0.2 t.
  const double t = 4.8 / 2.2;
  EXPECT_EQ(out.status, RunStatus::kOutsideGoal);
  EXPECT_NEAR((out.point - Vec2(1 + t, 9 - 2 * t)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(out.time, t * std::sqrt(5.0), 1e-12);
  // Without the watched segment it reaches the goal line.
  const Outcome goal_out =
      MotionTask(world, m, stopOn(StopOn::kCrossing), goal).run({1, 9}, policy);
  EXPECT_EQ(goal_out.status, RunStatus::kGoal);
  EXPECT_NEAR((goal_out.point - Vec2(4.5, 2)).norm(), 0.0, 1e-12);
  // A segment that only touches the path with its end point stops it there.
  const Goal touching = goalSegments({{{3, 5}, {6, 5}}});
  const Outcome touch =
      MotionTask(world, m, stopOn(StopOn::kCrossing), touching).run({1, 9}, policy);
  EXPECT_EQ(touch.status, RunStatus::kGoal);
  EXPECT_NEAR((touch.point - Vec2(3, 5)).norm(), 0.0, 1e-12);
  // Starting on a watched segment terminates at once.
  const Outcome on = MotionTask(world, m, stopOn(StopOn::kCrossing), touching).run({4, 5}, policy);
  EXPECT_EQ(on.status, RunStatus::kGoal);
  EXPECT_EQ(on.time, 0.0);
}

TEST(MotionTask, RegionPredicateFiresOnEntryAndAtAStartInside) {
  const BlockScene s;
  const MotionModel m = motionOf({0, -1}, 0.0);
  Termination term = stopOn(StopOn::kRegion);
  Goal goal;
  goal.region = PolygonSet(Box({4, 4}, {6, 6}));
  ConstantPolicy policy(0.0);
  const MotionTask task(s.world, m, term, goal);
  const Outcome entry = task.run({5, 9}, policy);
  EXPECT_EQ(entry.status, RunStatus::kGoal);
  EXPECT_NEAR((entry.point - Vec2(5, 6)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(entry.time, 3.0, 1e-12);
  const Outcome inside = task.run({5, 5}, policy);
  EXPECT_EQ(inside.status, RunStatus::kGoal);
  EXPECT_EQ(inside.time, 0.0);
  // A watched region that is not the goal, entered first: failure.
  term.region = PolygonSet(Box({4, 6.5}, {6, 7}));
  const Outcome early = MotionTask(s.world, m, term, goal).run({5, 9}, policy);
  EXPECT_EQ(early.status, RunStatus::kOutsideGoal);
  EXPECT_NEAR((early.point - Vec2(5, 7)).norm(), 0.0, 1e-12);
  // Entered while sliding along an obstacle edge: the block's top from x = 3 to the right,
  // into a region that overlaps the block from x = 5 on.
  Goal on_edge;
  on_edge.region = PolygonSet(Box({5, 2}, {6, 4}));
  const MotionTask sliding(s.world, motionOf({1, -1}, 0.0), stopOn(StopOn::kRegion), on_edge);
  const Outcome slid = sliding.run({2, 4}, policy);
  EXPECT_EQ(slid.status, RunStatus::kGoal);
  EXPECT_LE((slid.point - Vec2(5, 3)).norm(), 2 * s.world.tolerance());  // the entry
  EXPECT_EQ(slid.contact.edge, s.top);
}

TEST(MotionTask, TouchingTheBoundsFails) {
  // A block touching the left and bottom bounds: sliding left along its top reaches the bounds.
  const CSpace cs = pointSpace(Box({0, 0}, {10, 10}), {Polygon::rectangle(Box({0, 0}, {5, 3}))});
  const ModelWorld world(cs);
  ConstantPolicy policy(0.0);
  const Goal nowhere = goalSegments({{{9, 9}, {9, 8}}});
  const Outcome down = MotionTask(world, motionOf({0, -1}, 0.1), stopOn(StopOn::kStick), nowhere)
                           .run({8, 5}, policy);
  EXPECT_EQ(down.status, RunStatus::kBounds);
  EXPECT_NEAR((down.point - Vec2(8, 0)).norm(), 0.0, 1e-12);
  const Outcome slide =
      MotionTask(world, motionOf({-1, -0.5}, 0.1), stopOn(StopOn::kStick), nowhere)
          .run({4, 4}, policy);
  EXPECT_EQ(slide.status, RunStatus::kBounds);
  EXPECT_EQ(slide.point, Vec2(0, 3));
  // Starting inside an obstacle is an invalid start.
  const Outcome invalid = MotionTask(world, motionOf({0, -1}, 0.1), stopOn(StopOn::kStick), nowhere)
                              .run({2, 2}, policy);
  EXPECT_EQ(invalid.status, RunStatus::kInvalidStart);
  EXPECT_EQ(invalid.point, Vec2(2, 2));
}

TEST(MotionTask, SwitchingPolicyBendsThePathAtTheSwitchTime) {
  const CSpace cs = pointSpace(Box({0, 0}, {10, 10}), {});
  const ModelWorld world(cs);
  const MotionModel m = motionOf({0, -1}, 0.3);
  const MotionTask task(world, m, stopOn(StopOn::kCrossing), goalSegments({{{0, 1}, {10, 1}}}));
  SwitchingPolicy policy(1.0, -1.0, {2.0});
  const Outcome out = task.run({5, 9}, policy);
  const Vec2 dl = rotated(Vec2(0, -1), 0.3), dr = rotated(Vec2(0, -1), -0.3);
  const Vec2 bend = Vec2(5, 9) + 2.0 * dl;
  const double rest = (bend.y() - 1.0) / -dr.y();
  ASSERT_EQ(out.status, RunStatus::kGoal);
  EXPECT_NEAR((out.point - (bend + rest * dr)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(out.time, 2.0 + rest, 1e-12);
  EXPECT_EQ(out.events, 1u);
  EXPECT_EQ(out.switches, 1u);
}

TEST(MotionTask, StuckWaitsForTheNextSwitch) {
  // Friction holds the centre direction on the block's top; a later switch to the left
  // extreme slides the point off the right end, where a watched segment takes it.
  const BlockScene s;
  const MotionModel m = motionOf({0, -1}, 0.5, 0.3);
  const MotionTask task(s.world, m, stopOn(StopOn::kCrossing), goalSegments({{{9, 0.5}, {9, 3}}}));
  SwitchingPolicy late(0.0, 1.0, {10.0});
  const Outcome out = task.run({7, 5}, late);
  EXPECT_EQ(out.status, RunStatus::kGoal) << out.briefReport();
  ConstantPolicy stays(0.0);
  EXPECT_EQ(task.run({7, 5}, stays).status, RunStatus::kStuck);
}

TEST(MotionTask, RejectsBadInput) {
  const BlockScene s;
  EXPECT_THROW(MotionTask(s.world, motionOf({0, 0}, 0.1), stopOn(StopOn::kContact), {}),
               InputError);
  EXPECT_THROW(MotionTask(s.world, motionOf({0, -1}, 0.1), stopOn(StopOn::kContact),
                          goalSegments({{{1, 1}, {1, 1}}})),
               InputError);
  const MotionTask task(s.world, motionOf({0, -1}, 0.1), stopOn(StopOn::kContact), {});
  ReactivePolicy wild([](const PolicyEvent&) { return 1.5; });
  EXPECT_THROW(task.run({5, 5}, wild), InputError);
  RunOptions options;
  options.max_events = 0;
  ConstantPolicy policy(0.0);
  EXPECT_THROW(task.run({5, 5}, policy, options), InputError);
}

TEST(MotionTask, EventBudgetStopsAPolicyThatSwitchesTooOften) {
  const CSpace cs = pointSpace(Box({0, 0}, {10, 10}), {});
  const ModelWorld world(cs);
  const MotionTask task(world, motionOf({0, -1}, 0.3), stopOn(StopOn::kCrossing),
                        goalSegments({{{0, 1}, {10, 1}}}));
  RandomPolicy frantic(5, 1e-4);
  RunOptions options;
  options.max_events = 1000;
  const Outcome out = task.run({5, 9}, frantic, options);
  EXPECT_EQ(out.status, RunStatus::kBudget);
  EXPECT_EQ(out.events + out.switches, 1000u);
}

// ---------------------------------------------------------------------------------------
// Random scenes: the event loop stays far below its cap and paths stay in free space; with
// a constant direction d, x·d grows along the path (free: ẋ·d = 1, sliding: ẋ·d =
// (|d·t| − μ|d·n|)|d·t|), and the flight to first contact agrees with a brute-force first-hit
// scan.

std::vector<Polygon> randomObstacles(std::mt19937& rng) {
  std::vector<Polygon> out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      out.emplace_back(test::randomStar(rng, {2.0 + 3.0 * i, 2.0 + 3.0 * j}, 6, 0.5, 1.3));
  return out;
}

double distanceToBoundary(const ModelWorld& world, const Vec2& p) {
  double best = INFINITY;
  for (const BoundaryEdge& e : world.edges())
    best = std::min(best, test::distanceToSegment(p, e.a, e.b));
  return best;
}

void expectInFreeSpace(const ModelWorld& world, const std::vector<Vec2>& path) {
  for (const Vec2& p : path) {
    if (world.locate(p) == Containment::kOutside) {
      EXPECT_LT(distanceToBoundary(world, p), 1e-9);
    }
  }
}

TEST(MotionTask, RandomScenesStayFarBelowTheEventCap) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::size_t most_events = 0;
  int runs = 0;
  RunOptions options;
  options.record_path = true;
  for (int scene = 0; scene < 6; ++scene) {
    const CSpace cs = pointSpace(Box({0, 0}, {10, 10}), randomObstacles(rng));
    const ModelWorld world(cs);
    std::vector<Segment> segments;
    for (const BoundaryEdge& e : world.edges()) segments.push_back({e.a, e.b});
    for (int k = 0; k < 40; ++k) {
      const double angle = 2 * std::numbers::pi * unit(rng);
      const MotionModel m =
          motionOf({std::cos(angle), std::sin(angle)}, 0.6 * unit(rng), 0.5 * unit(rng));
      const StopOn on =
          k % 3 == 0 ? StopOn::kStick : (k % 3 == 1 ? StopOn::kCrossing : StopOn::kContact);
      const Goal goal = goalSegments({{{1, 1}, {9, 9}}});
      const MotionTask task(world, m, stopOn(on), goal);
      const Vec2 start(10 * unit(rng), 10 * unit(rng));
      if (world.locate(start) != Containment::kInside) continue;
      ++runs;
      RandomPolicy random(static_cast<std::uint64_t>(k), 0.5 + unit(rng));
      const Outcome wander = task.run(start, random, options);
      ASSERT_NE(wander.status, RunStatus::kBudget) << wander.briefReport();
      ASSERT_NE(wander.status, RunStatus::kInvalidStart);
      most_events = std::max(most_events, wander.events);
      expectInFreeSpace(world, wander.path);

      ConstantPolicy constant(2 * unit(rng) - 1);
      const Vec2 d = task.direction(constant.choose({}));
      const MotionTask stick(world, m, stopOn(StopOn::kStick), goal);
      const Outcome steady = stick.run(start, constant, options);
      ASSERT_NE(steady.status, RunStatus::kBudget) << steady.briefReport();
      most_events = std::max(most_events, steady.events);
      expectInFreeSpace(world, steady.path);
      for (std::size_t i = 1; i < steady.path.size(); ++i)
        EXPECT_GT(steady.path[i].dot(d) - steady.path[i - 1].dot(d), -1e-12);

      const Outcome first =
          MotionTask(world, m, stopOn(StopOn::kContact), goal).run(start, constant);
      const auto hit = firstHit(segments, start, d);
      ASSERT_TRUE(hit);
      EXPECT_NEAR((first.point - hit->point).norm(), 0.0, 1e-9);
      const bool bounds = world.edges()[hit->segment].kind == BoundaryEdge::kBounds;
      EXPECT_EQ(first.status == RunStatus::kBounds, bounds) << first.briefReport();
    }
  }
  EXPECT_GT(runs, 150);
  EXPECT_LT(most_events, 200u);
}

TEST(MotionTask, RandomPolicyRunsRepeatWithTheirSeed) {
  std::mt19937 rng(77);
  const CSpace cs = pointSpace(Box({0, 0}, {10, 10}), randomObstacles(rng));
  const ModelWorld world(cs);
  const MotionTask task(world, motionOf({0.3, -1}, 0.5, 0.1), stopOn(StopOn::kCrossing),
                        goalSegments({{{0.2, 0.3}, {9.8, 0.3}}}));
  RunOptions options;
  options.record_path = true;
  RandomPolicy a(11, 0.7), b(11, 0.7), c(12, 0.7);
  const Outcome first = task.run({5, 9.8}, a, options);
  const Outcome second = task.run({5, 9.8}, a, options);  // the same policy object, reset
  const Outcome twin = task.run({5, 9.8}, b, options);
  const Outcome other = task.run({5, 9.8}, c, options);
  for (const Outcome* o : {&second, &twin}) {
    EXPECT_EQ(o->status, first.status);
    EXPECT_EQ(o->point, first.point);
    EXPECT_EQ(o->time, first.time);
    EXPECT_EQ(o->events, first.events);
    EXPECT_EQ(o->path, first.path);
  }
  EXPECT_NE(other.path, first.path);
}

// Independent oracle without friction: the generalized damper with μ = 0 is the sweeping
// process ẋ ∈ d − N_F(x), whose projected Euler scheme x ← Π_F(x + h d) (Π_F: nearest point
// of the closed free space) converges with error O(h). Constant directions on random scenes
// with concave and convex corners: same outcome, same crossing point of the goal line.
struct EulerEnd {
  RunStatus status = RunStatus::kBudget;
  Vec2 point = Vec2::Zero();
};

EulerEnd projectedEuler(const ModelWorld& world, Vec2 x, const Vec2& d, double line_y, double h) {
  int still = 0;
  for (int k = 0; k < 400000; ++k) {
    Vec2 y = x + h * d;
    if (world.locate(y) == Containment::kOutside) {
      double best = INFINITY;
      std::size_t nearest = 0;
      Vec2 foot = y;
      for (std::size_t i = 0; i < world.edges().size(); ++i) {
        const BoundaryEdge& e = world.edges()[i];
        const Vec2 ab = e.b - e.a;
        const double u = std::clamp((y - e.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        const Vec2 p = e.a + u * ab;
        if ((p - y).norm() < best) {
          best = (p - y).norm();
          nearest = i;
          foot = p;
        }
      }
      if (world.edges()[nearest].kind == BoundaryEdge::kBounds) return {RunStatus::kBounds, foot};
      y = foot;
    }
    if (y.y() <= line_y)
      return {RunStatus::kGoal, x + (x.y() - line_y) / (x.y() - y.y()) * (y - x)};
    still = (y - x).norm() < 1e-3 * h ? still + 1 : 0;
    if (still > 50) return {RunStatus::kStuck, y};
    x = y;
  }
  return {RunStatus::kBudget, x};
}

TEST(MotionTask, AgreesWithProjectedEulerWithoutFriction) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double h = 1e-3;
  int runs = 0, with_contacts = 0;
  for (int scene = 0; scene < 5; ++scene) {
    const CSpace cs = pointSpace(Box({0, 0}, {10, 10}), randomObstacles(rng));
    const ModelWorld world(cs);
    for (int k = 0; k < 30; ++k) {
      const double a = -std::numbers::pi / 2 + 1.6 * (unit(rng) - 0.5);
      const MotionModel m = motionOf({std::cos(a), std::sin(a)}, 0.0);
      const MotionTask task(world, m, stopOn(StopOn::kCrossing),
                            goalSegments({{{0, 0.3}, {10, 0.3}}}));
      const Vec2 start(10 * unit(rng), 5 + 4.7 * unit(rng));
      if (world.locate(start) != Containment::kInside) continue;
      ++runs;
      ConstantPolicy policy(0.0);
      const Outcome out = task.run(start, policy);
      with_contacts += out.events > 2;
      const EulerEnd euler = projectedEuler(world, start, m.velocity.normalized(), 0.3, h);
      EXPECT_EQ(out.status, euler.status) << out.briefReport();
      EXPECT_LT((out.point - euler.point).norm(), 5 * h) << out.briefReport();
    }
  }
  EXPECT_GT(runs, 100);
  EXPECT_GT(with_contacts, 30);
}

// ---------------------------------------------------------------------------------------
// What a run is told besides its start (RunContext), and shifted watched sets.

// A point dropped on a 45° ramp hanging above a floor slides off the ramp's lower corner
// and falls onto the floor.
struct RampScene {
  CSpace cs = pointSpace(Box({-1, -0.2}, {1, 1.5}),
                         {Polygon::rectangle(Box({-1, -0.2}, {1, 0})),
                          Polygon({{-0.3, 0.3}, {0.0, 0.3}, {-0.3, 0.6}}, "ramp")});
  ModelWorld world{cs};
};

// A force sensor that reports one fixed normal, whatever it touches.
class FixedSensor final : public NormalSensor {
 public:
  explicit FixedSensor(const Vec2& n) : n_(n) {}
  void reset() override { resets++; }
  Vec2 sense(const Vec2&, const Vec2&) override {
    ++calls;
    return n_;
  }
  int calls = 0, resets = 0;

 private:
  Vec2 n_;
};

TEST(MotionTask, NormalConditionEndsOnlyOnContactsWithThatNormal) {
  const RampScene s;
  const MotionModel m = motionOf({0, -1}, 0.0);
  ConstantPolicy down(0.0);
  // Any contact: the ramp at x = -0.15 (its hypotenuse is x + y = 0.3).
  const Outcome ramp = MotionTask(s.world, m, stopOn(StopOn::kContact), {}).run({-0.15, 1}, down);
  EXPECT_NEAR(ramp.point.y(), 0.45, 1e-12);
  // Only normals within 5° of +y: the ramp (45° off) is compliant; the point slides down it,
  // leaves at its corner (0, 0.3) and ends on the floor below.
  Termination floor = stopOn(StopOn::kContact);
  floor.normal = Vec2(0, 2);  // any length
  floor.normal_cone = 5.0 * kDeg;
  const MotionTask task(s.world, m, floor, {});
  RunOptions record;
  record.record_path = true;
  const Outcome out = task.run({-0.15, 1}, down, record);
  EXPECT_EQ(out.point, Vec2(0, 0));
  ASSERT_GE(out.path.size(), 4u);
  EXPECT_NEAR(out.path[1].y(), 0.45, 1e-12);  // touched the ramp first
  EXPECT_EQ(out.path[2], Vec2(0, 0.3));       // its corner
  // A sensor that reads +y everywhere ends the motion at the ramp, the first contact.
  FixedSensor up(Vec2(0, 1));
  RunContext context;
  context.normal_sensor = &up;
  const Outcome sensed = task.run({-0.15, 1}, down, {}, context);
  EXPECT_NEAR(sensed.point.y(), 0.45, 1e-12);
  EXPECT_EQ(up.calls, 1);
  EXPECT_EQ(up.resets, 1);
  // One reading -y everywhere never fires: the point ends stuck on the floor.
  FixedSensor wrong(Vec2(0, -1));
  context.normal_sensor = &wrong;
  EXPECT_EQ(task.run({-0.15, 1}, down, {}, context).status, RunStatus::kStuck);
  EXPECT_GE(wrong.calls, 3);  // ramp, its corner, the floor
}

TEST(MotionTask, ContinuesFromWhereAPreviousRunStopped) {
  // A slanted edge whose hit points are rounded, so they need not lie on it exactly.
  const CSpace cs =
      pointSpace(Box({0, 0}, {10, 10}), {Polygon({{1, 1}, {9, 1}, {9, 1 + 8.0 / 3.0}}, "wedge")});
  const ModelWorld world(cs);
  const MotionTask drop(world, motionOf({0, -1}, 0.0), stopOn(StopOn::kContact), {});
  const MotionTask again(world, motionOf({0.3, -1}, 0.0), stopOn(StopOn::kContact), {});
  ConstantPolicy down(0.0);
  int off_edge = 0;
  for (int k = 0; k < 200; ++k) {
    const Outcome first = drop.run({1.5 + 0.0371 * k, 9}, down);
    ASSERT_EQ(first.status, RunStatus::kOutsideGoal);
    ASSERT_FALSE(first.contact.free());
    off_edge += world.locate(first.point) != Containment::kBoundary;
    // Told the contact, a guarded move starting there ends at once, where it started.
    RunContext context;
    context.contact = first.contact;
    const Outcome second = again.run(first.point, down, {}, context);
    EXPECT_EQ(second.status, RunStatus::kOutsideGoal);
    EXPECT_EQ(second.time, 0.0);
    EXPECT_EQ(second.point, first.point);
    EXPECT_EQ(second.contact.edge, first.contact.edge);
  }
  EXPECT_GT(off_edge, 0);  // why the contact must be passed on
}

TEST(MotionTask, ShiftedWatchMovesTheWatchedSetOnly) {
  const BlockScene s;
  ConstantPolicy down(0.0);
  Termination term = stopOn(StopOn::kRegion);
  term.region = PolygonSet(Box({4, 4}, {6, 6}));
  const MotionTask task(s.world, motionOf({0, -1}, 0.0), term, {});
  EXPECT_NEAR(task.run({5, 9}, down).point.y(), 6.0, 1e-12);
  // A sensed position with error e = (0, −0.5) reads inside Q once x ∈ Q − e.
  const MotionTask shifted = task.shiftedWatch({0.0, 0.5});
  const Outcome out = shifted.run({5, 9}, down);
  EXPECT_EQ(out.status, RunStatus::kOutsideGoal);  // no goal: the predicate fired
  EXPECT_NEAR(out.point.y(), 6.5, 1e-12);
  EXPECT_NEAR(task.run({5, 9}, down).point.y(), 6.0, 1e-12);  // the original is unchanged
  // Sliding into a shifted region along the block's top.
  Termination on_top = stopOn(StopOn::kRegion);
  on_top.region = PolygonSet(Box({5, 2}, {6, 4}));
  const MotionTask slide(s.world, motionOf({1, -1}, 0.0), on_top, {});
  EXPECT_NEAR(slide.shiftedWatch({0.5, 0}).run({2, 4}, down).point.x(), 5.5,
              2 * s.world.tolerance());
  // Crossing segments move too.
  Termination cross = stopOn(StopOn::kCrossing);
  cross.crossings = {{{0.5, 5}, {9.5, 5}}};
  const MotionTask line(s.world, motionOf({0, -1}, 0.0), cross, {});
  EXPECT_NEAR(line.shiftedWatch({0, 1}).run({5, 9}, down).point.y(), 6.0, 1e-12);
}

TEST(ModelWorld, InwardNormalPointsIntoWhatIsTouched) {
  const BlockScene s;
  EXPECT_EQ(s.world.inwardNormal({}), Vec2::Zero());
  const Vec2 on_top = s.world.inwardNormal({s.top, -1});
  EXPECT_NEAR((on_top - Vec2(0, -1)).norm(), 0.0, 1e-15);
  // The convex corner (8, 3) between the top and the right side: the bisector into the block.
  const Vec2 corner = s.world.inwardNormal({s.top, s.right});
  EXPECT_NEAR((corner - Vec2(-1, -1).normalized()).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace viscon
