// The colours of the scene pictures, one per kind of object.
#pragma once

#include <array>

#include "viscon/viz/color.h"

namespace viscon {

/// A calm palette: muted greys for the physical world, blues for the camera, one hue per
/// visual surface, green for the start, red for the goal. Fills named `*_fill` carry
/// their opacity; the defaults are what `viscon render` uses.
struct ScenePalette {
  Color background = Color::hex(0xffffff);
  Color outside_bounds = Color::hex(0xeef0f3);  ///< the view box outside the bounds
  Color bounds = Color::hex(0x6c757d);
  Color obstacle_fill = Color::hex(0xadb5bd);  ///< opaque
  Color obstacle_stroke = Color::hex(0x495057);
  Color cobstacle_fill = Color::hex(0xe9c46a, 0.35);  ///< C-obstacles (C-space view)
  Color cobstacle_stroke = Color::hex(0xb08900);
  Color camera = Color::hex(0x1d3557);
  Color fov_fill = Color::hex(0xa8c5e6, 0.22);
  Color fov_stroke = Color::hex(0x457b9d);
  /// Visual surfaces cycle through these hues; the band uses the hue at band_alpha.
  std::array<Color, 5> surfaces = {Color::hex(0x7b2cbf), Color::hex(0x0f8b8d), Color::hex(0xc9184a),
                                   Color::hex(0x6a994e), Color::hex(0xbc6c25)};
  double band_alpha = 0.35;
  Color out_of_view = Color::hex(0x9aa0a6);  ///< a surface whose image is off the sensor
  Color start_fill = Color::hex(0x2a9d8f, 0.30);
  Color start_stroke = Color::hex(0x1b6f65);
  Color goal = Color::hex(0xd62828);
  Color goal_fill = Color::hex(0xd62828, 0.25);
  Color robot_fill = Color::hex(0x8ecae6, 0.55);
  Color robot_stroke = Color::hex(0x1d3557);
  /// Preimages of plan steps cycle through these (step 1 first).
  std::array<Color, 4> preimages = {Color::hex(0x4895ef, 0.22), Color::hex(0xf4a261, 0.25),
                                    Color::hex(0x90be6d, 0.25), Color::hex(0xb5838d, 0.25)};
  Color cone_fill = Color::hex(0xf77f00, 0.25);
  Color cone_stroke = Color::hex(0xd35400);
  Color expected = Color::hex(0x3a0ca3);  ///< terminal sets that plan steps end in
  Color success = Color::hex(0x2b9348);
  Color failure = Color::hex(0xe63946);
  Color text = Color::hex(0x212529);

  /// The hue of the i-th visual surface (cycling).
  const Color& surface(std::size_t i) const { return surfaces[i % surfaces.size()]; }
  const Color& preimage(std::size_t step) const { return preimages[step % preimages.size()]; }
};

}  // namespace viscon
