#include "autotelic/agent/learners.hpp"

#include <vector>

namespace autotelic::agent {
namespace {

// The registry: the built-in learners, then any registered since (a registry, like the signals' table, not
// state of a run: nothing a run does changes it).
std::vector<LearnerEntry>& registry() {
  static std::vector<LearnerEntry> entries = {crbp_learner(), actor_critic_learner(), ppo_learner()};
  return entries;
}

}  // namespace

std::span<const LearnerEntry> learner_registry() { return registry(); }

const LearnerEntry* find_learner(std::string_view name) {
  for (const LearnerEntry& e : registry()) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

std::string learner_names() {
  std::string names;
  for (const LearnerEntry& e : registry()) names += (names.empty() ? "" : ", ") + std::string(e.name);
  return names;
}

std::string register_learner(const LearnerEntry& entry) {
  if (entry.name.empty()) return "a learner needs a name";
  if (entry.make == nullptr) return "learner " + std::string(entry.name) + " has no make";
  if (find_learner(entry.name) != nullptr) return "a learner is already named " + std::string(entry.name);
  registry().push_back(entry);
  return "";
}

void visit_learner_choice(LearningParams& learning, core::KeyVisitor& visitor) {
  std::vector<std::string_view> names;
  std::string summaries;
  for (const LearnerEntry& e : registry()) {
    names.push_back(e.name);
    summaries += (summaries.empty() ? "" : "; ") + std::string(e.name) + ": " + std::string(e.summary);
  }
  visitor.choice("learning.learner", learning.learner, names,
                 "who trains the motor output: " + learner_names() + " (" + summaries + ")");
}

void visit_learner_keys(LearningParams& learning, core::KeyVisitor& visitor) {
  for (const LearnerEntry& e : registry()) {
    if (e.keys != nullptr) e.keys(learning, visitor);
  }
}

int learner_value_units(std::string_view name) {
  const LearnerEntry* e = find_learner(name);
  return e != nullptr ? e->value_units : 0;
}

}  // namespace autotelic::agent
