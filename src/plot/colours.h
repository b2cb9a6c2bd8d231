// The colour map 0 entries of a figure, shared by the panels' drawing code (internal to plot).
#pragma once

class plstream;

namespace wg::plot {

enum Colour {
  kBackground = 0,
  kInk = 1,
  kBarFill = 2,
  kInterval = 3,
  kGridBase = 4,    // rewritten per cell by CountGrid
  kGridLine = 5,    // light grey
  kMarkerLine = 6,  // mid grey
  kPaletteBase = 7  // kPaletteSize entries of figure.h's palette
};

// Sets every entry; called once before plstream::init.
void SetColours(plstream& pls);

// The cmap0 entry of palette colour `index` (any int: taken modulo the palette's size).
int PaletteColour(int index);

}  // namespace wg::plot
