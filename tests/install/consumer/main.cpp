// A tiny outside project: projects a point with an installed viscon and checks eq. (1).
#include <viscon/camera/camera.h>
#include <viscon/version.h>

#include <cmath>
#include <cstdio>

int main() {
  using namespace viscon;
  const Camera cam(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 0.01,
                   Sensor::fromSize(0.0064, 0.0048, 640, 480));
  const Projection p = cam.project(Vec3(0.2, 0.1, -0.99));
  const bool ok = p.ok() && std::abs(p.image.xi - 0.002) < 1e-15 &&
                  std::abs(p.image.xk - 0.01) < 1e-15;
  std::printf("viscon %s consumer: X'_I = %.6g, X'_K = %.6g: %s\n", VISCON_VERSION,
              p.image.xi, p.image.xk, ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
