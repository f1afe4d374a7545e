// Image sensors: the rectangle (3-D camera) or segment (2-D camera) of the image plane that
// is read out, and its pixel grid.
#pragma once

namespace viscon {

/// A rectangular sensor on the image plane of a 3-D camera.
///
/// Pixel convention (the OpenCV/ViSP one): pixel (u, v) = (0, 0) is the *centre* of the
/// first pixel; u grows along the image axis I, v grows along -J (image rows go "down"),
/// and the principal point (the foot r0 of the perpendicular from the centre of
/// projection) lies at pixel (cx, cy). The sensor covers u in [-0.5, pixels_u - 0.5] and
/// v in [-0.5, pixels_v - 0.5].
struct Sensor {
  double pixel_width = 0;   ///< metres per pixel along I, > 0
  double pixel_height = 0;  ///< metres per pixel along J, > 0
  int pixels_u = 0;         ///< number of pixel columns, > 0
  int pixels_v = 0;         ///< number of pixel rows, > 0
  double cx = 0;            ///< principal point column, pixels
  double cy = 0;            ///< principal point row, pixels

  /// A sensor of `width` x `height` metres with `pixels_u` x `pixels_v` pixels, centred on
  /// the principal point. Throws InputError on non-positive sizes or counts.
  static Sensor fromSize(double width, double height, int pixels_u, int pixels_v);
  /// A sensor with the given pixel pitch, centred on the principal point.
  static Sensor fromPixelSize(double pixel_width, double pixel_height, int pixels_u,
                              int pixels_v);

  double width() const { return pixel_width * pixels_u; }    ///< metres
  double height() const { return pixel_height * pixels_v; }  ///< metres

  /// Throws InputError naming the offending field unless every field is valid.
  void validate() const;
};

/// The 1-D sensor of a 2-D camera: `pixels` cells over `width` metres of the image line.
/// Cell i is centred at pixel coordinate u = i; the principal point is at u = cx.
struct LineSensor {
  double pixel_width = 0;  ///< metres per pixel, > 0
  int pixels = 0;          ///< number of cells, > 0
  double cx = 0;           ///< principal point, pixels

  /// A sensor of `width` metres and `pixels` cells centred on the principal point.
  static LineSensor fromSize(double width, int pixels);

  double width() const { return pixel_width * pixels; }  ///< metres
  void validate() const;
};

}  // namespace viscon
