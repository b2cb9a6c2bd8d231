#include "sim/tag_image.h"

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace wg::sim {

core::Image Tag36h11Image(int id, int pixels_per_cell) {
  std::unique_ptr<apriltag_family_t, void (*)(apriltag_family_t*)> family(tag36h11_create(),
                                                                          tag36h11_destroy);
  if (id < 0 || id >= int(family->ncodes))
    throw std::invalid_argument("tag36h11 id out of range: " + std::to_string(id));
  image_u8_t* cells = apriltag_to_image(family.get(), id);
  const int n = cells->width;
  core::Image out(n * pixels_per_cell, n * pixels_per_cell, 1);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      out.Row(y)[x] = cells->buf[(y / pixels_per_cell) * cells->stride + x / pixels_per_cell];
  image_u8_destroy(cells);
  return out;
}

}  // namespace wg::sim
