#include "plot/figure.h"

#include <plstream.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "plot/colours.h"
#include "plot/layout.h"

namespace wg::plot {
namespace {

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

double AutoMax(const BarChart& c) {
  double top = 0;
  for (const Bar& b : c.bars) top = std::max({top, b.value, b.hi.value_or(b.value)});
  return top > 0 ? top * 1.15 : 1;
}

// Shade of a grid cell: white for 0, the bar colour for the largest count.
void SetCellColour(plstream& pls, double fraction) {
  const auto mix = [&](int full) { return int(std::lround(255 + (full - 255) * fraction)); };
  pls.scol0(kGridBase, mix(70), mix(130), mix(180));
  pls.col0(kGridBase);
}

}  // namespace

std::string EscapeText(const std::string& text) {
  std::string out;
  for (const char c : text) {
    out += c;
    if (c == '#') out += '#';
  }
  return out;
}

Figure::Figure(const std::string& path, int width, int height, const std::string& source)
    : source_(source), file_(path, source) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw core::InputError(source, "", "image size must be within 16x16 .. 8192x8192");
  pls_ = std::make_unique<plstream>();
  pls_->sdev("pngcairo");
  pls_->sfnam(file_.temp_path().c_str());
  pls_->spage(0, 0, width, height, 0, 0);
  SetColours(*pls_);
  pls_->init();
  pls_->adv(0);
}

Figure::~Figure() =
    default;  // ending the stream writes the (uncommitted) temp file; file_ removes it

void Figure::Title(const std::string& text) {
  pls_->vpor(0, 1, 0, 1);
  pls_->wind(0, 1, 0, 1);
  pls_->col0(kInk);
  pls_->schr(0, 1.1);
  pls_->ptex(0.5, 0.97, 1, 0, 0.5, EscapeText(text).c_str());
  pls_->schr(0, 1.0);
}

void Figure::Draw(const Rect& a, const BarChart& c) {
  plstream& pls = *pls_;
  const int n = std::max<int>(1, int(c.bars.size()));
  const double y_max = c.y_max.value_or(AutoMax(c));
  pls.vpor(a.x0, a.x1, a.y0, a.y1);
  pls.wind(0, n, c.y_min, y_max);
  pls.col0(kInk);
  pls.schr(0, 0.8);
  pls.box("bc", 0, 0, "bcnstv", 0, 0);
  pls.lab(EscapeText(c.x_label).c_str(), EscapeText(c.y_label).c_str(),
          EscapeText(c.title).c_str());
  // labels wider than a bar's slot alternate between two rows, so neighbours do not run together
  PLFLT sx0, sx1, sy0, sy1, def_mm, char_mm;
  pls.gspa(sx0, sx1, sy0, sy1);
  pls.gchr(def_mm, char_mm);
  const double slot_mm = (a.x1 - a.x0) * (sx1 - sx0) / n;
  bool stagger = false;
  for (const Bar& b : c.bars) stagger = stagger || TextWidth(b.label, char_mm) > 0.9 * slot_mm;
  for (int i = 0; i < int(c.bars.size()); ++i) {
    const Bar& b = c.bars[i];
    const double x0 = i + 0.15, x1 = i + 0.85, v = std::clamp(b.value, c.y_min, y_max);
    const PLFLT xs[4] = {x0, x1, x1, x0}, ys[4] = {c.y_min, c.y_min, v, v};
    pls.col0(kBarFill);
    pls.fill(4, xs, ys);
    pls.col0(kInk);
    pls.mtex("b", stagger && i % 2 == 1 ? 2.6 : 1.2, (i + 0.5) / n, 0.5,
             EscapeText(b.label).c_str());
    if (b.lo && b.hi) {
      const PLFLT x = i + 0.5, lo = *b.lo, hi = *b.hi;
      pls.col0(kInterval);
      pls.width(2);
      pls.erry(1, &x, &lo, &hi);
      pls.width(1);
      pls.col0(kInk);
    }
    if (!b.annotation.empty()) {
      // shrunk to fit its slot: PLplot clips text at the chart's edge
      const double fit = 0.9 * slot_mm / std::max(1e-9, TextWidth(b.annotation, char_mm));
      pls.schr(0, 0.8 * std::min(1.0, fit));
      const double top = std::max(v, b.hi.value_or(v));
      pls.ptex(i + 0.5, top + 0.04 * (y_max - c.y_min), 1, 0, 0.5,
               EscapeText(b.annotation).c_str());
      pls.schr(0, 0.8);
    }
  }
  pls.schr(0, 1.0);
}

void Figure::Draw(const Rect& a, const CountGrid& g) {
  plstream& pls = *pls_;
  const int rows = int(g.rows.size()), cols = int(g.columns.size());
  double top = 0;
  for (const auto& row : g.values)
    for (const double v : row) top = std::max(top, v);
  pls.vpor(a.x0, a.x1, a.y0, a.y1);
  pls.wind(0, std::max(cols, 1), 0, std::max(rows, 1));
  pls.schr(0, 0.8);
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < cols; ++k) {
      const double v = r < int(g.values.size()) && k < int(g.values[r].size()) ? g.values[r][k] : 0;
      const double y0 = rows - r - 1, y1 = rows - r;  // the first row on top
      const PLFLT xs[4] = {double(k), k + 1.0, k + 1.0, double(k)}, ys[4] = {y0, y0, y1, y1};
      SetCellColour(pls, top > 0 ? v / top : 0);
      pls.fill(4, xs, ys);
      pls.col0(top > 0 && v / top > 0.6 ? kBackground : kInk);
      pls.ptex(k + 0.5, y0 + 0.45, 1, 0, 0.5, Number(v).c_str());
    }
  pls.col0(kInk);
  pls.box("bc", 1, 0, "bc", 1, 0);
  for (int k = 0; k < cols; ++k)
    pls.mtex("b", 1.2, (k + 0.5) / cols, 0.5, EscapeText(g.columns[k]).c_str());
  for (int r = 0; r < rows; ++r)
    pls.mtex("lv", 0.8, 1 - (r + 0.5) / rows, 1, EscapeText(g.rows[r]).c_str());
  pls.mtex("t", 1.0, 0.5, 0.5, EscapeText(g.title).c_str());
  if (!g.column_label.empty()) pls.mtex("b", 2.8, 0.5, 0.5, EscapeText(g.column_label).c_str());
  pls.schr(0, 1.0);
}

void Figure::Commit() {
  pls_.reset();  // ends the stream: the driver writes and closes the file
  file_.Commit();
}

}  // namespace wg::plot
