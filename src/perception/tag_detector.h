// tag36h11 detection with libapriltag on core::Image (the first half of the virtual receptor
// r_cam).
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include "core/image.h"

namespace wg::perception {

// Detector settings; the defaults favour pose accuracy over speed on 640x480 renders.
struct DetectorConfig {
  // The corners come from quads found on an image decimated by this factor (decoding stays at
  // full resolution). 1.0 keeps them at full-resolution accuracy; at 2.0 the localisation sweep's
  // worst error grows from 2.0 to 3.9 mm (bench/perception_bench.cc).
  float quad_decimate = 1.0f;
  // Two passes when search_decimate > quad_decimate: tags are first searched for on the image
  // decimated by search_decimate, then each is detected again at quad_decimate in a window
  // around it. The corners are those of a full pass at quad_decimate, at half its cost at the
  // default 640 x 480 camera (most pixels are table, not tags), provided the search finds the
  // tag: at 2.0 it found every tag of the sweep. A tag the search misses is still found when a
  // found tag's window holds it, or when the search found none (then one full pass follows).
  // <= quad_decimate: one pass at quad_decimate.
  float search_decimate = 2.0f;
  // Gaussian blur [px] before quad segmentation; 0 = none (renders are noise-free unless noise is
  // added on purpose, then ~0.8 helps).
  float quad_sigma = 0.0f;
  // Snap quad edges to strong gradients (libapriltag's recommended default).
  bool refine_edges = true;
  double decode_sharpening = 0.25;  // libapriltag's default
  int threads = 1;                  // the machine's cores are shared; 1 keeps runs deterministic
  // Bits the decoder may correct. 0 rejects every corrected code: with 587 codes in use and
  // clean renders a corrected code is more likely a false positive than a real tag.
  int max_bits_corrected = 1;
};

// One decoded tag in libapriltag's image coordinates: x right, y down, pixel (u, v) covers
// [u, u + 1) x [v, v + 1), so its centre is at (u + 0.5, v + 0.5) (pinned by perception_test).
struct TagDetection {
  int id = -1;
  int hamming = 0;             // bits corrected
  double decision_margin = 0;  // libapriltag's decoding margin (higher = cleaner)
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  // The black square's corners in libapriltag's order: tag-frame (-1,+1), (+1,+1), (+1,-1), (-1,-1)
  // with the tag frame x right and y down as printed, i.e. bottom-left, bottom-right, top-right,
  // top-left of the printed tag.
  std::array<Eigen::Vector2d, 4> corners;
  // libapriltag's homography from the ideal tag (corners at (+-1, +-1)) to pixels (diagnostics:
  // the pose comes from the corners, perception/marker_pose.h)
  Eigen::Matrix3d H = Eigen::Matrix3d::Identity();
};

class TagDetector {
 public:
  // Throws std::invalid_argument for quad_decimate or search_decimate < 1, threads < 1 or
  // max_bits_corrected outside 0..2 (libapriltag's limit).
  explicit TagDetector(const DetectorConfig& config = {});
  ~TagDetector();
  TagDetector(const TagDetector&) = delete;
  TagDetector& operator=(const TagDetector&) = delete;

  // Detects tags on an RGB or gray image (RGB is converted with ToGray, perception/gray_image.h),
  // sorted by id. An empty image gives no detections. Not thread-safe (libapriltag keeps
  // per-detector state).
  std::vector<TagDetection> Detect(const core::Image& image);

  const DetectorConfig& config() const { return config_; }

 private:
  struct Impl;
  DetectorConfig config_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wg::perception
