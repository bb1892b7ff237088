#pragma once
// What the browser page (view/serve.hpp) asks its server for, as text: which runs a served folder holds and
// how far each is (the index), a run's trials.csv (the live feed's rows while it runs, else the file), and a
// live frame. A served folder is a run folder, a folder of seed-K run folders (`run --seeds`) or a sweep
// folder (`sweep plan`); the page draws one line per seed, or per sweep point the median of its seeds.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "autotelic/io/sweep.hpp"
#include "autotelic/view/serve_feed.hpp"

namespace autotelic::view {

/// What a served folder is.
enum class FolderKind { kRun, kSeeds, kSweep };

/// One run of a served folder.
struct ServedRun {
  std::string id;     ///< its folder relative to the served one: ".", "seed-3", "points/p000/seed-1"
  std::string label;  ///< "seed 3", "p000 seed 1"
  std::string point;  ///< a sweep's point id ("" otherwise)
};

/// A folder the page serves, and the runs it holds.
struct ServedFolder {
  std::filesystem::path dir;  ///< as given
  FolderKind kind = FolderKind::kRun;
  std::vector<ServedRun> runs;
  int trials = 0;                         ///< trials per run (0: unknown)
  std::vector<std::string> point_labels;  ///< a sweep's, per point: its grid values
  bool sweep_open = false;                ///< `plan` holds the sweep
  io::SweepPlan plan;
};

/// Reads what `dir` holds: a sweep folder (sweep.toml), a seeds folder (seeds.txt, or seed-K folders), or a
/// run folder (config.toml or trials.csv). Returns "" or why it is none of them, naming `dir`.
std::string open_served_folder(const std::string& dir, ServedFolder& out);

/// The folder of a run about to start under `--out` (it need not exist yet): one run, or the seeds given.
ServedFolder live_folder(const std::string& dir, const std::vector<std::uint64_t>& seeds, int trials);

/// The index as JSON: the folder's kind and name, whether it is live and how the session stands, per run its
/// id, label, point, whether it is finished or live, and a version that changes when its trials.csv does;
/// a sweep's points and task counts (done, running, pending, failed).
std::string index_json(const ServedFolder& folder, const LiveHub* hub);

/// trials.csv of run `id` into `out`: while the hub has a feed for it and the run has not written
/// summary.json, the feed's rows; else the run folder's file as it is now. False for an unknown id or a
/// run with no trials.csv yet.
bool run_trials_csv(const ServedFolder& folder, const LiveHub* hub, const std::string& id, std::string& out);

/// The feed's last frame as JSON (camera, prediction and map as pictures of their banks, the arena, the
/// drives, the recent path), or "" when it has none yet.
std::string frame_json(const LiveFeed& feed);

}  // namespace autotelic::view
