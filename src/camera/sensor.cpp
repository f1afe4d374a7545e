#include "viscon/camera/sensor.h"

#include <cmath>
#include <string>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

namespace {
void requireCount(int n, const char* what) {
  if (n <= 0)
    throw InputError(std::string("sensor ") + what + ": expected a pixel count > 0, got " +
                     std::to_string(n));
}
}  // namespace

Sensor Sensor::fromSize(double width, double height, int pixels_u, int pixels_v) {
  requirePositive(width, "sensor width");
  requirePositive(height, "sensor height");
  requireCount(pixels_u, "pixels_u");
  requireCount(pixels_v, "pixels_v");
  return fromPixelSize(width / pixels_u, height / pixels_v, pixels_u, pixels_v);
}

Sensor Sensor::fromPixelSize(double pixel_width, double pixel_height, int pixels_u,
                             int pixels_v) {
  Sensor s;
  s.pixel_width = pixel_width;
  s.pixel_height = pixel_height;
  s.pixels_u = pixels_u;
  s.pixels_v = pixels_v;
  s.cx = 0.5 * (pixels_u - 1);
  s.cy = 0.5 * (pixels_v - 1);
  s.validate();
  return s;
}

void Sensor::validate() const {
  requirePositive(pixel_width, "sensor pixel_width (pixel size)");
  requirePositive(pixel_height, "sensor pixel_height (pixel size)");
  requireCount(pixels_u, "pixels_u");
  requireCount(pixels_v, "pixels_v");
  requireFinite(cx, "sensor principal point cx");
  requireFinite(cy, "sensor principal point cy");
}

LineSensor LineSensor::fromSize(double width, int pixels) {
  requirePositive(width, "sensor width");
  requireCount(pixels, "pixels");
  LineSensor s;
  s.pixel_width = width / pixels;
  s.pixels = pixels;
  s.cx = 0.5 * (pixels - 1);
  s.validate();
  return s;
}

void LineSensor::validate() const {
  requirePositive(pixel_width, "sensor pixel_width (pixel size)");
  requireCount(pixels, "pixels");
  requireFinite(cx, "sensor principal point cx");
}

}  // namespace viscon
