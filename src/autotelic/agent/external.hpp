#pragma once
// A controller driven from outside: the caller (an agent in Python, a test) sets the motor level before
// each experiment::step, which then performs it at step 9. It learns nothing and has no network, so the
// trial and leg logic stays in experiment::step (the Gymnasium-style environment of python/ is built on it).

#include <string>

#include "autotelic/agent/controller.hpp"

namespace autotelic::agent {

/// Performs the motor level last given to set_level() (and a mobile robot's drive level, set_drive_level()).
class ActionController final : public Controller {
 public:
  /// The level 0..8 the next decide() returns (4, stop, until set).
  void set_level(int level);
  int level() const { return level_; }
  /// The drive group's level 0..8 the next decide() hands to the step in info.drive_level (docs/beyond.md,
  /// Drives; 4, still, until set). A fixed robot ignores it.
  void set_drive_level(int level);
  int drive_level() const { return drive_level_; }
  void begin_leg() override {}
  int decide(const Percept&, StepInfo& info) override {
    info.drive_level = drive_level_;
    return level_;
  }
  /// Writes the pending turn level (a checkpoint at a trial boundary keeps it; the drive level is set
  /// before every step by its caller, the env, and is not written, so the bytes stay the paper's).
  void save(core::ByteWriter& out) const override;
  std::string restore(core::ByteReader& in) override;

 private:
  int level_ = 4;
  int drive_level_ = 4;
};

}  // namespace autotelic::agent
