// The checks of a config (config.hpp's validate, config_warnings): every key's declared range, then what no
// single key's range can say, how keys fit together, asked of the registries' flags (a signal that mixes
// others, one that reads the drives, a sense that always reads) rather than of names.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string_view>
#include <type_traits>

#include "autotelic/agent/learners.hpp"
#include "autotelic/core/vec2.hpp"
#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/config_keys.hpp"
#include "autotelic/experiment/toml_value.hpp"
#include "autotelic/learn/signals/registry.hpp"
#include "autotelic/sim/motor.hpp"

namespace autotelic::experiment {
namespace detail {

bool senses_known(const sim::SensesParams& senses) {
  for (std::size_t i = 0; i < senses.names.size(); ++i) {
    if (sim::find_sense(senses.names[i]) == nullptr) return false;
    for (std::size_t j = 0; j < i; ++j) {
      if (senses.names[j] == senses.names[i]) return false;
    }
  }
  return !senses.names.empty();
}

bool good_body_name(std::string_view name) {
  return !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
  });
}

bool mixes(const Config& c) {
  const learn::SignalEntry* s = learn::find_signal(c.learning.signal);
  return s != nullptr && s->mixes;
}

namespace {

using learn::kMixPrefix;

// Every key's range against the value a Config holds: load_config has checked each value as written, but
// validate() may be given a Config built in code, and a value can narrow (1e-50 is 0 as a float).
struct RangeChecker {
  Problems& problems;
  template <class T>
  void key(std::string_view name, T& field, std::string_view, const core::Range* range) {
    if constexpr (core::Numeric<T>) {
      if (!range->contains(static_cast<double>(field))) {
        std::string value;
        if constexpr (std::is_floating_point_v<T>) {
          value = shortest(field);
        } else {
          value = std::to_string(field);
        }
        problems.emplace_back(std::string(name), core::out_of_range(value, *range, std::is_integral_v<T>));
      }
    }
  }
};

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
    const auto key = [&](std::string_view f) { return sim::body_key(b, f); };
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
          const core::Vec2 corner = start.pos + (sx * start.length_m) * core::unit(start.heading_rad) +
                                    (sy * start.width_m) * core::unit(start.heading_rad + 0.5 * core::kPi);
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

// The mix (docs/how-to/drives.md): its parts known signals other than itself, at most kMaxMixParts, and for
// learning.signal = "mix" at least one part of weight above 0. The weights' range is each key's.
void check_mix(const Config& c, Problems& p) {
  const auto& parts = c.signal.mix.parts;
  for (const auto& [name, weight] : parts) {
    const std::string key = std::string(kMixPrefix) + name;
    const learn::SignalEntry* part = learn::find_signal(name);
    if (part == nullptr) {
      p.emplace_back(key, "unknown signal \"" + name + "\" (known: " + learn::signal_names() + ")");
    } else if (part->mixes) {
      p.emplace_back(key, "a mix cannot be a part of itself");
    }
  }
  if (parts.size() > static_cast<std::size_t>(learn::kMaxMixParts)) {
    p.emplace_back("signal.mix", "has " + std::to_string(parts.size()) + " parts; at most " +
                                     std::to_string(learn::kMaxMixParts));
  }
  if (!mixes(c)) return;
  if (parts.empty()) {
    p.emplace_back(
        "learning.signal",
        "\"mix\" needs a [signal.mix] table of signal names to weights (signal.mix.NAME = weight)");
  } else if (std::all_of(parts.begin(), parts.end(), [](const auto& part) { return part.second == 0.0; })) {
    p.emplace_back("signal.mix", "every weight is 0: the mix would never reinforce");
  }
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
  // A predicted bank with a cell that reads above 0 whatever the world holds (the sonar ring).
  const bool always_lit = std::any_of(layout.banks.begin(), layout.banks.end(), [](const core::Bank& b) {
    const sim::SenseEntry* sense = sim::find_sense(b.name);
    return b.predicted && sense != nullptr && sense->always_reads;
  });
  // The signal, or each part of a mix (named by its own key).
  const auto check_signal = [&](const std::string& name, const std::string& key) {
    const learn::SignalEntry* signal = learn::find_signal(name);
    if (signal != nullptr && signal->counts_lit_cells &&
        c.signal.centroid.fusion == learn::Fusion::kBearing && always_lit) {
      p.emplace_back(key, "\"" + name +
                              "\" counts every cell above 0, and every sonar reads the "
                              "wall: fused by bearing, the ring would always outweigh the camera (use "
                              "signal.fusion = \"camera\")");
    }
    if (signal != nullptr && signal->camera_only && !sim::camera_alone(s)) {
      p.emplace_back(key, "\"" + name + "\" reads the camera image alone, not " + listed() +
                              " (use senses = [\"camera\"] or another signal)");
    }
  };
  if (!mixes(c)) {
    check_signal(c.learning.signal, "learning.signal");
  } else {
    for (const auto& part : c.signal.mix.parts)
      check_signal(part.first, std::string(kMixPrefix) + part.first);
  }
}

}  // namespace

// The declared ranges, then what no single key's range can say: how keys fit together, names from a list.
Problems check(const Config& c) {
  Problems p;
  Config copy = c;  // visit_keys hands out mutable fields; the checker only reads them
  RangeChecker ranges{p};
  visit_keys(copy, ranges);
  auto need = [&](bool ok, const char* key, const std::string& msg) {
    if (!ok) p.emplace_back(key, msg);
  };
  need(c.run.init_network.empty() || controller_learns(c.run.controller), "run.init_network",
       "only a learning controller has a network (run.controller is \"" + c.run.controller + "\")");
  need(find_controller(c.run.controller) != nullptr, "run.controller",
       "must be one of " + controller_names() + " (got \"" + c.run.controller + "\")");
  if (const ControllerEntry* e = find_controller(c.run.controller)) {
    need(!e->drives || c.world.mobile.mobile, "run.controller",
         "\"" + c.run.controller + "\" drives the robot: it needs robot.mobile = true");
    need(!e->reads_gray || agent::camera_reads_gray(c.camera), "run.controller",
         "\"" + c.run.controller +
             "\" reads a body's gray at the camera's horizon, between two image rows: it needs an even "
             "camera.height (or camera.blob_rows equal to it)");
  }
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
  if (const agent::LearnerEntry* learner = agent::find_learner(c.learning.learner);
      learner != nullptr && learner->check != nullptr)
    learner->check(c.learning, p);
  check_mix(c, p);
  check_senses(c, p);
  std::vector<int> recorded;
  const std::string record_error = parse_recorded_trials(c.record.trials.text, c.run.trials, recorded);
  need(record_error.empty() || c.run.trials < 1, "record.trials", record_error);
  return p;
}

}  // namespace detail

std::vector<std::string> config_warnings(const Config& c) {
  std::vector<std::string> out;
  const auto reads_wellbeing = [](std::string_view name) {
    const learn::SignalEntry* s = learn::find_signal(name);
    return s != nullptr && s->reads_wellbeing;
  };
  const auto& parts = c.signal.mix.parts;
  const bool reads_drives =
      reads_wellbeing(c.learning.signal) ||
      (detail::mixes(c) && std::any_of(parts.begin(), parts.end(), [&](const auto& part) {
         return part.second > 0.0 && reads_wellbeing(part.first);
       }));
  if (reads_drives && !c.world.drives.enabled) {
    out.push_back(
        "drives.enabled: the drives signal reads well-being, which is 0 with the drives off: it never "
        "reinforces (set drives.enabled = true)");
  }
  if (c.world.mobile.mobile) return out;
  for (const sim::BodyParams& b : c.world.bodies) {
    if (!b.enabled || b.shape != sim::Shape::kFood) continue;
    if (std::hypot(b.x_m, b.y_m) > c.world.food.reach_m) {
      out.push_back(sim::body_key(b, "shape") + ": food " + b.name +
                    " is out of a fixed robot's reach (it never eats it; set robot.mobile = true to let it "
                    "drive)");
    }
  }
  return out;
}

std::vector<std::string> validate(const Config& config) {
  std::vector<std::string> out;
  for (const auto& [key, msg] : detail::check(config)) out.push_back(key + ": " + msg);
  return out;
}

}  // namespace autotelic::experiment
