// A tiny outside project: with an installed viscon, projects a point (eq. 1), builds the
// visual constraint surface of an edge (eq. 2) and checks both against closed forms.
#include <viscon/camera/camera.h>
#include <viscon/surfaces/visual_surface.h>
#include <viscon/version.h>

#include <cmath>
#include <cstdio>

int main() {
  using namespace viscon;
  const Camera cam(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 0.01,
                   Sensor::fromSize(0.0064, 0.0048, 640, 480));
  const Projection p = cam.project(Vec3(0.2, 0.1, -0.99));
  bool ok = p.ok() && std::abs(p.image.xi - 0.002) < 1e-15 && std::abs(p.image.xk - 0.01) < 1e-15;
  // Every point of the surface of an edge projects onto the edge's image.
  const VisualSurface s(cam, SegmentFeature(Vec3(-0.1, 0.0, -1.0), Vec3(0.1, 0.05, -1.2)));
  const ImageCoords edge = cam.projectOrThrow(s.featurePoint(0.3));
  const ImageCoords mid = cam.projectOrThrow(s.point(0.3, 0.6));
  ok = ok && std::abs(edge.xi - mid.xi) < 1e-12 && std::abs(edge.xj - mid.xj) < 1e-12;
  std::printf("viscon %s consumer: X'_I = %.6g, X'_K = %.6g, surface check: %s\n",
              VISCON_VERSION, p.image.xi, p.image.xk, ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
