#include "perception/tag_detector.h"

#include <apriltag/apriltag.h>
#include <apriltag/common/image_types.h>
#include <apriltag/common/matd.h>
#include <apriltag/common/zarray.h>
#include <apriltag/tag36h11.h>

#include <algorithm>
#include <stdexcept>

namespace wg::perception {

struct TagDetector::Impl {
  apriltag_family_t* family = nullptr;
  apriltag_detector_t* detector = nullptr;
  ~Impl() {
    // the detector does not own the family: destroy it first, then the family
    if (detector) apriltag_detector_destroy(detector);
    if (family) tag36h11_destroy(family);
  }
};

TagDetector::TagDetector(const DetectorConfig& config) : config_(config), impl_(new Impl) {
  if (config.quad_decimate < 1.0f) throw std::invalid_argument("quad_decimate must be >= 1");
  if (config.threads < 1) throw std::invalid_argument("threads must be >= 1");
  if (config.max_bits_corrected < 0 || config.max_bits_corrected > 2)
    throw std::invalid_argument("max_bits_corrected must be in 0..2");
  impl_->family = tag36h11_create();
  impl_->detector = apriltag_detector_create();
  apriltag_detector_add_family_bits(impl_->detector, impl_->family, config.max_bits_corrected);
  impl_->detector->quad_decimate = config.quad_decimate;
  impl_->detector->quad_sigma = config.quad_sigma;
  impl_->detector->refine_edges = config.refine_edges;
  impl_->detector->decode_sharpening = config.decode_sharpening;
  impl_->detector->nthreads = config.threads;
}

TagDetector::~TagDetector() = default;

std::vector<TagDetection> TagDetector::Detect(const core::Image& image) {
  std::vector<TagDetection> out;
  if (image.empty()) return out;
  core::Image gray = core::ToGray(image);
  // a view on our buffer: libapriltag only reads it, so no copy and no image_u8 allocation
  image_u8_t view{gray.width, gray.height, gray.width, gray.data.data()};
  zarray_t* detections = apriltag_detector_detect(impl_->detector, &view);
  for (int i = 0; i < zarray_size(detections); ++i) {
    apriltag_detection_t* det = nullptr;
    zarray_get(detections, i, &det);
    TagDetection t;
    t.id = det->id;
    t.hamming = det->hamming;
    t.decision_margin = det->decision_margin;
    t.center = Eigen::Vector2d(det->c[0], det->c[1]);
    for (int k = 0; k < 4; ++k) t.corners[k] = Eigen::Vector2d(det->p[k][0], det->p[k][1]);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) t.H(r, c) = MATD_EL(det->H, r, c);
    out.push_back(t);
  }
  apriltag_detections_destroy(detections);
  std::sort(out.begin(), out.end(), [](const TagDetection& a, const TagDetection& b) {
    return a.id != b.id ? a.id < b.id : a.decision_margin > b.decision_margin;
  });
  return out;
}

}  // namespace wg::perception
