// The pinhole model of OpenCV and ViSP: intrinsics in pixels plus the world-to-camera pose.
#pragma once

#include "viscon/common/types.h"

namespace viscon {

/// Pinhole camera in the OpenCV/ViSP convention. A world point X maps to camera
/// coordinates Xc = R X + t (camera frame: z along the optical axis, away from the camera;
/// x along image columns; y along image rows), then to pixels
///   u = fx Xc.x / Xc.z + cx,   v = fy Xc.y / Xc.z + cy.
/// In ViSP's vpCameraParameters(px, py, u0, v0): px = fx, py = fy, u0 = cx, v0 = cy.
struct PinholeModel {
  double fx = 0;  ///< focal length in pixels along columns
  double fy = 0;  ///< focal length in pixels along rows
  double cx = 0;  ///< principal point column, pixels
  double cy = 0;  ///< principal point row, pixels
  int width = 0;  ///< image columns
  int height = 0; ///< image rows
  Mat3 R = Mat3::Identity();  ///< world-to-camera rotation
  Vec3 t = Vec3::Zero();      ///< world-to-camera translation, metres

  /// The 3x3 intrinsic matrix [[fx, 0, cx], [0, fy, cy], [0, 0, 1]].
  Mat3 intrinsics() const;
};

}  // namespace viscon
