// A whole plan on a scene picture (DESIGN §9): each step's preimage shaded, its commanded
// cone, the terminal set it was proven to end in, and optionally simulated trajectories.
#pragma once

#include <vector>

#include "viscon/planning/plan.h"
#include "viscon/scene/scene.h"
#include "viscon/viz/canvas.h"
#include "viscon/viz/palette.h"
#include "viscon/viz/plan_drawing.h"

namespace viscon {

/// What drawPlan() adds to a scene picture.
struct PlanDrawOptions {
  bool preimages = true;  ///< 2-D preimages shaded, 1-D preimages as thick strokes
  bool cones = true;      ///< commanded velocity v* with its control cone θ per step
  bool expected = true;   ///< each step's expected (terminal) set
  /// Drawn radius of the cones as a fraction of the larger side of the scene's bounds.
  double cone_fraction = 0.1;
  ScenePalette palette;
};

/// What drawPlan() drew, for messages and tests.
struct PlanDrawReport {
  int preimages = 0;      ///< steps with a 2-D or 1-D preimage drawn
  int cones = 0;          ///< commanded cones
  int expected_sets = 0;  ///< steps with an expected set drawn
};

/// The drawing data of `plan`'s steps (configuration coordinates): preimages (2-D pieces
/// of PlanStep::preimage and 1-D PlanStep::preimage_segments), labelled P1, P2, ...
std::vector<PreimageDrawing> planPreimages(const Plan& plan);
/// Expected sets E1, E2, ... of the steps (PlanStep::expected_segments / expected_region).
std::vector<ExpectedSetDrawing> planExpectedSets(const Plan& plan);
/// The commanded cones: step 1's apex at the start ball's centre c*_init, step k's at the
/// middle of the piece of step k−1's expected set (where step k starts) nearest to step k's
/// own expected set (where it ends). kMove steps get the
/// scene's control cone θ; Type II steps (kAlongSurface) an arrow along their velocity
/// (θ = 0, the image servo holds the ray); goal-driven vision + force steps none (their
/// velocity is the servo's, not a command). `length` is the drawn radius, metres.
std::vector<VelocityConeDrawing> planCones(const Scene& scene, const Plan& plan, double length);

/// Draws `plan` over a scene picture (call drawScene() on the canvas first, or after:
/// layers keep the order). A plan with no steps draws nothing.
PlanDrawReport drawPlan(Canvas& canvas, const Scene& scene, const Plan& plan,
                        const PlanDrawOptions& options = {});

}  // namespace viscon
