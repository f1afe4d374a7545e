// The paper's figures redrawn from computation (Hutchinson, Figs. 1, 2 and 4; Fig. 3 is a
// plan picture: viz/plan_picture.h). Each function computes what it draws with viscon's
// camera, surfaces and planner and returns the numbers it checked.
#pragma once

#include <array>
#include <vector>

#include "viscon/camera/camera.h"
#include "viscon/camera/camera2d.h"
#include "viscon/planning/planner.h"
#include "viscon/planning/vision_force_preimage.h"
#include "viscon/scene/scene.h"
#include "viscon/viz/canvas.h"
#include "viscon/viz/palette.h"

namespace viscon {

/// Fig. 1: an object edge X(τ), its image X'(τ) on the image plane of `camera`, and the
/// ruled visual constraint surface S(τ, λ) = X(τ) + λ (X'(τ) − X(τ)) between them (eq. 2),
/// seen in perspective through a second camera, `viewer`. World coordinates, metres.
struct RuledSurfaceScene {
  Camera camera;                             ///< the camera that generates the surface
  Vec3 edge_from = Vec3::Zero();             ///< X(0)
  Vec3 edge_to = Vec3::UnitX();              ///< X(1)
  std::vector<std::array<Vec3, 2>> context;  ///< other edges drawn for context (the block)
  Camera viewer;                             ///< the camera the picture is seen through
  int generating_lines = 11;                 ///< generating lines drawn, ≥ 2
  int check_grid = 5;                        ///< the (τ, λ) samples checked per side, ≥ 2
};
/// The scene of the paper's Fig. 1: a block on a table, its top front edge, a camera above
/// and in front of it, and a viewer off to the side.
RuledSurfaceScene paperFigure1Scene();

/// What drawRuledSurface() checked: every sample S(τ_i, λ_j) of the check grid projects
/// through `camera` onto the image of X(τ_i).
struct RuledSurfaceCheck {
  int samples = 0;
  double max_deviation_px = 0;  ///< largest pixel distance between the two images
};
/// The figure, on a page whose world is the viewer's image plane (X'_I, X'_J, metres; no
/// scale bar: lengths there are not world lengths). Throws InputError when a drawn point
/// has no image in the viewer or the surface cannot be built (VisualSurface's rules).
Canvas drawRuledSurface(const RuledSurfaceScene& scene, RuledSurfaceCheck* check = nullptr,
                        double page_width = 640);

/// Fig. 2: the image displacement between the actual projection p' of P̂ and its desired
/// projection p̂', and the world correction ṗ it produces (eq. 3 with J_v for motion
/// parallel to the image line, Camera2D::correction):
///   ṗ' = p̂' − p' (image metres),  ṗ = gain / X'_K · ṗ' · I.
struct CorrectionScene {
  Camera2D camera;
  Vec2 point = Vec2::Zero();    ///< the true P̂, world metres
  Vec2 desired = Vec2::Zero();  ///< a point whose image is the desired projection p̂'
  double gain = 1.0;            ///< the correction's gain (1: a full step)
};
/// A camera looking down at a table with P̂ right of where it should be seen.
CorrectionScene paperFigure2Scene();

/// What drawCorrection() computed.
struct CorrectionCheck {
  double actual_xi = 0, desired_xi = 0;  ///< X'_I of p' and p̂', metres
  double image_error = 0;                ///< ṗ' = p̂' − p', metres
  double xk = 0;                         ///< X'_K of P̂
  Vec2 correction = Vec2::Zero();        ///< ṗ, world metres (per unit time at gain 1)
  /// X'_I of P̂ + ṗ minus p̂': zero to rounding at gain 1, since at constant depth the image
  /// moves by X'_K times the displacement parallel to the image line.
  double residual = 0;
};
/// The figure in world coordinates with a scale bar. InputError when P̂ or the desired
/// point has no image.
Canvas drawCorrection(const CorrectionScene& scene, CorrectionCheck* check = nullptr,
                      double page_width = 640);

/// Fig. 4: draws one side of the comparison of visionForcePreimage() over a scene
/// picture (drawScene first): without vision + force, the compliant move's preimage of G
/// and the contact edges from which it succeeds; with it, the larger preimage and the
/// contact edges (in the field of view) from which the vision + force law converges on
/// G; and the commanded cone at the start ball.
void drawVisionForcePreimage(Canvas& canvas, const Scene& scene,
                             const VisionForcePreimage& preimage, bool with_vision_force,
                             const ScenePalette& palette = {});

}  // namespace viscon
