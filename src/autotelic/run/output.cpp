#include "autotelic/run/output.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

#include "autotelic/run/network_file.hpp"
#include "autotelic/run/recording.hpp"
#include "autotelic/run/version.hpp"

namespace autotelic::run {
namespace fs = std::filesystem;
namespace {

std::string fixed(double v, int digits = 6) {
  if (std::isnan(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) return "cannot write " + path.string();
  return "";
}

double mean_score(const std::vector<TrialRecord>& t, std::size_t from) {
  double sum = 0.0;
  for (std::size_t i = from; i < t.size(); ++i) sum += t[i].score;
  return t.size() > from ? sum / static_cast<double>(t.size() - from) : 0.0;
}

}  // namespace

std::string trials_csv(const std::vector<TrialRecord>& trials) {
  std::string out = std::string(kTrialsCsvHeader) + "\n";
  append_trials_csv_rows(trials, 0, out);
  return out;
}

void append_trials_csv_rows(const std::vector<TrialRecord>& trials, std::size_t from, std::string& out) {
  for (std::size_t i = from; i < trials.size(); ++i) {
    const TrialRecord& r = trials[i];
    out += std::to_string(r.trial) + "," + std::to_string(r.steps) + "," + fixed(r.score) + "," +
           fixed(r.bearing_score) + "," + fixed(r.visible) + "," + fixed(r.tss) + "," +
           std::to_string(r.reward_pos) + "," + std::to_string(r.reward_neg) + "," +
           std::to_string(r.reward_zero) + "," + fixed(r.tau_mean) + "\n";
  }
}

std::string summary_json(const Config& config, const std::vector<TrialRecord>& trials) {
  const std::size_t n = trials.size();
  const std::size_t last10 = n > 10 ? n - 10 : 0;
  double best = 0.0;
  int best_trial = 0;
  for (const TrialRecord& r : trials) {
    if (r.score > best) {
      best = r.score;
      best_trial = r.trial;
    }
  }
  std::string out = "{\n";
  out += "  \"version\": \"" + std::string(kVersion) + "\",\n";
  out += "  \"seed\": " + std::to_string(config.run.seed) + ",\n";
  out += "  \"controller\": \"" + config.run.controller + "\",\n";
  out += "  \"signal\": \"" + config.learning.signal + "\",\n";
  out += "  \"trials\": " + std::to_string(n) + ",\n";
  out += "  \"mean_score\": " + fixed(mean_score(trials, 0)) + ",\n";
  out += "  \"mean_score_last10\": " + fixed(mean_score(trials, last10)) + ",\n";
  out += "  \"final_score\": " + fixed(n ? trials.back().score : 0.0) + ",\n";
  out += "  \"best_score\": " + fixed(best) + ",\n";
  out += "  \"best_trial\": " + std::to_string(best_trial) + "\n";
  out += "}\n";
  return out;
}

std::string write_png(const std::string& path, const core::Image& img, int scale) {
  const int w = img.width * scale, h = img.height * scale;
  std::vector<unsigned char> px(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float v = std::clamp(img.at(x / scale, y / scale), 0.0f, 1.0f);
      px[static_cast<std::size_t>(y) * w + x] = static_cast<unsigned char>(std::lround(v * 255.0f));
    }
  }
  if (stbi_write_png(path.c_str(), w, h, 1, px.data(), w) == 0) return "cannot write " + path;
  return "";
}

std::string check_out_dir(const std::string& dir, bool force) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return "";
  if (!fs::is_directory(dir, ec)) return dir + ": exists and is not a folder";
  if (fs::is_empty(dir, ec) || force) return "";
  return dir + ": folder exists and is not empty (use --force to replace it)";
}

std::string write_run_folder(const std::string& dir, const Config& config, const RunResult& result) {
  std::error_code ec;
  const fs::path target = fs::path(dir).lexically_normal();
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  const fs::path tmp = parent / (".partial-" + target.filename().string() + "-" + std::to_string(getpid()));
  fs::remove_all(tmp, ec);
  if (!fs::create_directories(tmp, ec)) return "cannot create " + tmp.string() + ": " + ec.message();
  auto fail = [&](const std::string& msg) {
    fs::remove_all(tmp, ec);
    return msg;
  };

  std::string err = write_text(tmp / "config.toml", to_toml(config));
  if (err.empty()) err = write_text(tmp / "trials.csv", trials_csv(result.trials));
  if (err.empty()) err = write_text(tmp / "summary.json", summary_json(config, result.trials));
  if (err.empty()) err = write_text(tmp / "VERSION", std::string(kVersion) + "\n");
  if (err.empty() && result.network) err = save_network((tmp / "network.bin").string(), *result.network);
  if (err.empty() && !result.recording.trials.empty()) {
    err = write_recording_file((tmp / "recording.bin").string(), result.recording);
  }
  if (err.empty() && !result.frames.empty()) {
    fs::create_directories(tmp / "frames", ec);
    constexpr int kFrameScale = 8;  // 40 x 10 becomes 320 x 80: a person can see it
    for (std::size_t i = 0; i < result.frames.size() && err.empty(); ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "step-%06zu.png", i + 1);
      err = write_png((tmp / "frames" / name).string(), result.frames[i], kFrameScale);
    }
  }
  if (!err.empty()) return fail(err);

  fs::remove_all(target, ec);
  fs::rename(tmp, target, ec);
  if (ec) return fail("cannot move the run into " + target.string() + ": " + ec.message());
  return "";
}

}  // namespace autotelic::run
