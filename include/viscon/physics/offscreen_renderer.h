// Offscreen rendering of a MuJoCo camera without a display or GPU: an EGL context on Mesa's
// surfaceless platform (software rasteriser) and MuJoCo's own renderer (DESIGN §7).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace viscon::physics {

class Simulation;

/// Is offscreen rendering possible on this machine? The first call probes EGL (a few
/// hundred milliseconds) and caches the answer. On false, `why` gets one sentence naming
/// what is missing (for example the EGL surfaceless platform or a GL context).
bool offscreenAvailable(std::string* why = nullptr);

/// One rendered frame, rows from the top of the image to the bottom (image row v = 0 at the
/// top, as OpenCV and docs/camera.md count), columns left to right.
struct Frame {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< width × height × 3, row-major
  /// Distance along the camera's optical axis to the surface seen at each pixel, metres
  /// (infinity where only the background is seen); empty unless depth was asked for.
  std::vector<float> depth;

  const std::uint8_t* pixel(int u, int v) const {
    return rgb.data() + 3 * (static_cast<std::size_t>(v) * static_cast<std::size_t>(width) +
                             static_cast<std::size_t>(u));
  }
  float depthAt(int u, int v) const {
    return depth[static_cast<std::size_t>(v) * static_cast<std::size_t>(width) +
                 static_cast<std::size_t>(u)];
  }
};

/// Renders the cameras of one Simulation offscreen. Owns its EGL context and MuJoCo render
/// context; use it from one thread at a time (it makes its context current on that thread
/// in every call). Renderers on different threads take turns (one process-wide lock,
/// held while a frame is rendered and read back: docs/simulation.md). The model's offscreen buffer must be at least width × height
/// (MJCF `<visual><global offwidth offheight/>`).
class OffscreenRenderer {
 public:
  /// Throws InputError when offscreen rendering is unavailable (offscreenAvailable's
  /// reason) or the size is invalid or larger than the model's offscreen buffer.
  OffscreenRenderer(const Simulation& sim, int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Renders camera `camera` (a MuJoCo camera id) of the simulation's current state into
  /// `frame` (resized as needed). With `rows` > 0 only the `rows` middle rows are read
  /// back (the frame is then width × rows): a 1-D camera reads one row. Antialiased with
  /// the model's multisampling (MJCF `offsamples`).
  void render(const Simulation& sim, int camera, Frame& frame, bool with_depth = false,
              int rows = 0);
  /// The same for the `count` columns from `first` only (the frame is then count wide):
  /// the full frame's pixels there, at the cost of rendering the window alone. Throws
  /// InputError for a window outside the frame.
  void renderColumns(const Simulation& sim, int camera, int first, int count, Frame& frame,
                     bool with_depth = false, int rows = 0);

  int width() const { return width_; }
  int height() const { return height_; }

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace viscon::physics
