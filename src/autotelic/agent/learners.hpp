#pragma once
// The learners by name (docs/how-to/learners.md): what `learning.learner` may say, each learner's keys, the
// sizes it derives, its trials.csv columns and its state (its step and its part of a checkpoint). Another
// learner is one file beside learner.cpp defining its entry, and a line in the registry (learners.cpp); a
// program or a test may also register one before it reads a config.

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "autotelic/agent/learner.hpp"
#include "autotelic/core/keys.hpp"

namespace autotelic::agent {

/// One registered learner.
struct LearnerEntry {
  std::string_view name;     ///< as in configs (`learning.learner`)
  std::string_view summary;  ///< one line for `learning.learner`'s documentation
  /// Its state for `learner`, whose network (with value_units value units), signal, motor stream and shared
  /// buffers are made and sized: sizes every buffer its step uses.
  std::unique_ptr<LearnerState> (*make)(const Learner& learner);
  /// Its own keys (the actor-critic's `ac.*`), each with its range; nullptr for none.
  void (*keys)(LearningParams& learning, core::KeyVisitor& visitor) = nullptr;
  /// What its keys' ranges cannot say (how they fit together): adds (key, message) problems; nullptr for
  /// none. Asked only of the learner a config names.
  void (*check)(const LearningParams& learning,
                std::vector<std::pair<std::string, std::string>>& problems) = nullptr;
  /// The sizes it derives: the network's value units (`network.value`: 1 for the critic's V, else 0).
  int value_units = 0;
  /// Its columns of trials.csv: value_mean and td_error_mean (it sets StepInfo's value and td_error).
  bool value_columns = false;
  /// Its columns of trials.csv: ppo_value_mean, ppo_approx_kl, ppo_clip_fraction, ppo_entropy (it sets
  /// StepInfo's value on every step and has_update with its statistics when an update ends).
  bool ppo_columns = false;
};

/// The paper's CRBP (learner.cpp), the actor-critic (actor_critic.cpp) and PPO (ppo.cpp): the registry's
/// first entries.
LearnerEntry crbp_learner();
LearnerEntry actor_critic_learner();
LearnerEntry ppo_learner();

/// Every learner, in the order `learning.learner`'s documentation lists them.
std::span<const LearnerEntry> learner_registry();

/// The entry of `name`, or nullptr.
const LearnerEntry* find_learner(std::string_view name);

/// The registered names, comma separated, for messages and `autotelic keys`.
std::string learner_names();

/// Adds `entry` to the registry (a learner defined outside agent/, such as a test's); "" or why not (an
/// empty or taken name, no make). Not while another thread reads the registry.
std::string register_learner(const LearnerEntry& entry);

/// The key `learning.learner`: one of the registered names.
void visit_learner_choice(LearningParams& learning, core::KeyVisitor& visitor);

/// Every registered learner's own keys, in registry order.
void visit_learner_keys(LearningParams& learning, core::KeyVisitor& visitor);

/// The value units learner `name` derives (0 for an unknown name, which the config refuses).
int learner_value_units(std::string_view name);

}  // namespace autotelic::agent
