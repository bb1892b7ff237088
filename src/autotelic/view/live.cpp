#include "autotelic/view/live.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <span>
#include <system_error>
#include <thread>

#include "autotelic/core/vec2.hpp"
#include "autotelic/experiment/frames.hpp"

namespace autotelic::view {
namespace {

constexpr int kBlack = 16;
constexpr int kGrayRamp = 232;  // 232..255: 24 grays from near black to near white
constexpr int kCounted = 196;   // bright red: the cell counts toward the error centroid
constexpr int kCentroid = 226;  // yellow: the centroid's cell
constexpr int kRobot = 130;     // brown: the robot inside a ring of cells (the sonar)
constexpr int kSelf = 160;      // red: the mobile robot in the arena map
constexpr int kFood = 34;       // green: food in the arena map
constexpr int kFloor = 234;     // the arena's floor, dark gray
constexpr int kWall = 250;      // its wall, light gray
constexpr int kArenaSize = 24;  // the arena map's pixels across and down
constexpr const char* kUpperHalf = "\u2580";

int gray(float v) { return kGrayRamp + static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 23.0f)); }

// Colour of an error-map cell: red above the threshold, dark red below it, blue where P saw more than S.
int error_color(float e, double threshold) {
  if (e > threshold) return kCounted;
  if (e > 0.0f) return e > 0.5 * threshold ? 88 : 52;
  if (e < -0.5f) return 21;
  if (e < -0.1f) return 18;
  return kBlack;
}

// Plain characters for a terminal without colours, lightest first.
char shade(int color) {
  if (color == kCentroid) return 'X';
  if (color == kCounted) return '#';
  if (color >= kGrayRamp) return " .:-=+*%#@"[std::clamp((color - kGrayRamp) * 10 / 24, 0, 9)];
  if (color == kRobot) return 'o';
  if (color == kSelf) return 'R';
  if (color == kFood) return 'f';
  return color == kBlack ? ' ' : '.';
}

// Draws a width x height grid of 256-colour indices as half-blocks, `scale` cells per pixel.
template <class ColorAt>
void draw_grid(std::string& out, int width, int height, const LiveLayout& layout, ColorAt color_at) {
  for (int row = 0; row < height * layout.scale; row += 2) {
    int fg = -1, bg = -1;
    for (int x = 0; x < width * layout.scale; ++x) {
      const int col = x / layout.scale;
      const int top = color_at(col, row / layout.scale);
      const int bottom = row + 1 < height * layout.scale ? color_at(col, (row + 1) / layout.scale) : kBlack;
      if (!layout.color) {
        out += shade(std::max(top, bottom) == kCentroid ? kCentroid : top);
        continue;
      }
      if (top != fg) out += "\x1b[38;5;" + std::to_string(fg = top) + "m";
      if (bottom != bg) out += "\x1b[48;5;" + std::to_string(bg = bottom) + "m";
      out += kUpperHalf;
    }
    out += layout.color ? "\x1b[0m\x1b[K\n" : "\x1b[K\n";
  }
}

std::string fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// The colour of picture cell (col, row) of `pic`: the robot inside a ring, black outside every bank, else
// `value_color(index)` of the value drawn there.
template <class ValueColor>
int picture_color(const experiment::BankPicture& pic, int col, int row, ValueColor value_color) {
  const int at = pic.at(col, row);
  if (at == experiment::BankPicture::kRobot) return kRobot;
  if (at < 0) return kBlack;
  return value_color(static_cast<std::size_t>(at));
}

// The banks drawn side by side, for the titles: "camera | sonar (ring around the robot, front up)".
std::string picture_title(const experiment::BankPicture& pic) {
  std::string out;
  for (const experiment::BankTile& t : pic.tiles) {
    out += (out.empty() ? "" : " | ") + t.name;
    if (t.ring)
      out += " (" + std::to_string(t.cells) + " cells around the robot o, front up, left on the left)";
  }
  return out;
}

// What the step-2 map holds, for its title.
std::string map_title(const LiveLayout& layout) {
  return layout.map_kind == learn::MapKind::kImage      ? "visual map S_t"
         : layout.map_kind == learn::MapKind::kProgress ? "progress map (fall of the squared error)"
                                                        : "error map E_t = S_t - P_(t-1)";
}

// Several banks (docs/how-to/senses.md): S_t of every bank, then P_(t-1) and E_t of the predicted ones, each
// a picture of its banks side by side (experiment::bank_picture); the centroid is on the camera's cells.
void draw_banks(std::string& out, const experiment::StepView& v, const LiveLayout& layout) {
  const sim::World& w = *v.world;
  const agent::StepInfo& info = *v.info;
  const std::span<const float> s = sim::sensed(w);
  const experiment::BankPicture sp = experiment::bank_picture(w.layout, false);
  const experiment::BankPicture pp = experiment::bank_picture(w.layout, true);
  const auto p_size = static_cast<std::size_t>(w.layout.p_size);
  out += "S_t: " + picture_title(sp) + "\x1b[K\n";
  draw_grid(out, sp.width, sp.height, layout, [&](int col, int row) {
    return picture_color(sp, col, row, [&](std::size_t at) { return gray(s[at]); });
  });
  const bool has_p = info.has_prediction && v.prediction.size() == p_size;
  out += has_p ? "prediction P_(t-1): " + picture_title(pp) + "\x1b[K\n"
               : std::string("prediction: none at this step (a leg's first step)\x1b[K\n");
  draw_grid(out, pp.width, pp.height, layout, [&](int col, int row) {
    if (!has_p) return kBlack;
    return picture_color(pp, col, row, [&](std::size_t at) { return gray(v.prediction[at]); });
  });
  const bool has_map = info.has_prediction && v.map.size() == p_size;
  const experiment::BankTile* cam = pp.find("camera");
  std::string centroid = "none";
  if (info.centroid.present) {
    centroid = std::string(1, '(') + fixed(info.centroid.col, 1) + ", " + fixed(info.centroid.row, 1) + ")";
  }
  out += has_map ? map_title(layout) + "  red > " + fixed(layout.error_threshold, 2) +
                       ", blue < 0, yellow: centroid " + centroid + " (on the camera's cells)\x1b[K\n"
                 : std::string("error map: none at this step (a leg's first step)\x1b[K\n");
  const int ccol = static_cast<int>(std::lround(info.centroid.col));
  const int crow = static_cast<int>(std::lround(info.centroid.row));
  draw_grid(out, pp.width, pp.height, layout, [&](int col, int row) {
    if (!has_map) return kBlack;
    if (info.centroid.present && cam != nullptr && ccol >= 0 && ccol < cam->width && crow >= 0 &&
        crow < cam->height && col == cam->x + ccol && row == cam->y + crow)
      return kCentroid;
    return picture_color(pp, col, row,
                         [&](std::size_t at) { return error_color(v.map[at], layout.error_threshold); });
  });
}

// The drives (docs/how-to/drives.md) in one line.
std::string drives_line(const sim::World& w) {
  const sim::DriveState& d = w.state.drives;
  return "energy " + fixed(d.energy, 2) + "  pain " + fixed(d.pain, 2) + "  restless " +
         fixed(d.restless, 2) + "  W " + fixed(d.wellbeing, 2) + "  at (" + fixed(w.state.robot_pos.x, 2) +
         ", " + fixed(w.state.robot_pos.y, 2) + ") m  meals " + std::to_string(w.state.totals.meals) +
         "  bumps " + std::to_string(w.state.totals.bumps) + "\x1b[K\n";
}

}  // namespace

LiveArena live_arena(const sim::World& w, int size) {
  LiveArena a;
  a.size = std::max(size, 3);
  a.color.assign(static_cast<std::size_t>(a.size) * a.size, kBlack);
  const double r = w.arena.wall_radius_m;
  const double pixel_m = 2.0 * r / a.size;
  auto pixel_of = [&](core::Vec2 p, int& col, int& row) {
    col = std::clamp(static_cast<int>(std::floor((p.x + r) / pixel_m)), 0, a.size - 1);
    row = std::clamp(static_cast<int>(std::floor((r - p.y) / pixel_m)), 0, a.size - 1);
  };
  for (int row = 0; row < a.size; ++row) {
    for (int col = 0; col < a.size; ++col) {
      const double x = -r + (col + 0.5) * pixel_m, y = r - (row + 0.5) * pixel_m;
      const double d = std::sqrt(x * x + y * y);
      a.color[static_cast<std::size_t>(row) * a.size + col] = d > r + 0.5 * pixel_m   ? kBlack
                                                              : d > r - 0.5 * pixel_m ? kWall
                                                                                      : kFloor;
    }
  }
  for (std::size_t b = 0; b < w.state.bodies.size(); ++b) {
    const sim::Body& body = w.state.bodies[b];
    if (!body.present) continue;
    const bool food = w.arena.bodies[w.state.body_params[b]].shape == sim::Shape::kFood;
    int col = 0, row = 0;
    pixel_of(body.pos, col, row);
    a.color[static_cast<std::size_t>(row) * a.size + col] = food ? kFood : gray(0.2f + 0.8f * body.gray);
  }
  const core::Vec2 ahead{w.state.robot_pos.x + 1.5 * pixel_m * std::cos(w.state.heading_rad),
                         w.state.robot_pos.y + 1.5 * pixel_m * std::sin(w.state.heading_rad)};
  int col = 0, row = 0;
  pixel_of(ahead, col, row);
  a.color[static_cast<std::size_t>(row) * a.size + col] = kCentroid;
  pixel_of(w.state.robot_pos, a.robot_col, a.robot_row);
  a.color[static_cast<std::size_t>(a.robot_row) * a.size + a.robot_col] = kSelf;
  return a;
}

LiveLayout live_layout(const experiment::RunState& state) {
  LiveLayout layout;
  if (const learn::Signal* signal = state.controller->signal()) {
    const learn::MapInfo info = signal->map_info();
    layout.error_threshold = info.threshold;
    layout.map_kind = info.kind;
  }
  return layout;
}

std::string live_frame(const experiment::RunState& state, const experiment::StepView& v,
                       const LiveLayout& layout) {
  const core::Image& s = v.world->frame.image;
  const agent::StepInfo& info = *v.info;
  const std::span<const experiment::TrialRecord> trials_done = state.trials;
  std::string out = "\x1b[H";
  experiment::TrialRecord now;
  state.measures->finish(now);
  double mean = 0.0;
  for (const experiment::TrialRecord& t : trials_done) mean += t.score;
  out += "autotelic --live  trial " + std::to_string(v.trial) + "/" +
         std::to_string(state.config.run.trials) + "  step " + std::to_string(v.step_in_trial) +
         "  score so far " + fixed(now.score, 3) + " (in view " + fixed(now.visible, 2) + ")\x1b[K\n";
  if (!trials_done.empty()) {
    out += "last trial " + fixed(trials_done.back().score, 3) + "  mean of " +
           std::to_string(trials_done.size()) + " trials " +
           fixed(mean / static_cast<double>(trials_done.size()), 3) + "  ";
  }
  if (info.has_feedback) {
    out += std::string("r = ") +
           (info.r > 0   ? "+1"
            : info.r < 0 ? "-1"
                         : " 0") +
           "  tau = " + fixed(info.tau, 0);
  } else {
    out += "no r, tau (hand-coded)";
  }
  out += "  motor " + std::to_string(v.level) + (v.level < 4 ? " left" : v.level > 4 ? " right" : " stop");
  // Every body: where it is from the heading, and whether the camera sees it.
  out += "\x1b[K\n";
  const sim::World& w = *v.world;
  for (std::size_t b = 0; b < w.state.bodies.size(); ++b) {
    const std::string& name = w.arena.bodies[w.state.body_params[b]].name;
    out += (b == 0 ? "" : "  ") + name + " ";
    if (!w.state.bodies[b].present) {
      out += "away";
    } else {
      out +=
          fixed(core::rad_to_deg(w.frame.bearing_rad[b]), 0) + "deg" + (w.frame.in_view[b] ? " in view" : "");
    }
  }
  out += "\x1b[K\n";
  if (experiment::has_drive_measures(state.config)) {
    out += drives_line(w);
    out += "arena from above (north up): robot red, yellow ahead of it, food green\x1b[K\n";
    const LiveArena arena = live_arena(w, kArenaSize);
    draw_grid(out, arena.size, arena.size, layout, [&](int c, int r) { return arena.at(c, r); });
  }
  if (!w.s.empty()) {
    draw_banks(out, v, layout);
    out += "\x1b[J";
    return out;
  }
  out += "camera image S_t\x1b[K\n";
  draw_grid(out, s.width, s.height, layout, [&](int col, int row) { return gray(s.at(col, row)); });

  const bool has_map = info.has_prediction && v.map.size() == s.data.size();
  std::string centroid = "none";
  if (info.centroid.present) {
    centroid = std::string(1, '(') + fixed(info.centroid.col, 1) + ", " + fixed(info.centroid.row, 1) + ")";
  }
  const std::string what = map_title(layout);
  out += has_map ? what + "  red > " + fixed(layout.error_threshold, 2) + ", blue < 0, yellow: centroid " +
                       centroid + "\x1b[K\n"
                 : std::string("error map: none at this step (a leg's first step)\x1b[K\n");
  const int ccol = static_cast<int>(std::lround(info.centroid.col));
  const int crow = static_cast<int>(std::lround(info.centroid.row));
  draw_grid(out, s.width, s.height, layout, [&](int col, int row) {
    if (!has_map) return kBlack;
    if (info.centroid.present && col == ccol && row == crow) return kCentroid;
    return error_color(v.map[static_cast<std::size_t>(row) * s.width + col], layout.error_threshold);
  });
  out += "\x1b[J";
  return out;
}

std::string parse_live_rate(const std::string& text, double& steps_per_s) {
  if (text == "real") {
    steps_per_s = kRealStepsPerS;
    return "";
  }
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(v) || !(v > 0.0)) {
    return "--live-rate " + text + ": expected a positive number of steps per second, or real (" +
           std::to_string(static_cast<int>(kRealStepsPerS)) + " steps/s, the paper's robot)";
  }
  steps_per_s = v;
  return "";
}

std::chrono::steady_clock::time_point live_step_due(std::chrono::steady_clock::time_point start,
                                                    long long steps_done, double steps_per_s) {
  return start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                     std::chrono::duration<double>(static_cast<double>(steps_done) / steps_per_s));
}

LiveView::LiveView(std::FILE* out, const experiment::Config& config, double max_per_s, double steps_per_s)
    : out_(out),
      interval_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(1.0 / std::max(max_per_s, 0.1)))),
      steps_per_s_(steps_per_s) {
  winsize ws{};
  // The camera alone: two images of 10 rows at scale 2 and five text lines need 25 rows and 80 columns;
  // several banks: three pictures of them side by side. Smaller terminals get scale 1.
  if (ioctl(fileno(out), TIOCGWINSZ, &ws) == 0 && ws.ws_row > 0) {
    int need_cols = config.camera.width * 2, need_rows = config.camera.height * 2 + 6;
    if (!config.learning.banks.banks.empty()) {
      const experiment::BankPicture sp = experiment::bank_picture(config.learning.banks, false);
      const experiment::BankPicture pp = experiment::bank_picture(config.learning.banks, true);
      need_cols = std::max(sp.width, pp.width) * 2;
      need_rows = sp.height + 2 * pp.height + 7;
    }
    if (experiment::has_drive_measures(config)) need_rows += kArenaSize + 2;  // the drives and the arena
    layout_.scale = ws.ws_col >= need_cols && ws.ws_row >= need_rows ? 2 : 1;
  }
}

LiveView::~LiveView() {
  if (started_) std::fputs("\x1b[0m\x1b[?25h\n", out_);
  std::fflush(out_);
}

void LiveView::on_step(const experiment::RunState& state, const experiment::StepView& step) {
  if (steps_per_s_ > 0.0) {
    // Step k waits for start + k / rate, counted from the first step this view sees.
    if (steps_seen_ == 0) paced_from_ = std::chrono::steady_clock::now();
    std::this_thread::sleep_until(live_step_due(paced_from_, steps_seen_, steps_per_s_));
    ++steps_seen_;
  }
  const auto now = std::chrono::steady_clock::now();
  if (now < next_) return;
  if (!layout_known_) {
    const int scale = layout_.scale;
    layout_ = live_layout(state);
    layout_.scale = scale;
    layout_known_ = true;
  }
  next_ = now + interval_;
  if (!started_) {
    std::fputs("\x1b[2J\x1b[?25l", out_);  // clear once, hide the cursor while drawing
    started_ = true;
  }
  const std::string frame = live_frame(state, step, layout_);
  std::fwrite(frame.data(), 1, frame.size(), out_);
  std::fflush(out_);
  ++frames_;
}

}  // namespace autotelic::view
