#include "autotelic/view/report.hpp"

#include <stb/stb_image_write.h>  // the implementation is compiled in io/frames.cpp
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>

#include "autotelic/experiment/step.hpp"
#include "autotelic/io/recording_file.hpp"
#include "autotelic/learn/signals/registry.hpp"
#include "autotelic/io/run_folder.hpp"
#include "autotelic/view/svg.hpp"
#include "autotelic/core/version.hpp"

namespace autotelic::view {
using experiment::Config;
using experiment::Recording;
using experiment::TrialRecord;
using experiment::TrialRecording;
using experiment::RecordedStep;
namespace fs = std::filesystem;
namespace {

using svg::escape;
using svg::num;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kFigure3Trials = 150;   // the paper's Figure 3 spans trials 0-150
constexpr int kMaxChartPoints = 400;  // all-trials charts average consecutive trials down to this many points
constexpr int kStripRows = 4;         // the paper's Figures 4 and 6 show four consecutive steps
constexpr int kImageScale = 6;        // a 40 x 10 image becomes 240 x 60 pixels
constexpr double kLearnedLevel = 0.80;  // a seed learns when its 5-trial moving average reaches this (docs/)
constexpr int kMovingAverage = 5;

// Colours: seeds pale, their median dark, the hand-coded tracker red.
constexpr const char* kSeedColor = "#7f9fc8";
constexpr const char* kMedianColor = "#1b3a87";
constexpr const char* kHandColor = "#c0392b";
constexpr const char* kPaperColor = "#555";
constexpr const char* kGroupColors[] = {"#1b3a87", "#d35400", "#1e8449", "#7d3c98", "#616a6b", "#b7950b"};

// ---- reading ----

bool read_text(const fs::path& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  out = s.str();
  return static_cast<bool>(in) || in.eof();
}

bool is_run_folder(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "trials.csv", ec) || fs::is_regular_file(dir / "summary.json", ec);
}

// seed-K/ run folders of `dir`, by K.
std::vector<std::pair<long long, fs::path>> seed_folders(const fs::path& dir) {
  std::vector<std::pair<long long, fs::path>> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("seed-", 0) != 0 || !e.is_directory(ec)) continue;
    long long k = 0;
    const std::string_view digits = std::string_view(name).substr(5);
    const auto [end, err] = std::from_chars(digits.data(), digits.data() + digits.size(), k);
    if (err != std::errc() || end != digits.data() + digits.size()) continue;
    out.emplace_back(k, e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool parse_double(std::string_view s, double& out) {
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && std::isfinite(out);
}

bool parse_int(std::string_view s, int& out) {
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

std::vector<std::string_view> split(std::string_view line, char sep) {
  std::vector<std::string_view> out;
  while (true) {
    const std::size_t at = line.find(sep);
    out.push_back(line.substr(0, at));
    if (at == std::string_view::npos) return out;
    line.remove_prefix(at + 1);
  }
}

// The line of `text` holding byte `pos`, from 1.
int line_of(std::string_view text, std::size_t pos) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + std::min(pos, text.size()), '\n'));
}

// A minimal reader for summary.json: one object, values kept as their raw text.
struct JsonReader {
  std::string_view t;
  std::size_t i = 0;
  void ws() {
    while (i < t.size() && (t[i] == ' ' || t[i] == '\n' || t[i] == '\r' || t[i] == '\t')) ++i;
  }
  bool string(std::string& out) {
    if (i >= t.size() || t[i] != '"') return false;
    for (++i; i < t.size() && t[i] != '"'; ++i) {
      if (t[i] == '\\' && i + 1 < t.size()) ++i;
      out += t[i];
    }
    if (i >= t.size()) return false;
    ++i;
    return true;
  }
  // Skips one value (string, number, literal, array or object); false when malformed.
  bool value() {
    ws();
    if (i >= t.size()) return false;
    if (t[i] == '"') {
      std::string ignored;
      return string(ignored);
    }
    if (t[i] == '{' || t[i] == '[') {
      const char close = t[i] == '{' ? '}' : ']';
      ++i;
      ws();
      if (i < t.size() && t[i] == close) return ++i, true;
      while (true) {
        if (close == '}') {
          std::string key;
          ws();
          if (!string(key)) return false;
          ws();
          if (i >= t.size() || t[i++] != ':') return false;
        }
        if (!value()) return false;
        ws();
        if (i < t.size() && t[i] == ',') {
          ++i;
          continue;
        }
        return i < t.size() && t[i++] == close;
      }
    }
    const std::size_t from = i;
    while (i < t.size() && std::string_view("+-.0123456789eEtruefalsn").find(t[i]) != std::string_view::npos)
      ++i;
    return i > from;
  }
};

std::string trial_list(const std::vector<int>& trials) {
  std::string s;
  for (int t : trials) s += (s.empty() ? "" : ", ") + std::to_string(t);
  return s;
}

// The line of config.toml's [record] trials key, for messages (0 when absent).
int record_key_line(std::string_view toml) {
  const std::size_t table = toml.find("[record]");
  if (table == std::string_view::npos) return 0;
  const std::size_t key = toml.find("\ntrials", table);
  return key == std::string_view::npos ? 0 : line_of(toml, key + 1);
}

// ---- statistics across seeds ----

double quantile(std::vector<double>& v, double p) {
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) - 1.0) * p;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

// Per trial, across seeds: the lower quartile, median and upper quartile of a measure (NaN where no seed
// has a value).
struct Spread {
  std::vector<double> q1, median, q3;
};

template <class Get>
Spread spread(const std::vector<const RunFolder*>& runs, int trials, Get get) {
  Spread s;
  s.q1.assign(trials, kNaN);
  s.median.assign(trials, kNaN);
  s.q3.assign(trials, kNaN);
  std::vector<double> v;
  for (int i = 0; i < trials; ++i) {
    v.clear();
    for (const RunFolder* r : runs) {
      if (i < static_cast<int>(r->trials.size())) {
        const double x = get(r->trials[i]);
        if (!std::isnan(x)) v.push_back(x);
      }
    }
    if (v.empty()) continue;
    s.q1[i] = quantile(v, 0.25);
    s.median[i] = quantile(v, 0.5);
    s.q3[i] = quantile(v, 0.75);
  }
  return s;
}

// Means of `bin` consecutive values of v[0..n) (NaNs left out), and the mean trial number of each bin.
struct Binned {
  std::vector<double> x, y;
};

Binned bin_means(const std::vector<double>& v, int n, int bin) {
  Binned b;
  for (int from = 0; from < n; from += bin) {
    const int to = std::min(n, from + bin);
    double sum = 0.0;
    int count = 0;
    for (int i = from; i < to; ++i) {
      if (!std::isnan(v[i])) {
        sum += v[i];
        ++count;
      }
    }
    b.x.push_back(0.5 * (from + 1 + to));
    b.y.push_back(count > 0 ? sum / count : kNaN);
  }
  return b;
}

template <class Get>
std::vector<double> column(const RunFolder& r, Get get) {
  std::vector<double> v;
  v.reserve(r.trials.size());
  for (const TrialRecord& t : r.trials) v.push_back(get(t));
  return v;
}

// The first trial whose 5-trial moving average of score reaches `level`, or 0.
int first_moving_average_at(const RunFolder& r, double level) {
  double sum = 0.0;
  for (std::size_t i = 0; i < r.trials.size(); ++i) {
    sum += r.trials[i].score;
    if (i >= kMovingAverage) sum -= r.trials[i - kMovingAverage].score;
    const double n = static_cast<double>(std::min<std::size_t>(i + 1, kMovingAverage));
    if (sum / n >= level) return static_cast<int>(i) + 1;
  }
  return 0;
}

double mean_of(const std::vector<double>& v) {
  double sum = 0.0;
  int n = 0;
  for (double x : v) {
    if (!std::isnan(x)) {
      sum += x;
      ++n;
    }
  }
  return n > 0 ? sum / n : kNaN;
}

// ---- experiments ----

struct Group {
  std::string name;         // the folder's name
  std::string description;  // the controller and signal in words
  bool handcoded = false;
  std::vector<const RunFolder*> runs;
  int trials = 0;  // trials per run
};

std::string describe(const Config& c) {
  if (c.run.controller == "handcoded") return "hand-coded tracker";
  if (c.learning.signal == "error-centroid")
    return "internal reinforcement: error centroid (the paper's experiment 2)";
  if (c.learning.signal == "visual-centroid")
    return "external reinforcement: visual centroid (the paper's experiment 1)";
  return "learner, signal " + c.learning.signal;
}

std::string folder_name(const std::string& dir) {
  fs::path p = fs::path(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  const std::string leaf = p.filename().string();
  if (leaf.rfind("seed-", 0) == 0 && p.has_parent_path() && !p.parent_path().filename().empty()) {
    return p.parent_path().filename().string();
  }
  return leaf;
}

std::vector<Group> group_runs(const std::vector<RunFolder>& runs) {
  std::vector<Group> groups;
  std::vector<std::string> keys;
  for (const RunFolder& r : runs) {
    Config c = r.config;
    c.run.seed = 0;
    const std::string key = to_toml(c);
    const auto at = std::find(keys.begin(), keys.end(), key);
    if (at == keys.end()) {
      keys.push_back(key);
      Group g;
      g.name = folder_name(r.dir);
      g.description = describe(r.config);
      g.handcoded = r.config.run.controller == "handcoded";
      groups.push_back(std::move(g));
      groups.back().runs.push_back(&r);
    } else {
      groups[at - keys.begin()].runs.push_back(&r);
    }
  }
  for (Group& g : groups) {
    for (const RunFolder* r : g.runs) g.trials = std::max(g.trials, static_cast<int>(r->trials.size()));
  }
  return groups;
}

std::string seed_label(const RunFolder& r) { return "seed " + std::to_string(r.config.run.seed); }

// The run whose mean score is the group's median: the paper shows "a representative run".
const RunFolder& representative(const Group& g) {
  std::vector<std::pair<double, const RunFolder*>> by_score;
  for (const RunFolder* r : g.runs)
    by_score.emplace_back(mean_of(column(*r, [](const TrialRecord& t) { return t.score; })), r);
  std::sort(by_score.begin(), by_score.end(), [](const auto& a, const auto& b) {
    return a.first < b.first || (a.first == b.first && a.second->config.run.seed < b.second->config.run.seed);
  });
  return *by_score[(by_score.size() - 1) / 2].second;
}

// ---- charts ----

struct ChartSpan {
  int last_trial;  // trials 1..last_trial
  int bin;         // trials per point
};

ChartSpan span_for(int trials, int limit) {
  const int last = limit > 0 ? std::min(trials, limit) : trials;
  return {last, std::max(1, (last + kMaxChartPoints - 1) / kMaxChartPoints)};
}

std::string per_point(const ChartSpan& s) {
  return s.bin == 1 ? "one point per trial" : "each point the mean of " + std::to_string(s.bin) + " trials";
}

// Each seed a thin line, the median across seeds and its interquartile band, over trials 1..span.last_trial.
template <class Get>
svg::Chart seed_chart(const Group& g, const ChartSpan& span, Get get, const std::string& id) {
  svg::Chart c;
  c.id = id;
  c.x_label = "trial";
  c.x_min = 1;
  c.x_max = std::max(2, span.last_trial);
  double lo = kNaN, hi = kNaN;
  for (const RunFolder* r : g.runs) {
    const Binned b = bin_means(column(*r, get),
                               std::min<int>(span.last_trial, static_cast<int>(r->trials.size())), span.bin);
    for (double y : b.y) {
      if (std::isnan(y)) continue;
      lo = std::isnan(lo) ? y : std::min(lo, y);
      hi = std::isnan(hi) ? y : std::max(hi, y);
    }
    c.lines.push_back(
        {b.x, b.y, "seed-line", kSeedColor, 0.8, g.runs.size() > 1 ? 0.6 : 1.0, "", seed_label(*r)});
  }
  c.y_min = std::isnan(lo) ? 0.0 : lo;
  c.y_max = std::isnan(hi) ? 1.0 : hi;
  c.legend.push_back(
      {g.runs.size() == 1 ? seed_label(*g.runs.front()) : "each seed (" + std::to_string(g.runs.size()) + ")",
       kSeedColor, false, "", 1.0});
  if (g.runs.size() > 1) {
    const Spread s = spread(g.runs, span.last_trial, get);
    const Binned q1 = bin_means(s.q1, span.last_trial, span.bin),
                 med = bin_means(s.median, span.last_trial, span.bin),
                 q3 = bin_means(s.q3, span.last_trial, span.bin);
    c.areas.push_back({q1.x, q1.y, q3.y, "iqr-band", kSeedColor, 0.35});
    c.lines.push_back({med.x, med.y, "median-line", kMedianColor, 2.2, 1.0, "", "median across seeds"});
    c.legend.push_back({"median across seeds", kMedianColor, false, "", 2.2});
    c.legend.push_back({"interquartile range", kSeedColor, true, "", 2.0});
  }
  return c;
}

svg::Chart score_chart(const Group& g, const ChartSpan& span, double hand_level, const std::string& id,
                       const std::string& title) {
  svg::Chart c = seed_chart(
      g, span, [](const TrialRecord& t) { return t.score; }, id);
  c.title = title;
  c.y_label = "score";
  c.y_min = 0.0;  // scores live in [0, 1]; the paper's axes show that whole range
  c.y_max = 1.0;
  if (!std::isnan(hand_level)) {
    const std::string label = "hand-coded tracker " + num(hand_level, 3) + " (paper: 0.92)";
    c.levels.push_back({hand_level, "level-line", kHandColor, label, "6 4"});
    c.legend.push_back({"hand-coded tracker", kHandColor, false, "6 4", 1.5});
  }
  if (!g.handcoded && g.runs.front()->config.learning.signal == "error-centroid" && span.last_trial >= 44) {
    c.marks.push_back({44.0, 0.87, "paper: peak 0.87 at trial 44", kPaperColor});
  }
  return c;
}

// ---- images ----

void append_png(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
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
  std::string png;
  stbi_write_png_to_func(append_png, &png, p.w, p.h, 3, p.px.data(), p.w * 3);
  return "<img class=\"px\" width=\"" + std::to_string(p.w) + "\" height=\"" + std::to_string(p.h) +
         "\" alt=\"" + escape(alt) + "\" src=\"data:image/png;base64," + base64(png) + "\">";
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

// The step-2 map: black where a cell counts toward the centroid (above `threshold`), gray for smaller
// positive error, pink where the prediction saw more than the camera; a red cross on the centroid and a blue
// dot on the map's centre.
Picture error_picture(const std::int8_t* e, int width, int height, double threshold, const RecordedStep& st) {
  Picture p(width * kImageScale, height * kImageScale);
  for (int row = 0; row < height; ++row) {
    for (int col = 0; col < width; ++col) {
      const double v = e[row * width + col] / 127.0;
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
  }
  const int cx0 = static_cast<int>(std::lround(0.5 * width * kImageScale));
  const int cy0 = static_cast<int>(std::lround(0.5 * height * kImageScale));
  for (int dy = -1; dy <= 0; ++dy) {
    for (int dx = -1; dx <= 0; ++dx) p.set(cx0 + dx, cy0 + dy, 30, 90, 220);
  }
  if (st.has(RecordedStep::kHasCentroid)) {
    const int cx = static_cast<int>(std::lround((st.centroid_col + 0.5) * kImageScale));
    const int cy = static_cast<int>(std::lround((st.centroid_row + 0.5) * kImageScale));
    const int arm = 2 * kImageScale;
    for (int k = -arm; k <= arm; ++k) {
      for (int t = -1; t <= 0; ++t) {
        p.set(cx + k, cy + t, 230, 20, 20);
        p.set(cx + t, cy + k, 230, 20, 20);
      }
    }
  }
  return p;
}

// ---- the arena (Figure 2) ----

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

// The arena from above at one recorded step (or, without a recording, at the start of a trial).
std::string arena_svg(const Config& c, const TrialRecording* tr, int at_step, const std::string& id) {
  const sim::ArenaParams& w = c.world;
  const double r = w.wall_radius_m;
  const double m = r * 1.12;
  // Where everything is at the start of a trial (sim's own layout), or at the recorded step.
  core::Rng world_stream(c.run.seed, core::Stream::kWorld);
  double heading = experiment::initial_heading_rad(c, world_stream);
  sim::ArenaState start = sim::make_arena(w, heading);
  std::vector<sim::Body> bodies = start.bodies;
  if (tr != nullptr && tr->steps > 0 && tr->bodies == static_cast<int>(bodies.size())) {
    const int k = std::clamp(at_step, 0, tr->steps - 1);
    heading = tr->step[k].heading_rad;
    for (int b = 0; b < tr->bodies; ++b) {
      const experiment::RecordedPose& p = tr->at(k, b);
      bodies[b].pos = {p.x_m, p.y_m};
      bodies[b].heading_rad = p.heading_rad;
    }
  }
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
  for (double a : {heading + half, heading - half}) {
    s += "<line class=\"fov\" x1=\"0\" y1=\"0\" x2=\"" + num(r * std::cos(a), 3) + "\" y2=\"" +
         num(-r * std::sin(a), 3) + "\" stroke=\"#333\" stroke-width=\"" + num(1.2 * sw, 4) + "\"/>\n";
  }
  s += "<path d=\"M0 0 L" + num(r * std::cos(heading + half), 3) + " " +
       num(-r * std::sin(heading + half), 3) + " A" + num(r, 3) + " " + num(r, 3) + " 0 0 1 " +
       num(r * std::cos(heading - half), 3) + " " + num(-r * std::sin(heading - half), 3) +
       " Z\" fill=\"#f4d03f\" fill-opacity=\"0.18\" stroke=\"none\"/>\n";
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
  // Every body: the leg body (the moving decoy) dark, the others in their own gray.
  for (int b = 0; b < static_cast<int>(bodies.size()); ++b) {
    const sim::Body& body = bodies[b];
    const sim::BodyParams& bp = w.bodies[start.body_params[b]];
    const bool decoy = b == leg_body;
    const int g = static_cast<int>(std::lround(std::clamp(1.0f - 0.8f * body.gray, 0.0f, 1.0f) * 255));
    const std::string fill = decoy ? "#444" : "rgb(" + std::to_string(g) + "," + std::to_string(g) + "," + std::to_string(g) + ")";
    const std::string cls = decoy ? "decoy" : bp.behaviour == sim::Behaviour::kStationary ? "stationary-decoy" : "body";
    s += "<polygon class=\"" + cls + "\" data-body=\"" + escape(bp.name) + "\" points=\"" +
         box_points(body.pos.x, body.pos.y, body.heading_rad, body.length_m, body.width_m) + "\" fill=\"" + fill +
         "\" stroke=\"#222\" stroke-width=\"" + num(sw, 4) + "\"><title>" + escape(bp.name) + "</title></polygon>\n";
  }
  s += "<polygon class=\"robot\" points=\"" + box_points(0, 0, heading, w.robot.length_m, w.robot.width_m) +
       "\" fill=\"#c0392b\" stroke=\"#000\" stroke-width=\"" + num(sw, 4) + "\"/>\n";
  s += "<line x1=\"0\" y1=\"0\" x2=\"" + num(0.3 * std::cos(heading), 3) + "\" y2=\"" +
       num(-0.3 * std::sin(heading), 3) + "\" stroke=\"#fff\" stroke-width=\"" + num(1.5 * sw, 4) + "\"/>\n";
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

// ---- recorded steps (Figures 4 and 6) ----

const char* phase_of(int trial) {
  if (trial <= 35) return "early phase";
  if (trial <= 60) return "middle phase";
  return "late phase";
}

// The leg body's (the moving decoy's) bearing at step k, recorded by the run; 0 when it has none.
double leg_bearing(const TrialRecording& tr, int k) {
  return tr.leg_body >= 0 ? tr.at(k, tr.leg_body).bearing_rad : 0.0;
}

// Four consecutive steps of one leg worth showing, as the paper's "representative camera images": of the
// windows in which the decoy is in view and a prediction existed at every step, the one with the decoy
// closest to the centre of view (the earliest of equals); failing that, the middle of the trial.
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

std::string reward_text(const RecordedStep& st) {
  if (!st.has(RecordedStep::kHasFeedback)) return "";
  const char* r = st.r > 0 ? "r = +1" : st.r < 0 ? "r = &minus;1" : "r = 0";
  return std::string(r) + ", &tau; = " + num(st.tau, 0);
}

// What the run's signal says of its map (learn::Signal::map_info): its kind and threshold.
learn::MapInfo map_info(const Config& c) {
  const std::unique_ptr<learn::Signal> signal = learn::make_signal(c.learning.signal, c.signal);
  return signal ? signal->map_info() : learn::MapInfo{};
}

double map_threshold(const Config& c) { return map_info(c).threshold; }

std::string bearing_chart(const TrialRecording& tr, int from, const std::string& id, double half_fov_deg) {
  svg::Chart c;
  c.id = id;
  c.title = "Trial " + std::to_string(tr.trial) + ": bearing of the moving decoy from the heading, per step";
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
    l.y.push_back(leg_bearing(tr, k) * 180.0 / std::numbers::pi);
  }
  c.lines.push_back(l);
  c.levels.push_back({half_fov_deg, "fov-line", "#777", "edge of view", "4 3"});
  c.levels.push_back({-half_fov_deg, "fov-line", "#777", "", "4 3"});
  c.marks.push_back({static_cast<double>(from + 1),
                     leg_bearing(tr, from) * 180.0 / std::numbers::pi, "rows shown below",
                     "#c0392b"});
  return svg::render(c);
}

// What the columns of a strip show, for its caption.
std::string strip_legend(const Config& c) {
  std::string s =
      "The four consecutive steps with the decoy in view closest to the centre of view; time runs down the "
      "rows. Camera images and predictions are drawn light, the decoy dark. ";
  if (c.run.controller == "handcoded") {
    return s + "The hand-coded tracker predicts nothing: only its camera images and motor levels are kept.";
  }
  if (map_info(c).kind == learn::MapKind::kImage) {
    s += "Experiment 1 reinforces on the visual centroid: its map is the camera image itself, black where a "
         "pixel is above 0, with the visual centroid as a red cross. ";
  } else {
    s += "In the error map black cells exceed the threshold (" + num(map_threshold(c), 2) +
         ") and count toward the error centroid (red cross); gray cells hold smaller positive error, pink "
         "cells "
         "a prediction of something not seen. ";
  }
  return s + "The blue dot is the map's centre; r compares a row's centroid with the row above's.";
}

std::string strip_html(const RunFolder& run, const TrialRecording& tr, int from, const std::string& figure,
                       const std::string& id) {
  const int w = run.recording->width, h = run.recording->height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  std::string s = "<figure class=\"strip\" id=\"" + escape(id) + "\">\n";
  s += bearing_chart(tr, from, id + "-bearing", 0.5 * run.config.camera.fov_deg);
  s += "<table class=\"strip\"><tr><th>step</th><th>camera image S<sub>t</sub></th>"
       "<th>prediction P<sub>t&minus;1</sub></th><th>" +
       std::string(map_info(run.config).kind == learn::MapKind::kImage ? "visual map (S<sub>t</sub>)"
                                                                   : "prediction error E<sub>t</sub>") +
       "</th><th>feedback</th></tr>\n";
  for (int k = from; k < std::min(tr.steps, from + kStripRows); ++k) {
    const RecordedStep& st = tr.step[k];
    const std::string where = "trial " + std::to_string(tr.trial) + " step " + std::to_string(k + 1);
    s += "<tr><td class=\"k\">" + std::to_string(k + 1) + "<br><span class=\"small\">leg " +
         std::to_string(st.leg + 1) + "</span></td>";
    s += "<td>" + img_tag(gray_picture(&tr.s[k * n], w, h), "camera image, " + where) + "</td>";
    if (st.has(RecordedStep::kHasPrediction)) {
      s += "<td>" + img_tag(gray_picture(&tr.p[k * n], w, h), "prediction, " + where) + "</td>";
      s += "<td>" +
           img_tag(error_picture(&tr.e[k * n], w, h, map_threshold(run.config), st), "error map, " + where) +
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

// ---- tables ----

std::string summary_value(const RunFolder& r, std::string_view key) {
  for (const auto& [k, v] : r.summary) {
    if (k == key) return v.size() >= 2 && v.front() == '"' ? v.substr(1, v.size() - 2) : v;
  }
  return "";
}

std::string fmt(double v, int digits = 3) { return std::isnan(v) ? "&ndash;" : num(v, digits); }

// A summary.json number to three decimals (the text as it is when it is not a number).
std::string summary_number(const RunFolder& r, std::string_view key) {
  const std::string v = summary_value(r, key);
  double x = 0.0;
  return parse_double(v, x) ? fmt(x) : escape(v);
}

std::string summary_table(const Group& g) {
  std::string s =
      "<table class=\"summary\"><tr><th>run</th><th>seed</th><th>trials</th><th>mean score</th>"
      "<th>mean score, last 10</th><th>final score</th><th>best score (trial)</th>"
      "<th>first trial MA5 &ge; 0.80</th><th>mean visible</th><th>TSS, first 10%</th><th>TSS, last "
      "10%</th></tr>\n";
  for (const RunFolder* r : g.runs) {
    const std::vector<double> tss = column(*r, [](const TrialRecord& t) { return t.tss; });
    const std::size_t tenth = std::max<std::size_t>(1, tss.size() / 10);
    const std::vector<double> first(tss.begin(), tss.begin() + std::min(tenth, tss.size()));
    const std::vector<double> last(tss.end() - std::min(tenth, tss.size()), tss.end());
    const int reached = first_moving_average_at(*r, kLearnedLevel);
    s += "<tr><td class=\"k\">" + escape(r->dir) + "</td><td>" + escape(summary_value(*r, "seed")) +
         "</td><td>" + escape(summary_value(*r, "trials")) + "</td><td>" + summary_number(*r, "mean_score") +
         "</td><td>" + summary_number(*r, "mean_score_last10") + "</td><td>" +
         summary_number(*r, "final_score") + "</td><td>" + summary_number(*r, "best_score") + " (" +
         escape(summary_value(*r, "best_trial")) + ")</td><td>" +
         (reached > 0 ? std::to_string(reached) : "never") + "</td><td>" +
         fmt(mean_of(column(*r, [](const TrialRecord& t) { return t.visible; }))) + "</td><td>" +
         fmt(mean_of(first)) + "</td><td>" + fmt(mean_of(last)) + "</td></tr>\n";
  }
  return s + "</table>\n";
}

// config.toml as a table of key, value and meaning; seeds listed for the whole experiment.
std::string config_table(const Group& g) {
  std::string seeds;
  for (const RunFolder* r : g.runs) seeds += (seeds.empty() ? "" : ", ") + std::to_string(r->config.run.seed);
  std::string s = "<table class=\"config\"><tr><th>key</th><th>value</th><th>meaning</th></tr>\n";
  std::string table;
  std::istringstream in(g.runs.front()->config_toml);
  for (std::string line; std::getline(in, line);) {
    if (line.size() > 2 && line.front() == '[' && line.back() == ']') {
      table = line.substr(1, line.size() - 2);
      continue;
    }
    const std::size_t eq = line.find(" = ");
    if (eq == std::string::npos) continue;
    const std::size_t hash = line.find("  # ", eq);
    const std::string key = table + "." + line.substr(0, eq);
    std::string value = line.substr(eq + 3, hash == std::string::npos ? std::string::npos : hash - eq - 3);
    if (key == "run.seed") value = seeds;
    s += "<tr><td class=\"k\">" + escape(key) + "</td><td class=\"k\">" + escape(value) +
         "</td><td class=\"doc\">" + (hash == std::string::npos ? "" : escape(line.substr(hash + 4))) +
         "</td></tr>\n";
  }
  return s + "</table>\n";
}

// ---- the page ----

constexpr const char* kStyle = R"(
body { font-family: Helvetica, Arial, sans-serif; color: #111; margin: 24px auto; max-width: 1120px;
       padding: 0 16px; }
h1 { font-size: 24px; margin-bottom: 4px; }
h2 { font-size: 19px; border-bottom: 2px solid #1b3a87; padding-bottom: 3px; margin-top: 36px; }
h3 { font-size: 15px; margin: 22px 0 6px; }
p, li { font-size: 13px; line-height: 1.45; max-width: 900px; }
figure { margin: 10px 0 22px; break-inside: avoid; page-break-inside: avoid; }
figcaption { font-size: 12px; color: #333; max-width: 880px; margin-top: 4px; line-height: 1.4; }
table { border-collapse: collapse; font-size: 12px; margin: 6px 0 12px; }
th, td { border: 1px solid #c8c8c8; padding: 2px 6px; text-align: right; vertical-align: middle; }
th { background: #eef1f7; }
td.k { text-align: left; font-family: Menlo, Consolas, monospace; font-size: 11px; }
td.doc { text-align: left; color: #444; font-size: 11px; }
td.fb { text-align: left; font-size: 11px; min-width: 150px; }
td.none { color: #777; font-size: 11px; text-align: center; }
table.strip td { padding: 4px 8px; }
img.px { display: block; image-rendering: pixelated; border: 1px solid #888; }
.row { display: flex; flex-wrap: wrap; gap: 18px; align-items: flex-start; }
.small { font-size: 10px; color: #555; }
.note { color: #555; font-size: 12px; }
svg { max-width: 100%; height: auto; }
@media print {
  body { margin: 0; max-width: none; }
  section.experiment { break-before: page; page-break-before: always; }
  h2, h3 { break-after: avoid; page-break-after: avoid; }
}
)";

std::string overview_html(const std::vector<Group>& groups, double hand_level) {
  std::string s =
      "<table class=\"overview\"><tr><th>experiment</th><th>what</th><th>seeds</th><th>trials</th>"
      "<th>median of mean score</th><th>median score, last 10</th><th>seeds whose MA5 reaches "
      "0.80</th></tr>\n";
  for (const Group& g : groups) {
    std::vector<double> means, last10;
    int learned = 0;
    for (const RunFolder* r : g.runs) {
      const std::vector<double> score = column(*r, [](const TrialRecord& t) { return t.score; });
      means.push_back(mean_of(score));
      last10.push_back(
          mean_of(std::vector<double>(score.end() - std::min<std::size_t>(10, score.size()), score.end())));
      learned += first_moving_average_at(*r, kLearnedLevel) > 0;
    }
    s += "<tr><td class=\"k\"><a href=\"#" + escape("exp-" + g.name) + "\">" + escape(g.name) +
         "</a></td><td class=\"doc\">" + escape(g.description) + "</td><td>" + std::to_string(g.runs.size()) +
         "</td><td>" + std::to_string(g.trials) + "</td><td>" + fmt(quantile(means, 0.5)) + "</td><td>" +
         fmt(quantile(last10, 0.5)) + "</td><td>" + std::to_string(learned) + " of " +
         std::to_string(g.runs.size()) + "</td></tr>\n";
  }
  s += "</table>\n";

  // The medians of every experiment over the first 150 trials, side by side.
  int longest = 0;
  for (const Group& g : groups) longest = std::max(longest, g.trials);
  const ChartSpan span = span_for(longest, kFigure3Trials);
  svg::Chart c;
  c.id = "overview-score";
  c.title = "Median score per trial of each experiment, trials 1-" + std::to_string(span.last_trial);
  c.x_label = "trial";
  c.y_label = "score (median across seeds)";
  c.x_min = 1;
  c.x_max = std::max(2, span.last_trial);
  c.y_min = 0;
  c.y_max = 1;
  std::size_t k = 0;
  for (const Group& g : groups) {
    if (g.handcoded) continue;
    const char* color = kGroupColors[k++ % std::size(kGroupColors)];
    const int n = std::min(span.last_trial, g.trials);
    const Spread sp = spread(g.runs, n, [](const TrialRecord& t) { return t.score; });
    const Binned med = bin_means(sp.median, n, span.bin);
    c.lines.push_back({med.x, med.y, "group-line", color, 2.0, 1.0, "", g.name});
    c.legend.push_back({g.name + " (" + std::to_string(g.runs.size()) + " seeds)", color, false, "", 2.0});
  }
  if (!std::isnan(hand_level)) {
    c.levels.push_back(
        {hand_level, "level-line", kHandColor, "hand-coded tracker " + num(hand_level, 3), "6 4"});
    c.legend.push_back({"hand-coded tracker", kHandColor, false, "6 4", 1.5});
  }
  if (!c.lines.empty()) s += "<figure>" + svg::render(c) + "</figure>\n";
  return s;
}

std::string experiment_html(const Group& g, std::size_t index, double hand_level) {
  const std::string gid = "g" + std::to_string(index + 1);
  std::string s = "<section class=\"experiment\" id=\"" + escape("exp-" + g.name) + "\">\n";
  s += "<h2>" + escape(g.name) + " &mdash; " + escape(g.description) + "</h2>\n";
  s += "<p>" + std::to_string(g.runs.size()) + (g.runs.size() == 1 ? " run" : " seeds") + ", " +
       std::to_string(g.trials) + " trials each.</p>\n";

  // Figures 3 and 5: the score.
  const ChartSpan first = span_for(g.trials, kFigure3Trials);
  s += "<h3>Figure 3: score, trials 1&ndash;" + std::to_string(first.last_trial) + "</h3>\n<figure>";
  s += svg::render(score_chart(g, first, g.handcoded ? kNaN : hand_level, "fig3-" + gid,
                               "Score per trial, trials 1-" + std::to_string(first.last_trial)));
  s += "<figcaption>Score: over the steps with the moving decoy in view, the mean of 1 &minus; min(1, |b| / "
       "60&deg;), b "
       "its bearing from the heading (0.5 is what a random heading gives). Each seed a thin line, " +
       per_point(first) + "; the dark line is the median across seeds and the band its interquartile range." +
       std::string(std::isnan(hand_level) || g.handcoded
                       ? ""
                       : " The dashed red line is the hand-coded tracker's mean score.") +
       "</figcaption></figure>\n";
  if (g.trials > kFigure3Trials) {
    const ChartSpan all = span_for(g.trials, 0);
    s += "<h3>Figure 5: score, all " + std::to_string(g.trials) + " trials</h3>\n<figure>";
    s += svg::render(score_chart(g, all, g.handcoded ? kNaN : hand_level, "fig5-" + gid,
                                 "Score per trial, all " + std::to_string(g.trials) + " trials"));
    s += "<figcaption>As Figure 3 over the whole run, " + per_point(all) + ".</figcaption></figure>\n";
  }

  // Figure 7: prediction error, with the mix of r and the temperature.
  if (!g.handcoded) {
    const ChartSpan all = span_for(g.trials, 0);
    s += "<h3>Figure 7: prediction error (TSS) per trial; the mix of r and the temperature</h3>\n<figure>";
    svg::Chart tss = seed_chart(
        g, all, [](const TrialRecord& t) { return t.tss; }, "fig7-tss-" + gid);
    tss.title = "TSS per trial (mean over steps of the sum over P of (S_t - P_(t-1))^2)";
    tss.y_label = "TSS";
    tss.y_min = std::min(0.0, tss.y_min);
    s += svg::render(tss);

    svg::Chart mix;
    mix.id = "fig7-rmix-" + gid;
    mix.title = "Mix of r per trial (fraction of steps, mean across seeds)";
    mix.x_label = "trial";
    mix.y_label = "fraction of steps";
    mix.x_min = 1;
    mix.x_max = std::max(2, all.last_trial);
    mix.height_px = 240;
    std::vector<double> pos(all.last_trial, 0.0), zero(all.last_trial, 0.0), neg(all.last_trial, 0.0);
    std::vector<int> seen(all.last_trial, 0);
    for (const RunFolder* r : g.runs) {
      for (int i = 0; i < std::min<int>(all.last_trial, static_cast<int>(r->trials.size())); ++i) {
        const TrialRecord& t = r->trials[i];
        const double steps = std::max(1, t.reward_pos + t.reward_neg + t.reward_zero);
        pos[i] += t.reward_pos / steps;
        zero[i] += t.reward_zero / steps;
        neg[i] += t.reward_neg / steps;
        ++seen[i];
      }
    }
    std::vector<double> lo(all.last_trial), mid1(all.last_trial), mid2(all.last_trial),
        hi(all.last_trial, 1.0);
    for (int i = 0; i < all.last_trial; ++i) {
      const double n = std::max(1, seen[i]);
      mid1[i] = pos[i] / n;
      mid2[i] = mid1[i] + zero[i] / n;
      hi[i] = mid2[i] + neg[i] / n;
      lo[i] = 0.0;
    }
    const Binned b_lo = bin_means(lo, all.last_trial, all.bin),
                 b_m1 = bin_means(mid1, all.last_trial, all.bin),
                 b_m2 = bin_means(mid2, all.last_trial, all.bin),
                 b_hi = bin_means(hi, all.last_trial, all.bin);
    mix.areas.push_back({b_lo.x, b_lo.y, b_m1.y, "r-pos", "#27ae60", 0.75});
    mix.areas.push_back({b_m1.x, b_m1.y, b_m2.y, "r-zero", "#bdc3c7", 0.75});
    mix.areas.push_back({b_m2.x, b_m2.y, b_hi.y, "r-neg", "#c0392b", 0.6});
    mix.legend = {{"r = +1 (reward)", "#27ae60", true, "", 2.0},
                  {"r = 0 (no learning)", "#bdc3c7", true, "", 2.0},
                  {"r = -1 (punishment)", "#c0392b", true, "", 2.0}};
    s += svg::render(mix);

    svg::Chart tau = seed_chart(
        g, all, [](const TrialRecord& t) { return t.tau_mean; }, "fig7-tau-" + gid);
    tau.title = "Mean temperature tau per trial";
    tau.y_label = "tau";
    tau.y_min = 0.0;
    tau.y_max = std::max(tau.y_max, 1.0);
    tau.height_px = 240;
    s += svg::render(tau);
    s += "<figcaption>Top: TSS, the paper's Figure 7 (" + per_point(all) +
         "). Middle: the share of steps rewarded (r = +1), punished (r = &minus;1) and skipped (r = 0). "
         "Bottom: the "
         "mean temperature at step 7 (100 when the error map has no centroid, 50 when the centroid stays put "
         "off "
         "centre).</figcaption></figure>\n";
  }

  // Figure 2 and Figures 4 and 6, from the representative run's recording.
  const RunFolder& rep = representative(g);
  const TrialRecording* shown = nullptr;
  int shown_step = 0;
  std::string strips;
  if (rep.recording) {
    for (const TrialRecording& tr : rep.recording->trials) {
      if (tr.steps == 0) continue;
      const int from = strip_start(tr);
      const std::string phase = phase_of(tr.trial);
      const std::string label =
          std::string(g.handcoded               ? ""
                      : phase == "middle phase" ? "As the paper's Figure 4: "
                      : phase == "late phase"   ? "As the paper's Figure 6: "
                                                : "") +
          "trial " + std::to_string(tr.trial) + " (" + phase + "), steps " + std::to_string(from + 1) +
          "&ndash;" + std::to_string(std::min(tr.steps, from + kStripRows)) + " of " + seed_label(rep) + ".";
      if (shown == nullptr || phase == "middle phase") {
        shown = &tr;
        shown_step = from;
      }
      strips += "<h3>Trial " + std::to_string(tr.trial) + " (" + phase + ")</h3>\n";
      strips += strip_html(rep, tr, from, label + " " + strip_legend(rep.config),
                           "strip-" + gid + "-t" + std::to_string(tr.trial));
    }
  }
  s += "<h3>Figure 2: the arena from above</h3>\n<div class=\"row\"><figure>";
  s += arena_svg(rep.config, shown, shown_step, "fig2-" + gid);
  s += "<figcaption>The wall (radius " + num(rep.config.world.wall_radius_m, 2) +
       " m), the developing robot (red) at the centre with its " + num(rep.config.camera.fov_deg, 0) +
       "&deg; field of view, the moving decoy (dark)" +
       (rep.config.world.bodies.size() > 1 ? ", the other bodies in their gray levels" : "") +
       (shown ? " and its path in trial " + std::to_string(shown->trial) + " of " + seed_label(rep) +
                    " (blue: leg 1, leftward from due north; orange: leg 2, rightward), at step " +
                    std::to_string(shown_step + 1) + "."
              : " at the start of a trial and its nominal path (no recording).") +
       "</figcaption></figure></div>\n";
  if (!strips.empty()) {
    s += "<h3>Figures 4 and 6: recorded steps</h3>\n<p class=\"note\">From " + escape(rep.dir) +
         ", the run whose mean score is the median of this experiment's.</p>\n" + strips;
  } else {
    s += "<p class=\"note\">No recorded steps: set record.trials (e.g. \"first,44,last\") to see Figures 4 "
         "and 6.</p>\n";
  }

  s += "<h3>Runs</h3>\n" + summary_table(g);
  s += "<h3>Config</h3>\n" + config_table(g);
  s += "</section>\n";
  return s;
}

}  // namespace

std::string find_run_folders(const std::vector<std::string>& args, std::vector<std::string>& dirs) {
  dirs.clear();
  std::error_code ec;
  for (const std::string& a : args) {
    const fs::path p(a);
    if (!fs::is_directory(p, ec)) return a + ": no such folder";
    if (is_run_folder(p)) {
      dirs.push_back(a);
      continue;
    }
    const auto seeds = seed_folders(p);
    std::size_t found = 0;
    for (const auto& [k, d] : seeds) {
      if (is_run_folder(d)) {
        dirs.push_back(d.string());
        ++found;
      }
    }
    if (found == 0) return a + ": not a run folder (no trials.csv, and no seed-K/ run folders in it)";
  }
  if (dirs.empty()) return "no run folders given";
  return "";
}

std::string parse_trials_csv(std::string_view text, const std::string& path, std::vector<TrialRecord>& out) {
  out.clear();
  const std::vector<std::string_view> expected = split(io::kTrialsCsvHeader, ',');
  std::size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string at = path + ":" + std::to_string(line_no) + ": ";
    const std::vector<std::string_view> fields = split(line, ',');
    if (line_no == 1) {
      if (fields.size() < expected.size() || !std::equal(expected.begin(), expected.end(), fields.begin())) {
        return at + "expected the header " + std::string(io::kTrialsCsvHeader);
      }
      continue;
    }
    if (line.empty() && pos >= text.size()) break;
    if (fields.size() < expected.size()) {
      return at + "expected " + std::to_string(expected.size()) + " fields, got " +
             std::to_string(fields.size()) + " (is the file truncated?)";
    }
    TrialRecord r;
    int* ints[] = {&r.trial, &r.steps, &r.reward_pos, &r.reward_neg, &r.reward_zero};
    double* reals[] = {&r.score, &r.bearing_score, &r.visible, &r.tss, &r.tau_mean};
    const int int_columns[] = {0, 1, 6, 7, 8};
    const int real_columns[] = {2, 3, 4, 5, 9};
    for (int k = 0; k < 5; ++k) {
      const std::string_view f = fields[int_columns[k]];
      if (!parse_int(f, *ints[k])) {
        return at + "column " + std::string(expected[int_columns[k]]) + ": expected an integer, got \"" +
               std::string(f) + "\"";
      }
    }
    for (int k = 0; k < 5; ++k) {
      const std::string_view f = fields[real_columns[k]];
      if (real_columns[k] == 5 && f.empty()) continue;  // tss is empty for a controller without predictions
      if (!parse_double(f, *reals[k])) {
        return at + "column " + std::string(expected[real_columns[k]]) + ": expected a number, got \"" +
               std::string(f) + "\"";
      }
    }
    if (r.trial != static_cast<int>(out.size()) + 1) {
      return at + "trial " + std::to_string(r.trial) + " where trial " + std::to_string(out.size() + 1) +
             " was expected";
    }
    if (r.steps < 1 || r.reward_pos < 0 || r.reward_neg < 0 || r.reward_zero < 0) {
      return at + "steps and reward counts must be non-negative (steps >= 1)";
    }
    out.push_back(r);
  }
  if (line_no == 0)
    return path + ":1: empty file (expected the header " + std::string(io::kTrialsCsvHeader) + ")";
  return "";
}

std::string parse_summary_json(std::string_view text, const std::string& path,
                               std::vector<std::pair<std::string, std::string>>& out) {
  out.clear();
  JsonReader j{text};
  auto fail = [&](const std::string& what) {
    return path + ":" + std::to_string(line_of(text, j.i)) + ": " + what;
  };
  j.ws();
  if (j.i >= text.size() || text[j.i] != '{') return fail("expected a JSON object");
  ++j.i;
  j.ws();
  if (j.i < text.size() && text[j.i] == '}') return "";
  while (true) {
    j.ws();
    std::string key;
    if (!j.string(key)) return fail("expected a quoted key");
    j.ws();
    if (j.i >= text.size() || text[j.i] != ':') return fail("expected ':' after \"" + key + "\"");
    ++j.i;
    j.ws();
    const std::size_t from = j.i;
    if (!j.value()) return fail("malformed value of \"" + key + "\"");
    out.emplace_back(key, std::string(text.substr(from, j.i - from)));
    j.ws();
    if (j.i < text.size() && text[j.i] == ',') {
      ++j.i;
      continue;
    }
    if (j.i < text.size() && text[j.i] == '}') return "";
    return fail("expected ',' or '}' (is the file truncated?)");
  }
}

std::string read_run_folder(const std::string& dir, RunFolder& out) {
  out = RunFolder{};
  out.dir = dir;
  const fs::path d(dir);
  std::error_code ec;
  for (const char* f : {"config.toml", "trials.csv", "summary.json"}) {
    if (!fs::is_regular_file(d / f, ec)) {
      return (d / f).string() +
             ": missing: not a finished run folder (`autotelic run` writes config.toml, "
             "trials.csv and, when the run is done, summary.json)";
    }
  }
  const std::string config_path = (d / "config.toml").string();
  if (!read_text(config_path, out.config_toml)) return config_path + ": cannot read";
  const experiment::ConfigResult loaded = experiment::load_config(config_path, {});
  if (!loaded.ok()) return loaded.errors.front();
  out.config = loaded.config;

  const std::string trials_path = (d / "trials.csv").string();
  std::string text;
  if (!read_text(trials_path, text)) return trials_path + ": cannot read";
  if (std::string e = parse_trials_csv(text, trials_path, out.trials); !e.empty()) return e;
  if (static_cast<int>(out.trials.size()) != out.config.run.trials) {
    return trials_path + ":" + std::to_string(out.trials.size() + 1) + ": " +
           std::to_string(out.trials.size()) +
           " trials, but config.toml says run.trials = " + std::to_string(out.config.run.trials) +
           " (is the file truncated?)";
  }
  const std::string summary_path = (d / "summary.json").string();
  if (!read_text(summary_path, text)) return summary_path + ": cannot read";
  if (std::string e = parse_summary_json(text, summary_path, out.summary); !e.empty()) return e;

  // A config.toml written before recordings existed has no [record] table and references no recording.
  std::vector<int> recorded;
  if (record_key_line(out.config_toml) > 0) {
    experiment::parse_recorded_trials(out.config.record.trials.text, out.config.run.trials, recorded);
  }
  const std::string rec_path = (d / "recording.bin").string();
  const std::string referenced = config_path + ":" + std::to_string(record_key_line(out.config_toml)) +
                                 ": record.trials names trials " + trial_list(recorded);
  if (!recorded.empty()) {
    if (!fs::is_regular_file(rec_path, ec)) return rec_path + ": missing (" + referenced + ")";
    std::string bytes, error;
    if (!read_text(rec_path, bytes)) return rec_path + ": cannot read";
    Recording rec;
    if (!io::decode_recording(bytes, rec, error)) return rec_path + ": " + error;
    std::vector<int> in_file;
    for (const TrialRecording& tr : rec.trials) {
      in_file.push_back(tr.trial);
      if (tr.trial < 1 || tr.trial > static_cast<int>(out.trials.size()) ||
          tr.steps != out.trials[tr.trial - 1].steps) {
        return rec_path + ": trial " + std::to_string(tr.trial) + " has " + std::to_string(tr.steps) +
               " recorded steps, but trials.csv:" + std::to_string(tr.trial + 1) + " gives it " +
               (tr.trial >= 1 && tr.trial <= static_cast<int>(out.trials.size())
                    ? std::to_string(out.trials[tr.trial - 1].steps)
                    : std::string("no row"));
      }
    }
    if (in_file != recorded)
      return rec_path + ": holds trials " + trial_list(in_file) + " (" + referenced + ")";
    out.recording = std::move(rec);
  }
  return "";
}

std::string report_html(const std::vector<RunFolder>& runs) {
  const std::vector<Group> groups = group_runs(runs);
  // The hand-coded tracker's level: its mean score over every hand-coded run and trial given.
  double hand_sum = 0.0;
  int hand_n = 0;
  for (const Group& g : groups) {
    if (!g.handcoded) continue;
    for (const RunFolder* r : g.runs) {
      for (const TrialRecord& t : r->trials) {
        hand_sum += t.score;
        ++hand_n;
      }
    }
  }
  const double hand_level = hand_n > 0 ? hand_sum / hand_n : kNaN;

  std::string s;
  s.reserve(1 << 20);
  s += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  s += "<title>autotelic report</title>\n<style>" + std::string(kStyle) + "</style>\n</head>\n<body>\n";
  s += "<h1>autotelic report</h1>\n";
  s += "<p class=\"note\">Meeden, Marshall &amp; Blank (2004), <i>Self-Motivated, Task-Independent "
       "Reinforcement "
       "Learning for Robots</i>, reimplemented. " +
       std::to_string(runs.size()) + " run folder" + (runs.size() == 1 ? "" : "s") + " in " +
       std::to_string(groups.size()) + " experiment" + (groups.size() == 1 ? "" : "s") +
       "; runs of one experiment share their config but for the seed. "
       "Report by autotelic " +
       escape(kVersion) + ".</p>\n";
  s += "<h2>Experiments</h2>\n" + overview_html(groups, hand_level);
  for (std::size_t i = 0; i < groups.size(); ++i) s += experiment_html(groups[i], i, hand_level);
  s += "</body>\n</html>\n";
  return s;
}

ReportStatus write_report(const std::vector<std::string>& args, const std::string& out_path) {
  std::vector<std::string> dirs;
  if (std::string e = find_run_folders(args, dirs); !e.empty()) return {e, true};
  std::vector<RunFolder> runs(dirs.size());
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    if (std::string e = read_run_folder(dirs[i], runs[i]); !e.empty()) return {e, true};
  }
  const std::string html = report_html(runs);

  const fs::path target(out_path);
  const fs::path tmp = target.string() + ".partial-" + std::to_string(getpid());
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  {
    std::ofstream out(tmp, std::ios::binary);
    out << html;
    out.close();
    if (!out) {
      fs::remove(tmp, ec);
      return {"cannot write " + tmp.string(), false};
    }
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return {"cannot move the report into " + target.string() + ": " + ec.message(), false};
  }
  return {"", false};
}

}  // namespace autotelic::view
