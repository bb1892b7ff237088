#include "autotelic/view/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace autotelic::view::svg {
namespace {

// The plot's frame inside the <svg>, px: room for the title and legend above, tick labels left and below.
constexpr double kLeft = 62.0, kRight = 18.0, kTop = 50.0, kBottom = 44.0;
constexpr const char* kFont = "font-family=\"Helvetica, Arial, sans-serif\"";

struct Frame {
  double x0, x1, y0, y1;          // px: left, right, top, bottom of the plot
  double lo_x, hi_x, lo_y, hi_y;  // data units at the frame's edges
  double px(double x) const { return x0 + (x - lo_x) / (hi_x - lo_x) * (x1 - x0); }
  double py(double y) const { return y1 - (y - lo_y) / (hi_y - lo_y) * (y1 - y0); }
};

void path_data(std::string& d, const Frame& f, const std::vector<double>& x, const std::vector<double>& y) {
  bool pen_down = false;
  const std::size_t n = std::min(x.size(), y.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isnan(x[i]) || std::isnan(y[i])) {
      pen_down = false;
      continue;
    }
    d += pen_down ? 'L' : 'M';
    d += num(f.px(x[i])) + ' ' + num(f.py(y[i]));
    pen_down = true;
  }
}

// A legend entry's width at font-size 11, px: its line or box, a gap, and about 6.6 px a character
// (Helvetica's digits and capitals are wider than its average letter, so this errs wide).
double legend_width(const LegendEntry& e) { return 34.0 + 6.6 * static_cast<double>(e.label.size()); }

constexpr double kLegendRow = 16.0;  // px between the legend's rows

// Where each legend entry goes (x, and its row from 0): left to right above the plot, a new row whenever the
// next entry would pass the plot's right edge, so that no entry is cut off by the <svg>'s edge.
struct LegendPlace {
  double x;
  int row;
};
std::vector<LegendPlace> place_legend(const Chart& c) {
  std::vector<LegendPlace> out;
  const double right = c.width_px - kRight;
  double lx = kLeft;
  int row = 0;
  for (const LegendEntry& e : c.legend) {
    if (lx > kLeft && lx + legend_width(e) - 6.0 > right) {
      lx = kLeft;
      ++row;
    }
    out.push_back({lx, row});
    lx += legend_width(e);
  }
  return out;
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) {
    const double pad = lo == 0.0 ? 1.0 : std::abs(lo) * 0.1;
    lo -= pad;
    hi += pad;
  }
  target = std::max(target, 2);
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  // Snap to the step grid with a little slack so that 0.1 x 3 still counts as 0.3.
  const double eps = step * 1e-9;
  const double first = std::floor((lo + eps) / step) * step;
  std::vector<double> ticks;
  for (int k = 0;; ++k) {
    const double v = first + k * step;
    ticks.push_back(std::abs(v) < eps ? 0.0 : v);
    if (v >= hi - eps) break;
  }
  return ticks;
}

std::string num(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string tick_label(double v) {
  if (v == 0.0) return "0";
  const double a = std::abs(v);
  if (a < 1e-3 || a >= 1e6) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
  }
  return num(v, 4);
}

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string render(const Chart& c) {
  const std::vector<double> xt = nice_ticks(c.x_min, c.x_max, c.x_ticks);
  const std::vector<double> yt = nice_ticks(c.y_min, c.y_max, c.y_ticks);
  // Each legend row past the first makes the <svg> taller by a row, so the plot keeps its height.
  const std::vector<LegendPlace> legend = place_legend(c);
  const double extra = legend.empty() ? 0.0 : kLegendRow * legend.back().row;
  const int height_px = c.height_px + static_cast<int>(extra);
  const Frame f{kLeft,      c.width_px - kRight, kTop + extra, height_px - kBottom,
                xt.front(), xt.back(),           yt.front(),   yt.back()};
  const std::string clip = "clip-" + c.id;
  std::string s;
  s.reserve(16384);
  s += "<svg class=\"chart\" id=\"" + escape(c.id) + "\" width=\"" + std::to_string(c.width_px) +
       "\" height=\"" + std::to_string(height_px) + "\" viewBox=\"0 0 " + std::to_string(c.width_px) + " " +
       std::to_string(height_px) + "\" role=\"img\" aria-label=\"" + escape(c.title) + "\">\n";
  s += "<defs><clipPath id=\"" + clip + "\"><rect x=\"" + num(f.x0) + "\" y=\"" + num(f.y0 - 1) +
       "\" width=\"" + num(f.x1 - f.x0) + "\" height=\"" + num(f.y1 - f.y0 + 2) + "\"/></clipPath></defs>\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n";
  s += std::string("<text x=\"") + num(f.x0) + "\" y=\"18\" " + kFont +
       " font-size=\"14\" font-weight=\"bold\">" + escape(c.title) + "</text>\n";

  // Grid and ticks.
  for (double v : yt) {
    const double y = f.py(v);
    s += "<line x1=\"" + num(f.x0) + "\" x2=\"" + num(f.x1) + "\" y1=\"" + num(y) + "\" y2=\"" + num(y) +
         "\" stroke=\"#e4e4e4\"/>\n";
    s += std::string("<text class=\"tick-y\" x=\"") + num(f.x0 - 6) + "\" y=\"" + num(y + 4) + "\" " + kFont +
         " font-size=\"11\" text-anchor=\"end\">" + tick_label(v) + "</text>\n";
  }
  for (double v : xt) {
    const double x = f.px(v);
    s += "<line x1=\"" + num(x) + "\" x2=\"" + num(x) + "\" y1=\"" + num(f.y1) + "\" y2=\"" + num(f.y1 + 4) +
         "\" stroke=\"#333\"/>\n";
    s += std::string("<text class=\"tick-x\" x=\"") + num(x) + "\" y=\"" + num(f.y1 + 17) + "\" " + kFont +
         " font-size=\"11\" text-anchor=\"middle\">" + tick_label(v) + "</text>\n";
  }

  s += "<g clip-path=\"url(#" + clip + ")\">\n";
  for (const Area& a : c.areas) {
    // One closed shape per stretch of points with both edges (a bin with no value, such as the trials past
    // a shorter run's end, breaks the band rather than the path).
    std::string d;
    const std::size_t n = std::min({a.x.size(), a.lo.size(), a.hi.size()});
    const auto finite = [&](std::size_t i) {
      return std::isfinite(a.x[i]) && std::isfinite(a.lo[i]) && std::isfinite(a.hi[i]);
    };
    for (std::size_t from = 0; from < n;) {
      if (!finite(from)) {
        ++from;
        continue;
      }
      std::size_t to = from;
      while (to < n && finite(to)) ++to;
      for (std::size_t i = from; i < to; ++i)
        d += (i == from ? 'M' : 'L') + num(f.px(a.x[i])) + ' ' + num(f.py(a.hi[i]));
      for (std::size_t i = to; i-- > from;) d += 'L' + num(f.px(a.x[i])) + ' ' + num(f.py(a.lo[i]));
      d += 'Z';
      from = to;
    }
    s += "<path class=\"" + escape(a.cls) + "\" d=\"" + d + "\" fill=\"" + a.color + "\" fill-opacity=\"" +
         num(a.opacity, 2) + "\" stroke=\"none\"/>\n";
  }
  for (const Line& l : c.lines) {
    std::string d;
    path_data(d, f, l.x, l.y);
    s += "<path class=\"" + escape(l.cls) + "\" d=\"" + d + "\" fill=\"none\" stroke=\"" + l.color +
         "\" stroke-width=\"" + num(l.width_px, 2) + "\" stroke-opacity=\"" + num(l.opacity, 2) +
         "\" stroke-linejoin=\"round\"" + (l.dash.empty() ? "" : " stroke-dasharray=\"" + l.dash + "\"") +
         ">";
    s += l.title.empty() ? "" : "<title>" + escape(l.title) + "</title>";
    s += "</path>\n";
  }
  s += "</g>\n";
  for (const Level& l : c.levels) {
    const double y = f.py(l.y);
    s += "<line class=\"" + escape(l.cls) + "\" x1=\"" + num(f.x0) + "\" x2=\"" + num(f.x1) + "\" y1=\"" +
         num(y) + "\" y2=\"" + num(y) + "\" stroke=\"" + l.color + "\" stroke-width=\"1.5\"" +
         (l.dash.empty() ? "" : " stroke-dasharray=\"" + l.dash + "\"") + "/>\n";
    s += std::string("<text x=\"") + num(f.x1 - 4) + "\" y=\"" + num(y - 4) + "\" " + kFont +
         " font-size=\"11\" text-anchor=\"end\" fill=\"" + l.color + "\">" + escape(l.label) + "</text>\n";
  }
  for (const Mark& m : c.marks) {
    const double x = f.px(m.x), y = f.py(m.y);
    s += "<circle class=\"mark\" cx=\"" + num(x) + "\" cy=\"" + num(y) +
         "\" r=\"4\" fill=\"none\" stroke=\"" + m.color + "\" stroke-width=\"1.5\"/>\n";
    const bool right_half = x > 0.5 * (f.x0 + f.x1);
    s += std::string("<text x=\"") + num(right_half ? x - 7 : x + 7) + "\" y=\"" + num(y - 7) + "\" " +
         kFont + " font-size=\"11\" text-anchor=\"" + (right_half ? "end" : "start") + "\" fill=\"" +
         m.color + "\">" + escape(m.label) + "</text>\n";
  }

  // Axes and their labels.
  s += "<line class=\"axis-x\" x1=\"" + num(f.x0) + "\" x2=\"" + num(f.x1) + "\" y1=\"" + num(f.y1) +
       "\" y2=\"" + num(f.y1) + "\" stroke=\"#333\"/>\n";
  s += "<line class=\"axis-y\" x1=\"" + num(f.x0) + "\" x2=\"" + num(f.x0) + "\" y1=\"" + num(f.y0) +
       "\" y2=\"" + num(f.y1) + "\" stroke=\"#333\"/>\n";
  s += std::string("<text x=\"") + num(0.5 * (f.x0 + f.x1)) + "\" y=\"" + num(height_px - 8.0) + "\" " +
       kFont + " font-size=\"12\" text-anchor=\"middle\">" + escape(c.x_label) + "</text>\n";
  s += std::string("<text transform=\"translate(14 ") + num(0.5 * (f.y0 + f.y1)) + ") rotate(-90)\" " +
       kFont + " font-size=\"12\" text-anchor=\"middle\">" + escape(c.y_label) + "</text>\n";

  // The legend, in rows above the plot.
  for (std::size_t i = 0; i < c.legend.size(); ++i) {
    const LegendEntry& e = c.legend[i];
    const double lx = legend[i].x;
    const double ly = 36.0 + kLegendRow * legend[i].row;
    if (e.box) {
      s += "<rect x=\"" + num(lx) + "\" y=\"" + num(ly - 6) + "\" width=\"22\" height=\"10\" fill=\"" +
           e.color + "\" fill-opacity=\"0.5\"/>\n";
    } else {
      s += "<line x1=\"" + num(lx) + "\" x2=\"" + num(lx + 22) + "\" y1=\"" + num(ly - 1) + "\" y2=\"" +
           num(ly - 1) + "\" stroke=\"" + e.color + "\" stroke-width=\"" + num(e.width_px, 2) + "\"" +
           (e.dash.empty() ? "" : " stroke-dasharray=\"" + e.dash + "\"") + "/>\n";
    }
    // An entry too long for a row of its own is squeezed to the row's width rather than cut.
    const double room = c.width_px - kRight - (lx + 27);
    const bool squeeze = legend_width(e) - 34.0 > room;
    s += std::string("<text class=\"legend\" x=\"") + num(lx + 27) + "\" y=\"" + num(ly + 3) + "\" " + kFont +
         " font-size=\"11\"" +
         (squeeze ? " textLength=\"" + num(room) + "\" lengthAdjust=\"spacingAndGlyphs\"" : "") + ">" +
         escape(e.label) + "</text>\n";
  }
  s += "</svg>\n";
  return s;
}

}  // namespace autotelic::view::svg
