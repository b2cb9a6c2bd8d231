// Figure::Draw for a LineChart: the layout (legend width, marker label rows) is computed first from
// the character size, then the box, the series, the markers and the legend are drawn.
#include <plplot.h>
#include <plstream.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "plot/colours.h"
#include "plot/figure.h"
#include "plot/layout.h"

namespace wg::plot {
namespace {

constexpr double kMarkerTextScale = 0.8;  // of the default character height
constexpr double kLegendTextScale = 0.8;
constexpr double kRowPitch = 1.5;       // marker label rows, in marker character heights
constexpr double kLegendSample = 2.5;   // the line sample's length, in character heights
constexpr double kLegendMargins = 2.5;  // the legend's space besides sample and text, likewise
constexpr double kSymbolScale = 0.45;   // points' symbols, of the default character height
constexpr int kDashedStyle = 3;         // PLplot's predefined style 3: 2 mm dashes, 2 mm gaps
constexpr double kLineWidth = 2;
constexpr double kLabelIndent = 0.4;  // from a marker's line to its label, character heights

// Points of one series in a symbol by colour, so that points stay apart without colour.
const char* Symbol(int color) {
  static const char* const kSymbols[kPaletteSize] = {"●", "■", "▲", "◆", "▼", "○", "□", "△"};
  return kSymbols[((color % kPaletteSize) + kPaletteSize) % kPaletteSize];
}

// The page's size and the default character height, in mm.
struct PageMetrics {
  double width_mm = 1, height_mm = 1, char_mm = 1;
};

PageMetrics Metrics(plstream& pls) {
  PLFLT x0, x1, y0, y1, def, ht;
  pls.gspa(x0, x1, y0, y1);
  pls.gchr(def, ht);
  return {x1 - x0, y1 - y0, def};
}

// An axis' range in axis units (log10 on a log axis): the chart's, checked, or the shown points'.
AxisRange ResolveRange(const std::optional<Range>& given, bool log,
                       const std::vector<double>& shown, const std::string& source,
                       const char* field) {
  if (!given) return PaddedRange(shown);
  if (!(given->hi > given->lo) || (log && !(given->lo > 0)))
    throw core::InputError(source, field,
                           "range [" + std::to_string(given->lo) + ", " +
                               std::to_string(given->hi) + "] must be increasing" +
                               (log ? " and positive on a log axis" : ""));
  return log ? AxisRange{std::log10(given->lo), std::log10(given->hi)}
             : AxisRange{given->lo, given->hi};
}

struct MarkerLayout {
  std::vector<double> x;  // axis units
  std::vector<std::string> labels;
  std::vector<int> row;
  int rows = 0;
  double indent = 0;  // from the line to the text, axis units
};

// The markers inside the x range with their labels' rows; `axis_per_mm` converts page mm along x.
MarkerLayout LayOutMarkers(const LineChart& c, const AxisRange& xr, double axis_per_mm,
                           double char_mm) {
  MarkerLayout m;
  std::vector<double> width;
  const double text_mm = kMarkerTextScale * char_mm;
  for (const Marker& marker : c.markers) {
    if (c.log_x && !(marker.x > 0)) continue;
    const double x = c.log_x ? std::log10(marker.x) : marker.x;
    if (!(x >= xr.lo && x <= xr.hi)) continue;
    m.x.push_back(x);
    m.labels.push_back(marker.label);
    width.push_back((kLabelIndent * text_mm + TextWidth(marker.label, text_mm)) * axis_per_mm);
  }
  m.indent = kLabelIndent * text_mm * axis_per_mm;
  m.row = StaggerLabels(m.x, width, 0.6 * text_mm * axis_per_mm);
  for (const int r : m.row) m.rows = std::max(m.rows, r + 1);
  return m;
}

struct LegendEntries {
  std::vector<std::string> text;
  std::vector<PLINT> opt, colour, style, symbol_number;
  std::vector<PLFLT> width, symbol_scale;
  std::vector<const char*> symbol;
};

double LegendWidthMm(const LineChart& c, const std::vector<ShownPoints>& shown, double char_mm) {
  if (c.legend != LineChart::kRight) return 0;
  double text = 0;
  bool any = false;
  for (size_t i = 0; i < c.series.size(); ++i) {
    if (c.series[i].label.empty()) continue;
    any = true;
    text = std::max(
        text, TextWidth(LegendLabel(c.series[i].label, shown[i]), kLegendTextScale * char_mm));
  }
  return any ? text + (kLegendSample + kLegendMargins) * char_mm : 0;
}

void DrawSeries(plstream& pls, const Series& s, const ShownPoints& shown) {
  pls.col0(PaletteColour(s.color));
  pls.width(kLineWidth);
  pls.lsty(s.style == Series::kDashed ? kDashedStyle : 1);
  for (size_t r = 0; r < shown.x.size(); ++r) {
    const int n = int(shown.x[r].size());
    if (s.style == Series::kPoints) {
      pls.schr(0, kSymbolScale);
      pls.string(n, shown.x[r].data(), shown.y[r].data(), Symbol(s.color));
      pls.schr(0, 1.0);
    } else {
      pls.line(n, shown.x[r].data(), shown.y[r].data());
    }
  }
  pls.lsty(1);
  pls.width(1);
}

void DrawLegend(plstream& pls, const LineChart& c, const std::vector<ShownPoints>& shown,
                double sample_fraction) {
  LegendEntries e;
  for (size_t i = 0; i < c.series.size(); ++i) {
    const Series& s = c.series[i];
    if (s.label.empty()) continue;
    e.text.push_back(EscapeText(LegendLabel(s.label, shown[i])));
    e.opt.push_back(s.style == Series::kPoints ? PL_LEGEND_SYMBOL : PL_LEGEND_LINE);
    e.colour.push_back(PaletteColour(s.color));
    e.style.push_back(s.style == Series::kDashed ? kDashedStyle : 1);
    e.width.push_back(kLineWidth);
    e.symbol_number.push_back(1);
    e.symbol_scale.push_back(kSymbolScale);
    e.symbol.push_back(Symbol(s.color));
  }
  if (e.text.empty()) return;
  std::vector<const char*> text;
  for (const std::string& t : e.text) text.push_back(t.c_str());
  const std::vector<PLINT> ink(text.size(), kInk);
  PLFLT w, h;
  pls.schr(0, 1.0);
  const bool right = c.legend == LineChart::kRight;
  const PLINT position = right ? PL_POSITION_RIGHT | PL_POSITION_OUTSIDE
                         : c.legend == LineChart::kInsideTopLeft
                             ? PL_POSITION_INSIDE | PL_POSITION_TOP | PL_POSITION_LEFT
                             : PL_POSITION_INSIDE | PL_POSITION_BOTTOM | PL_POSITION_RIGHT;
  pls.legend(&w, &h, right ? 0 : PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, position,
             right ? 0.01 : 0.02, right ? 0.0 : 0.03, sample_fraction, kBackground, kInk, 1, 0, 0,
             PLINT(text.size()), e.opt.data(), 0.5, kLegendTextScale, 2.0, 0.0, ink.data(),
             text.data(), nullptr, nullptr, nullptr, nullptr, e.colour.data(), e.style.data(),
             e.width.data(), e.colour.data(), e.symbol_scale.data(), e.symbol_number.data(),
             e.symbol.data());
}

// The marker labels in the band above the box, [x0, x1] x [y0, y1] in page fractions, one row per
// kRowPitch, each joined to its line by a leader. The band reaches on to `x_end` (the area's right
// edge) at the same scale, so that a label near the box's right edge is not clipped.
void DrawMarkerLabels(plstream& pls, const MarkerLayout& m, const AxisRange& xr, double x0,
                      double x1, double x_end, double y0, double y1) {
  if (m.rows == 0) return;
  pls.vpor(x0, x_end, y0, y1);
  pls.wind(xr.lo, xr.lo + (xr.hi - xr.lo) * (x_end - x0) / (x1 - x0), 0, m.rows);
  pls.schr(0, kMarkerTextScale);
  for (size_t i = 0; i < m.x.size(); ++i) {
    const PLFLT lx[2] = {m.x[i], m.x[i]}, ly[2] = {0, m.row[i] + 0.5};
    pls.col0(kMarkerLine);
    pls.line(2, lx, ly);
    pls.col0(kInk);
    pls.ptex(m.x[i] + m.indent, m.row[i] + 0.5, 1, 0, 0, EscapeText(m.labels[i]).c_str());
  }
  pls.schr(0, 1.0);
}

std::string AxisOptions(const char* base, bool log) { return std::string(base) + (log ? "l" : ""); }

std::string TickLabel(double v, double step) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::round(v / step) * step);
  return buf;
}

// A tick step (decades on a log axis) whose labels, `text_mm` high, keep apart along `length_mm`:
// along x by 1.5 times their width, along y by 2.2 times their height.
double TickStep(const AxisRange& r, bool log, bool along_x, double length_mm, double text_mm) {
  const double span = r.hi - r.lo;
  double step = NiceStep(span, 10);
  for (int pass = 0; pass < 2; ++pass) {
    // PLplot writes every label with the decimals of the step, so an inner label is typical
    double widest = log ? TextWidth("10-0", text_mm) : 0;
    if (!log)
      for (const double v : {r.lo, r.lo + step, r.hi - step, r.hi})
        widest = std::max(widest, TextWidth(TickLabel(v, step), text_mm));
    const double label_mm = along_x ? 1.6 * widest : 2.2 * text_mm;
    step = NiceStep(span, std::max(1, int(length_mm / label_mm)));
  }
  return log ? std::max(1.0, std::round(step)) : step;
}

}  // namespace

void Figure::Draw(const Rect& a, const LineChart& c) {
  plstream& pls = *pls_;
  std::vector<ShownPoints> shown;
  std::vector<double> all_x, all_y;
  for (const Series& s : c.series) {
    shown.push_back(ShowablePoints(s.x, s.y, c.log_x, c.log_y));
    for (size_t r = 0; r < shown.back().x.size(); ++r) {
      all_x.insert(all_x.end(), shown.back().x[r].begin(), shown.back().x[r].end());
      all_y.insert(all_y.end(), shown.back().y[r].begin(), shown.back().y[r].end());
    }
  }
  const AxisRange xr = ResolveRange(c.x_range, c.log_x, all_x, source_, "x_range");
  const AxisRange yr = ResolveRange(c.y_range, c.log_y, all_y, source_, "y_range");

  // the legend takes the right of the area, the marker labels' rows its top
  const PageMetrics page = Metrics(pls);
  const double box_x1 = std::max(a.x0 + 0.1 * (a.x1 - a.x0),
                                 a.x1 - LegendWidthMm(c, shown, page.char_mm) / page.width_mm);
  const double box_width_mm = (box_x1 - a.x0) * page.width_mm;
  const MarkerLayout markers = LayOutMarkers(c, xr, (xr.hi - xr.lo) / box_width_mm, page.char_mm);
  const double band = markers.rows * kRowPitch * kMarkerTextScale * page.char_mm / page.height_mm;
  const double box_y1 = std::max(a.y0 + 0.1 * (a.y1 - a.y0), a.y1 - band);

  pls.vpor(a.x0, box_x1, a.y0, box_y1);
  pls.wind(xr.lo, xr.hi, yr.lo, yr.hi);
  const double tick_mm = 0.8 * page.char_mm;
  const double x_step = TickStep(xr, c.log_x, true, box_width_mm, tick_mm);
  const double y_step = TickStep(yr, c.log_y, false, (box_y1 - a.y0) * page.height_mm, tick_mm);
  pls.col0(kGridLine);
  pls.box(AxisOptions("g", c.log_x).c_str(), x_step, 0, AxisOptions("g", c.log_y).c_str(), y_step,
          0);
  if (c.diagonal) {
    const double lo = std::max(xr.lo, yr.lo), hi = std::min(xr.hi, yr.hi);
    const PLFLT d[2] = {lo, hi};
    pls.col0(kMarkerLine);
    pls.lsty(2);
    if (hi > lo) pls.line(2, d, d);
    pls.lsty(1);
  }
  for (const double x : markers.x) {
    const PLFLT lx[2] = {x, x}, ly[2] = {yr.lo, yr.hi};
    pls.col0(kMarkerLine);
    pls.line(2, lx, ly);
  }
  for (size_t i = 0; i < c.series.size(); ++i) DrawSeries(pls, c.series[i], shown[i]);
  pls.col0(kInk);
  pls.schr(0, 0.8);
  pls.box(AxisOptions("bcnst", c.log_x).c_str(), x_step, 0, AxisOptions("bcnstv", c.log_y).c_str(),
          y_step, 0);
  pls.schr(0, 1.0);
  // closer than pllab's offsets (3.2 and 5): the tick labels are drawn smaller
  pls.mtex("b", 2.6, 0.5, 0.5, EscapeText(c.x_label).c_str());
  pls.mtex("l", 3.6, 0.5, 0.5, EscapeText(c.y_label).c_str());
  pls.mtex("t", 0.8 + markers.rows * kRowPitch * kMarkerTextScale, 0.5, 0.5,
           EscapeText(c.title).c_str());
  DrawLegend(pls, c, shown, kLegendSample * page.char_mm / box_width_mm);
  DrawMarkerLabels(pls, markers, xr, a.x0, box_x1, a.x1, box_y1, a.y1);
}

}  // namespace wg::plot
