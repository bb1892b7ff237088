#pragma once
// Every key of a Config, once, in the order of `autotelic keys`, config.toml and to_toml: the run's and the
// recording's keys (this room's), composed with the keys each room declares beside its params struct. The
// config's reading (config_read.cpp), writing (config_write.cpp) and checks (config_check.cpp) all walk it.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "autotelic/agent/forager.hpp"
#include "autotelic/agent/learners.hpp"
#include "autotelic/agent/tracker.hpp"
#include "autotelic/core/choices.hpp"
#include "autotelic/core/keys.hpp"
#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/controllers.hpp"
#include "autotelic/experiment/key_visitor.hpp"
#include "autotelic/learn/crbp.hpp"
#include "autotelic/learn/signals/registry.hpp"
#include "autotelic/learn/srn.hpp"
#include "autotelic/sim/arena_keys.hpp"
#include "autotelic/sim/camera.hpp"
#include "autotelic/sim/senses/registry.hpp"

namespace autotelic::experiment {

/// The run's keys (`run.*`).
template <class V>
void visit_keys(RunParams& r, core::Keys<V>& v) {
  using core::closed;
  v.key("run.seed", r.seed,
        "the run's seed: every random stream (weights, motor sampling, world) derives from it",
        core::open_high(0, core::kInf));
  v.key("run.trials", r.trials, "trials to run; a trial is both legs of the decoy's journey",
        closed(1, 100000000));
  v.key("run.controller", r.controller, "who turns the developing robot: " + controller_names());
  v.key("run.random_heading", r.random_heading, "first heading uniform in [0, 360) degrees from the seed");
  v.key("run.initial_heading_deg", r.initial_heading_deg,
        "first heading when random_heading is false, degrees", closed(-360, 360));
  v.key("run.init_network", r.init_network,
        "a saved network.bin to start the learner from (\"\" for fresh weights)");
  v.key("run.checkpoint_every", r.checkpoint_every,
        "checkpoint every this many trials (0: only on SIGINT/SIGTERM)", closed(0, 100000000));
  v.key("run.frames", r.frames, "write the camera images of the first this many steps to frames/ (--frames)",
        closed(0, 1000000));
}

/// The recording's key (`record.trials`).
template <class V>
void visit_keys(RecordParams& r, core::Keys<V>& v) {
  v.key("record.trials", r.trials,
        "trials whose every step goes to recording.bin: first, mid, last, N or A-B, comma separated (\"\": "
        "none)");
}

/// Every key of `c` with its range, for a visitor `visitor` (see core::Keys).
template <class V>
void visit_keys(Config& c, V& visitor) {
  using core::closed, core::open_high, core::open_low;
  core::Keys<V> v{visitor};
  sim::visit_senses_key(c.senses, v);
  visit_keys(c.run, v);
  sim::visit_trial_steps_key(c.world, v);
  sim::visit_keys(c.world, v);
  learn::visit_keys(c.signal.drives, v);
  sim::visit_paper_aliases(c.world, v);
  sim::visit_keys(c.camera, v);
  sim::visit_keys(c.senses, v);
  agent::visit_keys(c.tracker, v);
  agent::visit_keys(c.forager, v);
  learn::visit_keys(c.network, v);

  ConfigKeyVisitor<V> learner_keys(visitor);              // the learners' keys (agent/learners.hpp)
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
  learn::visit_keys(c.crbp, v);

  agent::visit_learner_keys(c.learning, learner_keys);  // each learner's own (ac.*)

  learn::visit_keys(c.signal, v);
  visit_keys(c.record, v);
  sim::visit_body_keys(c.world, v);
}

namespace detail {

/// Sizes that follow from other keys rather than being keys themselves (config.cpp).
void derive(Config& c);

/// A key and what is wrong with its value.
using Problems = std::vector<std::pair<std::string, std::string>>;

/// Every problem of `c`: the declared ranges, then how keys fit together (config_check.cpp).
Problems check(const Config& c);

/// True when `senses` can be laid out: known names, each once (check() names what is wrong otherwise).
bool senses_known(const sim::SensesParams& senses);

/// True when learning.signal is a signal made of others (the [signal.mix] parts).
bool mixes(const Config& c);

/// A body's name is part of its keys and of trials.csv's column names: letters, digits, '_' and '-'.
bool good_body_name(std::string_view name);

}  // namespace detail

}  // namespace autotelic::experiment
