#pragma once
// The controllers by name: what `run.controller` may say, made from a Config. Code that needs to know
// whether a run learns asks `learns` here rather than testing names.

#include <memory>
#include <string>
#include <string_view>

#include "autotelic/agent/controller.hpp"
#include "autotelic/experiment/config.hpp"

namespace autotelic::experiment {

/// One registered controller.
struct ControllerEntry {
  std::string_view name;     ///< as in configs
  std::string_view summary;  ///< in words, for reports
  bool learns;               ///< it has a network, a signal and a learner (`learning.*`, `network.*`)
  std::unique_ptr<agent::Controller> (*make)(const Config&);
  bool drives = false;      ///< it sets the drive level: a mobile robot's (robot.mobile)
  bool reads_gray = false;  ///< it reads a body's gray at the camera's horizon (agent::camera_reads_gray)
};

/// The controller named `name`, or nullptr.
const ControllerEntry* find_controller(std::string_view name);

/// True when `name` is a controller that learns (false for an unknown name).
bool controller_learns(std::string_view name);

/// The registered names, comma separated.
std::string controller_names();

}  // namespace autotelic::experiment
