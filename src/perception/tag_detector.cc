#include "perception/tag_detector.h"

#include <apriltag/apriltag.h>
#include <apriltag/common/image_types.h>
#include <apriltag/common/matd.h>
#include <apriltag/common/zarray.h>
#include <apriltag/tag36h11.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "perception/gray_image.h"

namespace wg::perception {
namespace {

// A rectangle of pixels [x0, x1) x [y0, y1).
struct Window {
  int x0, y0, x1, y1;
  bool Overlaps(const Window& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

// The detections of `detector` on the part `w` of the gray image, in the whole image's pixels.
std::vector<TagDetection> DetectIn(apriltag_detector_t* detector, const core::Image& gray,
                                   const Window& w) {
  // a view on our buffer: libapriltag only reads it, so no copy and no image_u8 allocation
  image_u8_t view{
      w.x1 - w.x0, w.y1 - w.y0, gray.width,
      const_cast<std::uint8_t*>(gray.data.data()) + std::size_t(w.y0) * gray.width + w.x0};
  zarray_t* detections = apriltag_detector_detect(detector, &view);
  std::vector<TagDetection> out;
  const Eigen::Vector2d offset(w.x0, w.y0);
  for (int i = 0; i < zarray_size(detections); ++i) {
    apriltag_detection_t* det = nullptr;
    zarray_get(detections, i, &det);
    TagDetection t;
    t.id = det->id;
    t.hamming = det->hamming;
    t.decision_margin = det->decision_margin;
    t.center = Eigen::Vector2d(det->c[0], det->c[1]) + offset;
    for (int k = 0; k < 4; ++k) t.corners[k] = Eigen::Vector2d(det->p[k][0], det->p[k][1]) + offset;
    Eigen::Matrix3d H;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) H(r, c) = MATD_EL(det->H, r, c);
    Eigen::Matrix3d shift = Eigen::Matrix3d::Identity();
    shift.topRightCorner<2, 1>() = offset;
    t.H = shift * H;
    out.push_back(t);
  }
  apriltag_detections_destroy(detections);
  return out;
}

// The window in which a found tag is detected again: its corners' bounding box grown by half the
// box's larger side (at least 16 px), so that libapriltag's thresholding, which looks at 4 x 4
// pixel tiles and their neighbours, sees what it sees in the whole image. The corner is snapped
// to multiples of 4 so that the tiles are the same tiles.
Window WindowAround(const TagDetection& d, int width, int height) {
  double x0 = d.corners[0].x(), x1 = x0, y0 = d.corners[0].y(), y1 = y0;
  for (const Eigen::Vector2d& c : d.corners) {
    x0 = std::min(x0, c.x());
    x1 = std::max(x1, c.x());
    y0 = std::min(y0, c.y());
    y1 = std::max(y1, c.y());
  }
  const double pad = std::max(16.0, 0.5 * std::max(x1 - x0, y1 - y0));
  Window w{int(std::floor(x0 - pad)), int(std::floor(y0 - pad)), int(std::ceil(x1 + pad)),
           int(std::ceil(y1 + pad))};
  w.x0 = std::max(0, w.x0 - w.x0 % 4);
  w.y0 = std::max(0, w.y0 - w.y0 % 4);
  w.x1 = std::min(width, w.x1);
  w.y1 = std::min(height, w.y1);
  return w;
}

// Overlapping windows merged into their bounding boxes, so that no tag is detected twice.
std::vector<Window> Merged(std::vector<Window> windows) {
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < windows.size() && !merged; ++i)
      for (std::size_t j = i + 1; j < windows.size() && !merged; ++j)
        if (windows[i].Overlaps(windows[j])) {
          windows[i] = {
              std::min(windows[i].x0, windows[j].x0), std::min(windows[i].y0, windows[j].y0),
              std::max(windows[i].x1, windows[j].x1), std::max(windows[i].y1, windows[j].y1)};
          windows.erase(windows.begin() + long(j));
          merged = true;
        }
  }
  return windows;
}

// A libapriltag detector with its own tag family: libapriltag keeps the family's decoding table
// in the family and frees it with the detector that added it, so detectors do not share one.
struct Pass {
  apriltag_family_t* family = nullptr;
  apriltag_detector_t* detector = nullptr;
  Pass(const DetectorConfig& config, float quad_decimate) {
    family = tag36h11_create();
    detector = apriltag_detector_create();
    apriltag_detector_add_family_bits(detector, family, config.max_bits_corrected);
    detector->quad_decimate = quad_decimate;
    detector->quad_sigma = config.quad_sigma;
    detector->refine_edges = config.refine_edges;
    detector->decode_sharpening = config.decode_sharpening;
    detector->nthreads = config.threads;
  }
  ~Pass() {
    // the detector does not own the family: destroy it first, then the family
    apriltag_detector_destroy(detector);
    tag36h11_destroy(family);
  }
  Pass(const Pass&) = delete;
  Pass& operator=(const Pass&) = delete;
};

}  // namespace

struct TagDetector::Impl {
  std::unique_ptr<Pass> fine;    // at quad_decimate: the corners
  std::unique_ptr<Pass> search;  // at search_decimate; null for one pass
};

TagDetector::TagDetector(const DetectorConfig& config) : config_(config), impl_(new Impl) {
  if (!(config.quad_decimate >= 1.0f)) throw std::invalid_argument("quad_decimate must be >= 1");
  if (!(config.search_decimate >= 1.0f))
    throw std::invalid_argument("search_decimate must be >= 1");
  if (config.threads < 1) throw std::invalid_argument("threads must be >= 1");
  if (config.max_bits_corrected < 0 || config.max_bits_corrected > 2)
    throw std::invalid_argument("max_bits_corrected must be in 0..2");
  impl_->fine = std::make_unique<Pass>(config, config.quad_decimate);
  if (config.search_decimate > config.quad_decimate)
    impl_->search = std::make_unique<Pass>(config, config.search_decimate);
}

TagDetector::~TagDetector() = default;

std::vector<TagDetection> TagDetector::Detect(const core::Image& image) {
  if (image.empty()) return {};
  const core::Image gray = ToGray(image);
  const Window whole{0, 0, gray.width, gray.height};
  std::vector<TagDetection> out;
  const std::vector<TagDetection> found =
      impl_->search ? DetectIn(impl_->search->detector, gray, whole) : std::vector<TagDetection>();
  if (found.empty()) {
    // one pass: asked for, or the search found nothing, where a full pass may still find small
    // tags (a frame without any tag costs the two passes' time)
    out = DetectIn(impl_->fine->detector, gray, whole);
  } else {
    std::vector<Window> windows;
    for (const TagDetection& d : found) windows.push_back(WindowAround(d, gray.width, gray.height));
    for (const Window& w : Merged(windows)) {
      // a sliver at the image's edge holds no tag libapriltag could segment
      if (w.x1 - w.x0 < 16 || w.y1 - w.y0 < 16) continue;
      for (const TagDetection& d : DetectIn(impl_->fine->detector, gray, w)) out.push_back(d);
    }
    // a tag the search found and the window's pass did not keeps the search's corners; the two
    // passes' centres of one tag agree to about a pixel (both refine edges at full resolution)
    constexpr double kSameTagPx = 4.0;
    for (const TagDetection& d : found) {
      const bool again = std::any_of(out.begin(), out.end(), [&](const TagDetection& o) {
        return o.id == d.id && (o.center - d.center).norm() < kSameTagPx;
      });
      if (!again) out.push_back(d);
    }
  }
  std::sort(out.begin(), out.end(), [](const TagDetection& a, const TagDetection& b) {
    return a.id != b.id ? a.id < b.id : a.decision_margin > b.decision_margin;
  });
  return out;
}

}  // namespace wg::perception
