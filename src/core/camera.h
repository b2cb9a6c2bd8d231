// Pinhole camera intrinsics and the camera frame conventions.
#pragma once

#include <cmath>

namespace wg::core {

// Optical convention: x right in the image, y down, z forward (out of the lens).
struct CameraIntrinsics {
  int width = 640;
  int height = 480;
  double fx = 0, fy = 0, cx = 0, cy = 0;

  // A MuJoCo-style camera: vertical field of view fovy [deg], square pixels, principal point at
  // the image centre, f = 0.5 H / tan(fovy / 2).
  static CameraIntrinsics FromFovy(int width, int height, double fovy_deg) {
    CameraIntrinsics k;
    k.width = width;
    k.height = height;
    k.fy = 0.5 * height / std::tan(0.5 * fovy_deg * M_PI / 180.0);
    k.fx = k.fy;
    k.cx = 0.5 * width;
    k.cy = 0.5 * height;
    return k;
  }
};

}  // namespace wg::core
