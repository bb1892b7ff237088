#include "autotelic/view/serve_data.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <system_error>

#include "autotelic/core/vec2.hpp"
#include "autotelic/experiment/frames.hpp"
#include "autotelic/io/atomic_file.hpp"
#include "autotelic/io/run_folder.hpp"
#include "autotelic/io/session.hpp"

namespace autotelic::view {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
namespace {

bool present(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

// The trials a run of the config in `file` has (0 when it does not load).
int config_trials(const fs::path& file) {
  if (!present(file)) return 0;
  const experiment::ConfigResult c = experiment::load_config(file.string(), {});
  return c.ok() ? c.config.run.trials : 0;
}

// The seed-K folders of `dir`, by K.
std::vector<std::uint64_t> seed_folders(const fs::path& dir) {
  std::vector<std::uint64_t> seeds;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("seed-", 0) != 0 || name.size() == 5 || name.size() > 24 || !e.is_directory(ec)) continue;
    if (name.find_first_not_of("0123456789", 5) != std::string::npos) continue;
    seeds.push_back(std::stoull(name.substr(5)));
  }
  std::sort(seeds.begin(), seeds.end());
  return seeds;
}

std::vector<ServedRun> seed_runs(const std::vector<std::uint64_t>& seeds) {
  std::vector<ServedRun> runs;
  for (const std::uint64_t s : seeds)
    runs.push_back({"seed-" + std::to_string(s), "seed " + std::to_string(s), ""});
  return runs;
}

// What changes when a file does: its size and modification time.
std::string file_version(const fs::path& p) {
  std::error_code ec;
  const auto size = fs::file_size(p, ec);
  if (ec) return "";
  const auto time = fs::last_write_time(p, ec);
  return std::to_string(size) + "-" + std::to_string(time.time_since_epoch().count());
}

const char* state_name(LiveState s) {
  switch (s) {
    case LiveState::kRunning:
      return "running";
    case LiveState::kFinished:
      return "finished";
    case LiveState::kStopped:
      return "stopped";
    case LiveState::kFailed:
      return "failed";
  }
  return "running";
}

// A picture of `values`: the camera image as it is, or the banks side by side (experiment::bank_picture).
// Cells of no bank and the robot inside a ring are null; "robot" lists the latter.
Json picture(const experiment::Config& c, bool predicted_only, const std::vector<float>& values) {
  Json out;
  Json v = Json::array();
  if (c.learning.banks.banks.empty()) {
    out["w"] = c.camera.width;
    out["h"] = c.camera.height;
    for (const float x : values) v.push_back(x);
    out["v"] = std::move(v);
    out["banks"] = "camera";
    return out;
  }
  const experiment::BankPicture pic = experiment::bank_picture(c.learning.banks, predicted_only);
  Json robot = Json::array();
  for (std::size_t k = 0; k < pic.source.size(); ++k) {
    const int at = pic.source[k];
    if (at >= 0 && static_cast<std::size_t>(at) < values.size()) {
      v.push_back(values[static_cast<std::size_t>(at)]);
    } else {
      v.push_back(nullptr);
      if (at == experiment::BankPicture::kRobot) robot.push_back(k);
    }
  }
  out["w"] = pic.width;
  out["h"] = pic.height;
  out["v"] = std::move(v);
  out["robot"] = std::move(robot);
  out["banks"] = pic.names();
  const experiment::BankTile* cam = pic.find("camera");
  if (cam != nullptr) out["camera_at"] = {cam->x, cam->y};
  return out;
}

const char* map_kind_name(learn::MapKind k) {
  return k == learn::MapKind::kImage ? "image" : k == learn::MapKind::kProgress ? "progress" : "error";
}

}  // namespace

std::string open_served_folder(const std::string& dir_text, ServedFolder& out) {
  const fs::path dir(dir_text);
  std::error_code ec;
  out = ServedFolder{};
  out.dir = dir;
  if (!fs::is_directory(dir, ec)) return dir_text + ": not a folder";
  if (present(dir / io::kSweepFile)) {
    if (std::string e = io::open_sweep(dir_text, out.plan); !e.empty()) return e;
    out.kind = FolderKind::kSweep;
    out.sweep_open = true;
    out.trials = out.plan.spec.trials;
    for (const io::SweepPoint& p : out.plan.points) {
      std::string label;
      for (const std::string& o : p.overrides) label += (label.empty() ? "" : ", ") + o;
      out.point_labels.push_back(p.id + (label.empty() ? "" : ": " + label));
    }
    for (const io::SweepTask& t : out.plan.tasks) {
      const std::string& point = out.plan.points[static_cast<std::size_t>(t.point)].id;
      const std::string id =
          fs::path(io::task_dir(dir_text, out.plan, t)).lexically_relative(dir).generic_string();
      out.runs.push_back({id, point + " seed " + std::to_string(t.seed), point});
    }
    return "";
  }
  std::vector<std::uint64_t> seeds;
  if (present(dir / io::kSeedsFile)) {
    std::string range;
    if (std::string e = io::read_file((dir / io::kSeedsFile).string(), range); !e.empty()) return e;
    range.erase(std::remove(range.begin(), range.end(), '\n'), range.end());
    if (!io::parse_seed_range(range, seeds))
      return (dir / io::kSeedsFile).string() + ": malformed seed range";
  } else if (!present(dir / io::kConfigFile) && !present(dir / io::kTrialsFile)) {
    seeds = seed_folders(dir);
  }
  if (!seeds.empty()) {
    out.kind = FolderKind::kSeeds;
    out.runs = seed_runs(seeds);
    out.trials = config_trials(dir / io::kConfigFile);
    if (out.trials == 0) out.trials = config_trials(dir / out.runs.front().id / io::kConfigFile);
    return "";
  }
  if (present(dir / io::kConfigFile) || present(dir / io::kTrialsFile)) {
    out.kind = FolderKind::kRun;
    out.runs = {{".", dir.filename().string(), ""}};
    out.trials = config_trials(dir / io::kConfigFile);
    return "";
  }
  return dir_text + ": not a run, seeds or sweep folder (no " + io::kConfigFile + ", " + io::kTrialsFile +
         ", " + io::kSeedsFile + ", seed-K folders or " + io::kSweepFile + ")";
}

ServedFolder live_folder(const std::string& dir, const std::vector<std::uint64_t>& seeds, int trials) {
  ServedFolder out;
  out.dir = dir;
  out.trials = trials;
  if (seeds.empty()) {
    out.kind = FolderKind::kRun;
    out.runs = {{".", fs::path(dir).filename().string(), ""}};
  } else {
    out.kind = FolderKind::kSeeds;
    out.runs = seed_runs(seeds);
  }
  return out;
}

std::string index_json(const ServedFolder& folder, const LiveHub* hub) {
  Json j;
  j["kind"] = folder.kind == FolderKind::kSweep   ? "sweep"
              : folder.kind == FolderKind::kSeeds ? "seeds"
                                                  : "run";
  j["name"] = folder.dir.generic_string();
  j["trials"] = folder.trials;
  j["live"] = hub != nullptr;
  if (hub != nullptr) {
    j["state"] = state_name(hub->state());
    j["message"] = hub->message();
    j["fps"] = hub->max_per_s();
  }
  Json runs = Json::array();
  for (const ServedRun& r : folder.runs) {
    const fs::path run_dir = folder.dir / r.id;
    const bool finished = present(run_dir / io::kSummaryFile);
    const LiveFeed* feed = hub != nullptr ? hub->find(r.id) : nullptr;
    Json run;
    run["id"] = r.id;
    run["label"] = r.label;
    run["point"] = r.point;
    run["finished"] = finished;
    run["live"] = feed != nullptr && !finished;
    run["version"] = feed != nullptr && !finished ? "live-" + std::to_string(feed->rows_done())
                                                  : file_version(run_dir / io::kTrialsFile);
    runs.push_back(std::move(run));
  }
  j["runs"] = std::move(runs);
  if (folder.kind == FolderKind::kSweep && folder.sweep_open) {
    Json points = Json::array();
    for (std::size_t k = 0; k < folder.plan.points.size(); ++k)
      points.push_back({{"id", folder.plan.points[k].id}, {"label", folder.point_labels[k]}});
    j["points"] = std::move(points);
    const io::SweepStatus s = io::sweep_status(folder.dir.string(), folder.plan);
    j["sweep"] = {{"done", s.done},
                  {"running", s.running},
                  {"pending", s.pending},
                  {"failed", s.failed},
                  {"failures", s.failures}};
  }
  return j.dump();
}

bool run_trials_csv(const ServedFolder& folder, const LiveHub* hub, const std::string& id, std::string& out) {
  const auto known =
      std::find_if(folder.runs.begin(), folder.runs.end(), [&](const ServedRun& r) { return r.id == id; });
  if (known == folder.runs.end()) return false;
  const fs::path run_dir = folder.dir / id;
  const LiveFeed* feed = hub != nullptr ? hub->find(id) : nullptr;
  // A resumed run's feed has no rows before its first trial boundary: the file has them meanwhile.
  if (feed != nullptr && !present(run_dir / io::kSummaryFile) &&
      (feed->rows_done() > 0 || !present(run_dir / io::kTrialsFile))) {
    std::vector<experiment::TrialRecord> rows;
    feed->read_rows(rows);
    out = io::trials_csv(rows, io::trial_column_set(feed->config()));
    return true;
  }
  // The file as it is now: a run replaces it whole (io/atomic_file.hpp), so a read sees the old or the new.
  return io::read_file((run_dir / io::kTrialsFile).string(), out).empty();
}

std::string frame_json(const LiveFeed& feed) {
  const experiment::Config& c = feed.config();
  LiveFrame f;
  if (!feed.read_frame(f)) return "";
  Json j;
  j["seq"] = f.seq;
  j["trial"] = f.trial;
  j["trials"] = c.run.trials;
  j["step"] = f.step_in_trial;
  j["steps_done"] = f.steps_done;
  j["level"] = f.level;
  j["feedback"] = f.has_feedback;
  j["r"] = f.r;
  j["tau"] = f.tau;
  j["interest"] = f.interest;
  j["s"] = picture(c, false, f.s);
  j["p"] = f.has_prediction ? picture(c, true, f.prediction) : Json(nullptr);
  j["e"] = f.has_prediction ? picture(c, true, f.map) : Json(nullptr);
  j["map_kind"] = map_kind_name(f.map_kind);
  j["threshold"] = f.map_threshold;
  j["centroid"] = f.centroid_present ? Json{f.centroid_col, f.centroid_row} : Json(nullptr);
  Json arena;
  arena["radius_m"] = c.world.wall_radius_m;
  arena["fov_deg"] = c.camera.fov_deg;
  arena["robot"] = {f.robot_pos.x, f.robot_pos.y};
  arena["heading_rad"] = f.heading_rad;
  arena["mobile"] = c.world.mobile.mobile;
  Json bodies = Json::array();
  std::size_t b = 0;
  for (const sim::BodyParams& p : c.world.bodies) {
    if (!p.enabled) continue;
    if (b >= f.bodies.size()) break;
    const sim::Body& body = f.bodies[b++];
    bodies.push_back({{"name", p.name},
                      {"x", body.pos.x},
                      {"y", body.pos.y},
                      {"heading_rad", body.heading_rad},
                      {"length_m", body.length_m},
                      {"width_m", body.width_m},
                      {"gray", body.gray},
                      {"food", p.shape == sim::Shape::kFood},
                      {"present", body.present},
                      {"legs", p.carries_legs}});
  }
  arena["bodies"] = std::move(bodies);
  Json path = Json::array();
  for (int k = 0; k < f.path_len; ++k) {
    const core::Vec2 at = f.path[static_cast<std::size_t>(k)];
    path.push_back({at.x, at.y});
  }
  arena["path"] = std::move(path);
  arena["path_of"] = c.world.mobile.mobile ? "robot" : "leg body";
  j["arena"] = std::move(arena);
  j["drives"] = experiment::has_drive_measures(c) ? Json{{"energy", f.drives.energy},
                                                         {"pain", f.drives.pain},
                                                         {"restless", f.drives.restless},
                                                         {"wellbeing", f.drives.wellbeing}}
                                                  : Json(nullptr);
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace autotelic::view
