#include "autotelic/experiment/controllers.hpp"

#include <array>

#include "autotelic/agent/forager.hpp"
#include "autotelic/agent/learner.hpp"
#include "autotelic/agent/tracker.hpp"

namespace autotelic::experiment {
namespace {

const std::array<ControllerEntry, 3> kRegistry = {{
    {"learner", "the developing robot", true,
     [](const Config& c) -> std::unique_ptr<agent::Controller> {
       return std::make_unique<agent::LearnerController>(
           agent::make_learner(c.learning, c.network, c.crbp, c.signal, c.run.seed));
     }},
    {"handcoded", "hand-coded tracker", false,
     [](const Config& c) -> std::unique_ptr<agent::Controller> {
       return std::make_unique<agent::TrackerController>(c.tracker);
     }},
    {"forager", "hand-coded forager", false,
     [](const Config& c) -> std::unique_ptr<agent::Controller> {
       return std::make_unique<agent::ForagerController>(c.forager, c.camera);
     },
     true, true},
}};

}  // namespace

const ControllerEntry* find_controller(std::string_view name) {
  for (const ControllerEntry& e : kRegistry) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

bool controller_learns(std::string_view name) {
  const ControllerEntry* e = find_controller(name);
  return e != nullptr && e->learns;
}

std::string controller_names() {
  std::string names;
  for (const ControllerEntry& e : kRegistry) names += (names.empty() ? "" : ", ") + std::string(e.name);
  return names;
}

}  // namespace autotelic::experiment
