#pragma once
// A reinforcement signal written in Python: a callable (image, prediction, error_map) -> (r, tau) or
// (r, tau, interest) in place of the config's learning.signal (steps 2 and 3), for prototyping. It is called
// with the GIL held (it takes it when the step runs with the GIL released, as run_trials does); an exception
// it raises propagates out of experiment::step as pybind11::error_already_set. It cannot be checkpointed.

#include <pybind11/pybind11.h>

#include <span>
#include <string>
#include <string_view>

#include "autotelic/learn/signals/signal.hpp"

namespace autotelic::python {

/// Steps 2 and 3 by a Python callable. The map it is given is E_t = S_t - P_(t-1).
class PythonSignal final : public learn::Signal {
 public:
  /// `fn` is called at every step that has a previous prediction; `fn.reset()`, when it has one, at every
  /// leg start. `width` x `height` is the camera image's size.
  PythonSignal(pybind11::object fn, int width, int height, double threshold);
  ~PythonSignal() override;

  /// The Python object the arrays handed to `fn` keep alive (the Run that owns this signal); borrowed.
  void set_owner(pybind11::handle owner) { owner_ = owner; }
  /// Drops the views made for `fn` (they hold the owner: kept past a call into the run, they would hold it
  /// in a cycle). Call with the GIL held when a call into the run returns; the next step makes them again.
  void release_views();

  void reset() override;
  learn::Feedback step(const learn::SignalInput& in, std::span<float> map) override;
  std::string_view name() const override { return "python"; }
  learn::MapInfo map_info() const override { return {learn::MapKind::kError, threshold_}; }
  /// Refuses: a Python callable's state has no bytes (throws std::logic_error).
  void save(core::ByteWriter& out) const override;
  /// Refuses with the reason.
  std::string restore(core::ByteReader& in) override;

 private:
  pybind11::object fn_;
  pybind11::object reset_;  ///< fn.reset, or None
  pybind11::handle owner_;
  /// Read-only views over the buffers step() is given, made once per call into the run and kept while their
  /// buffer is the same (P_(t-1) alternates between two buffers of the learner).
  struct View {
    const float* data = nullptr;
    pybind11::object array;
  };
  pybind11::object cached(View& v, std::span<const float> data);
  View image_, map_, prediction_[2];
  int next_prediction_ = 0;
  int width_, height_;
  double threshold_;
};

/// Why a run with a Python signal cannot be saved.
inline constexpr const char* kPythonSignalNoCheckpoint =
    "a run with a Python signal (signal=) cannot be checkpointed: its state lives in Python";

}  // namespace autotelic::python
