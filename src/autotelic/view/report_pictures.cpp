#include "autotelic/view/report_pictures.hpp"

#include <stb/stb_image_write.h>  // the implementation is compiled in io/frames.cpp

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <utility>

#include "autotelic/core/vec2.hpp"
#include "autotelic/experiment/controllers.hpp"
#include "autotelic/experiment/frames.hpp"
#include "autotelic/experiment/step.hpp"
#include "autotelic/learn/signals/registry.hpp"
#include "autotelic/sim/arena.hpp"
#include "autotelic/view/svg.hpp"

namespace autotelic::view {
using experiment::Config;
using experiment::RecordedStep;
using experiment::TrialRecording;
using io::RunFolder;
using svg::escape;
using svg::num;
namespace {

constexpr const char* kMedianColor = "#1b3a87";  // as the charts' median (view/report_figures.cpp)

void append_png(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

// An RGB picture being drawn.
struct Picture {
  int w = 0, h = 0;
  std::vector<unsigned char> px;  // w * h * 3
  Picture(int width, int height)
      : w(width), h(height), px(static_cast<std::size_t>(width) * height * 3, 255) {}
  void set(int x, int y, unsigned char r, unsigned char g, unsigned char b) {
    if (x < 0 || y < 0 || x >= w || y >= h) return;
    unsigned char* p = &px[(static_cast<std::size_t>(y) * w + x) * 3];
    p[0] = r;
    p[1] = g;
    p[2] = b;
  }
  void cell(int col, int row, unsigned char r, unsigned char g, unsigned char b) {
    for (int y = row * kImageScale; y < (row + 1) * kImageScale; ++y) {
      for (int x = col * kImageScale; x < (col + 1) * kImageScale; ++x) set(x, y, r, g, b);
    }
  }
};

std::string img_tag(const Picture& p, const std::string& alt) {
  return "<img class=\"px\" width=\"" + std::to_string(p.w) + "\" height=\"" + std::to_string(p.h) +
         "\" alt=\"" + escape(alt) + "\" src=\"" + png_data_uri(p.px, p.w, p.h) + "\">";
}

// A gray image (0..255 for 0..1) drawn light: background white, the decoy (1.0) dark gray, as in the paper.
Picture gray_picture(const std::uint8_t* v, int width, int height) {
  Picture p(width * kImageScale, height * kImageScale);
  for (int row = 0; row < height; ++row) {
    for (int col = 0; col < width; ++col) {
      const auto g = static_cast<unsigned char>(255 - v[row * width + col] * 200 / 255);
      p.cell(col, row, g, g, g);
    }
  }
  return p;
}

// A cell of the step-2 map holding `v`: black when it counts toward the centroid (above `threshold`), gray
// for smaller positive error, pink where the prediction saw more than the sense; white for none.
void error_cell(Picture& p, int col, int row, double v, double threshold) {
  if (v > threshold) {
    p.cell(col, row, 0, 0, 0);
  } else if (v > 0.0) {
    const auto g = static_cast<unsigned char>(255 - std::lround(150.0 * v / std::max(threshold, 1e-9)));
    p.cell(col, row, g, g, g);
  } else if (v < 0.0) {
    const auto g = static_cast<unsigned char>(255 - std::lround(120.0 * std::min(1.0, -v)));
    p.cell(col, row, 255, g, g);
  }
}

// A blue dot on the centre of the width x height map whose top-left is cell (x0, y0), and a red cross on the
// step's centroid (in that map's cells), kept inside the map.
void mark_centroid(Picture& p, int x0, int y0, int width, int height, const RecordedStep& st) {
  const int left = x0 * kImageScale, top = y0 * kImageScale;
  const int right = (x0 + width) * kImageScale, bottom = (y0 + height) * kImageScale;
  auto set = [&](int x, int y, unsigned char r, unsigned char g, unsigned char b) {
    if (x >= left && x < right && y >= top && y < bottom) p.set(x, y, r, g, b);
  };
  const int cx0 = left + static_cast<int>(std::lround(0.5 * width * kImageScale));
  const int cy0 = top + static_cast<int>(std::lround(0.5 * height * kImageScale));
  for (int dy = -1; dy <= 0; ++dy) {
    for (int dx = -1; dx <= 0; ++dx) set(cx0 + dx, cy0 + dy, 30, 90, 220);
  }
  if (st.has(RecordedStep::kHasCentroid)) {
    const int cx = left + static_cast<int>(std::lround((st.centroid_col + 0.5) * kImageScale));
    const int cy = top + static_cast<int>(std::lround((st.centroid_row + 0.5) * kImageScale));
    const int arm = 2 * kImageScale;
    for (int k = -arm; k <= arm; ++k) {
      for (int t = -1; t <= 0; ++t) {
        set(cx + k, cy + t, 230, 20, 20);
        set(cx + t, cy + k, 230, 20, 20);
      }
    }
  }
}

// The step-2 map: error_cell's colours, a red cross on the centroid and a blue dot on the map's centre.
Picture error_picture(const std::int8_t* e, int width, int height, double threshold, const RecordedStep& st) {
  Picture p(width * kImageScale, height * kImageScale);
  for (int row = 0; row < height; ++row) {
    for (int col = 0; col < width; ++col) error_cell(p, col, row, e[row * width + col] / 127.0, threshold);
  }
  mark_centroid(p, 0, 0, width, height, st);
  return p;
}

// Several banks (docs/how-to/senses.md): the recorded values `v` of one step (S_t, or P_(t-1)) drawn as `pic`
// lays them out, light as gray_picture draws them; the robot inside a ring red, as in Figure 2.
Picture banks_gray_picture(const experiment::BankPicture& pic, const std::uint8_t* v) {
  Picture p(pic.width * kImageScale, pic.height * kImageScale);
  for (int row = 0; row < pic.height; ++row) {
    for (int col = 0; col < pic.width; ++col) {
      const int at = pic.at(col, row);
      if (at == experiment::BankPicture::kRobot) {
        p.cell(col, row, 192, 57, 43);
      } else if (at >= 0) {
        const auto g = static_cast<unsigned char>(255 - v[at] * 200 / 255);
        p.cell(col, row, g, g, g);
      }
    }
  }
  return p;
}

// The step-2 map of several banks as error_picture draws the camera's, its centre and centroid on the
// camera's cells (when the camera is predicted).
Picture banks_error_picture(const experiment::BankPicture& pic, const std::int8_t* e, double threshold,
                            const RecordedStep& st) {
  Picture p(pic.width * kImageScale, pic.height * kImageScale);
  for (int row = 0; row < pic.height; ++row) {
    for (int col = 0; col < pic.width; ++col) {
      const int at = pic.at(col, row);
      if (at == experiment::BankPicture::kRobot) p.cell(col, row, 192, 57, 43);
      if (at >= 0) error_cell(p, col, row, e[at] / 127.0, threshold);
    }
  }
  if (const experiment::BankTile* cam = pic.find("camera"))
    mark_centroid(p, cam->x, cam->y, cam->width, cam->height, st);
  return p;
}

// The corners of a length x width box centred on (x, y), m, facing `heading`, as SVG points.
std::string box_points(double x, double y, double heading, double length, double width) {
  const double c = std::cos(heading), s = std::sin(heading);
  std::string pts;
  for (auto [a, b] : {std::pair{0.5, 0.5}, {0.5, -0.5}, {-0.5, -0.5}, {-0.5, 0.5}}) {
    const double px = x + a * length * c - b * width * s;
    const double py = y + a * length * s + b * width * c;
    pts += num(px, 3) + "," + num(-py, 3) + " ";  // SVG's y points down; north is up
  }
  return pts;
}

// The leg body's (the moving decoy's) bearing at step k, recorded by the run; 0 when it has none.
double leg_bearing(const TrialRecording& tr, int k) {
  return tr.leg_body >= 0 ? tr.at(k, tr.leg_body).bearing_rad : 0.0;
}

// A step's feedback in words: r and tau, "" for a step without feedback (the tracker).
std::string reward_text(const RecordedStep& st) {
  if (!st.has(RecordedStep::kHasFeedback)) return "";
  const char* r = st.r > 0 ? "r = +1" : st.r < 0 ? "r = &minus;1" : "r = 0";
  return std::string(r) + ", &tau; = " + num(st.tau, 0);
}

// The leg body's bearing at every step of `tr`, degrees, with the edges of view and the first strip row.
std::string bearing_chart(const TrialRecording& tr, int from, const std::string& id, double half_fov_deg) {
  svg::Chart c;
  c.id = id;
  c.title = "Trial " + std::to_string(tr.trial) + ": bearing of each body from the heading, per step";
  c.x_label = "step of the trial";
  c.y_label = "bearing, degrees (left +)";
  c.width_px = 760;
  c.height_px = 220;
  c.x_min = 1;
  c.x_max = std::max(2, tr.steps);
  c.y_min = -180;
  c.y_max = 180;
  c.y_ticks = 6;
  svg::Line l;
  l.cls = "bearing-line";
  l.color = kMedianColor;
  l.width_px = 1.2;
  for (int k = 0; k < tr.steps; ++k) {
    l.x.push_back(k + 1);
    l.y.push_back(core::rad_to_deg(leg_bearing(tr, k)));
  }
  c.lines.push_back(l);
  // The other bodies, thinner, where they are in the world.
  static constexpr const char* kOthers[] = {"#c0392b", "#27ae60", "#8e44ad", "#e67e22", "#16a085"};
  for (int b = 0, other = 0; b < tr.bodies; ++b) {
    if (b == tr.leg_body) continue;
    svg::Line o;
    o.cls = "bearing-line-other";
    o.color = kOthers[other++ % std::size(kOthers)];
    o.width_px = 0.9;
    for (int k = 0; k < tr.steps; ++k) {
      o.x.push_back(k + 1);
      o.y.push_back(core::rad_to_deg(tr.at(k, b).bearing_rad));
    }
    c.lines.push_back(o);
  }
  c.levels.push_back({half_fov_deg, "fov-line", "#777", "edge of view", "4 3"});
  c.levels.push_back({-half_fov_deg, "fov-line", "#777", "", "4 3"});
  c.marks.push_back({static_cast<double>(from + 1), core::rad_to_deg(leg_bearing(tr, from)),
                     "rows shown below", "#c0392b"});
  return svg::render(c);
}

}  // namespace

std::string seed_label(const RunFolder& r) { return "seed " + std::to_string(r.config.run.seed); }

learn::MapInfo map_info_of(const Config& c) {
  const std::unique_ptr<learn::Signal> signal = learn::make_signal(c.learning.signal, c.signal);
  return signal ? signal->map_info() : learn::MapInfo{};
}

std::string arena_svg(const Config& c, const TrialRecording* tr, int at_step, const std::string& id) {
  const sim::ArenaParams& w = c.world;
  const double r = w.wall_radius_m;
  const double m = r * 1.12;
  // Where everything is at the start of a trial (sim's own layout), or at the recorded step.
  core::Rng world_stream(c.run.seed, core::Stream::kWorld);
  double heading = experiment::initial_heading_rad(c, world_stream);
  sim::ArenaState start = sim::make_arena(w, heading);
  std::vector<sim::Body> bodies = start.bodies;
  // A robot with drives moves (docs/how-to/drives.md): it is drawn where the recording has it, with its path;
  // the paper's fixed robot stays at the centre, drawn as it always was.
  const bool mobile = experiment::has_drive_measures(c);
  core::Vec2 robot = start.robot_pos;
  const bool recorded = tr != nullptr && tr->steps > 0 && tr->bodies == static_cast<int>(bodies.size());
  // A recording of an older build (before version 4) has no path: the robot stays at its start.
  const bool path = recorded && tr->mobile;
  if (recorded) {
    const int k = std::clamp(at_step, 0, tr->steps - 1);
    heading = tr->step[k].heading_rad;
    if (path) robot = {tr->step[k].x_m, tr->step[k].y_m};
    for (int b = 0; b < tr->bodies; ++b) {
      const experiment::RecordedPose& p = tr->at(k, b);
      bodies[b].pos = {p.x_m, p.y_m};
      bodies[b].heading_rad = p.heading_rad;
      if (path) bodies[b].present = p.present != 0;
    }
  }
  auto xy = [](double x, double y) { return num(x, 3) + " " + num(-y, 3); };
  const int leg_body = start.leg_body;
  std::string s = "<svg class=\"arena\" id=\"" + escape(id) + "\" width=\"360\" height=\"360\" viewBox=\"" +
                  num(-m, 3) + " " + num(-m, 3) + " " + num(2 * m, 3) + " " + num(2 * m, 3) +
                  "\" role=\"img\" aria-label=\"the arena from above\">\n";
  const double sw = r / 150.0;  // one stroke unit, m
  s += "<rect x=\"" + num(-m, 3) + "\" y=\"" + num(-m, 3) + "\" width=\"" + num(2 * m, 3) + "\" height=\"" +
       num(2 * m, 3) + "\" fill=\"#fff\"/>\n";
  s += "<circle class=\"wall\" cx=\"0\" cy=\"0\" r=\"" + num(r, 3) +
       "\" fill=\"#fafafa\" stroke=\"#222\" stroke-width=\"" + num(3 * sw, 4) + "\"/>\n";
  // The field of view: two lines from the centre at heading +/- fov / 2, out to the wall.
  const double half = core::deg_to_rad(0.5 * c.camera.fov_deg);
  if (mobile) {
    // From the robot: where a ray along `a` meets the wall, and the wall's arc between the two rays.
    auto wall_point = [&](double a) {
      const core::Vec2 d{std::cos(a), std::sin(a)};
      const double pd = robot.x * d.x + robot.y * d.y;
      const double t =
          -pd + std::sqrt(std::max(0.0, pd * pd - (robot.x * robot.x + robot.y * robot.y) + r * r));
      return core::Vec2{robot.x + t * d.x, robot.y + t * d.y};
    };
    const core::Vec2 left = wall_point(heading + half), right = wall_point(heading - half);
    for (const core::Vec2& e : {left, right}) {
      s += "<line class=\"fov\" x1=\"" + num(robot.x, 3) + "\" y1=\"" + num(-robot.y, 3) + "\" x2=\"" +
           num(e.x, 3) + "\" y2=\"" + num(-e.y, 3) + "\" stroke=\"#333\" stroke-width=\"" + num(1.2 * sw, 4) +
           "\"/>\n";
    }
    // Clockwise along the wall from the left ray's end to the right one's.
    double span = std::atan2(left.y, left.x) - std::atan2(right.y, right.x);
    while (span < 0.0) span += 2.0 * std::numbers::pi;
    s += "<path d=\"M" + xy(robot.x, robot.y) + " L" + xy(left.x, left.y) + " A" + num(r, 3) + " " +
         num(r, 3) + " 0 " + (span > std::numbers::pi ? "1" : "0") + " 1 " + xy(right.x, right.y) +
         " Z\" fill=\"#f4d03f\" fill-opacity=\"0.18\" stroke=\"none\"/>\n";
  }
  for (double a : {heading + half, heading - half}) {
    if (mobile) break;
    s += "<line class=\"fov\" x1=\"0\" y1=\"0\" x2=\"" + num(r * std::cos(a), 3) + "\" y2=\"" +
         num(-r * std::sin(a), 3) + "\" stroke=\"#333\" stroke-width=\"" + num(1.2 * sw, 4) + "\"/>\n";
  }
  if (!mobile) {
    s += "<path d=\"M0 0 L" + num(r * std::cos(heading + half), 3) + " " +
         num(-r * std::sin(heading + half), 3) + " A" + num(r, 3) + " " + num(r, 3) + " 0 0 1 " +
         num(r * std::cos(heading - half), 3) + " " + num(-r * std::sin(heading - half), 3) +
         " Z\" fill=\"#f4d03f\" fill-opacity=\"0.18\" stroke=\"none\"/>\n";
  }
  // The leg body's path: the recorded positions of both legs, or the nominal circle.
  if (tr != nullptr && tr->steps > 1 && leg_body >= 0 && tr->bodies == static_cast<int>(bodies.size())) {
    for (int leg = 0; leg < 2; ++leg) {
      std::string pts;
      for (int k = 0; k < tr->steps; ++k) {
        if (tr->step[k].leg != leg) continue;
        pts += num(tr->at(k, leg_body).x_m, 3) + "," + num(-tr->at(k, leg_body).y_m, 3) + " ";
      }
      s += "<polyline class=\"decoy-path\" points=\"" + pts + "\" fill=\"none\" stroke=\"" +
           (leg == 0 ? "#2e86c1" : "#e67e22") + "\" stroke-width=\"" + num(1.5 * sw, 4) +
           "\" stroke-dasharray=\"" + num(6 * sw, 4) + " " + num(3 * sw, 4) + "\"/>\n";
    }
  } else if (leg_body >= 0) {
    const sim::BodyParams& bp = w.bodies[start.body_params[leg_body]];
    s += "<circle class=\"decoy-path\" cx=\"0\" cy=\"0\" r=\"" + num(bp.wall_follow.path_radius_m, 3) +
         "\" fill=\"none\" stroke=\"#2e86c1\" stroke-width=\"" + num(1.5 * sw, 4) + "\" stroke-dasharray=\"" +
         num(6 * sw, 4) + " " + num(3 * sw, 4) + "\"/>\n";
  }
  // The recorded paths of the other bodies that move, dotted.
  if (tr != nullptr && tr->steps > 1 && tr->bodies == static_cast<int>(bodies.size())) {
    for (int b = 0; b < tr->bodies; ++b) {
      const sim::Behaviour how = w.bodies[start.body_params[b]].behaviour;
      if (b == leg_body || how == sim::Behaviour::kStationary || how == sim::Behaviour::kFlicker) continue;
      std::string pts;
      for (int k = 0; k < tr->steps; ++k)
        pts += num(tr->at(k, b).x_m, 3) + "," + num(-tr->at(k, b).y_m, 3) + " ";
      s += "<polyline class=\"body-path\" data-body=\"" + escape(w.bodies[start.body_params[b]].name) +
           "\" points=\"" + pts + "\" fill=\"none\" stroke=\"#27ae60\" stroke-width=\"" + num(1.2 * sw, 4) +
           "\" stroke-dasharray=\"" + num(2 * sw, 4) + " " + num(2 * sw, 4) + "\"/>\n";
    }
  }
  // A mobile robot's path over the recorded trial, and every place food was at during it.
  if (mobile && path) {
    std::string pts;
    for (int k = 0; k < tr->steps; ++k) pts += num(tr->step[k].x_m, 3) + "," + num(-tr->step[k].y_m, 3) + " ";
    s += "<polyline class=\"robot-path\" points=\"" + pts +
         "\" fill=\"none\" stroke=\"#c0392b\" stroke-width=\"" + num(1.2 * sw, 4) +
         "\" stroke-opacity=\"0.7\"><title>the robot's path in trial " + std::to_string(tr->trial) +
         "</title></polyline>\n";
    for (int b = 0; b < tr->bodies; ++b) {
      const sim::BodyParams& bp = w.bodies[start.body_params[b]];
      if (bp.shape != sim::Shape::kFood) continue;
      for (int k = 0; k < tr->steps; ++k) {
        const experiment::RecordedPose& p = tr->at(k, b);
        if (p.present == 0 || (k > 0 && tr->at(k - 1, b).present != 0 && tr->at(k - 1, b).x_m == p.x_m &&
                               tr->at(k - 1, b).y_m == p.y_m))
          continue;
        s += "<circle class=\"food-place\" data-body=\"" + escape(bp.name) + "\" cx=\"" + num(p.x_m, 3) +
             "\" cy=\"" + num(-p.y_m, 3) + "\" r=\"" + num(0.5 * bodies[b].length_m, 3) +
             "\" fill=\"none\" stroke=\"#27ae60\" stroke-width=\"" + num(sw, 4) + "\" stroke-dasharray=\"" +
             num(2 * sw, 4) + " " + num(2 * sw, 4) + "\"/>\n";
      }
    }
  }
  // Every body: the leg body (the moving decoy) dark, the others in their own gray.
  for (int b = 0; b < static_cast<int>(bodies.size()); ++b) {
    const sim::Body& body = bodies[b];
    const sim::BodyParams& bp = w.bodies[start.body_params[b]];
    if (mobile && !body.present) continue;  // eaten food, a body outside its trials
    const bool decoy = b == leg_body;
    const int g = static_cast<int>(std::lround(std::clamp(1.0f - 0.8f * body.gray, 0.0f, 1.0f) * 255));
    const std::string fill =
        decoy ? "#444" : "rgb(" + std::to_string(g) + "," + std::to_string(g) + "," + std::to_string(g) + ")";
    const std::string cls = decoy                                         ? "decoy"
                            : bp.behaviour == sim::Behaviour::kStationary ? "stationary-decoy"
                                                                          : "body";
    if (bp.shape == sim::Shape::kFood) {  // a short cylinder: a disc from above, green-edged
      s += "<circle class=\"food\" data-body=\"" + escape(bp.name) + "\" cx=\"" + num(body.pos.x, 3) +
           "\" cy=\"" + num(-body.pos.y, 3) + "\" r=\"" + num(0.5 * body.length_m, 3) + "\" fill=\"" + fill +
           "\" stroke=\"#27ae60\" stroke-width=\"" + num(2 * sw, 4) + "\"><title>" + escape(bp.name) +
           "</title></circle>\n";
      continue;
    }
    s += "<polygon class=\"" + cls + "\" data-body=\"" + escape(bp.name) + "\" points=\"" +
         box_points(body.pos.x, body.pos.y, body.heading_rad, body.length_m, body.width_m) + "\" fill=\"" +
         fill + "\" stroke=\"#222\" stroke-width=\"" + num(sw, 4) + "\"><title>" + escape(bp.name) +
         "</title></polygon>\n";
  }
  if (!mobile) {
    s += "<polygon class=\"robot\" points=\"" + box_points(0, 0, heading, w.robot.length_m, w.robot.width_m) +
         "\" fill=\"#c0392b\" stroke=\"#000\" stroke-width=\"" + num(sw, 4) + "\"/>\n";
    s += "<line x1=\"0\" y1=\"0\" x2=\"" + num(0.3 * std::cos(heading), 3) + "\" y2=\"" +
         num(-0.3 * std::sin(heading), 3) + "\" stroke=\"#fff\" stroke-width=\"" + num(1.5 * sw, 4) +
         "\"/>\n";
  } else {
    s += "<polygon class=\"robot\" data-x=\"" + num(robot.x, 3) + "\" data-y=\"" + num(robot.y, 3) +
         "\" points=\"" + box_points(robot.x, robot.y, heading, w.robot.length_m, w.robot.width_m) +
         "\" fill=\"#c0392b\" stroke=\"#000\" stroke-width=\"" + num(sw, 4) + "\"/>\n";
    s += "<line x1=\"" + num(robot.x, 3) + "\" y1=\"" + num(-robot.y, 3) + "\" x2=\"" +
         num(robot.x + 0.3 * std::cos(heading), 3) + "\" y2=\"" +
         num(-(robot.y + 0.3 * std::sin(heading)), 3) + "\" stroke=\"#fff\" stroke-width=\"" +
         num(1.5 * sw, 4) + "\"/>\n";
  }
  const std::string font =
      "font-family=\"Helvetica, Arial, sans-serif\" font-size=\"" + num(0.11 * r, 3) + "\"";
  s += "<text x=\"0\" y=\"" + num(-r - 0.04 * r, 3) + "\" " + font + " text-anchor=\"middle\">N</text>\n";
  s += "<text x=\"0\" y=\"" + num(r + 0.11 * r, 3) + "\" " + font + " text-anchor=\"middle\">S</text>\n";
  s += "<line x1=\"" + num(-m + 0.05, 3) + "\" x2=\"" + num(-m + 1.05, 3) + "\" y1=\"" + num(m - 0.08, 3) +
       "\" y2=\"" + num(m - 0.08, 3) + "\" stroke=\"#000\" stroke-width=\"" + num(1.5 * sw, 4) + "\"/>\n";
  s += "<text x=\"" + num(-m + 0.55, 3) + "\" y=\"" + num(m - 0.13, 3) + "\" " + font +
       " text-anchor=\"middle\">1 m</text>\n";
  s += "</svg>\n";
  return s;
}

const char* phase_of(int trial) {
  if (trial <= 35) return "early phase";
  if (trial <= 60) return "middle phase";
  return "late phase";
}

int strip_start(const TrialRecording& tr) {
  const int n = tr.steps;
  if (n <= kStripRows) return 0;
  int best = -1;
  double best_bearing = 0.0;
  for (int k = 0; k + kStripRows <= n; ++k) {
    bool good = true;
    double bearing = 0.0;
    for (int j = k; j < k + kStripRows && good; ++j) {
      const RecordedStep& st = tr.step[j];
      good = st.leg == tr.step[k].leg && st.has(RecordedStep::kDecoyInView) &&
             (st.has(RecordedStep::kHasPrediction) || !st.has(RecordedStep::kHasFeedback));
      bearing += std::abs(leg_bearing(tr, j));
    }
    if (good && (best < 0 || bearing < best_bearing)) {
      best = k;
      best_bearing = bearing;
    }
  }
  return best >= 0 ? best : n / 2 - kStripRows / 2;
}

std::string strip_legend(const Config& c) {
  std::string s =
      "The four consecutive steps with the decoy in view closest to the centre of view; time runs down the "
      "rows. Camera images and predictions are drawn light, the decoy dark. ";
  if (!experiment::controller_learns(c.run.controller)) {
    return s + "The hand-coded tracker predicts nothing: only its camera images and motor levels are kept.";
  }
  if (map_info_of(c).kind == learn::MapKind::kImage) {
    s += "Experiment 1 reinforces on the visual centroid: its map is the camera image itself, black where a "
         "pixel is above 0, with the visual centroid as a red cross. ";
  } else if (map_info_of(c).kind == learn::MapKind::kProgress) {
    s +=
        "The map is each pixel's learning progress (how much its squared error fell); black cells exceed the "
        "threshold (" +
        num(map_info_of(c).threshold, 2) + ") and count toward the centroid (red cross). ";
  } else {
    s += "In the error map black cells exceed the threshold (" + num(map_info_of(c).threshold, 2) +
         ") and count toward the error centroid (red cross); gray cells hold smaller positive error, pink "
         "cells "
         "a prediction of something not seen. ";
  }
  s += "The blue dot is the map's centre; r compares a row's centroid with the row above's.";
  if (!c.learning.banks.banks.empty()) {
    const experiment::BankPicture sp = experiment::bank_picture(c.learning.banks, false);
    s += " Each picture holds the banks of S (or of P) side by side, in the order of <code>senses</code>: " +
         escape(sp.names()) + ".";
    for (const experiment::BankTile& t : sp.tiles) {
      if (t.ring)
        s += " The " + escape(t.name) + " is a ring of its " + std::to_string(t.cells) +
             " cells around the robot (red), front up and the robot's left on the left; a cell is dark when "
             "something is near.";
    }
  }
  return s;
}

// The banks a strip draws: the config's (their bearings place a ring's cells) when the recording's are the
// same, else the recording's own.
const core::BankLayout& strip_banks(const RunFolder& run) {
  return core::same_banks(run.recording->layout, run.config.learning.banks) ? run.config.learning.banks
                                                                            : run.recording->layout;
}

std::string strip_html(const RunFolder& run, const TrialRecording& tr, int from, const std::string& figure,
                       const std::string& id) {
  const int w = run.recording->width, h = run.recording->height;
  const std::size_t ns = static_cast<std::size_t>(run.recording->s_cells());
  const std::size_t n = static_cast<std::size_t>(run.recording->p_cells());
  // Several banks (docs/how-to/senses.md): each column a picture of its banks side by side.
  const bool several = !run.recording->layout.banks.empty();
  const experiment::BankPicture sp = experiment::bank_picture(strip_banks(run), false);
  const experiment::BankPicture pp = experiment::bank_picture(strip_banks(run), true);
  const std::string s_banks = several ? " (" + sp.names() + ")" : "";
  const std::string p_banks = several ? " (" + pp.names() + ")" : "";
  std::string s = "<figure class=\"strip\" id=\"" + escape(id) + "\">\n";
  s += bearing_chart(tr, from, id + "-bearing", 0.5 * run.config.camera.fov_deg);
  s += "<table class=\"strip\"><tr><th>step</th><th>" +
       std::string(several ? "senses S<sub>t</sub>: " + escape(sp.names()) : "camera image S<sub>t</sub>") +
       "</th><th>prediction P<sub>t&minus;1</sub>" + escape(p_banks) + "</th><th>" +
       std::string(map_info_of(run.config).kind == learn::MapKind::kImage ? "visual map (S<sub>t</sub>)"
                   : map_info_of(run.config).kind == learn::MapKind::kProgress
                       ? "learning progress per pixel"
                       : "prediction error E<sub>t</sub>") +
       escape(p_banks) + "</th><th>feedback</th></tr>\n";
  for (int k = from; k < std::min(tr.steps, from + kStripRows); ++k) {
    const RecordedStep& st = tr.step[k];
    const std::string where = "trial " + std::to_string(tr.trial) + " step " + std::to_string(k + 1);
    s += "<tr><td class=\"k\">" + std::to_string(k + 1) + "<br><span class=\"small\">leg " +
         std::to_string(st.leg + 1) + "</span></td>";
    s += "<td>" +
         (several ? img_tag(banks_gray_picture(sp, &tr.s[k * ns]), "senses" + s_banks + ", " + where)
                  : img_tag(gray_picture(&tr.s[k * n], w, h), "camera image, " + where)) +
         "</td>";
    if (st.has(RecordedStep::kHasPrediction)) {
      const double threshold = map_info_of(run.config).threshold;
      s += "<td>" +
           (several ? img_tag(banks_gray_picture(pp, &tr.p[k * n]), "prediction" + p_banks + ", " + where)
                    : img_tag(gray_picture(&tr.p[k * n], w, h), "prediction, " + where)) +
           "</td>";
      s += "<td>" +
           (several ? img_tag(banks_error_picture(pp, &tr.e[k * n], threshold, st),
                              "error map" + p_banks + ", " + where)
                    : img_tag(error_picture(&tr.e[k * n], w, h, threshold, st), "error map, " + where)) +
           "</td>";
    } else {
      s += "<td class=\"none\">no prediction (" +
           std::string(st.has(RecordedStep::kHasFeedback) ? "first step of a leg" : "hand-coded tracker") +
           ")</td><td class=\"none\">&mdash;</td>";
    }
    std::string fb = reward_text(st);
    if (st.has(RecordedStep::kHasFeedback))
      fb += st.has(RecordedStep::kHasCentroid)
                ? "<br>centroid (" + num(st.centroid_col, 1) + ", " + num(st.centroid_row, 1) + ")"
                : "<br>no centroid";
    fb += "<br>motor level " + std::to_string(st.level);
    s += "<td class=\"fb\">" + fb + "</td></tr>\n";
  }
  s += "</table>\n<figcaption>" + figure + "</figcaption>\n</figure>\n";
  return s;
}

std::string base64(std::string_view bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t a = static_cast<unsigned char>(bytes[i]);
    const std::uint32_t b = i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) : 0;
    const std::uint32_t c = i + 2 < bytes.size() ? static_cast<unsigned char>(bytes[i + 2]) : 0;
    const std::uint32_t v = a << 16 | b << 8 | c;
    out += kDigits[v >> 18 & 63];
    out += kDigits[v >> 12 & 63];
    out += i + 1 < bytes.size() ? kDigits[v >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[v & 63] : '=';
  }
  return out;
}

std::string png_data_uri(const std::vector<unsigned char>& rgb, int width, int height) {
  std::string png;
  stbi_write_png_to_func(append_png, &png, width, height, 3, rgb.data(), width * 3);
  return "data:image/png;base64," + base64(png);
}

}  // namespace autotelic::view
