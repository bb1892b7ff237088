#pragma once
// Small SVG charts for the report (view/report.hpp): line charts with labelled axes, ticks, bands and a
// legend, written as text with every style as an attribute, so that a page without a stylesheet still draws
// them.
//
// Classes a reader (or a test) can count: "seed-line" (one polyline per seed), "median-line", "iqr-band",
// "level-line", "tick-x" and "tick-y" (tick labels, in data units), "axis-x" and "axis-y".

#include <string>
#include <string_view>
#include <vector>

namespace autotelic::view::svg {

/// Tick values at a step of 1, 2, 2.5 or 5 x 10^k, about `target` of them, the first <= lo and the last >=
/// hi. lo == hi gives a span of one step around them.
std::vector<double> nice_ticks(double lo, double hi, int target);

/// A tick value as a short label: "0", "0.25", "1500", "1e-05".
std::string tick_label(double v);

/// `text` with &, <, >, " and ' escaped for XML and HTML.
std::string escape(std::string_view text);

/// A polyline through (x[i], y[i]), data units; points with a NaN coordinate break the line.
struct Line {
  std::vector<double> x, y;  ///< the points, data units
  std::string cls;           ///< class attribute ("seed-line", "median-line", ...)
  std::string color = "#000";
  double width_px = 1.0;
  double opacity = 1.0;
  std::string dash;   ///< stroke-dasharray, "" for solid
  std::string title;  ///< tooltip, e.g. "seed 3"
};

/// A filled area between lo[i] (below) and hi[i] (above) over x[i], data units.
struct Area {
  std::vector<double> x, lo, hi;  ///< data units
  std::string cls;                ///< class attribute ("iqr-band", ...)
  std::string color = "#9ab";     ///< fill
  double opacity = 0.4;           ///< fill opacity
};

/// A horizontal line across the plot at y, labelled at its right end.
struct Level {
  double y = 0.0;
  std::string cls = "level-line";
  std::string color = "#c00";
  std::string label;
  std::string dash = "6 4";
};

/// A labelled dot at (x, y), data units (e.g. the paper's peak).
struct Mark {
  double x = 0.0, y = 0.0;
  std::string label;
  std::string color = "#000";
};

/// One entry of the legend: a short line (or a filled box) and its text.
struct LegendEntry {
  std::string label;
  std::string color;
  bool box = false;  ///< a filled box (for areas) instead of a line
  std::string dash;
  double width_px = 2.0;
};

/// A line chart. The axes run over nice ticks that cover [x_min, x_max] and [y_min, y_max].
struct Chart {
  std::string id;                   ///< id attribute of the <svg>
  std::string title;                ///< drawn above the plot
  std::string x_label;              ///< under the x axis
  std::string y_label;              ///< beside the y axis
  double x_min = 0.0, x_max = 1.0;  ///< data range the x axis must cover (it rounds out to nice ticks)
  double y_min = 0.0, y_max = 1.0;  ///< data range the y axis must cover
  int x_ticks = 6, y_ticks = 5;     ///< about this many ticks
  int width_px = 760;               ///< width of the whole <svg>, px
  int height_px = 300;              ///< its height, px, and 16 px more per legend row past the first
  std::vector<Area> areas;          ///< drawn first
  std::vector<Line> lines;          ///< then these, in order
  std::vector<Level> levels;
  std::vector<Mark> marks;
  std::vector<LegendEntry> legend;  ///< in rows above the plot, a new row where one would pass its edge
};

/// The chart as an <svg> element.
std::string render(const Chart& chart);

/// A number with `digits` decimals and no trailing zeros, for coordinates and labels.
std::string num(double v, int digits = 1);

}  // namespace autotelic::view::svg
