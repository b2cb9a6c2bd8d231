#include "plot/colours.h"

#include <plstream.h>

#include "plot/figure.h"

namespace wg::plot {
namespace {

struct Rgb {
  int r, g, b;
};
// Okabe and Ito's palette, yellow last: it is the hardest to see on white.
constexpr Rgb kPalette[kPaletteSize] = {{0, 114, 178},   {213, 94, 0},  {0, 158, 115},
                                        {204, 121, 167}, {230, 159, 0}, {86, 180, 233},
                                        {0, 0, 0},       {240, 228, 66}};

}  // namespace

void SetColours(plstream& pls) {
  pls.scmap0n(kPaletteBase + kPaletteSize);
  pls.scol0(kBackground, 255, 255, 255);
  pls.scol0(kInk, 0, 0, 0);
  pls.scol0(kBarFill, 70, 130, 180);
  pls.scol0(kInterval, 200, 60, 40);
  pls.scol0(kGridBase, 255, 255, 255);
  pls.scol0(kGridLine, 225, 225, 225);
  pls.scol0(kMarkerLine, 120, 120, 120);
  for (int i = 0; i < kPaletteSize; ++i)
    pls.scol0(kPaletteBase + i, kPalette[i].r, kPalette[i].g, kPalette[i].b);
}

int PaletteColour(int index) {
  return kPaletteBase + ((index % kPaletteSize) + kPaletteSize) % kPaletteSize;
}

}  // namespace wg::plot
