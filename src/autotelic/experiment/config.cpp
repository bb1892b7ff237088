#include "autotelic/experiment/config.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <concepts>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string_view>
#include <type_traits>
#include <utility>

#include "autotelic/agent/learners.hpp"
#include "autotelic/core/check.hpp"
#include "autotelic/core/nearest.hpp"
#include "autotelic/experiment/controllers.hpp"
#include "autotelic/experiment/key_visitor.hpp"
#include "autotelic/experiment/trial_spec.hpp"
#include "autotelic/learn/signals/registry.hpp"
#include "autotelic/sim/camera.hpp"
#include "autotelic/sim/motor.hpp"

namespace autotelic::experiment {
namespace {

// The bodies the paper's keys `decoy.*` and `stationary_decoy.*` configure (sim::ArenaParams's defaults
// always hold both).
template <class C>  // Config or const Config
auto& named_body(C& c, std::string_view name) {
  for (auto& b : c.world.bodies) {
    if (b.name == name) return b;
  }
  AUTOTELIC_ASSERT(false);
  return c.world.bodies.front();
}

template <class T>
concept Numeric = std::is_arithmetic_v<T> && !std::is_same_v<T, bool>;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }    // [lo, hi]
constexpr Range open_low(double lo, double hi) { return {lo, hi, true, false}; }   // (lo, hi]
constexpr Range open_high(double lo, double hi) { return {lo, hi, false, true}; }  // [lo, hi)
constexpr Range open(double lo, double hi) { return {lo, hi, true, true}; }        // (lo, hi)

// What visit_keys calls: a numeric key must come with its range (one without does not compile), any other
// key comes without. The visitor V sees `key(name, field, doc, range)`, range nullptr for non-numeric keys.
template <class V>
struct Keys {
  V& v;
  template <Numeric T>
  void key(std::string_view name, T& field, std::string_view doc, const Range& range) {
    v.key(name, field, doc, &range);
  }
  template <class T>
  requires(!Numeric<T>) void key(std::string_view name, T& field, std::string_view doc) {
    v.key(name, field, doc, static_cast<const Range*>(nullptr));
  }
  /// `name` is another name of the key `canonical` (the paper's `decoy.*` for `body.decoy.*`): it is read and
  /// listed, never written (to_toml writes the canonical key) nor checked twice.
  template <class T>
  void alias(std::string_view name, std::string_view canonical, T& field, const Range* range) {
    if constexpr (requires { v.alias(name, canonical, field, range); })
      v.alias(name, canonical, field, range);
  }
};

// A body's key: "body.NAME.FIELD".
std::string body_key(const sim::BodyParams& b, std::string_view field) {
  return "body." + b.name + "." + std::string(field);
}

// Every key of one body (docs/how-to/worlds.md). Ranges as for the rest: generous, finite.
template <class V>
void visit_body(sim::BodyParams& b, Keys<V>& v) {
  const auto k = [&](std::string_view field) { return body_key(b, field); };
  v.key(k("enabled"), b.enabled, "this body is in the world");
  v.key(k("shape"), b.shape, "what it looks like: " + sim::shape_names());
  v.key(k("panel_width_m"), b.panel_width_m, "a panel's width, m", open_low(0, 10));
  v.key(k("radius_m"), b.food_radius_m, "food's radius, m", open_low(0, 10));
  v.key(k("gray"), b.gray,
        "its gray level in the camera image (0: it paints nothing, the camera cannot see it; the sonar can)",
        closed(0, 1));
  v.key(k("behaviour"), b.behaviour, "what it does: " + sim::behaviour_names());
  v.key(k("x_m"), b.x_m, "its start (or fixed) centre, m east of the arena centre", closed(-1000, 1000));
  v.key(k("y_m"), b.y_m, "its start (or fixed) centre, m north of the arena centre", closed(-1000, 1000));
  v.key(k("heading_deg"), b.heading_deg, "its start heading, degrees from east (a panel faces the centre)",
        closed(-360, 360));
  v.key(k("carries_legs"), b.carries_legs,
        "the trial's two legs are this body's journey, put back due north at each (one body at most)");
  v.key(k("appear_trial"), b.appear_trial, "first trial it is in the world", closed(1, 100000000));
  v.key(k("vanish_trial"), b.vanish_trial, "first trial it is gone again (0: never)", closed(0, 100000000));
  v.key(k("path_radius_m"), b.wall_follow.path_radius_m, "wall-follow: distance from the centre it keeps, m",
        open_low(0, 1000));
  v.key(k("speed_mps"), b.wall_follow.speed_mps, "wall-follow and random-walk: forward speed, m/s",
        open_low(0, 100));
  v.key(k("sensor_range_m"), b.wall_follow.sensor_range_m,
        "wall-follow and random-walk: range of its range sensors, m", open_low(0, 1000));
  v.key(k("follow_gain"), b.wall_follow.follow_gain, "wall-follow: turn per m of distance error, rad/s/m",
        closed(0, 1000));
  v.key(k("follow_damping"), b.wall_follow.follow_damping, "wall-follow: turn per m/s of distance change",
        closed(0, 1000));
  v.key(k("avoid_distance_m"), b.wall_follow.avoid_distance_m,
        "wall-follow and random-walk: something ahead closer than this: turn away, m", closed(0, 1000));
  v.key(k("clockwise"), b.clockwise, "wall-follow without the legs: go round clockwise");
  v.key(k("angular_speed_deg_s"), b.angular_speed_deg_s,
        "orbit: degrees per second about the centre, counter-clockwise positive", closed(-3600, 3600));
  v.key(k("turn_sigma_deg"), b.turn_sigma_deg, "random-walk: standard deviation of each step's turn, degrees",
        closed(0, 180));
  v.key(k("gray_lo"), b.gray_lo, "flicker: lowest gray level", open_low(0, 1));
  v.key(k("gray_hi"), b.gray_hi, "flicker: highest gray level", open_low(0, 1));
}

// Makes `table.field` another name of body `b`'s key `field`.
template <class V>
struct AliasOf {
  Keys<V>& v;
  std::string_view field;
  std::string alias;
  template <class T>
  void key(std::string_view name, T& value, std::string_view, const Range* range) {
    if (name.substr(name.rfind('.') + 1) == field) v.alias(alias, name, value, range);
  }
};

template <class V>
void visit_alias(sim::BodyParams& b, std::string_view table, std::string_view field, Keys<V>& v) {
  AliasOf<V> a{v, field, std::string(table) + "." + std::string(field)};
  Keys<AliasOf<V>> inner{a};
  visit_body(b, inner);
}

// Every key of a Config, once, with its range. The ranges are generous (well past anything the paper or a
// sensible variation of it uses) but keep every run finite: no learning rate, weight or gain that makes the
// network's floats overflow, no world too large for its doubles, no size that cannot be allocated.
template <class V>
void visit_keys(Config& c, V& visitor) {
  Keys<V> v{visitor};
  sim::BodyParams& decoy = named_body(c, "decoy");
  sim::BodyParams& stationary = named_body(c, "stationary_decoy");
  // The one key outside a table (TOML writes it before the first one).
  v.key("senses", c.senses.names,
        "the banks of S in order (P: the predicted ones): any of " + sim::sense_names() +
            ", each once ([\"camera\"]: the paper)");
  v.key("run.seed", c.run.seed,
        "the run's seed: every random stream (weights, motor sampling, world) derives from it",
        open_high(0, kInf));
  v.key("run.trials", c.run.trials, "trials to run; a trial is both legs of the decoy's journey",
        closed(1, 100000000));
  v.key("run.controller", c.run.controller, "who turns the developing robot: " + controller_names());
  v.key("run.random_heading", c.run.random_heading,
        "first heading uniform in [0, 360) degrees from the seed");
  v.key("run.initial_heading_deg", c.run.initial_heading_deg,
        "first heading when random_heading is false, degrees", closed(-360, 360));
  v.key("run.init_network", c.run.init_network,
        "a saved network.bin to start the learner from (\"\" for fresh weights)");
  v.key("run.checkpoint_every", c.run.checkpoint_every,
        "checkpoint every this many trials (0: only on SIGINT/SIGTERM)", closed(0, 100000000));
  v.key("run.frames", c.run.frames,
        "write the camera images of the first this many steps to frames/ (--frames)", closed(0, 1000000));
  v.key("run.trial_steps", c.world.trial_steps, "a world without a leg body: steps in a trial (one leg)",
        closed(1, 1000000));

  v.key("world.wall_radius_m", c.world.wall_radius_m, "radius of the circular wall, m", open_low(0, 1000));
  v.key("world.dt_s", c.world.dt_s, "length of one step, s", open_low(0, 10));
  v.key("world.max_turn_deg_s", c.world.max_turn_deg_s,
        "fastest rotation of a robot, deg/s (motor level 0 or 8)", open_low(0, 3600));
  v.key("world.robot_length_m", c.world.robot.length_m, "robot box length along its heading, m (Pioneer 2DX)",
        open_low(0, 10));
  v.key("world.robot_width_m", c.world.robot.width_m, "robot box width, m", open_low(0, 10));
  v.key("world.max_leg_steps", c.world.max_leg_steps,
        "a leg that has not reached due south ends after this many steps", closed(1, 1000000));

  // The mobile robot, food and drives (docs/how-to/drives.md).
  v.key("robot.mobile", c.world.mobile.mobile,
        "the developing robot drives too: Mout gains the 8-bit drive group, Min its level (false: fixed at "
        "the centre, the paper's)");
  v.key("robot.max_speed_mps", c.world.mobile.max_speed_mps,
        "a mobile robot's speed with every drive bit on (backward with none), m/s", open_low(0, 10));
  v.key("robot.reset_pose", c.world.mobile.reset_pose,
        "when a mobile robot goes back to the centre, facing its first heading: never, each-trial");
  v.key("food.reach_m", c.world.food.reach_m, "the robot eats food whose centre is this near its own, m",
        open_low(0, 10));
  v.key("food.respawn_steps", c.world.food.respawn_steps,
        "steps from a meal until the food is back, at a place drawn from the world stream",
        closed(1, 100000000));
  v.key("food.height_m", c.world.food.height_m, "food's height in the camera, m (a robot's is 0.6)",
        open_low(0, 100));
  v.key("drives.enabled", c.world.drives.enabled,
        "the homeostatic drives: energy, pain, restlessness and the well-being they make (false: W = 0)");
  v.key("drives.energy_start", c.world.drives.energy_start, "energy at the run's start", closed(0, 1));
  v.key("drives.energy_decay", c.world.drives.energy_decay, "energy lost every step", closed(0, 1));
  v.key("drives.food_energy", c.world.drives.food_energy, "energy gained by a meal", closed(0, 1));
  v.key("drives.pain_decay", c.world.drives.pain_decay,
        "pain jumps to 1 on a bump, then falls by this a step", closed(0, 1));
  v.key("drives.restless_rate", c.world.drives.restless_rate,
        "restlessness gained on each step the robot neither turns nor drives", closed(0, 1));
  v.key("drives.restless_decay", c.world.drives.restless_decay,
        "restlessness lost on each step the robot turns or drives", closed(0, 1));
  v.key("drives.w_energy", c.world.drives.w_energy, "well-being's weight of energy", closed(0, 100));
  v.key("drives.w_pain", c.world.drives.w_pain, "well-being's weight of pain (subtracted)", closed(0, 100));
  v.key("drives.w_restless", c.world.drives.w_restless, "well-being's weight of restlessness (subtracted)",
        closed(0, 100));
  v.key("drives.reward", c.signal.drives.reward,
        "the drives signal's interest: " + core::names_of(choices(c.signal.drives.reward)) +
            " (change: W_t - W_(t-1), what Gadanho & Hallam reinforce; level: W_t)");

  // The paper's names for the two bodies it has, kept as other names of their body.* keys.
  for (const char* f : {"path_radius_m", "speed_mps", "gray", "sensor_range_m", "follow_gain",
                        "follow_damping", "avoid_distance_m"}) {
    visit_alias(decoy, "decoy", f, v);
  }
  for (const char* f : {"enabled", "x_m", "y_m", "heading_deg", "gray"})
    visit_alias(stationary, "stationary_decoy", f, v);

  v.key("camera.fov_deg", c.camera.fov_deg, "lens angle, degrees, centred on the heading", open(0, 180));
  v.key("camera.rays", c.camera.rays, "blobfinder rays (blob-image columns); a multiple of camera.width",
        closed(1, 16384));
  v.key("camera.blob_rows", c.camera.blob_rows, "blob-image rows; a multiple of camera.height",
        closed(1, 16384));
  v.key("camera.robot_height_m", c.camera.robot_height_m, "synthetic robot height for blob rows, m",
        open_low(0, 100));
  v.key("camera.deg_per_row", c.camera.deg_per_row, "vertical angle of one blob-image row, degrees",
        open_low(0, 90));
  v.key("camera.width", c.camera.width, "gray image columns (S and P banks are width x height)",
        closed(1, 1024));
  v.key("camera.height", c.camera.height, "gray image rows", closed(1, 1024));
  v.key("camera.noise_sigma", c.camera.noise_sigma,
        "Gaussian noise added to each gray pixel, clipped to [0, 1] (0: none)", closed(0, 1));
  v.key("camera.dropout", c.camera.dropout, "probability that a gray pixel reads 0 (0: none)",
        open_high(0, 1));

  for (const sim::SenseEntry& e : sim::sense_registry()) {
    const std::string n(e.name);
    sim::SenseSettings& s = c.senses.settings(e.name);
    v.key("sense." + n + ".predict", s.predict,
          e.can_predict ? "the " + n + " bank is in P too (predicted, and read by the signals)"
                        : "the " + n + " bank is input only: must stay false");
    v.key("sense." + n + ".weight", s.weight,
          "how much the " + n + " bank's cells count in the fused signals (signal.fusion, the scalar route)",
          closed(0, 1000));
  }
  v.key("sonar.cone_deg", c.senses.sonar_ring.cone_deg, "each sonar's cone, full angle, degrees",
        open_low(0, 180));
  v.key("sonar.rays", c.senses.sonar_ring.rays, "rays spread across each sonar's cone",
        closed(1, sim::kMaxSonarRays));
  v.key("sonar.max_range_m", c.senses.sonar_ring.max_range_m,
        "a sonar reads nothing beyond this, m (a cell is 1 - range / max_range)", open_low(0, 1000));
  v.key("sonar.noise_sigma", c.senses.sonar_ring.noise_sigma,
        "Gaussian noise on each sonar's range, m, from the world stream (0: none)", closed(0, 100));

  v.key("tracker.gain", c.tracker.gain, "hand-coded tracker: motor levels per cell of centroid offset",
        open_low(0, 100));
  v.key("tracker.search_levels", c.tracker.search_levels,
        "hand-coded tracker: levels from stop when searching", closed(0, 4));

  v.key("network.hidden", c.network.hidden, "hidden units (the context bank has as many)", closed(1, 4096));
  v.key("network.init_range", c.network.init_range,
        "weights and biases start uniform in [-init_range, init_range]", closed(0, 10));
  v.key("network.momentum", c.network.momentum, "momentum of every weight update (conx's default is 0.9)",
        open_high(0, 1));
  v.key("network.flat_spot", c.network.flat_spot, "conx's sigmoid-prime offset added to a(1 - a)",
        closed(0, 1));

  ConfigKeyVisitor<V> learner_keys(visitor);                // the learners' keys (agent/learners.hpp)
  agent::visit_learner_choice(c.learning, learner_keys);  // learning.learner
  v.key("learning.signal", c.learning.signal,
        "reinforcement source: " + learn::signal_names() + " (mix: the signals of [signal.mix], weighed)");
  v.key("learning.eta_reward", c.learning.eta_reward, "step 5 learning rate on reward (r = +1)",
        closed(0, 10));
  v.key("learning.eta_punish", c.learning.eta_punish, "step 5 learning rate on punishment (r = -1)",
        closed(0, 10));
  v.key("learning.eta_predict", c.learning.eta_predict, "step 6 learning rate (prediction)", closed(0, 10));
  v.key("learning.context_on_skip", c.learning.context_on_skip,
        "C_t when r = 0 skips learning: \"keep\" C_(t-1), or \"hidden\" of the step-8 pass of t-1");
  v.key("learning.enabled", c.learning.enabled,
        "false: the learner never learns (steps 4-6 skipped), as in `autotelic eval`");
  v.key("learning.alpha_max", c.crbp.alpha_max, "CRBP steepness: alpha = alpha_max (1 - tau / 100)",
        closed(0, 1000));

  agent::visit_learner_keys(c.learning, learner_keys);  // each learner's own (ac.*)

  v.key("signal.fusion", c.signal.centroid.fusion,
        "the map route over several banks: " + core::names_of(choices(c.signal.centroid.fusion)) +
            " (camera: the paper's 2-D centroid on the camera bank; bearing: the weighted mean bearing of "
            "the cells above threshold in every predicted bank)");
  v.key("signal.error_threshold", c.signal.centroid.error_threshold,
        "a cell counts when S_t - P_(t-1) exceeds this", closed(0, 1));
  v.key("signal.stay_put_cells", c.signal.centroid.stay_put_cells,
        "centroid moved less than this: it stayed put (cells)", closed(0, 1024));
  v.key("signal.centred_cells", c.signal.centroid.centred_cells,
        "centroid within this of the centre: centred (cells)", closed(0, 1024));

  v.key("signal.progress_window", c.signal.progress.window.window,
        "progress-centroid: how far back the older stretch of a pixel's errors starts (steps)",
        closed(1, 1000));
  v.key("signal.progress_theta", c.signal.progress.window.theta,
        "progress-centroid: how many errors each stretch averages", closed(1, 1000));
  v.key("signal.progress_threshold", c.signal.progress.threshold,
        "progress-centroid: a cell counts when its progress (fall in squared error) exceeds this",
        closed(0, 1));
  v.key("signal.lp_window", c.signal.learning_progress.window.window,
        "learning-progress: how far back the older stretch of a region's errors starts (steps)",
        closed(1, 1000));
  v.key("signal.lp_theta", c.signal.learning_progress.window.theta,
        "learning-progress: how many errors each stretch averages", closed(1, 1000));
  v.key("signal.lp_regions", c.signal.learning_progress.regions,
        "learning-progress regions: " + core::names_of(choices(c.signal.learning_progress.regions)) +
            " (motor level x third of the view where S_(t-1)'s visual centroid lay, or one)");
  v.key("signal.comparison_rate", c.signal.comparison.rate,
        "scalar route: rate of the running baseline and spread of the interest", closed(0, 1));
  v.key("signal.comparison_dead_zone", c.signal.comparison.dead_zone,
        "scalar route: r = 0 while |interest - baseline| <= this x spread", closed(0, 1000));
  v.key("signal.comparison_tau_rule", c.signal.comparison.tau_rule,
        "scalar route's tau: " + core::names_of(choices(c.signal.comparison.tau_rule)) +
            " (boredom: 100 when no cell of E_t exceeds signal.error_threshold, else 0)");
  v.key("signal.comparison_tau", c.signal.comparison.tau,
        "scalar route: tau when signal.comparison_tau_rule is \"constant\"", closed(0, 100));

  v.key("signal.rnd_rate", c.signal.rnd.net.rate, "rnd: the predictor's SGD rate", closed(0, 10));
  v.key("signal.rnd_warmup_steps", c.signal.rnd.warmup_steps,
        "rnd: first steps that only gather the image statistics (r = 0)", closed(0, 100000000));
  v.key("signal.rnd_hidden", c.signal.rnd.net.hidden, "rnd: hidden units of the target and the predictor",
        closed(1, 4096));
  v.key("signal.rnd_outputs", c.signal.rnd.net.outputs, "rnd: outputs of the target and the predictor",
        closed(1, 4096));
  v.key("signal.rnd_clip", c.signal.rnd.net.clip, "rnd: the normalised image is clipped to [-clip, clip]",
        closed(0, 1000));
  // The mix's parts, one key each (signal.mix.NAME), in name order; a part is added where a file or --set
  // names one (apply), so that a default Config lists none.
  for (auto& [name, weight] : c.signal.mix.parts) {
    v.key("signal.mix." + name, weight, "mix: the weight of signal " + name + " (learning.signal = \"mix\")",
          closed(0, 1000));
  }

  v.key("record.trials", c.record.trials,
        "trials whose every step goes to recording.bin: first, mid, last, N or A-B, comma separated (\"\": "
        "none)");

  for (sim::BodyParams& b : c.world.bodies) visit_body(b, v);
}

// True when `senses` can be laid out: known names, each once (validate() names what is wrong otherwise).
bool senses_known(const sim::SensesParams& senses) {
  for (std::size_t i = 0; i < senses.names.size(); ++i) {
    if (sim::find_sense(senses.names[i]) == nullptr) return false;
    for (std::size_t j = 0; j < i; ++j) {
      if (senses.names[j] == senses.names[i]) return false;
    }
  }
  return !senses.names.empty();
}

// The banks' part of the signals' and the learner's params: P's layout, the camera's place in it, and each
// cell's bearing and weight for the bearing fusion.
void derive_banks(Config& c) {
  learn::CentroidParams& cp = c.signal.centroid;
  c.learning.banks = {};
  cp.camera_offset = 0;
  cp.cells = static_cast<int>(
      std::clamp<long long>(static_cast<long long>(c.camera.width) * c.camera.height, 0, 1 << 30));
  cp.cell_bearing_rad.clear();
  cp.cell_weight.clear();
  cp.column_rad = core::deg_to_rad(c.camera.fov_deg) / std::max(1, c.camera.width);
  if (!senses_known(c.senses) || c.camera.width < 1 || c.camera.height < 1 ||
      static_cast<long long>(c.camera.width) * c.camera.height > (1 << 20))
    return;  // a config validate() refuses
  core::BankLayout layout = sim::make_bank_layout(c.senses, c.camera);
  if (cp.fusion == learn::Fusion::kBearing) {  // the camera alone too: the 1-D rule on its columns
    cp.cell_bearing_rad.assign(static_cast<std::size_t>(layout.p_size),
                               std::numeric_limits<double>::quiet_NaN());
    cp.cell_weight.assign(static_cast<std::size_t>(layout.p_size), 0.0f);
    for (const core::Bank& b : layout.banks) {
      if (!b.predicted) continue;
      for (int i = 0; i < b.size(); ++i) {
        const auto at = static_cast<std::size_t>(b.p_offset + i);
        if (b.has_bearings()) cp.cell_bearing_rad[at] = b.cell_bearing_rad[static_cast<std::size_t>(i)];
        cp.cell_weight[at] = static_cast<float>(b.weight);
      }
    }
    learn::set_fusion_cells(cp);
  }
  if (sim::camera_alone(c.senses)) return;  // the paper's: S is P, no layout for the learner
  c.network.state = layout.s_size;
  c.network.prediction = layout.p_size;
  cp.cells = layout.p_size;
  if (const core::Bank* cam = layout.find("camera"); cam != nullptr && cam->predicted)
    cp.camera_offset = cam->p_offset;
  c.learning.banks = std::move(layout);
}

// Sizes that follow from other keys rather than being keys themselves.
void derive(Config& c) {
  // In 64 bits: the sizes are validated after this, and an absurd width x height must not overflow first.
  const long long cells = static_cast<long long>(c.camera.width) * c.camera.height;
  c.network.state = c.network.prediction = static_cast<int>(std::clamp<long long>(cells, 0, 1 << 30));
  c.network.context = c.network.hidden;
  c.network.value = agent::learner_value_units(c.learning.learner);
  // A mobile robot's second motor group (docs/how-to/drives.md): Mout 8 + 8 bits, Min the two levels.
  c.network.motor_in = c.world.mobile.mobile ? 2 : 1;
  c.network.motor_out = c.world.mobile.mobile ? 2 * sim::kMotorBits : sim::kMotorBits;
  c.signal.centroid.width = c.camera.width;
  c.signal.centroid.height = c.camera.height;
  c.signal.centroid.center_col = 0.5 * (c.camera.width - 1);
  c.signal.centroid.center_row = 0.5 * (c.camera.height - 1);
  derive_banks(c);
  c.signal.rnd.net.inputs = c.network.state;
}

std::string_view type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    default:
      return "a date or time";
  }
}

// The shortest text that reads back as `v` ("0.1", "10", "1e+300"), for values and range ends in messages.
template <class F>
std::string shortest(F v) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

std::string bound_text(double b, bool integer) {
  if (std::isinf(b)) return b < 0 ? "-inf" : "inf";
  return integer ? std::to_string(static_cast<long long>(b)) : shortest(b);
}

// "[0, 10]", "(0, 1]", "[0, inf)".
std::string range_text(const Range& r, bool integer) {
  return std::string(r.lo_open ? "(" : "[") + bound_text(r.lo, integer) + ", " + bound_text(r.hi, integer) +
         (r.hi_open ? ")" : "]");
}

std::string out_of_range(const std::string& value, const Range& r, bool integer) {
  return value + " is out of range " + range_text(r, integer);
}

// Reads a number (an integer is taken as one) as parsed, before it is narrowed to its field.
std::string read_number(const toml::node& n, double& out) {
  if (!n.is_number()) return "expected a number, got " + std::string(type_name(n));
  // toml++'s value<double>() refuses integers a double cannot hold exactly (found by config_fuzz).
  out = n.is_integer() ? static_cast<double>(n.as_integer()->get()) : n.as_floating_point()->get();
  return std::isfinite(out) ? "" : "expected a finite number";
}
std::string read_integer(const toml::node& n, std::int64_t& out) {
  if (!n.is_integer()) return "expected an integer, got " + std::string(type_name(n));
  out = n.as_integer()->get();
  return "";
}

// Assigns a TOML value to a numeric field after checking the value as written against the key's range, so
// that a float key refuses 1e300 as out of range rather than holding inf. Returns an error text or "".
template <Numeric T>
std::string assign(const toml::node& n, T& out, const Range& range) {
  if constexpr (std::is_floating_point_v<T>) {
    double d = 0.0;
    if (std::string e = read_number(n, d); !e.empty()) return e;
    if (!range.contains(d)) return out_of_range(shortest(d), range, false);
    out = static_cast<T>(d);
  } else {
    std::int64_t i = 0;
    if (std::string e = read_integer(n, i); !e.empty()) return e;
    if (!range.contains(static_cast<double>(i))) return out_of_range(std::to_string(i), range, true);
    if (!std::in_range<T>(i)) return "integer out of range";  // only for a range wider than its field
    out = static_cast<T>(i);
  }
  return "";
}
std::string assign(const toml::node& n, bool& out) {
  if (!n.is_boolean()) return "expected true or false, got " + std::string(type_name(n));
  out = n.as_boolean()->get();
  return "";
}
std::string assign(const toml::node& n, std::string& out) {
  if (!n.is_string()) return "expected a string, got " + std::string(type_name(n));
  out = n.as_string()->get();
  return "";
}
std::string assign(const toml::node& n, sim::Shape& out) {
  std::string name;
  if (std::string e = assign(n, name); !e.empty()) return e;
  if (!sim::parse_shape(name, out))
    return "unknown shape \"" + name + "\" (known: " + sim::shape_names() + ")";
  return "";
}
std::string assign(const toml::node& n, sim::Behaviour& out) {
  std::string name;
  if (std::string e = assign(n, name); !e.empty()) return e;
  if (!sim::parse_behaviour(name, out)) {
    return "unknown behaviour \"" + name + "\" (known: " + sim::behaviour_names() + ")";
  }
  return "";
}
// A choice key: an enum with its names (core/choices.hpp).
template <class E>
concept Choice = std::is_enum_v<E> && requires(E e) {
  choices(e);
};

template <Choice E>
std::string assign(const toml::node& n, E& out) {
  std::string name;
  if (std::string e = assign(n, name); !e.empty()) return e;
  if (!core::parse_named(choices(out), name, out))
    return "must be one of " + core::names_of(choices(out)) + " (got \"" + name + "\")";
  return "";
}
// A trial list: "first,44,last", 44, or ["first", 44, "last"], kept as its comma separated text.
std::string assign(const toml::node& n, TrialSpec& out) {
  auto item = [](const toml::node& v, std::string& text) {
    if (v.is_string()) {
      text = v.as_string()->get();
    } else if (v.is_integer()) {
      text = std::to_string(v.as_integer()->get());
    } else {
      return false;
    }
    return true;
  };
  std::string text;
  if (const toml::array* a = n.as_array()) {
    for (const toml::node& v : *a) {
      std::string one;
      if (!item(v, one)) return "expected trials as strings or integers, got " + std::string(type_name(v));
      text += (text.empty() ? "" : ",") + one;
    }
  } else if (!item(n, text)) {
    return "expected a string such as \"first,44,last\", an integer or an array, got " +
           std::string(type_name(n));
  }
  out.text = std::move(text);
  return "";
}

// A list of names (`senses`): ["camera", "sonar"], or the same comma separated in one string (for --set).
std::string assign(const toml::node& n, std::vector<std::string>& out) {
  std::vector<std::string> names;
  if (const toml::array* a = n.as_array()) {
    for (const toml::node& v : *a) {
      if (!v.is_string())
        return "expected a list of names (strings), got " + std::string(type_name(v)) + " in it";
      names.push_back(v.as_string()->get());
    }
  } else if (n.is_string()) {
    std::string text = n.as_string()->get();
    if (text.size() >= 2 && text.front() == '[' && text.back() == ']') text = text.substr(1, text.size() - 2);
    for (std::size_t at = 0; at <= text.size();) {
      const std::size_t comma = std::min(text.find(',', at), text.size());
      std::string one = text.substr(at, comma - at);
      const auto first = one.find_first_not_of(" \"'"), last = one.find_last_not_of(" \"'");
      one = first == std::string::npos ? "" : one.substr(first, last - first + 1);
      if (!one.empty()) names.push_back(one);
      at = comma + 1;
    }
  } else {
    return "expected a list of names such as [\"camera\", \"sonar\"], got " + std::string(type_name(n));
  }
  out = std::move(names);
  return "";
}

// Finds the key `target` and assigns `node` to it.
struct Setter {
  std::string_view target;
  const toml::node* node;
  bool found = false;
  std::string error;
  std::string canonical;  ///< the key found (an alias names the key it stands for)
  template <class T>
  void key(std::string_view name, T& field, std::string_view, const Range* range) {
    if (name != target) return;
    found = true;
    canonical = std::string(name);
    if constexpr (Numeric<T>) {
      error = assign(*node, field, *range);
    } else {
      error = assign(*node, field);
    }
  }
  template <class T>
  void alias(std::string_view name, std::string_view of, T& field, const Range* range) {
    if (name != target) return;
    key(name, field, "", range);
    canonical = std::string(of);
  }
};

// A value as TOML: numbers keep a decimal point ("2.0"), so that they read back as numbers.
template <std::floating_point F>
std::string format_value(F v) {
  std::string s = shortest(v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}
std::string format_value(int v) { return std::to_string(v); }
std::string format_value(std::uint64_t v) { return std::to_string(v); }
std::string format_value(bool v) { return v ? "true" : "false"; }
std::string format_value(const std::string& v) {
  std::string s = "\"";
  for (char ch : v) {
    if (ch == '"' || ch == '\\') s += '\\';
    s += ch;
  }
  return s + "\"";
}
std::string format_value(const TrialSpec& v) { return format_value(v.text); }
std::string format_value(const std::vector<std::string>& v) {
  std::string s = "[";
  for (const std::string& one : v) s += (s.size() > 1 ? ", " : "") + format_value(one);
  return s + "]";
}
std::string format_value(sim::Shape v) { return format_value(std::string(sim::shape_name(v))); }
std::string format_value(sim::Behaviour v) { return format_value(std::string(sim::behaviour_name(v))); }
template <Choice E>
std::string format_value(E v) {
  return format_value(std::string(core::name_of(choices(v), v)));
}

std::string_view type_label(double) { return "number"; }
std::string_view type_label(float) { return "number"; }
std::string_view type_label(int) { return "integer"; }
std::string_view type_label(std::uint64_t) { return "integer"; }
std::string_view type_label(bool) { return "boolean"; }
std::string_view type_label(const std::string&) { return "string"; }
std::string_view type_label(const TrialSpec&) { return "trials"; }
std::string_view type_label(const std::vector<std::string>&) { return "list"; }
std::string_view type_label(sim::Shape) { return "string"; }
std::string_view type_label(sim::Behaviour) { return "string"; }
template <Choice E>
std::string_view type_label(E) {
  return "string";
}

struct TomlWriter {
  std::ostringstream out;
  std::string table;
  bool comments = true;
  template <class T>
  void key(std::string_view name, T& field, std::string_view doc, const Range*) {
    auto dot = name.find('.');
    std::string_view t = name.substr(0, dot);
    if (dot == std::string_view::npos) {  // a key outside every table: visited first, written first
      out << name << " = " << format_value(field);
      if (comments) out << "  # " << doc;
      out << "\n";
      return;
    }
    if (t == "body") {
      // Bodies as an array of tables, each opened by its name: body.NAME.FIELD.
      const auto second = name.find('.', dot + 1);
      const std::string_view body = name.substr(dot + 1, second - dot - 1);
      if ("body." + std::string(body) != table) {
        table = "body." + std::string(body);
        out << "\n[[body]]\nname = " << format_value(std::string(body)) << "\n";
      }
      dot = second;
    } else if (t != table) {
      out << (table.empty() ? "" : "\n") << "[" << t << "]\n";
      table = std::string(t);
    }
    out << name.substr(dot + 1) << " = " << format_value(field);
    if (comments) out << "  # " << doc;
    out << "\n";
  }
};

struct KeyLister {
  std::vector<KeyInfo> keys;
  template <class T>
  void key(std::string_view name, T& field, std::string_view doc, const Range* range) {
    KeyInfo k{std::string(name), std::string(type_label(field)), format_value(field), std::string(doc), {}};
    if (range) k.range = *range;
    keys.push_back(std::move(k));
  }
  template <class T>
  void alias(std::string_view name, std::string_view of, T& field, const Range* range) {
    key(name, field, "the paper's name for " + std::string(of), range);
  }
};

using Problems = std::vector<std::pair<std::string, std::string>>;  // key, message

// Every key's range against the value a Config holds: load_config has checked each value as written, but
// validate() may be given a Config built in code, and a value can narrow (1e-50 is 0 as a float).
struct RangeChecker {
  Problems& problems;
  template <class T>
  void key(std::string_view name, T& field, std::string_view, const Range* range) {
    if constexpr (Numeric<T>) {
      if (!range->contains(static_cast<double>(field))) {
        const std::string value = std::is_floating_point_v<T> ? shortest(field) : std::to_string(field);
        problems.emplace_back(std::string(name), out_of_range(value, *range, std::is_integral_v<T>));
      }
    }
  }
};

// The name of every key of a Config, its bodies' and aliases included: what a mistyped key is matched to.
struct NameLister {
  std::vector<std::string> names;
  template <class T>
  void key(std::string_view name, T&, std::string_view, const Range*) {
    names.emplace_back(name);
  }
  template <class T>
  void alias(std::string_view name, std::string_view, T&, const Range*) {
    names.emplace_back(name);
  }
};

// "; did you mean 'K'?" naming the key of `c` nearest `key`, or "" when none is close.
std::string did_you_mean(Config& c, const std::string& key) {
  NameLister names;
  visit_keys(c, names);
  const std::string near = core::nearest(key, names.names);
  return near.empty() ? "" : "; did you mean '" + near + "'?";
}

bool is_table_name(std::string_view t) {
  for (const KeyInfo& k : list_keys()) {
    if (std::string_view(k.name).substr(0, k.name.find('.')) == t) return true;
  }
  return false;
}

// A key's origin for messages: "file:line" or "--set key=value".
using Origins = std::map<std::string, std::string>;

// The mix's keys: signal.mix.NAME, one per part.
constexpr std::string_view kMixPrefix = "signal.mix.";

// Applies one value; records its origin or an error.
void apply(Config& c, const std::string& key, const toml::node& node, const std::string& where,
           Origins& origins, std::vector<std::string>& errors) {
  Setter s{key, &node, false, {}, {}};
  visit_keys(c, s);
  if (!s.found && key.rfind(kMixPrefix, 0) == 0) {  // a new part of the mix (check() refuses a bad name)
    c.signal.mix.parts.emplace(key.substr(kMixPrefix.size()), 0.0);
    visit_keys(c, s);
  }
  if (!s.found && key.rfind("body.", 0) == 0) {
    const std::string name = key.substr(5, key.find('.', 5) - 5);
    std::string names;
    for (const sim::BodyParams& b : c.world.bodies) names += (names.empty() ? "" : ", ") + b.name;
    const bool known = std::any_of(c.world.bodies.begin(), c.world.bodies.end(),
                                   [&](const sim::BodyParams& b) { return b.name == name; });
    errors.push_back(where + ": unknown key '" + key + "' (" +
                     (known ? "`autotelic keys` lists a body's keys"
                            : "no body is named \"" + name + "\"; the bodies: " + names) +
                     ")" + did_you_mean(c, key));
  } else if (!s.found) {
    errors.push_back(where + ": unknown key '" + key + "' (`autotelic keys` lists them all)" +
                     did_you_mean(c, key));
  } else if (!s.error.empty()) {
    errors.push_back(where + ": " + key + ": " + s.error);
  } else {
    origins[key] = where;
    origins[s.canonical] = where;  // checks name the body.* key an alias stands for
  }
}

// A body's name is part of its keys and of trials.csv's column names: letters, digits, '_' and '-'.
bool good_body_name(std::string_view name) {
  return !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
  });
}

// [[body]] tables: each names a body (one of the defaults, or a new one) and sets its keys.
void apply_bodies(Config& c, const toml::node& node, const std::string& path, Origins& origins,
                  std::vector<std::string>& errors) {
  const std::string at = path + ":" + std::to_string(node.source().begin.line);
  const toml::array* bodies = node.as_array();
  if (bodies == nullptr || !bodies->is_array_of_tables()) {
    errors.push_back(at + ": body: expected [[body]] tables, each with a name");
    return;
  }
  std::vector<std::string> seen;
  for (const toml::node& entry : *bodies) {
    const toml::table& t = *entry.as_table();
    const std::string where = path + ":" + std::to_string(entry.source().begin.line);
    const toml::node* name_node = t.get("name");
    if (name_node == nullptr || !name_node->is_string()) {
      errors.push_back(where + ": body.name: every [[body]] needs a name (a string)");
      continue;
    }
    const std::string name = name_node->as_string()->get();
    if (!good_body_name(name)) {
      errors.push_back(where + ": body.name: \"" + name +
                       "\" is not a body name (letters, digits, '_' and '-', at most 64)");
      continue;
    }
    if (std::find(seen.begin(), seen.end(), name) != seen.end()) {
      errors.push_back(where + ": body." + name + ": a second [[body]] of the same name");
      continue;
    }
    seen.push_back(name);
    const bool exists = std::any_of(c.world.bodies.begin(), c.world.bodies.end(),
                                    [&](const sim::BodyParams& b) { return b.name == name; });
    if (!exists) {
      sim::BodyParams b;
      b.name = name;
      c.world.bodies.push_back(b);
    }
    for (const auto& [leaf, value] : t) {
      if (leaf.str() == "name") continue;
      apply(c, "body." + name + "." + std::string(leaf.str()), value,
            path + ":" + std::to_string(value.source().begin.line), origins, errors);
    }
  }
}

// The keys of table `prefix`; a table inside it ([sense.sonar], or sense.sonar.weight written dotted) adds
// its name to the key.
void apply_leaves(Config& c, const std::string& prefix, const toml::table& table, const std::string& path,
                  Origins& origins, std::vector<std::string>& errors) {
  for (const auto& [leaf, value] : table) {
    const std::string key = prefix + "." + std::string(leaf.str());
    const toml::table* inner = value.as_table();
    if (inner != nullptr && (prefix == "sense" || key == "signal.mix")) {
      apply_leaves(c, key, *inner, path, origins, errors);
      continue;
    }
    apply(c, key, value, path + ":" + std::to_string(value.source().begin.line), origins, errors);
  }
}

void apply_table(Config& c, const toml::table& root, const std::string& path, Origins& origins,
                 std::vector<std::string>& errors) {
  for (const auto& [k, node] : root) {
    const std::string table(k.str());
    const std::string at = path + ":" + std::to_string(node.source().begin.line);
    if (table == "body") {
      apply_bodies(c, node, path, origins, errors);
      continue;
    }
    if (!node.is_table()) {
      if (table == "senses") {  // the one key outside a table
        apply(c, table, node, at, origins, errors);
        continue;
      }
      errors.push_back(at + ": unknown key '" + table + "' (keys live in tables such as [run] or [world])");
      continue;
    }
    if (!is_table_name(table)) {
      std::vector<std::string> tables;
      for (const KeyInfo& key : list_keys()) {
        const std::string t = key.name.substr(0, key.name.find('.'));
        if (key.name.find('.') != std::string::npos &&
            std::find(tables.begin(), tables.end(), t) == tables.end())
          tables.push_back(t);
      }
      const std::string near = core::nearest(table, tables);
      errors.push_back(at + ": unknown table [" + table + "] (`autotelic keys` lists them all)" +
                       (near.empty() ? "" : "; did you mean [" + near + "]?"));
      continue;
    }
    apply_leaves(c, table, *node.as_table(), path, origins, errors);
  }
}

void apply_overrides(Config& c, const std::vector<std::string>& overrides, Origins& origins,
                     std::vector<std::string>& errors) {
  for (const auto& o : overrides) {
    const std::string where = "--set " + o;
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) {
      errors.push_back(where + ": expected key=value");
      continue;
    }
    const std::string key = o.substr(0, eq);
    const std::string text = o.substr(eq + 1);
    // The value is read as a TOML value; what does not parse as one is taken as a bare string.
    toml::table parsed;
    try {
      parsed = toml::parse("v = " + text);
    } catch (const toml::parse_error&) {
      parsed.clear();
    }
    if (parsed.size() == 1 && parsed.get("v")) {
      apply(c, key, *parsed.get("v"), where, origins, errors);
    } else {
      const toml::value<std::string> raw(text);
      apply(c, key, raw, where, origins, errors);
    }
  }
}

// The declared ranges, then what no single key's range can say: how keys fit together, names from a list.
// The mobile robot and food (docs/how-to/drives.md): the robot fits inside the wall, and eaten food can come
// back (respawn needs a place out of the robot's reach inside the arena).
void check_mobile(const Config& c, Problems& p) {
  const sim::ArenaParams& w = c.world;
  const double robot_r = 0.5 * std::hypot(w.robot.length_m, w.robot.width_m);
  if (w.mobile.mobile && !(w.wall_radius_m > robot_r + 0.02)) {
    p.emplace_back("world.wall_radius_m", "a mobile robot (half-diagonal " + format_value(robot_r) +
                                              " m) must fit inside the wall with room to move (got " +
                                              format_value(w.wall_radius_m) + " m)");
  }
  for (const sim::BodyParams& b : w.bodies) {
    if (!b.enabled || b.shape != sim::Shape::kFood) continue;
    const double r = std::sqrt(2.0) * b.food_radius_m;  // its square's half-diagonal
    const double room = 2.0 * (w.wall_radius_m - r - 0.02);
    if (!(w.food.reach_m + r < room)) {
      p.emplace_back("food.reach_m", format_value(w.food.reach_m) + " m leaves body " + b.name +
                                         " no place out of the robot's reach to come back to in a wall of " +
                                         format_value(w.wall_radius_m) +
                                         " m (reach + its radius must be below " + format_value(room) +
                                         " m)");
    }
  }
}

// The bodies one by one, then together (docs/how-to/worlds.md): each fits in the arena where it starts, its
// trials and gray levels make sense, at most one carries the legs, and there are few enough for the camera.
void check_bodies(const Config& c, Problems& p) {
  const sim::ArenaParams& w = c.world;
  const double robot_r = 0.5 * std::hypot(w.robot.length_m, w.robot.width_m);
  int legs = 0, enabled = 0;
  std::vector<std::string> names;
  for (const sim::BodyParams& b : w.bodies) {
    const auto key = [&](std::string_view f) { return body_key(b, f); };
    if (!good_body_name(b.name)) p.emplace_back("body." + b.name, "\"" + b.name + "\" is not a body name");
    if (std::find(names.begin(), names.end(), b.name) != names.end()) {
      p.emplace_back("body." + b.name, "two bodies are named \"" + b.name + "\"");
    }
    names.push_back(b.name);
    if (!b.enabled) continue;
    ++enabled;
    const sim::Body box = sim::body_box(w, b, {b.x_m, b.y_m}, 0.0);
    const double r = 0.5 * std::hypot(box.length_m, box.width_m);
    if (b.behaviour == sim::Behaviour::kWallFollow) {
      const double path = b.wall_follow.path_radius_m;
      if (!(path + r < w.wall_radius_m && path > robot_r + r)) {
        p.emplace_back(key("path_radius_m"),
                       "body " + b.name +
                           " must fit between the developing robot and the wall: path radius in (" +
                           format_value(robot_r + r) + ", " + format_value(w.wall_radius_m - r) +
                           ") m (got " + format_value(path) + ")");
      }
    }
    if (!b.carries_legs) {
      // Its box where it starts: every corner inside the wall, its centre clear of the developing robot.
      const sim::Body start = sim::start_pose(w, b);
      double far = 0.0;
      for (double sx : {-0.5, 0.5}) {
        for (double sy : {-0.5, 0.5}) {
          const core::Vec2 corner =
              start.pos + (sx * start.length_m) * core::unit(start.heading_rad) +
              (sy * start.width_m) * core::unit(start.heading_rad + 0.5 * 3.14159265358979);
          far = std::max(far, core::norm(corner));
        }
      }
      const double d = std::hypot(b.x_m, b.y_m);
      if (!(far < w.wall_radius_m && d > robot_r + r)) {
        p.emplace_back(key("x_m"), "body " + b.name + " at (" + format_value(b.x_m) + ", " +
                                       format_value(b.y_m) +
                                       ") m must lie inside the wall and clear of the developing robot");
      }
    }
    if (b.shape == sim::Shape::kFood && b.behaviour != sim::Behaviour::kStationary) {
      p.emplace_back(key("behaviour"), "food stays where it is until eaten: body " + b.name + " is " +
                                           std::string(sim::behaviour_name(b.behaviour)) +
                                           ", not stationary");
    }
    if (b.shape == sim::Shape::kFood && b.carries_legs) {
      p.emplace_back(key("carries_legs"), "food cannot carry the legs (body " + b.name + ")");
    }
    if (b.carries_legs && w.mobile.mobile) {
      p.emplace_back("robot.mobile", "a mobile robot's world has no legs (they put body " + b.name +
                                         " back due north, where the robot may be): set body." + b.name +
                                         ".carries_legs = false, and trials are run.trial_steps long");
    }
    if (b.carries_legs) {
      ++legs;
      if (b.behaviour != sim::Behaviour::kWallFollow) {
        p.emplace_back(key("carries_legs"), "the legs are a wall follower's journey: body " + b.name +
                                                " is " + std::string(sim::behaviour_name(b.behaviour)));
      }
      if (legs == 2) p.emplace_back(key("carries_legs"), "two bodies carry the legs; at most one may");
    }
    if (b.vanish_trial != 0 && b.appear_trial >= b.vanish_trial) {
      p.emplace_back(key("appear_trial"),
                     "body " + b.name + " appears at trial " + std::to_string(b.appear_trial) +
                         ", not before it vanishes at trial " + std::to_string(b.vanish_trial));
    }
    if (b.gray_lo > b.gray_hi) {
      p.emplace_back(key("gray_lo"), "body " + b.name + ": gray_lo " + format_value(b.gray_lo) +
                                         " is above gray_hi " + format_value(b.gray_hi));
    }
  }
  if (enabled > sim::kMaxBodies) {
    p.emplace_back("body", std::to_string(enabled) + " bodies; the camera takes at most " +
                               std::to_string(sim::kMaxBodies));
  }
  check_mobile(c, p);
}

void check_senses(const Config& c, Problems& p);

// The mix (docs/how-to/drives.md): its parts known signals other than itself, at most kMaxMixParts, and for
// learning.signal = "mix" at least one part of weight above 0. The weights' range is each key's.
void check_mix(const Config& c, Problems& p) {
  const auto& parts = c.signal.mix.parts;
  for (const auto& [name, weight] : parts) {
    const std::string key = std::string(kMixPrefix) + name;
    if (name == "mix") {
      p.emplace_back(key, "a mix cannot be a part of itself");
    } else if (learn::find_signal(name) == nullptr) {
      p.emplace_back(key, "unknown signal \"" + name + "\" (known: " + learn::signal_names() + ")");
    }
  }
  if (parts.size() > static_cast<std::size_t>(learn::kMaxMixParts)) {
    p.emplace_back("signal.mix", "has " + std::to_string(parts.size()) + " parts; at most " +
                                     std::to_string(learn::kMaxMixParts));
  }
  if (c.learning.signal != "mix") return;
  if (parts.empty()) {
    p.emplace_back(
        "learning.signal",
        "\"mix\" needs a [signal.mix] table of signal names to weights (signal.mix.NAME = weight)");
  } else if (std::all_of(parts.begin(), parts.end(), [](const auto& part) { return part.second == 0.0; })) {
    p.emplace_back("signal.mix", "every weight is 0: the mix would never reinforce");
  }
}

Problems check(const Config& c) {
  Problems p;
  Config copy = c;  // visit_keys hands out mutable fields; the checker only reads them
  RangeChecker ranges{p};
  visit_keys(copy, ranges);
  auto need = [&](bool ok, const char* key, const std::string& msg) {
    if (!ok) p.emplace_back(key, msg);
  };
  // A key that names one of the choices in `choices` ("a, b, c").
  auto need_one_of = [&](const char* key, const std::string& value, std::string_view choices) {
    bool found = false;
    for (std::size_t at = 0; at <= choices.size() && !found;) {
      const std::size_t comma = std::min(choices.find(", ", at), choices.size());
      found = choices.substr(at, comma - at) == value;
      at = comma + 2;
    }
    need(found, key, "must be one of " + std::string(choices) + " (got \"" + value + "\")");
  };
  need(c.run.init_network.empty() || controller_learns(c.run.controller), "run.init_network",
       "only a learning controller has a network (run.controller is \"" + c.run.controller + "\")");
  need_one_of("run.controller", c.run.controller, controller_names());
  check_bodies(c, p);
  const auto& cam = c.camera;
  // The ranges keep width and height >= 1; a Config built in code may not, and % must not divide by 0.
  need(cam.width >= 1 && cam.rays % cam.width == 0, "camera.rays",
       "must be a multiple of camera.width (" + std::to_string(cam.width) + ") (got " +
           std::to_string(cam.rays) + ")");
  need(cam.height >= 1 && cam.blob_rows % cam.height == 0, "camera.blob_rows",
       "must be a multiple of camera.height (" + std::to_string(cam.height) + ") (got " +
           std::to_string(cam.blob_rows) + ")");
  need(learn::find_signal(c.learning.signal) != nullptr, "learning.signal",
       "unknown signal \"" + c.learning.signal + "\" (known: " + learn::signal_names() + ")");
  check_mix(c, p);
  check_senses(c, p);
  std::vector<int> recorded;
  const std::string record_error = parse_recorded_trials(c.record.trials.text, c.run.trials, recorded);
  need(record_error.empty() || c.run.trials < 1, "record.trials", record_error);
  return p;
}

// The senses (docs/how-to/senses.md): known, each once, input-only ones unpredicted, something to predict, a
// fusion the predicted banks can give, and a signal that can read them.
void check_senses(const Config& c, Problems& p) {
  const sim::SensesParams& s = c.senses;
  if (s.names.empty()) p.emplace_back("senses", "lists no sense (the paper's is [\"camera\"])");
  for (std::size_t i = 0; i < s.names.size(); ++i) {
    if (sim::find_sense(s.names[i]) == nullptr) {
      p.emplace_back("senses", "unknown sense \"" + s.names[i] + "\" (known: " + sim::sense_names() + ")");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (s.names[j] == s.names[i]) p.emplace_back("senses", "\"" + s.names[i] + "\" is listed twice");
    }
  }
  for (const sim::SenseEntry& e : sim::sense_registry()) {
    if (!e.can_predict && s.settings(e.name).predict) {
      p.emplace_back("sense." + std::string(e.name) + ".predict",
                     std::string(e.name) + " is input only: it cannot be predicted");
    }
  }
  if (!senses_known(s)) return;
  const core::BankLayout layout = sim::make_bank_layout(s, c.camera);
  const auto listed = [&]() { return "senses = " + format_value(s.names); };
  if (layout.p_size == 0) {
    p.emplace_back("senses",
                   listed() + " predicts nothing: list camera or sonar with sense.NAME.predict = true");
  }
  const core::Bank* cam = layout.find("camera");
  if (c.signal.centroid.fusion == learn::Fusion::kCamera && (cam == nullptr || !cam->predicted)) {
    p.emplace_back("signal.fusion", "\"camera\" takes the centroid on the camera bank, which " + listed() +
                                        " does not predict (use \"bearing\")");
  }
  const bool bearings = std::any_of(layout.banks.begin(), layout.banks.end(),
                                    [](const core::Bank& b) { return b.predicted && b.has_bearings(); });
  if (c.signal.centroid.fusion == learn::Fusion::kBearing && !bearings) {
    p.emplace_back("signal.fusion",
                   "\"bearing\" needs a predicted bank whose cells have bearings (camera or "
                   "sonar); " +
                       listed() + " has none");
  }
  if (c.signal.centroid.fusion == learn::Fusion::kBearing && bearings &&
      std::none_of(layout.banks.begin(), layout.banks.end(),
                   [](const core::Bank& b) { return b.predicted && b.has_bearings() && b.weight > 0.0; })) {
    p.emplace_back("signal.fusion",
                   "\"bearing\" weighs every predicted bank's cells by sense.NAME.weight, and "
                   "every weight of " +
                       listed() + " is 0: no centroid could ever form");
  }
  const core::Bank* sonar = layout.find("sonar");
  // The signal, or each part of a mix (named by its own key).
  const auto check_signal = [&](const std::string& name, const std::string& key) {
    if (name == "visual-centroid" && c.signal.centroid.fusion == learn::Fusion::kBearing &&
        sonar != nullptr && sonar->predicted) {
      p.emplace_back(key,
                     "\"visual-centroid\" counts every cell above 0, and every sonar reads the "
                     "wall: fused by bearing, the ring would always outweigh the camera (use "
                     "signal.fusion = \"camera\")");
    }
    const learn::SignalEntry* signal = learn::find_signal(name);
    if (signal != nullptr && signal->camera_only && !sim::camera_alone(s)) {
      p.emplace_back(key, "\"" + name + "\" reads the camera image alone, not " + listed() +
                              " (use senses = [\"camera\"] or another signal)");
    }
  };
  if (c.learning.signal != "mix") {
    check_signal(c.learning.signal, "learning.signal");
  } else {
    for (const auto& part : c.signal.mix.parts)
      check_signal(part.first, std::string(kMixPrefix) + part.first);
  }
}

ConfigResult finish(Config c, const Origins& origins, std::vector<std::string> errors) {
  derive(c);
  if (errors.empty()) {
    for (const auto& [key, msg] : check(c)) {
      const auto it = origins.find(key);
      errors.push_back((it != origins.end() ? it->second + ": " : std::string()) + key + ": " + msg);
    }
  }
  ConfigResult result{std::move(c), std::move(errors), {}};
  if (result.ok()) result.warnings = config_warnings(result.config);
  return result;
}

}  // namespace

bool Range::contains(double v) const { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }

std::vector<KeyInfo> list_keys() {
  Config c;
  KeyLister l;
  visit_keys(c, l);
  return std::move(l.keys);
}

std::vector<std::pair<std::string, std::string>> key_values(const Config& config) {
  Config c = config;  // visit_keys hands out mutable fields; the lister only reads them
  KeyLister l;
  visit_keys(c, l);
  std::vector<std::pair<std::string, std::string>> out;
  out.reserve(l.keys.size());
  for (KeyInfo& k : l.keys) {
    if (k.doc.rfind("the paper's name for ", 0) == 0) continue;  // an alias repeats its body's key
    out.emplace_back(std::move(k.name), std::move(k.default_value));
  }
  return out;
}

ConfigResult load_config(const std::string& path, const std::vector<std::string>& overrides) {
  // std::ifstream opens a directory without complaint and reads nothing from it, which would run the
  // defaults; so anything but a regular file (after symlinks) is refused by name first.
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  auto refuse = [&](const std::string& why) { return ConfigResult{Config{}, {path + ": " + why}, {}}; };
  if (st.type() == fs::file_type::not_found) return refuse("no such config file");
  if (ec) return refuse("cannot read the config: " + ec.message());
  if (fs::is_directory(st)) return refuse("is a directory, not a TOML config file");
  if (!fs::is_regular_file(st)) return refuse("not a regular file, not a TOML config file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return refuse(std::string("cannot read the config: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return load_config_text(text.str(), path, overrides);
}

ConfigResult load_config_text(std::string_view text, const std::string& path,
                              const std::vector<std::string>& overrides) {
  Config c;
  Origins origins;
  std::vector<std::string> errors;
  toml::table parsed;
  try {
    parsed = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    const std::string desc(e.description());
    if (!e.source().begin) {
      errors.push_back(path + ": cannot read the config: " + desc);
    } else {
      errors.push_back(path + ":" + std::to_string(e.source().begin.line) + ": malformed TOML: " + desc);
    }
    return {std::move(c), std::move(errors), {}};
  }
  apply_table(c, parsed, path, origins, errors);
  apply_overrides(c, overrides, origins, errors);
  return finish(std::move(c), origins, std::move(errors));
}

ConfigResult config_from_overrides(const std::vector<std::string>& overrides) {
  Config c;
  Origins origins;
  std::vector<std::string> errors;
  apply_overrides(c, overrides, origins, errors);
  return finish(std::move(c), origins, std::move(errors));
}

std::vector<std::string> config_warnings(const Config& c) {
  std::vector<std::string> out;
  const auto& parts = c.signal.mix.parts;
  const auto drives_part = parts.find("drives");
  const bool reads_drives =
      c.learning.signal == "drives" ||
      (c.learning.signal == "mix" && drives_part != parts.end() && drives_part->second > 0.0);
  if (reads_drives && !c.world.drives.enabled) {
    out.push_back(
        "drives.enabled: the drives signal reads well-being, which is 0 with the drives off: it never "
        "reinforces (set drives.enabled = true)");
  }
  if (c.world.mobile.mobile) return out;
  for (const sim::BodyParams& b : c.world.bodies) {
    if (!b.enabled || b.shape != sim::Shape::kFood) continue;
    if (std::hypot(b.x_m, b.y_m) > c.world.food.reach_m) {
      out.push_back(body_key(b, "shape") + ": food " + b.name +
                    " is out of a fixed robot's reach (it never eats it; set robot.mobile = true to let it "
                    "drive)");
    }
  }
  return out;
}

std::vector<std::string> validate(const Config& config) {
  std::vector<std::string> out;
  for (const auto& [key, msg] : check(config)) out.push_back(key + ": " + msg);
  return out;
}

std::string to_toml(const Config& config) {
  Config c = config;
  TomlWriter w;
  visit_keys(c, w);
  return w.out.str();
}

std::string to_toml_values(const Config& config) {
  Config c = config;
  TomlWriter w;
  w.comments = false;
  visit_keys(c, w);
  return w.out.str();
}

std::string describe_keys() {
  std::ostringstream out;
  for (const KeyInfo& k : list_keys()) {
    out << k.name << " (" << k.type << ", default " << k.default_value;
    if (k.range) out << ", range " << range_text(*k.range, k.type == "integer");
    out << "): " << k.doc << "\n";
  }
  return out.str();
}

std::string key_group(std::string_view key) {
  const auto dot = key.find('.');
  if (dot == std::string_view::npos) return std::string(key);
  if (key.substr(0, dot) == "body") return std::string(key.substr(0, key.find('.', dot + 1)));
  return std::string(key.substr(0, dot));
}

namespace {

// A Markdown table cell: '|' would end the cell, so it is escaped (GitHub's tables read "\|" as '|', in
// code spans too).
std::string cell(std::string_view text) {
  std::string s;
  for (const char ch : text) {
    if (ch == '|') s += '\\';
    s += ch;
  }
  return s;
}

}  // namespace

std::string describe_keys_markdown() {
  const std::vector<KeyInfo> keys = list_keys();
  std::vector<std::string> groups;  // in the order their first key comes
  for (const KeyInfo& k : keys) {
    const std::string g = key_group(k.name);
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
  }
  std::ostringstream out;
  out << "# Config keys\n\n"
         "Every key of a config file (and of `--set key=value`), generated by `autotelic keys --markdown`.\n";
  for (const std::string& g : groups) {
    out << "\n## " << g
        << "\n\n| key | type | default | range | meaning |\n| --- | --- | --- | --- | --- |\n";
    for (const KeyInfo& k : keys) {
      if (key_group(k.name) != g) continue;
      out << "| `" << cell(k.name) << "` | " << k.type << " | `" << cell(k.default_value) << "` | "
          << (k.range ? cell(range_text(*k.range, k.type == "integer")) : "") << " | " << cell(k.doc)
          << " |\n";
    }
  }
  return out.str();
}

}  // namespace autotelic::experiment
