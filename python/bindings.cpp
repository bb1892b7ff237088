// autotelic._core: thin pybind11 bindings over the open step (experiment/step.hpp), the controllers of
// agent/, the world of sim/ and the run folders of io/. Nothing here steps a run by itself: Run drives
// experiment::step and run_trial; the environments' cores (env_core.cpp) drive experiment/env.hpp. The
// package's Python files (autotelic/*.py) build the public API on these.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "agent_run.hpp"
#include "autotelic/agent/learner.hpp"
#include "autotelic/core/vec2.hpp"
#include "autotelic/core/version.hpp"
#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/controllers.hpp"
#include "autotelic/experiment/run.hpp"
#include "autotelic/experiment/step.hpp"
#include "autotelic/experiment/toml_value.hpp"
#include "autotelic/experiment/trial_columns.hpp"
#include "autotelic/io/atomic_file.hpp"
#include "autotelic/io/checkpoint.hpp"
#include "autotelic/io/network_file.hpp"
#include "autotelic/io/run_folder.hpp"
#include "autotelic/io/session.hpp"
#include "autotelic/learn/signals/registry.hpp"
#include "autotelic/sim/motor.hpp"
#include "autotelic/sim/senses/registry.hpp"
#include "env_core.hpp"
#include "python_signal.hpp"

namespace py = pybind11;

namespace autotelic::python {

namespace {

using experiment::Config;

// A ValueError holding every message of a config, one per line (the command line's text).
[[noreturn]] void throw_config_errors(const std::vector<std::string>& errors) {
  std::string text;
  for (const std::string& e : errors) text += (text.empty() ? "" : "\n") + e;
  throw py::value_error(text);
}

Config checked(experiment::ConfigResult r) {
  if (!r.ok()) throw_config_errors(r.errors);
  return r.config;
}

// A read-only view of `n` floats at `data` shaped `shape`, keeping `owner` alive; no copy.
py::array view(const float* data, std::vector<py::ssize_t> shape, py::handle owner) {
  std::vector<py::ssize_t> strides(shape.size(), sizeof(float));
  for (std::size_t i = shape.size(); i-- > 1;) strides[i - 1] = strides[i] * shape[i];
  py::array a(py::dtype::of<float>(), shape, strides, data, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// The trials.csv columns of trials[from..] as numpy arrays, in the file's order (experiment::kCsvGroups):
// the paper's, then in_view_NAME, centred_NAME, attention_NAME for each of `columns.bodies`, interest_mean,
// for an actor-critic run (its rows have a value) value_mean and td_error_mean, tss_BANK for each of
// `columns.tss_banks` (NaN where a row has none), for a robot with drives (its rows have them) energy_mean ..
// restless_mean, interest_NAME for each of `columns.mix_parts`, and for a run of a learner with PPO's
// columns (its rows have them) ppo_value_mean, ppo_approx_kl, ppo_clip_fraction and ppo_entropy (NaN where no
// update ended). The learners' groups need `columns` and the rows both: PPO's rows have a value too, but its
// file has no value_mean. Int columns are int64, the others float64.
py::dict trials_columns(const std::vector<experiment::TrialRecord>& trials, std::size_t from,
                        experiment::TrialColumnSet columns) {
  const std::size_t n = trials.size() > from ? trials.size() - from : 0;
  columns.value = columns.value && n > 0 && trials[from].has_value;
  columns.drives = n > 0 && trials[from].has_drives;
  columns.ppo = columns.ppo && n > 0 && trials[from].has_ppo;
  py::dict d;
  for (const experiment::TrialColumnGroup* g : experiment::kCsvGroups) {
    for (int item = 0; item < g->repeats(columns); ++item) {
      for (const experiment::TrialColumn& c : g->columns) {
        const py::str name(g->column_name(c, columns, item));
        if (c.kind == experiment::ColumnKind::kInt) {
          py::array_t<std::int64_t> a(n);
          for (std::size_t i = 0; i < n; ++i)
            a.mutable_at(i) = static_cast<std::int64_t>(g->value(c, trials[from + i], item));
          d[name] = a;
        } else {
          py::array_t<double> a(n);
          for (std::size_t i = 0; i < n; ++i) a.mutable_at(i) = g->value(c, trials[from + i], item);
          d[name] = a;
        }
      }
    }
  }
  return d;
}

// A run's trials.csv columns (trials[from..]) as its config names them (io::trial_column_set: its bodies,
// banks, the mix's parts, the learner's and the drives' columns).
py::dict run_columns(const experiment::RunState& s, std::size_t from) {
  return trials_columns(s.trials, from, io::trial_column_set(s.config));
}

// Bank `b`'s cells of `cells` (a buffer in S's layout at `offset`), as a read-only (height, width) view.
py::array bank_view(const float* cells, const core::Bank& b, int offset, py::handle owner) {
  return view(cells + offset, {b.height, b.width}, owner);
}

// The last step as the Python dict of Run.step(): kept by an observer, read after experiment::step.
struct LastStep final : experiment::Observer {
  int trial = 0, step = 0, level = 0, r = 0, drive_level = sim::kStopLevel;
  sim::Leg leg = sim::Leg::kLeftward;
  bool has_feedback = false, has_prediction = false, visible = false, has_value = false, has_td_error = false;
  double tau = 0.0, bearing_rad = 0.0, value = 0.0, td_error = 0.0, interest = 0.0;
  learn::Centroid centroid;
  void on_step(const experiment::RunState&, const experiment::StepView& v) override {
    trial = v.trial;
    step = v.step_in_trial;
    leg = v.leg;
    level = v.level;
    drive_level = v.info->drive_level;
    has_feedback = v.info->has_feedback;
    r = v.info->r;
    tau = v.info->tau;
    centroid = v.info->centroid;
    has_prediction = v.info->has_prediction;
    interest = v.info->interest;
    bearing_rad = v.decoy_bearing_rad;
    visible = v.decoy_in_view;
    has_value = v.info->has_value;
    value = v.info->value;
    has_td_error = v.info->has_td_error;
    td_error = v.info->td_error;
  }
};

const char* leg_name(sim::Leg leg) { return leg == sim::Leg::kLeftward ? "leftward" : "rightward"; }

// A run in memory (experiment::Run) as Python holds it.
class PyRun {
 public:
  PyRun(const Config& config, py::object signal) : run_(std::make_unique<experiment::Run>(config)) {
    experiment::RunState& s = run_->state;
    if (!signal.is_none()) {
      if (!PyCallable_Check(signal.ptr()))
        throw py::type_error(
            "signal: expected a callable (image, prediction, error_map) -> (r, tau) or (r, tau, interest)");
      if (!experiment::controller_learns(config.run.controller)) {
        throw py::value_error("signal: run.controller is \"" + config.run.controller +
                              "\"; a signal needs a learning controller (run.controller = \"learner\")");
      }
      if (!sim::camera_alone(config.senses)) {
        std::string listed;
        for (const std::string& n : config.senses.names)
          listed += (listed.empty() ? "\"" : ", \"") + n + "\"";
        throw py::value_error("signal: a Python signal reads the camera image alone, not senses = [" +
                              listed + "] (use senses = [\"camera\"] or learning.signal)");
      }
      auto sig = std::make_unique<PythonSignal>(std::move(signal), config.camera.width, config.camera.height,
                                                config.signal.centroid.error_threshold);
      python_signal_ = sig.get();
      s.controller = std::make_unique<agent::LearnerController>(
          agent::make_learner(config.learning, config.network, config.crbp, std::move(sig), config.run.seed));
    }
    if (!config.run.init_network.empty()) {
      if (std::string e = io::adopt_initial_network(config.run.init_network, *s.controller); !e.empty())
        throw py::value_error(e);
    }
    s.observers.push_back(&last_);
  }

  experiment::RunState& state() { return run_->state; }
  /// The controller's network (either learner's), or nullptr for one without.
  const learn::Srn* network() const { return run_->state.controller->network(); }
  std::span<const float> error_map() const { return run_->state.controller->error_map(); }
  /// S's banks (the camera alone: one bank, the image).
  const core::BankLayout& layout() const { return run_->state.world.layout; }
  /// The camera's first cell in P, or -1 when P holds no camera bank.
  int camera_in_p() const {
    const core::Bank* cam = layout().find("camera");
    return cam != nullptr && cam->predicted ? cam->p_offset : -1;
  }
  bool has_python_signal() const { return python_signal_ != nullptr; }

  // Before stepping (with the GIL held): the arrays the Python signal hands out keep `self` alive; a broken
  // run, or one already stepping (its signal calling back into it, or another thread), refuses.
  void prepare(py::handle self) {
    if (broken_) {
      throw std::runtime_error("this Run stopped inside a step when its signal raised; make a new Run");
    }
    if (busy_) throw std::runtime_error("this Run is already stepping (from its signal or another thread)");
    if (python_signal_) python_signal_->set_owner(self);
  }

  // Runs `body` (which steps the run), marking the run busy meanwhile and broken when it throws mid-step.
  template <class F>
  void guarded(F&& body) {
    busy_ = true;
    try {
      body();
    } catch (...) {
      done();
      broken_ = true;
      throw;
    }
    done();
  }

  // A call into the run returns to Python (GIL held): no longer busy, the signal's views dropped.
  void done() {
    busy_ = false;
    if (python_signal_) python_signal_->release_views();
  }

  py::dict last_step() const {
    py::dict d;
    d["trial"] = last_.trial;
    d["step"] = last_.step;
    d["leg"] = leg_name(last_.leg);
    d["r"] = last_.has_feedback ? py::object(py::int_(last_.r)) : py::object(py::none());
    d["tau"] = last_.has_feedback ? py::object(py::float_(last_.tau)) : py::object(py::none());
    d["motor_level"] = last_.level;
    d["bearing"] = core::rad_to_deg(last_.bearing_rad);
    d["visible"] = last_.visible;
    d["value"] = last_.has_value ? py::object(py::float_(last_.value)) : py::object(py::none());
    d["td_error"] = last_.has_td_error ? py::object(py::float_(last_.td_error)) : py::object(py::none());
    d["interest"] = last_.has_prediction ? py::object(py::float_(last_.interest)) : py::object(py::none());
    d["centroid"] = last_.centroid.present
                        ? py::object(py::make_tuple(last_.centroid.col, last_.centroid.row))
                        : py::object(py::none());
    const experiment::RunState& s = run_->state;
    if (experiment::has_drive_measures(s.config)) {  // the drives after the step (docs/how-to/drives.md)
      const sim::ArenaState& st = s.world.state;
      d["energy"] = st.drives.energy;
      d["pain"] = st.drives.pain;
      d["restless"] = st.drives.restless;
      d["wellbeing"] = st.drives.wellbeing;
      d["bumped"] = st.events.bumped;
      d["meals"] = st.events.meals;
      d["moved_m"] = st.events.moved_m;
      d["drive_level"] = last_.drive_level;
      d["x_m"] = st.robot_pos.x;
      d["y_m"] = st.robot_pos.y;
    }
    return d;
  }

 private:
  std::unique_ptr<experiment::Run> run_;
  LastStep last_;
  PythonSignal* python_signal_ = nullptr;  ///< owned by the learner
  bool broken_ = false;
  bool busy_ = false;  ///< read and set with the GIL held
};

// What Run.save writes, in the folder `dir`: config.toml and checkpoint.bin, as a run folder keeps them.
void save_run(PyRun& run, const std::string& dir) {
  const experiment::RunState& s = run.state();
  if (run.has_python_signal()) throw py::value_error(std::string("save: ") + kPythonSignalNoCheckpoint);
  if (s.in_trial) {
    throw py::value_error("save: the run is in the middle of trial " + std::to_string(s.trials.size() + 1) +
                          " (step " + std::to_string(s.step_in_trial) +
                          "); a checkpoint is taken at a trial boundary: step to the trial's end or call "
                          "run_trials first");
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw py::value_error("save: " + dir + ": " + ec.message());
  const std::string bytes = io::encode_checkpoint(s);
  if (std::string e = io::write_atomic(dir + "/" + io::kConfigFile, experiment::to_toml(s.config));
      !e.empty())
    throw py::value_error("save: " + e);
  if (std::string e = io::write_atomic(dir + "/" + io::kCheckpointFile, bytes); !e.empty())
    throw py::value_error("save: " + e);
}

std::unique_ptr<PyRun> load_run(const std::string& dir) {
  const Config config = checked(experiment::load_config(dir + "/" + io::kConfigFile, {}));
  auto run = std::make_unique<PyRun>(config, py::none());
  std::string bytes;
  if (std::string e = io::read_file(dir + "/" + io::kCheckpointFile, bytes); !e.empty())
    throw py::value_error(e);
  std::string toml;
  std::vector<std::string> keys;
  if (std::string e = io::read_file(dir + "/" + io::kConfigFile, toml); !e.empty()) throw py::value_error(e);
  if (std::string e = io::config_toml_keys(toml, dir + "/" + io::kConfigFile, keys); !e.empty())
    throw py::value_error(e);
  if (std::string e = io::decode_checkpoint(bytes, run->state(), &keys); !e.empty())
    throw py::value_error(dir + "/" + io::kCheckpointFile + ": " + e);
  return run;
}

py::dict weights(const learn::Srn& net, py::handle owner) {
  const learn::SrnParams& p = net.params;
  const learn::SrnTensors& w = net.w;
  py::dict d;
  d["w_min_h"] = view(w.w_min_h.data(), {p.motor_in, p.hidden}, owner);
  d["w_s_h"] = view(w.w_s_h.data(), {p.state, p.hidden}, owner);
  d["w_c_h"] = view(w.w_c_h.data(), {p.context, p.hidden}, owner);
  d["b_h"] = view(w.b_h.data(), {p.hidden}, owner);
  d["w_h_mout"] = view(w.w_h_mout.data(), {p.hidden, p.motor_out}, owner);
  d["b_mout"] = view(w.b_mout.data(), {p.motor_out}, owner);
  d["w_h_p"] = view(w.w_h_p.data(), {p.hidden, p.prediction}, owner);
  d["b_p"] = view(w.b_p.data(), {p.prediction}, owner);
  if (p.value > 0) {  // the actor-critic's value unit
    d["w_h_v"] = view(w.w_h_v.data(), {p.hidden, p.value}, owner);
    d["b_v"] = view(w.b_v.data(), {p.value}, owner);
  }
  return d;
}

// autotelic run: a session into `out` (one seed, or every seed of `seeds`), GIL released.
void run_session(const Config& config, const std::string& out, const std::vector<std::uint64_t>& seeds,
                 int jobs, bool force) {
  if (jobs < 1) throw py::value_error("jobs: expected 1 or more, got " + std::to_string(jobs));
  if (std::string e = io::check_out_dir(out, force); !e.empty()) throw py::value_error(e);
  io::SessionResult r;
  {
    py::gil_scoped_release release;
    r = seeds.empty() ? io::run_new(out, config, {}) : io::run_seeds(out, config, seeds, jobs, {});
  }
  if (r.exit_code == 0) return;
  if (r.exit_code == io::kExitBadInput) throw py::value_error(r.message);
  if (r.exit_code == io::kExitIo) throw std::runtime_error("I/O: " + r.message);
  if (r.exit_code == io::kExitNumeric) throw std::domain_error(r.message);
  throw std::runtime_error(r.message);
}

}  // namespace

}  // namespace autotelic::python

PYBIND11_MODULE(_core, m) {
  using namespace autotelic;
  using namespace autotelic::python;
  m.doc() =
      "autotelic's C++ core: configs, runs driven by the open step, the arena environment's core, run "
      "folders";
  m.attr("version") = autotelic::kVersion;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const std::domain_error& e) {
      PyErr_SetString(PyExc_FloatingPointError, e.what());
    }
  });

  py::class_<Config>(m, "Config", "A resolved config (experiment::Config).")
      .def(
          "to_toml", [](const Config& c) { return experiment::to_toml(c); }, "Every key as TOML.")
      .def(
          "key_values", [](const Config& c) { return experiment::key_values(c); },
          "Every key (aliases not) and its value as TOML text, in the order of `autotelic keys`.")
      .def_property_readonly("seed", [](const Config& c) { return c.run.seed; })
      .def_property_readonly("trials", [](const Config& c) { return c.run.trials; })
      .def_property_readonly(
          "banks",
          [](const Config& c) {
            py::list out;
            for (const core::Bank& b : sim::make_bank_layout(c.senses, c.camera).banks) {
              py::dict d;
              d["name"] = b.name;
              d["shape"] = py::make_tuple(b.height, b.width);
              d["predicted"] = b.predicted;
              const sim::SenseEntry* sense = sim::find_sense(b.name);
              d["low"] = sense->low;
              d["high"] = sense->high;
              out.append(d);
            }
            return out;
          },
          "S's banks in order (the senses): dicts of name, shape (height, width), predicted, and low\n"
          "and high (the least and greatest value of its cells).")
      .def_property_readonly("camera_shape",
                             [](const Config& c) { return py::make_tuple(c.camera.height, c.camera.width); })
      .def(py::pickle(
          [](const Config& c) { return experiment::to_toml(c); },
          [](const std::string& t) { return checked(experiment::load_config_text(t, "<pickle>", {})); }));

  m.def(
      "load_config",
      [](std::optional<std::string> path, const std::vector<std::string>& overrides) {
        return checked(path ? experiment::load_config(*path, overrides)
                            : experiment::config_from_overrides(overrides));
      },
      py::arg("path"), py::arg("overrides"),
      "load_config(path or None, [\"key=value\", ...]) -> Config; ValueError on bad input");
  m.def(
      "load_config_text",
      [](const std::string& text, const std::string& name, const std::vector<std::string>& overrides) {
        return checked(experiment::load_config_text(text, name, overrides));
      },
      py::arg("text"), py::arg("source_name"), py::arg("overrides"));
  m.def(
      "list_keys",
      [] {
        py::list out;
        for (const experiment::KeyInfo& k : experiment::list_keys()) {
          py::dict d;
          d["name"] = k.name;
          d["type"] = k.type;
          d["default"] = k.default_value;
          d["doc"] = k.doc;
          d["range"] =
              k.range
                  ? py::object(py::make_tuple(k.range->lo, k.range->hi, k.range->lo_open, k.range->hi_open))
                  : py::object(py::none());
          out.append(d);
        }
        return out;
      },
      "Every key: name, type, default (TOML), doc, range (lo, hi, lo_open, hi_open) or None.");
  m.def(
      "toml_string", [](const std::string& text) { return experiment::toml_string(text); }, py::arg("text"),
      "text as a TOML basic string, as config.toml writes one (quote, backslash and controls escaped).");
  m.def("signal_names", [] { return learn::signal_names(); });
  m.def(
      "signal_info",
      [] {
        py::list out;
        for (const learn::SignalEntry& e : learn::signal_registry()) {
          py::dict d;
          d["name"] = std::string(e.name);
          const learn::Route route = e.make({}, 0)->route();
          d["route"] = route == learn::Route::kMap      ? "map"
                       : route == learn::Route::kScalar ? "scalar"
                                                        : "mix";
          d["summary"] = std::string(e.summary);
          out.append(d);
        }
        return out;
      },
      "Every registered signal: dicts of name, route (\"map\", \"scalar\" or \"mix\") and summary.");

  py::class_<PyRun>(m, "Run", "One developing robot in its world, in memory; drives experiment::step.")
      .def(py::init<const Config&, py::object>(), py::arg("config"), py::arg("signal") = py::none())
      .def(
          "step",
          [](py::object self) {
            PyRun& r = self.cast<PyRun&>();
            r.prepare(self);
            r.guarded([&] { experiment::step(r.state()); });
            return r.last_step();
          },
          "One time step (the paper's steps 1 to 10); returns what it did.")
      .def(
          "run_trials",
          [](py::object self, int n) {
            if (n < 0) throw py::value_error("run_trials: n must be 0 or more, got " + std::to_string(n));
            PyRun& r = self.cast<PyRun&>();
            r.prepare(self);
            const std::size_t from = r.state().trials.size();
            r.guarded([&] {
              if (r.has_python_signal()) {
                // The signal runs Python at every step: holding the GIL between its calls spares a release
                // and an acquire per step, and the interpreter still hands it to other threads every
                // switch interval while the signal runs (sys.getswitchinterval()).
                for (int k = 0; k < n; ++k) experiment::run_trial(r.state());
                return;
              }
              py::gil_scoped_release release;
              for (int k = 0; k < n; ++k) experiment::run_trial(r.state());
            });
            return run_columns(r.state(), from);
          },
          py::arg("n"),
          "Runs n trials with the GIL released (held between a Python signal's calls); their trials.csv "
          "columns.")
      .def("trials", [](PyRun& r) { return run_columns(r.state(), 0); })
      .def(
          "trials_csv",
          [](PyRun& r) { return io::trials_csv(r.state().trials, io::trial_column_set(r.state().config)); },
          "trials.csv's text so far.")
      .def("summary_json", [](PyRun& r) { return io::summary_json(r.state().config, r.state().trials); })
      .def(
          "checkpoint_bytes",
          [](PyRun& r) {
            if (r.has_python_signal()) throw py::value_error(kPythonSignalNoCheckpoint);
            if (r.state().in_trial)
              throw py::value_error("checkpoint_bytes: the run is in the middle of a trial");
            return py::bytes(io::encode_checkpoint(r.state()));
          },
          "The checkpoint's bytes at this trial boundary.")
      .def("save", &save_run, py::arg("path"))
      .def_static("load", &load_run, py::arg("path"))
      .def_property_readonly("config", [](PyRun& r) { return r.state().config; })
      .def_property_readonly("in_trial", [](PyRun& r) { return r.state().in_trial; })
      .def_property_readonly("steps_done", [](PyRun& r) { return r.state().steps_done; })
      .def_property_readonly("trials_done", [](PyRun& r) { return r.state().trials.size(); })
      .def_property_readonly("image",
                             [](py::object self) {
                               const core::Image& img = self.cast<PyRun&>().state().world.frame.image;
                               return view(img.data.data(), {img.height, img.width}, self);
                             })
      .def_property_readonly(
          "prediction",
          [](py::object self) -> py::object {
            PyRun& r = self.cast<PyRun&>();
            if (!r.network() || r.camera_in_p() < 0) return py::none();
            const auto& c = r.state().config.camera;
            return view(r.network()->prediction.data() + r.camera_in_p(), {c.height, c.width}, self);
          })
      .def_property_readonly("error_map",
                             [](py::object self) -> py::object {
                               PyRun& r = self.cast<PyRun&>();
                               if (r.error_map().empty() || r.camera_in_p() < 0) return py::none();
                               const auto& c = r.state().config.camera;
                               return view(r.error_map().data() + r.camera_in_p(), {c.height, c.width}, self);
                             })
      .def_property_readonly(
          "banks",
          [](py::object self) {
            PyRun& r = self.cast<PyRun&>();
            const float* s = sim::sensed(r.state().world).data();
            py::dict d;
            for (const core::Bank& b : r.layout().banks)
              d[py::str(b.name)] = bank_view(s, b, b.s_offset, self);
            return d;
          },
          "S_t: bank name -> live read-only (height, width) view of its cells, in the senses' order.")
      .def_property_readonly(
          "prediction_banks",
          [](py::object self) -> py::object {
            PyRun& r = self.cast<PyRun&>();
            if (!r.network()) return py::none();
            const float* p = r.network()->prediction.data();
            py::dict d;
            for (const core::Bank& b : r.layout().banks) {
              if (b.predicted) d[py::str(b.name)] = bank_view(p, b, b.p_offset, self);
            }
            return d;
          },
          "P_t: predicted bank name -> live read-only (height, width) view of the network's prediction; None "
          "without a network.")
      .def_property_readonly("weights",
                             [](py::object self) -> py::object {
                               PyRun& r = self.cast<PyRun&>();
                               if (!r.network()) return py::none();
                               return weights(*r.network(), self);
                             })
      .def_property_readonly("heading",
                             [](PyRun& r) { return core::rad_to_deg(r.state().world.state.heading_rad); })
      .def_property_readonly(
          "position",
          [](PyRun& r) {
            const core::Vec2& p = r.state().world.state.robot_pos;
            return py::make_tuple(p.x, p.y);
          },
          "The developing robot's centre (x, y) in m (the arena's centre for a fixed robot).");

  bind_envs(m);
  bind_agent_run(m);

  m.def("run_session", &run_session, py::arg("config"), py::arg("out"), py::arg("seeds"), py::arg("jobs"),
        py::arg("force"), "autotelic run into `out` (GIL released).");
  m.def(
      "read_run",
      [](const std::string& dir) {
        io::RunFolder f;
        if (std::string e = io::read_run_folder(dir, f); !e.empty()) throw py::value_error(e);
        experiment::TrialColumnSet columns =
            io::trial_column_set(f.config, experiment::has_drive_measures(f.config), f.mix_parts);
        columns.bodies = f.bodies;
        return py::make_tuple(trials_columns(f.trials, 0, columns), f.config);
      },
      py::arg("dir"), "A finished run folder: (its trials.csv columns, its config).");
  m.def(
      "parse_trials_csv",
      [](const std::string& text, const std::string& path) {
        std::vector<experiment::TrialRecord> trials;
        experiment::TrialColumnSet columns;
        if (std::string e = io::parse_trials_csv(text, path, trials, columns); !e.empty())
          throw py::value_error(e);
        return trials_columns(trials, 0, columns);
      },
      py::arg("text"), py::arg("path"));
}
