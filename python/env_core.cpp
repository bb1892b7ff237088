// The environments' cores: EnvCore (one env, under autotelic.ArenaEnv) and VectorEnvCore (a batch, under
// autotelic.VectorArenaEnv), thin bindings over experiment/vector_env.hpp: a single env is a batch of one.
// experiment::write_env makes every info value; here they become Python's, with the C API and keys made
// once (they are on env.step's path). The observation is the camera image, (height, width), or with more
// senses than the camera (docs/how-to/senses.md) a dict of each bank's cells of S_t, name -> (height,
// width), in the senses' order.

#include "env_core.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <array>
#include <cstring>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "autotelic/core/choices.hpp"
#include "autotelic/experiment/env.hpp"
#include "autotelic/experiment/vector_env.hpp"
#include "autotelic/io/run_folder.hpp"
#include "autotelic/learn/reward.hpp"
#include "autotelic/sim/motor.hpp"
#include "autotelic/sim/senses/registry.hpp"

namespace py = pybind11;

namespace autotelic::python {

namespace {

using experiment::Config;
using RewardParts = std::vector<std::pair<std::string, double>>;

// The scaling `name` names (learn/reward.hpp); ValueError naming the known ones otherwise.
learn::RewardScaling reward_scaling(const std::string& name) {
  learn::RewardScaling scaling = learn::RewardScaling::kNone;
  if (!core::parse_named(learn::choices(scaling), name, scaling)) {
    throw py::value_error("reward_scale: expected one of " + core::names_of(learn::choices(scaling)) +
                          ", got \"" + name + "\"");
  }
  return scaling;
}

std::vector<experiment::RewardTerm> reward_terms(const RewardParts& parts, const Config& config) {
  std::vector<experiment::RewardTerm> terms;
  for (const auto& [name, weight] : parts) terms.push_back({name, weight});
  if (std::string e = experiment::check_reward(terms, config); !e.empty()) throw py::value_error(e);
  return terms;
}

// The banks of the observation: S's layout, or an empty one for the camera alone (a plain image).
core::BankLayout observed_banks(const Config& config) {
  if (sim::camera_alone(config.senses)) return {};
  return sim::make_bank_layout(config.senses, config.camera);
}

// A fresh (rows, cols) float32 array holding `data`.
py::array_t<float> copy_of(std::span<const float> data, int rows, int cols) {
  py::array_t<float> a({rows, cols});
  std::copy(data.begin(), data.end(), a.mutable_data());
  return a;
}

// The observation of `world`: a copy of the camera image, or with several banks a dict of copies of each
// bank's cells of S_t.
py::object observation_of(const sim::World& world, const core::BankLayout& banks) {
  if (banks.banks.empty()) {
    const core::Image& img = world.frame.image;
    return copy_of(img.data, img.height, img.width);
  }
  const std::span<const float> s = sim::sensed(world);
  py::dict d;
  for (const core::Bank& b : banks.banks)
    d[py::str(b.name)] = copy_of(s.subspan(b.s_offset, b.size()), b.height, b.width);
  return d;
}

// The camera image of `world` (a copy), what render() draws whatever the senses.
py::array camera_of(const sim::World& world) {
  const core::Image& img = world.frame.image;
  return copy_of(img.data, img.height, img.width);
}

// d[key] = value, taking the new reference `value`.
void set(PyObject* d, const py::str& key, PyObject* value) {
  PyDict_SetItem(d, key.ptr(), value);
  Py_DECREF(value);
}

void set(PyObject* d, const py::str& key, const py::object& value) {
  PyDict_SetItem(d, key.ptr(), value.ptr());
}

// The one check of actions, into turn[i] and (a mobile robot) drive[i] for i < n. A single env's action
// (`batch` false, n = 1): an integer motor level 0..8 (Python's, numpy's or a 0-d integer array; anything else
// raises TypeError), or a mobile robot's two integer levels (turn, drive) as a sequence or array of length 2
// (docs/how-to/drives.md). A batch's: (n,) motor levels, or (n, 2) for a mobile robot. Anything else wrong
// raises ValueError naming it.
void read_actions(py::handle action, bool batch, bool mobile, int n, std::span<int> turn,
                  std::span<int> drive) {
  PyObject* const obj = action.ptr();
  const auto type_of = [&] { return std::string(Py_TYPE(obj)->tp_name); };
  if (!batch && !mobile) {
    if (PyBool_Check(obj) || !PyIndex_Check(obj)) {
      throw py::type_error("action: expected an integer motor level 0..8, got " + type_of() + " " +
                           py::repr(action).cast<std::string>());
    }
    const long level = PyLong_AsLong(py::reinterpret_steal<py::object>(PyNumber_Index(obj)).ptr());
    if (level == -1 && PyErr_Occurred()) throw py::error_already_set();
    if (level < 0 || level > sim::kMotorBits) {
      throw py::value_error("action: expected a motor level 0..8, got " + std::to_string(level));
    }
    turn[0] = static_cast<int>(level);
    return;
  }
  if (!batch && (PyUnicode_Check(obj) || PyBytes_Check(obj) || PyDict_Check(obj) || PyAnySet_Check(obj))) {
    throw py::value_error("action: expected two integer levels (turn, drive), each 0..8, got " + type_of() +
                          " " + py::repr(action).cast<std::string>());
  }
  py::array a = py::array::ensure(action);
  if (!a) {
    if (batch) throw py::error_already_set();
    PyErr_Clear();
    throw py::value_error("action: expected two integer levels (turn, drive), each 0..8, got " + type_of());
  }
  const int columns = mobile ? 2 : 1;
  const bool shaped = batch ? a.ndim() == columns && a.shape(0) == n && (!mobile || a.shape(1) == 2)
                            : a.ndim() == 1 && a.shape(0) == 2;
  if (!shaped) {
    std::string shape = "(";
    for (py::ssize_t k = 0; k < a.ndim(); ++k) shape += (k ? ", " : "") + std::to_string(a.shape(k));
    shape += a.ndim() == 1 ? ",)" : ")";
    throw py::value_error(
        batch ? "actions: expected shape (" + std::to_string(n) + (mobile ? ", 2)" : ",)") + ", got " + shape
              : "action: expected two levels (turn, drive), shape (2,), got shape " + shape);
  }
  const char kind = a.dtype().kind();
  if (kind != 'i' && kind != 'u') {
    throw py::value_error(
        std::string(batch ? "actions: expected integer motor levels 0..8, got dtype "
                          : "action: expected integer levels (turn, drive) 0..8, got dtype ") +
        py::str(a.dtype()).cast<std::string>());
  }
  const auto ints = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
  const std::int64_t* p = ints.data();
  static constexpr const char* kGroup[2] = {"turn", "drive"};
  for (int i = 0; i < n; ++i) {
    for (int g = 0; g < columns; ++g) {
      const std::int64_t level = p[i * columns + g];
      if (level >= 0 && level <= sim::kMotorBits) continue;
      if (!batch) {
        throw py::value_error(std::string("action: expected a ") + kGroup[g] + " level 0..8, got " +
                              std::to_string(level));
      }
      const std::string what = !mobile ? "motor" : kGroup[g];
      throw py::value_error("actions: expected " + what + " levels 0..8, got " + std::to_string(level) +
                            " at env " + std::to_string(i));
    }
    turn[i] = static_cast<int>(p[i * columns]);
    if (mobile) drive[i] = static_cast<int>(p[i * columns + 1]);
  }
}

// A value of the buffers as a new Python reference.
PyObject* to_python(double v) { return PyFloat_FromDouble(v); }
PyObject* to_python(bool v) { return PyBool_FromLong(v); }
PyObject* to_python(std::int32_t v) { return PyLong_FromLong(v); }

struct Keys {
  py::str bearing{"bearing"}, visible{"visible"}, present{"present"}, leg{"leg"}, trial{"trial"},
      step{"step"}, bodies{"bodies"}, interest{"interest"}, tss{"tss"}, measures{"measures"};
  py::str r{"r"}, l{"l"};
  py::str leftward{"leftward"}, rightward{"rightward"};
  // Gymnasium's masks of a vector env's infos: "_" + key.
  py::str m_bearing{"_bearing"}, m_visible{"_visible"}, m_present{"_present"}, m_leg{"_leg"}, m_step{"_step"},
      m_bodies{"_bodies"}, m_interest{"_interest"}, m_tss{"_tss"}, m_measures{"_measures"};
  py::str m_r{"_r"}, m_l{"_l"};
  // The drives and the robot's place (experiment::for_each_drive_field), and their masks.
  std::array<py::str, experiment::kDriveFields> drives, m_drives;
  Keys() {
    std::size_t k = 0;
    experiment::for_each_drive_field([&](std::string_view name, auto, auto) {
      drives[k] = py::str(std::string(name));
      m_drives[k] = py::str("_" + std::string(name));
      ++k;
    });
  }
};

// A column of an episode's info["measures"] beside r and l: one of trials.csv's of an agent run in the env's
// world (io::agent_column_set) but trial, which a recorder numbers. Made once per env, with its key.
struct MeasureColumn {
  py::str key;
  const experiment::TrialColumnGroup* group;
  const experiment::TrialColumn* column;
  int item;
  /// Its value in `row` (an int column's exactly), as trials.csv writes it.
  double value(const experiment::TrialRecord& row) const { return group->value(*column, row, item); }
  bool integer() const { return column->kind == experiment::ColumnKind::kInt; }
};

// The one list of an episode's measures, for ArenaEnv's info and VectorArenaEnv's infos alike.
std::vector<MeasureColumn> measure_columns(const Config& config) {
  const experiment::TrialColumnSet set = io::agent_column_set(config);
  std::vector<MeasureColumn> out;
  for (const experiment::TrialColumnGroup* g : experiment::kCsvGroups) {
    for (int item = 0; item < g->repeats(set); ++item) {
      for (const experiment::TrialColumn& c : g->columns) {
        if (c.name == "trial") continue;
        out.push_back({py::str(g->column_name(c, set, item)), g, &c, item});
      }
    }
  }
  return out;
}

// One environment (ArenaEnv's core): a batch of one (experiment/vector_env.hpp), whose outputs go to buffers
// of its own, from which step() and info() make Python's values.
class EnvCore {
 public:
  EnvCore(const Config& config, const RewardParts& reward, const std::string& reward_scale, bool continuing)
      : vec_(config, reward_terms(reward, config), 1, 1, reward_scaling(reward_scale)),
        buffers_(1, 0, vec_.bodies, experiment::has_drive_measures(config)),
        out_(buffers_.out()),
        banks_(observed_banks(config)),
        drives_(experiment::has_drive_measures(config)),
        measures_(measure_columns(config)) {
    out_.obs = nullptr;  // observation() copies S from the world
    vec_.envs[0].continuing = continuing;
    for (const std::string& name : io::body_names(config)) names_.push_back(py::str(name));
  }

  // A new episode of run seed `seed`; with `restart` (a seeded reset) the module and the reward's scaling
  // are made new from it.
  py::object reset(std::uint64_t seed, bool restart) {
    const std::uint64_t seeds[1] = {seed};
    const std::uint8_t fresh[1] = {static_cast<std::uint8_t>(restart)};
    experiment::reset_all(vec_, seeds, out_, fresh);
    return observation();
  }

  py::tuple step(py::handle action) {
    const experiment::Env& env = vec_.envs[0];
    if (!env.run) throw std::runtime_error("step: call reset() first");
    if (!env.run->trials.empty())
      throw std::runtime_error("step: the episode ended (truncated); call reset()");
    read_actions(action, false, env.mobile, 1, levels_, drive_levels_);
    experiment::step_all(vec_, levels_, drive_levels_, no_reset_, out_);
    return py::make_tuple(observation(), buffers_.reward[0], false, buffers_.truncated[0], info());
  }

  py::dict info() const {
    const experiment::Env& env = vec_.envs[0];
    if (!env.run) throw std::runtime_error("info: call reset() first");
    const experiment::BatchBuffers& b = buffers_;
    py::dict d;
    PyObject* dp = d.ptr();
    if (vec_.leg_body) {  // without a leg body there is no bearing to give: 0 would read as "centred"
      set(dp, keys_.bearing, to_python(b.bearing_deg[0]));
      set(dp, keys_.visible, to_python(b.visible[0]));
    }
    set(dp, keys_.leg, b.leg[0] == 0 ? keys_.leftward : keys_.rightward);
    set(dp, keys_.trial, PyLong_FromLong(vec_.envs[0].run->trials_before + 1));  // the world's
    set(dp, keys_.step, to_python(b.step[0]));
    set(dp, keys_.interest, to_python(b.interest[0]));
    set(dp, keys_.tss, to_python(b.tss[0]));
    py::dict bodies;
    const std::size_t n = std::min(names_.size(), env.run->world.state.bodies.size());
    for (std::size_t i = 0; i < n; ++i) {
      py::dict m;
      set(m.ptr(), keys_.bearing, to_python(b.body_bearing_deg[i]));
      set(m.ptr(), keys_.visible, to_python(b.body_visible[i]));
      set(m.ptr(), keys_.present, to_python(b.body_present[i]));
      set(bodies.ptr(), names_[i], m);
    }
    set(dp, keys_.bodies, bodies);
    if (drives_) {
      std::size_t k = 0;
      experiment::for_each_drive_field([&](std::string_view, auto member, auto) {
        set(dp, keys_.drives[k++], to_python((out_.*member)[0]));
      });
    }
    if (b.ended[0]) {  // the episode ended: the trial's measures, its trials.csv row
      py::dict m;
      set(m.ptr(), keys_.r, to_python(b.episode_return[0]));
      set(m.ptr(), keys_.l, to_python(b.episode_length[0]));
      const experiment::TrialRecord& row = b.episode_row[0];
      for (const MeasureColumn& c : measures_) {
        const double v = c.value(row);
        set(m.ptr(), c.key,
            c.integer() ? PyLong_FromLongLong(static_cast<long long>(v)) : PyFloat_FromDouble(v));
      }
      set(dp, keys_.measures, m);
    }
    return d;
  }

  py::dict scene() const {
    if (!env().run) throw std::runtime_error("render: call reset() first");
    return scene_of(env());
  }

  // What render() draws: the wall, the developing robot (its place and heading) and every present body's
  // box (eaten food is absent).
  static py::dict scene_of(const experiment::Env& env) {
    const sim::World& w = env.run->world;
    py::list bodies;
    for (const sim::Body& b : w.state.bodies)
      if (b.present)
        bodies.append(py::make_tuple(b.pos.x, b.pos.y, b.heading_rad, b.length_m, b.width_m, b.gray));
    py::dict d;
    d["wall_radius"] = w.arena.wall_radius_m;
    d["heading"] = w.state.heading_rad;
    d["robot_pos"] = py::make_tuple(w.state.robot_pos.x, w.state.robot_pos.y);
    d["robot"] = py::make_tuple(w.arena.robot.length_m, w.arena.robot.width_m);
    d["bodies"] = bodies;
    return d;
  }

  py::object observation() const {
    if (!env().run) throw std::runtime_error("observation: call reset() first");
    return observation_of(env().run->world, banks_);
  }

  py::array camera() const {
    if (!env().run) throw std::runtime_error("render: call reset() first");
    return camera_of(env().run->world);
  }

  // P_t: the module's prediction of the observation the last step returned (a copy): the image, or with
  // several banks a dict of the predicted ones; None without a module.
  static py::object prediction_of(const experiment::Env& env, const core::BankLayout& banks) {
    if (!env.curiosity) return py::none();
    const std::span<const float> p = env.curiosity->net.prediction;
    if (banks.banks.empty()) return copy_of(p, env.config.camera.height, env.config.camera.width);
    py::dict d;
    for (const core::Bank& b : banks.banks) {
      if (b.predicted) d[py::str(b.name)] = copy_of(p.subspan(b.p_offset, b.size()), b.height, b.width);
    }
    return d;
  }

  py::object prediction() const { return prediction_of(env(), banks_); }
  void reset_curiosity() { experiment::reset_curiosity(vec_.envs[0]); }
  bool ready() const { return env().run != nullptr; }
  bool has_curiosity() const { return !env().curiosity_terms.empty(); }
  bool mobile() const { return env().mobile; }

 private:
  const experiment::Env& env() const { return vec_.envs[0]; }

  experiment::VectorEnv vec_;            ///< the batch of one
  experiment::BatchBuffers buffers_;     ///< its outputs (its observation aside)
  experiment::BatchOut out_;             ///< pointing at buffers_
  core::BankLayout banks_;               ///< the observation's banks; empty: the camera image alone
  bool drives_ = false;                  ///< the info holds the drives (experiment::has_drive_measures)
  std::vector<MeasureColumn> measures_;  ///< info["measures"]'s columns beside r and l
  std::array<int, 1> levels_{sim::kStopLevel}, drive_levels_{sim::kStopLevel};
  std::array<std::uint64_t, 1> no_reset_{
      0};  ///< the batch's reset seed, never used: step() refuses an ended episode
  std::vector<py::str> names_;
  Keys keys_;
};

// A batch of environments (VectorArenaEnv's core). Each step allocates its output arrays (the caller may
// keep them), then releases the GIL while the pool steps the envs into them.
class VectorEnvCore {
 public:
  VectorEnvCore(const Config& config, const RewardParts& reward, int num_envs, int threads,
                const std::string& reward_scale, bool continuing)
      : vec_(config, reward_terms(reward, config), num_envs, threads, reward_scaling(reward_scale)),
        n_(num_envs),
        buffers_(num_envs, 0, vec_.bodies, false),
        banks_(observed_banks(config)),
        mobile_(config.world.mobile.mobile),
        drives_(experiment::has_drive_measures(config)),
        measures_(measure_columns(config)) {
    for (const std::string& name : io::body_names(config)) {
      names_.push_back(py::str(name));
      body_masks_.push_back(py::str("_" + name));
    }
    for (const MeasureColumn& c : measures_)
      measure_masks_.push_back(py::str("_" + c.key.cast<std::string>()));
    all_ = py::array_t<bool>(n_);
    std::fill(all_.mutable_data(), all_.mutable_data() + n_, true);
    py::detail::array_proxy(all_.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    none_ = py::array_t<bool>(n_);
    std::fill(none_.mutable_data(), none_.mutable_data() + n_, false);
    py::detail::array_proxy(none_.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    for (experiment::Env& e : vec_.envs) e.continuing = continuing;
    levels_.assign(n_, sim::kStopLevel);
    if (mobile_) drive_levels_.assign(n_, sim::kStopLevel);
    const auto& c = config.camera;
    height_ = c.height;
    width_ = c.width;
  }

  // Every env reset with its seed; env i's module and reward scaling made new where restart[i] (its seed
  // was given).
  py::tuple reset(const py::array_t<std::uint64_t, py::array::c_style>& seeds,
                  const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& restart) {
    if (seeds.ndim() != 1 || seeds.shape(0) != n_)
      throw py::value_error("seed: expected " + std::to_string(n_) + " seeds, got " +
                            std::to_string(seeds.size()));
    if (restart.ndim() != 1 || restart.shape(0) != n_)
      throw py::value_error("restart: expected " + std::to_string(n_) + " flags, got " +
                            std::to_string(restart.size()));
    Batch b = allocate();
    {
      py::gil_scoped_release release;
      experiment::reset_all(vec_, {seeds.data(), static_cast<std::size_t>(n_)}, b.out,
                            {restart.data(), static_cast<std::size_t>(n_)});
    }
    started_ = true;
    return py::make_tuple(batched_obs(b.obs), infos(b));
  }

  py::tuple step(py::handle actions, const py::array_t<std::uint64_t, py::array::c_style>& reset_seeds) {
    if (!started_) throw std::runtime_error("step: call reset() first");
    read_actions(actions, true, mobile_, n_, levels_, drive_levels_);
    if (reset_seeds.ndim() != 1 || reset_seeds.shape(0) != n_)
      throw py::value_error("reset_seeds: expected " + std::to_string(n_) + " seeds");
    Batch b = allocate();
    {
      py::gil_scoped_release release;
      experiment::step_all(vec_, levels_, drive_levels_, {reset_seeds.data(), static_cast<std::size_t>(n_)},
                           b.out);
    }
    return py::make_tuple(batched_obs(b.obs), b.reward, none_, b.truncated, infos(b));
  }

  // Which envs the next step resets (their episode ended at the last step).
  py::array_t<bool> autoreset() const {
    py::array_t<bool> a(n_);
    for (int i = 0; i < n_; ++i) a.mutable_data()[i] = vec_.autoreset[i] != 0;
    return a;
  }

  bool any_autoreset() const {
    return std::any_of(vec_.autoreset.begin(), vec_.autoreset.end(), [](std::uint8_t x) { return x != 0; });
  }

  void reset_curiosity(std::optional<int> index) {
    if (index) {
      experiment::reset_curiosity(vec_.envs[checked_index(*index)]);
      return;
    }
    for (experiment::Env& e : vec_.envs) experiment::reset_curiosity(e);
  }

  py::object prediction(int index) const {
    return EnvCore::prediction_of(vec_.envs[checked_index(index)], banks_);
  }

  py::dict scene(int index) const {
    const experiment::Env& e = vec_.envs[checked_index(index)];
    if (!e.run) throw std::runtime_error("render: call reset() first");
    return EnvCore::scene_of(e);
  }

  py::object observation(int index) const {
    const experiment::Env& e = vec_.envs[checked_index(index)];
    if (!e.run) throw std::runtime_error("observation: call reset() first");
    return observation_of(e.run->world, banks_);
  }

  py::array camera(int index) const {
    const experiment::Env& e = vec_.envs[checked_index(index)];
    if (!e.run) throw std::runtime_error("render: call reset() first");
    return camera_of(e.run->world);
  }

  std::vector<std::string> body_names() const { return io::body_names(vec_.envs[0].config); }
  int num_envs() const { return n_; }
  bool mobile() const { return mobile_; }
  int threads() const { return vec_.pool.threads(); }
  int threads_in_use() const { return vec_.pool.threads_in_use(); }

 private:
  // One step's outputs: numpy arrays handed to the caller, beside the per-body and per-episode values, which
  // the step writes into the core's own buffers_ (copied out after it: fewer arrays made per step).
  struct Batch {
    py::array_t<float> obs;
    py::array_t<double> reward, bearing, interest, tss;
    py::array_t<bool> truncated, visible;
    py::array_t<std::int8_t> leg;
    py::array_t<std::int32_t> step;
    std::array<py::object, experiment::kDriveFields> drives;  ///< experiment::for_each_drive_field's order
    experiment::BatchOut out;
  };

  int checked_index(int index) const {
    if (index < 0 || index >= n_)
      throw py::index_error("env index " + std::to_string(index) + " out of range 0.." +
                            std::to_string(n_ - 1));
    return index;
  }

  Batch allocate() {
    Batch b;
    const py::ssize_t n = n_;
    b.obs = banks_.banks.empty()
                ? py::array_t<float>({n, static_cast<py::ssize_t>(height_), static_cast<py::ssize_t>(width_)})
                : py::array_t<float>({n, static_cast<py::ssize_t>(banks_.s_size)});
    b.reward = py::array_t<double>(n);
    b.truncated = py::array_t<bool>(n);
    b.bearing = py::array_t<double>(n);
    b.visible = py::array_t<bool>(n);
    b.leg = py::array_t<std::int8_t>(n);
    b.step = py::array_t<std::int32_t>(n);
    b.interest = py::array_t<double>(n);
    b.tss = py::array_t<double>(n);
    experiment::BatchOut& o = b.out;
    o = buffers_.out();  // the per-body and per-episode values; the rest are the caller's arrays
    o.terminated = nullptr;
    o.obs = b.obs.mutable_data();
    o.reward = b.reward.mutable_data();
    o.truncated = b.truncated.mutable_data();
    o.bearing_deg = b.bearing.mutable_data();
    o.visible = b.visible.mutable_data();
    o.leg = b.leg.mutable_data();
    o.step = b.step.mutable_data();
    o.interest = b.interest.mutable_data();
    o.tss = b.tss.mutable_data();
    if (drives_) {
      std::size_t k = 0;
      experiment::for_each_drive_field([&](std::string_view, auto member, auto) {
        using T = std::remove_pointer_t<std::remove_reference_t<decltype(o.*member)>>;
        py::array_t<T> a(n);
        o.*member = a.mutable_data();
        b.drives[k++] = std::move(a);
      });
    }
    return b;
  }

  // The batch's observations: `obs` itself (n, height, width) for the camera alone, else a dict of each
  // bank's (n, height, width) views into `obs` (n, S's cells), which they keep alive.
  py::object batched_obs(const py::array_t<float>& obs) const {
    if (banks_.banks.empty()) return obs;
    py::dict d;
    const auto f = static_cast<py::ssize_t>(sizeof(float));
    for (const core::Bank& b : banks_.banks) {
      d[py::str(b.name)] = py::array(py::dtype::of<float>(),
                                     {static_cast<py::ssize_t>(n_), static_cast<py::ssize_t>(b.height),
                                      static_cast<py::ssize_t>(b.width)},
                                     {f * banks_.s_size, f * b.width, f}, obs.data() + b.s_offset, obs);
    }
    return d;
  }

  // A fresh array of n values copied from `from` (bools are stored as bytes of 0 or 1).
  template <class T, class S = T>
  py::array_t<T> copied(const S* from) const {
    py::array_t<T> a(n_);
    std::memcpy(a.mutable_data(), from, sizeof(T) * n_);
    return a;
  }

  // The leg as ArenaEnv names it, an array of str.
  py::array leg_names(const py::array_t<std::int8_t>& leg) const {
    py::array out(leg_dtype_, std::vector<py::ssize_t>{n_});
    auto* p = static_cast<char32_t*>(out.mutable_data());
    static constexpr std::u32string_view kNames[2] = {U"leftward\0", U"rightward"};
    for (int i = 0; i < n_; ++i)
      std::memcpy(p + 9 * i, kNames[leg.data()[i] != 0].data(), 9 * sizeof(char32_t));
    return out;
  }

  // Gymnasium's vector infos: a dict of arrays, each key beside its mask "_key".
  py::dict infos(const Batch& b) {
    py::dict d;
    PyObject* dp = d.ptr();
    const py::object all = all_;
    const std::size_t n = n_;
    if (vec_.leg_body) {  // without a leg body there is no bearing to give: 0 would read as "centred"
      set(dp, keys_.bearing, b.bearing);
      set(dp, keys_.m_bearing, all);
      set(dp, keys_.visible, b.visible);
      set(dp, keys_.m_visible, all);
    }
    set(dp, keys_.leg, leg_names(b.leg));
    set(dp, keys_.m_leg, all);
    set(dp, keys_.step, b.step);
    set(dp, keys_.m_step, all);
    set(dp, keys_.interest, b.interest);
    set(dp, keys_.m_interest, all);
    set(dp, keys_.tss, b.tss);
    set(dp, keys_.m_tss, all);
    py::dict bodies;
    for (std::size_t k = 0; k < names_.size(); ++k) {
      py::dict m;
      set(m.ptr(), keys_.bearing, copied<double>(buffers_.body_bearing_deg.data() + k * n));
      set(m.ptr(), keys_.m_bearing, all);
      set(m.ptr(), keys_.visible, copied<bool>(buffers_.body_visible.get() + k * n));
      set(m.ptr(), keys_.m_visible, all);
      set(m.ptr(), keys_.present, copied<bool>(buffers_.body_present.get() + k * n));
      set(m.ptr(), keys_.m_present, all);
      set(bodies.ptr(), names_[k], m);
      set(bodies.ptr(), body_masks_[k], all);
    }
    set(dp, keys_.bodies, bodies);
    set(dp, keys_.m_bodies, all);
    if (drives_) {
      for (std::size_t k = 0; k < b.drives.size(); ++k) {
        set(dp, keys_.drives[k], b.drives[k]);
        set(dp, keys_.m_drives[k], all);
      }
    }
    experiment::BatchBuffers& e = buffers_;
    if (std::any_of(e.ended.get(), e.ended.get() + n, [](bool ended) { return ended; })) {
      // The measures of the envs whose episode ended, each its trials.csv row; 0 elsewhere.
      for (std::size_t i = 0; i < n; ++i) {
        if (e.ended[i]) continue;
        e.episode_return[i] = 0.0;
        e.episode_length[i] = 0;
        e.episode_row[i] = experiment::TrialRecord{};
      }
      py::dict m;
      const py::object mask = copied<bool>(e.ended.get());
      set(m.ptr(), keys_.r, copied<double>(e.episode_return.data()));
      set(m.ptr(), keys_.m_r, mask);
      set(m.ptr(), keys_.l, copied<std::int32_t>(e.episode_length.data()));
      set(m.ptr(), keys_.m_l, mask);
      for (std::size_t k = 0; k < measures_.size(); ++k) {
        const MeasureColumn& c = measures_[k];
        if (c.integer()) {
          py::array_t<std::int64_t> a(n_);
          for (std::size_t i = 0; i < n; ++i)
            a.mutable_data()[i] = e.ended[i] ? static_cast<std::int64_t>(c.value(e.episode_row[i])) : 0;
          set(m.ptr(), c.key, a);
        } else {
          py::array_t<double> a(n_);
          for (std::size_t i = 0; i < n; ++i)
            a.mutable_data()[i] = e.ended[i] ? c.value(e.episode_row[i]) : 0.0;
          set(m.ptr(), c.key, a);
        }
        set(m.ptr(), measure_masks_[k], mask);
      }
      set(dp, keys_.measures, m);
      set(dp, keys_.m_measures, mask);
    }
    return d;
  }

  experiment::VectorEnv vec_;
  int n_ = 0, height_ = 0, width_ = 0;
  experiment::BatchBuffers buffers_;  ///< the per-body and per-episode outputs, copied out after each step
  core::BankLayout banks_;            ///< the observation's banks; empty: the camera image alone
  bool mobile_ = false;               ///< robot.mobile: an action is (turn, drive)
  bool drives_ = false;               ///< the infos hold the drives (experiment::has_drive_measures)
  bool started_ = false;
  std::vector<int> levels_;
  std::vector<int> drive_levels_;  ///< a mobile robot's (empty for a fixed one)
  py::array_t<bool> all_;          ///< every env: the masks of the keys every env has (read-only, shared)
  py::array_t<bool> none_;         ///< no env: the terminations (never terminated; read-only, shared)
  py::dtype leg_dtype_{"<U9"};
  std::vector<MeasureColumn> measures_;                      ///< infos["measures"]'s columns beside r and l
  std::vector<py::str> names_, body_masks_, measure_masks_;  ///< made once, not per step
  Keys keys_;
};

}  // namespace

void bind_envs(py::module_& m) {
  m.def(
      "default_reward",
      [](const Config& config) {
        RewardParts parts;
        for (const experiment::RewardTerm& t : experiment::default_reward(config))
          parts.emplace_back(t.name, t.weight);
        return parts;
      },
      py::arg("config"),
      "The reward of an env of `config` given none: [(\"score\", 1.0)] where a body carries the legs, else "
      "the config's learning.signal (a mix: its parts), as [(name, weight), ...].");
  py::class_<EnvCore>(m, "EnvCore", "One environment's core (experiment/env.hpp): ArenaEnv's.")
      .def(py::init<const Config&, const RewardParts&, const std::string&, bool>(), py::arg("config"),
           py::arg("reward"), py::arg("reward_scale") = "none", py::arg("continuing") = false)
      .def("reset", &EnvCore::reset, py::arg("seed"), py::arg("restart") = false,
           "A new episode of run seed `seed`; its first observation. With `restart` the curiosity module and "
           "the reward's scaling are made new from `seed`, else they keep learning.")
      .def("step", &EnvCore::step, py::arg("action"), "(obs, reward, terminated, truncated, info).")
      .def("info", &EnvCore::info, "The info dict of the current step.")
      .def("scene", &EnvCore::scene, "What render() draws.")
      .def("observation", &EnvCore::observation,
           "The current observation (a copy): the camera image, or a dict of the banks of S_t.")
      .def("camera", &EnvCore::camera, "The current camera image (a copy), whatever the senses.")
      .def("prediction", &EnvCore::prediction,
           "The curiosity module's last prediction (the image, or a dict of the predicted banks), or None.")
      .def("reset_curiosity", &EnvCore::reset_curiosity, "The module made again from the last reset's seed.")
      .def_property_readonly("ready", &EnvCore::ready)
      .def_property_readonly("has_curiosity", &EnvCore::has_curiosity)
      .def_property_readonly("mobile", &EnvCore::mobile);

  py::class_<VectorEnvCore>(m, "VectorEnvCore",
                            "A batch of environments (experiment/vector_env.hpp): VectorArenaEnv's core.")
      .def(py::init<const Config&, const RewardParts&, int, int, const std::string&, bool>(),
           py::arg("config"), py::arg("reward"), py::arg("num_envs"), py::arg("threads"),
           py::arg("reward_scale") = "none", py::arg("continuing") = false)
      .def(
          "reset", &VectorEnvCore::reset, py::arg("seeds"), py::arg("restart"),
          "Every env reset with its seed: (obs, infos). Env i's curiosity module and reward scaling are made "
          "new from its seed where restart[i], else they keep learning.")
      .def("step", &VectorEnvCore::step, py::arg("actions"), py::arg("reset_seeds"),
           "One step of every env (GIL released): (obs, rewards, terminations, truncations, infos).")
      .def("autoreset", &VectorEnvCore::autoreset, "Which envs the next step resets.")
      .def("any_autoreset", &VectorEnvCore::any_autoreset, "Whether the next step resets any env.")
      .def("reset_curiosity", &VectorEnvCore::reset_curiosity, py::arg("index") = py::none(),
           "Env `index`'s curiosity module (every env's without one) made again.")
      .def("prediction", &VectorEnvCore::prediction, py::arg("index"),
           "Env `index`'s module's last prediction, or None.")
      .def("scene", &VectorEnvCore::scene, py::arg("index"), "What render() draws of env `index`.")
      .def("observation", &VectorEnvCore::observation, py::arg("index"),
           "Env `index`'s current observation (a copy).")
      .def("camera", &VectorEnvCore::camera, py::arg("index"), "Env `index`'s camera image (a copy).")
      .def_property_readonly("body_names", &VectorEnvCore::body_names)
      .def_property_readonly("num_envs", &VectorEnvCore::num_envs)
      .def_property_readonly("mobile", &VectorEnvCore::mobile)
      .def_property_readonly("threads", &VectorEnvCore::threads)
      .def_property_readonly("threads_in_use", &VectorEnvCore::threads_in_use);
}

}  // namespace autotelic::python
