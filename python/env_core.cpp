// The environments' cores: EnvCore (one env, under autotelic.ArenaEnv) and VectorEnvCore (a batch, under
// autotelic.VectorArenaEnv), thin bindings over experiment/env.hpp and experiment/vector_env.hpp. Their
// infos are built with the C API and keys made once: they are on env.step's path. The observation is the
// camera image, (height, width), or with more senses than the camera (docs/how-to/senses.md) a dict of each
// bank's cells of S_t, name -> (height, width), in the senses' order.

#include "env_core.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <array>
#include <cstring>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "autotelic/experiment/env.hpp"
#include "autotelic/experiment/vector_env.hpp"
#include "autotelic/io/run_folder.hpp"
#include "autotelic/sim/motor.hpp"
#include "autotelic/sim/senses/registry.hpp"

namespace py = pybind11;

namespace autotelic::python {

namespace {

using experiment::Config;
using RewardParts = std::vector<std::pair<std::string, double>>;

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

double to_deg(double rad) { return rad * 180.0 / std::numbers::pi; }

// The motor level an action names: an integer (Python's, numpy's or a 0-d integer array) in 0..8.
int motor_level(PyObject* action) {
  if (PyBool_Check(action) || !PyIndex_Check(action)) {
    throw py::type_error("action: expected an integer motor level 0..8, got " +
                         std::string(Py_TYPE(action)->tp_name) + " " + py::repr(action).cast<std::string>());
  }
  const long level = PyLong_AsLong(py::reinterpret_steal<py::object>(PyNumber_Index(action)).ptr());
  if (level == -1 && PyErr_Occurred()) throw py::error_already_set();
  if (level < 0 || level > sim::kMotorBits) {
    throw py::value_error("action: expected a motor level 0..8, got " + std::to_string(level));
  }
  return static_cast<int>(level);
}

// A mobile robot's action (docs/how-to/drives.md): two integer levels (turn, drive), each 0..8, as a sequence
// or array of length 2. Anything else raises ValueError naming what is wrong.
std::array<int, 2> motor_levels(py::handle action) {
  if (PyUnicode_Check(action.ptr()) || PyBytes_Check(action.ptr()) || PyDict_Check(action.ptr()) ||
      PyAnySet_Check(action.ptr())) {
    throw py::value_error("action: expected two integer levels (turn, drive), each 0..8, got " +
                          std::string(Py_TYPE(action.ptr())->tp_name) + " " +
                          py::repr(action).cast<std::string>());
  }
  py::array a = py::array::ensure(action);
  if (!a) {
    PyErr_Clear();
    throw py::value_error("action: expected two integer levels (turn, drive), each 0..8, got " +
                          std::string(Py_TYPE(action.ptr())->tp_name));
  }
  if (a.ndim() != 1 || a.shape(0) != 2) {
    std::string shape = "(";
    for (py::ssize_t k = 0; k < a.ndim(); ++k) shape += (k ? ", " : "") + std::to_string(a.shape(k));
    shape += a.ndim() == 1 ? ",)" : ")";
    throw py::value_error("action: expected two levels (turn, drive), shape (2,), got shape " + shape);
  }
  const char kind = a.dtype().kind();
  if (kind != 'i' && kind != 'u') {
    throw py::value_error("action: expected integer levels (turn, drive) 0..8, got dtype " +
                          py::str(a.dtype()).cast<std::string>());
  }
  const auto ints = py::array_t<std::int64_t, py::array::forcecast>::ensure(a);
  static constexpr const char* kGroup[2] = {"turn", "drive"};
  std::array<int, 2> out{};
  for (int g = 0; g < 2; ++g) {
    const std::int64_t level = ints.at(g);
    if (level < 0 || level > sim::kMotorBits) {
      throw py::value_error(std::string("action: expected a ") + kGroup[g] + " level 0..8, got " +
                            std::to_string(level));
    }
    out[g] = static_cast<int>(level);
  }
  return out;
}

struct Keys {
  py::str bearing{"bearing"}, visible{"visible"}, present{"present"}, leg{"leg"}, trial{"trial"},
      step{"step"}, bodies{"bodies"}, interest{"interest"}, tss{"tss"}, measures{"measures"};
  py::str r{"r"}, l{"l"}, score{"score"};
  py::str leftward{"leftward"}, rightward{"rightward"};
  // Gymnasium's masks of a vector env's infos: "_" + key.
  py::str m_bearing{"_bearing"}, m_visible{"_visible"}, m_present{"_present"}, m_leg{"_leg"}, m_step{"_step"},
      m_bodies{"_bodies"}, m_interest{"_interest"}, m_tss{"_tss"}, m_measures{"_measures"};
  py::str m_r{"_r"}, m_l{"_l"}, m_score{"_score"};
  // The drives and the robot's place (docs/how-to/drives.md), in the order of drive_keys(), and their masks.
  std::array<py::str, 9> drives{py::str("energy"),    py::str("pain"),   py::str("restless"),
                                py::str("wellbeing"), py::str("bumped"), py::str("meals"),
                                py::str("moved_m"),   py::str("x_m"),    py::str("y_m")};
  std::array<py::str, 9> m_drives{py::str("_energy"),    py::str("_pain"),   py::str("_restless"),
                                  py::str("_wellbeing"), py::str("_bumped"), py::str("_meals"),
                                  py::str("_moved_m"),   py::str("_x_m"),    py::str("_y_m")};
};

// The drives' info values of `world`, in Keys::drives' order, as new references.
std::array<PyObject*, 9> drive_values(const sim::World& world) {
  const sim::ArenaState& st = world.state;
  return {PyFloat_FromDouble(st.drives.energy),   PyFloat_FromDouble(st.drives.pain),
          PyFloat_FromDouble(st.drives.restless), PyFloat_FromDouble(st.drives.wellbeing),
          PyBool_FromLong(st.events.bumped),      PyLong_FromLong(st.events.meals),
          PyFloat_FromDouble(st.events.moved_m),  PyFloat_FromDouble(st.robot_pos.x),
          PyFloat_FromDouble(st.robot_pos.y)};
}

// One environment (ArenaEnv's core).
class EnvCore {
 public:
  EnvCore(const Config& config, const RewardParts& reward)
      : env_(experiment::make_env(config, reward_terms(reward, config))),
        banks_(observed_banks(config)),
        drives_(experiment::has_drive_measures(config)) {
    for (const std::string& name : io::body_names(config)) {
      names_.push_back(py::str(name));
      attention_keys_.push_back(py::str("attention_" + name));
    }
  }

  py::object reset(std::uint64_t seed) {
    experiment::reset_env(env_, seed);
    return observation();
  }

  py::tuple step(py::handle action) {
    if (!env_.run) throw std::runtime_error("step: call reset() first");
    if (!env_.run->trials.empty())
      throw std::runtime_error("step: the episode ended (truncated); call reset()");
    experiment::EnvStep s;
    if (env_.mobile) {
      const std::array<int, 2> levels = motor_levels(action);
      s = experiment::step_env(env_, levels[0], levels[1]);
    } else {
      s = experiment::step_env(env_, motor_level(action.ptr()));
    }
    return py::make_tuple(observation(), s.reward, false, s.truncated, info());
  }

  py::dict info() const {
    if (!env_.run) throw std::runtime_error("info: call reset() first");
    const experiment::RunState& run = *env_.run;
    const sim::World& world = run.world;
    py::dict d;
    PyObject* dp = d.ptr();
    set(dp, keys_.bearing, PyFloat_FromDouble(to_deg(sim::seen_decoy_bearing_rad(world))));
    set(dp, keys_.visible, PyBool_FromLong(sim::decoy_in_view(world)));
    set(dp, keys_.leg, world.state.leg == sim::Leg::kLeftward ? keys_.leftward : keys_.rightward);
    set(dp, keys_.trial, PyLong_FromLong(1));
    set(dp, keys_.step, PyLong_FromLong(run.in_trial || !run.trials.empty() ? run.step_in_trial : 0));
    set(dp, keys_.interest, PyFloat_FromDouble(env_.last.interest));
    set(dp, keys_.tss, PyFloat_FromDouble(env_.last.tss));
    py::dict bodies;
    const std::size_t n = std::min(names_.size(), world.state.bodies.size());
    for (std::size_t i = 0; i < n; ++i) {
      py::dict m;
      set(m.ptr(), keys_.bearing,
          PyFloat_FromDouble(to_deg(sim::seen_bearing_rad(world, static_cast<int>(i)))));
      set(m.ptr(), keys_.visible, PyBool_FromLong(sim::in_view(world, static_cast<int>(i))));
      set(m.ptr(), keys_.present, PyBool_FromLong(world.state.bodies[i].present));
      set(bodies.ptr(), names_[i], m);
    }
    set(dp, keys_.bodies, bodies);
    if (drives_) {
      const std::array<PyObject*, 9> values = drive_values(world);
      for (std::size_t k = 0; k < values.size(); ++k) set(dp, keys_.drives[k], values[k]);
    }
    if (!run.trials.empty()) {  // the episode ended: the trial's measures
      const experiment::TrialRecord& row = run.trials.back();
      py::dict m;
      set(m.ptr(), keys_.r, PyFloat_FromDouble(env_.episode_return));
      set(m.ptr(), keys_.l, PyLong_FromLong(row.steps));
      set(m.ptr(), keys_.score, PyFloat_FromDouble(row.score));
      set(m.ptr(), keys_.visible, PyFloat_FromDouble(row.visible));
      for (std::size_t b = 0; b < std::min<std::size_t>(attention_keys_.size(), row.bodies); ++b)
        set(m.ptr(), attention_keys_[b], PyFloat_FromDouble(row.body[b].attention));
      set(dp, keys_.measures, m);
    }
    return d;
  }

  py::dict scene() const {
    if (!env_.run) throw std::runtime_error("render: call reset() first");
    return scene_of(env_);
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
    if (!env_.run) throw std::runtime_error("observation: call reset() first");
    return observation_of(env_.run->world, banks_);
  }

  py::array camera() const {
    if (!env_.run) throw std::runtime_error("render: call reset() first");
    return camera_of(env_.run->world);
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

  py::object prediction() const { return prediction_of(env_, banks_); }
  void reset_curiosity() { experiment::reset_curiosity(env_); }
  bool ready() const { return env_.run != nullptr; }
  bool has_curiosity() const { return !env_.curiosity_terms.empty(); }
  bool mobile() const { return env_.mobile; }

 private:
  experiment::Env env_;
  core::BankLayout banks_;  ///< the observation's banks; empty: the camera image alone
  bool drives_ = false;     ///< the info holds the drives (experiment::has_drive_measures)
  std::vector<py::str> names_, attention_keys_;
  Keys keys_;
};

// A batch of environments (VectorArenaEnv's core). Each step allocates its output arrays (the caller may
// keep them), then releases the GIL while the pool steps the envs into them.
class VectorEnvCore {
 public:
  VectorEnvCore(const Config& config, const RewardParts& reward, int num_envs, int threads)
      : vec_(config, reward_terms(reward, config), num_envs, threads),
        n_(num_envs),
        banks_(observed_banks(config)),
        mobile_(config.world.mobile.mobile),
        drives_(experiment::has_drive_measures(config)) {
    for (const std::string& name : io::body_names(config)) {
      names_.push_back(py::str(name));
      attention_keys_.push_back(py::str("attention_" + name));
      attention_masks_.push_back(py::str("_attention_" + name));
    }
    all_ = py::array_t<bool>(n_);
    std::fill(all_.mutable_data(), all_.mutable_data() + n_, true);
    py::detail::array_proxy(all_.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    none_ = py::array_t<bool>(n_);
    std::fill(none_.mutable_data(), none_.mutable_data() + n_, false);
    py::detail::array_proxy(none_.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    const std::size_t n = n_, nb = names_.size();
    body_bearing_.assign(nb * n, 0.0);
    body_visible_.assign(nb * n, 0);
    body_present_.assign(nb * n, 0);
    ended_.assign(n, 0);
    ep_return_.assign(n, 0.0);
    ep_score_.assign(n, 0.0);
    ep_visible_.assign(n, 0.0);
    ep_length_.assign(n, 0);
    ep_attention_.assign(nb * n, 0.0);
    levels_.assign(n_, sim::kStopLevel);
    if (mobile_) drive_levels_.assign(n_, sim::kStopLevel);
    const auto& c = config.camera;
    height_ = c.height;
    width_ = c.width;
  }

  py::tuple reset(const py::array_t<std::uint64_t, py::array::c_style>& seeds) {
    if (seeds.ndim() != 1 || seeds.shape(0) != n_)
      throw py::value_error("seed: expected " + std::to_string(n_) + " seeds, got " +
                            std::to_string(seeds.size()));
    Batch b = allocate();
    {
      py::gil_scoped_release release;
      experiment::reset_all(vec_, {seeds.data(), static_cast<std::size_t>(n_)}, b.out);
    }
    started_ = true;
    return py::make_tuple(batched_obs(b.obs), infos(b));
  }

  py::tuple step(py::handle actions, const py::array_t<std::uint64_t, py::array::c_style>& reset_seeds) {
    if (!started_) throw std::runtime_error("step: call reset() first");
    read_levels(actions);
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

 private:
  // One step's outputs: numpy arrays handed to the caller, beside the per-body and per-episode values, which
  // the step writes into the core's own buffers (copied out after it: fewer arrays made per step).
  struct Batch {
    py::array_t<float> obs;
    py::array_t<double> reward, bearing, interest, tss;
    py::array_t<bool> truncated, visible;
    py::array_t<std::int8_t> leg;
    py::array_t<std::int32_t> step;
    // The drives (a config with drives measures): energy, pain, restless, wellbeing, moved_m, x_m, y_m
    // (Keys::drives' order without bumped and meals), bumped, meals.
    std::array<py::array_t<double>, 7> drives;
    py::array_t<bool> bumped;
    py::array_t<std::int32_t> meals;
    experiment::BatchOut out;
  };

  int checked_index(int index) const {
    if (index < 0 || index >= n_)
      throw py::index_error("env index " + std::to_string(index) + " out of range 0.." +
                            std::to_string(n_ - 1));
    return index;
  }

  // The actions into levels_ (and a mobile robot's drive_levels_): (n,) motor levels, or for a mobile
  // robot (n, 2) levels (turn, drive), every one an integer 0..8; anything else raises ValueError.
  void read_levels(py::handle actions) {
    py::array a = py::array::ensure(actions);
    if (!a) throw py::error_already_set();
    const int columns = mobile_ ? 2 : 1;
    if (a.ndim() != columns || a.shape(0) != n_ || (mobile_ && a.shape(1) != 2)) {
      std::string shape = "(";
      for (py::ssize_t k = 0; k < a.ndim(); ++k) shape += (k ? ", " : "") + std::to_string(a.shape(k));
      shape += a.ndim() == 1 ? ",)" : ")";
      throw py::value_error("actions: expected shape (" + std::to_string(n_) + (mobile_ ? ", 2)" : ",)") +
                            ", got " + shape);
    }
    const char kind = a.dtype().kind();
    if (kind != 'i' && kind != 'u') {
      throw py::value_error("actions: expected integer motor levels 0..8, got dtype " +
                            py::str(a.dtype()).cast<std::string>());
    }
    const auto ints = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
    const std::int64_t* p = ints.data();
    for (int i = 0; i < n_; ++i) {
      for (int g = 0; g < columns; ++g) {
        const std::int64_t level = p[i * columns + g];
        if (level < 0 || level > sim::kMotorBits) {
          const std::string what = !mobile_ ? "motor levels" : g == 0 ? "turn levels" : "drive levels";
          throw py::value_error("actions: expected " + what + " 0..8, got " + std::to_string(level) +
                                " at env " + std::to_string(i));
        }
      }
      levels_[i] = static_cast<int>(p[i * columns]);
      if (mobile_) drive_levels_[i] = static_cast<int>(p[i * columns + 1]);
    }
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
    o.obs = b.obs.mutable_data();
    o.reward = b.reward.mutable_data();
    o.truncated = b.truncated.mutable_data();
    o.bearing_deg = b.bearing.mutable_data();
    o.visible = b.visible.mutable_data();
    o.leg = b.leg.mutable_data();
    o.step = b.step.mutable_data();
    o.interest = b.interest.mutable_data();
    o.tss = b.tss.mutable_data();
    o.body_bearing_deg = body_bearing_.data();
    o.body_visible = reinterpret_cast<bool*>(body_visible_.data());
    o.body_present = reinterpret_cast<bool*>(body_present_.data());
    o.ended = reinterpret_cast<bool*>(ended_.data());
    o.episode_return = ep_return_.data();
    o.episode_length = ep_length_.data();
    o.episode_score = ep_score_.data();
    o.episode_visible = ep_visible_.data();
    o.episode_attention = ep_attention_.data();
    if (drives_) {
      for (py::array_t<double>& a : b.drives) a = py::array_t<double>(n);
      b.bumped = py::array_t<bool>(n);
      b.meals = py::array_t<std::int32_t>(n);
      o.energy = b.drives[0].mutable_data();
      o.pain = b.drives[1].mutable_data();
      o.restless = b.drives[2].mutable_data();
      o.wellbeing = b.drives[3].mutable_data();
      o.moved_m = b.drives[4].mutable_data();
      o.x_m = b.drives[5].mutable_data();
      o.y_m = b.drives[6].mutable_data();
      o.bumped = b.bumped.mutable_data();
      o.meals = b.meals.mutable_data();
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
    set(dp, keys_.bearing, b.bearing);
    set(dp, keys_.m_bearing, all);
    set(dp, keys_.visible, b.visible);
    set(dp, keys_.m_visible, all);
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
      set(m.ptr(), keys_.bearing, copied<double>(body_bearing_.data() + k * n));
      set(m.ptr(), keys_.m_bearing, all);
      set(m.ptr(), keys_.visible, copied<bool>(body_visible_.data() + k * n));
      set(m.ptr(), keys_.m_visible, all);
      set(m.ptr(), keys_.present, copied<bool>(body_present_.data() + k * n));
      set(m.ptr(), keys_.m_present, all);
      set(bodies.ptr(), names_[k], m);
      set(bodies.ptr(), py::str("_" + names_[k].cast<std::string>()), all);
    }
    set(dp, keys_.bodies, bodies);
    set(dp, keys_.m_bodies, all);
    if (drives_) {  // Keys::drives: energy, pain, restless, wellbeing, bumped, meals, moved_m, x_m, y_m
      const std::array<py::object, 9> values{b.drives[0], b.drives[1], b.drives[2], b.drives[3], b.bumped,
                                             b.meals,     b.drives[4], b.drives[5], b.drives[6]};
      for (std::size_t k = 0; k < values.size(); ++k) {
        set(dp, keys_.drives[k], values[k]);
        set(dp, keys_.m_drives[k], all);
      }
    }
    if (std::any_of(ended_.begin(), ended_.end(), [](std::uint8_t e) { return e != 0; })) {
      // The measures of the envs whose episode ended; 0 elsewhere.
      for (std::size_t i = 0; i < n; ++i) {
        if (ended_[i]) continue;
        ep_return_[i] = ep_score_[i] = ep_visible_[i] = 0.0;
        ep_length_[i] = 0;
        for (std::size_t k = 0; k < names_.size(); ++k) ep_attention_[k * n + i] = 0.0;
      }
      py::dict m;
      const py::object mask = copied<bool>(ended_.data());
      set(m.ptr(), keys_.r, copied<double>(ep_return_.data()));
      set(m.ptr(), keys_.m_r, mask);
      set(m.ptr(), keys_.l, copied<std::int32_t>(ep_length_.data()));
      set(m.ptr(), keys_.m_l, mask);
      set(m.ptr(), keys_.score, copied<double>(ep_score_.data()));
      set(m.ptr(), keys_.m_score, mask);
      set(m.ptr(), keys_.visible, copied<double>(ep_visible_.data()));
      set(m.ptr(), keys_.m_visible, mask);
      for (std::size_t k = 0; k < attention_keys_.size(); ++k) {
        set(m.ptr(), attention_keys_[k], copied<double>(ep_attention_.data() + k * n));
        set(m.ptr(), attention_masks_[k], mask);
      }
      set(dp, keys_.measures, m);
      set(dp, keys_.m_measures, mask);
    }
    return d;
  }

  experiment::VectorEnv vec_;
  int n_ = 0, height_ = 0, width_ = 0;
  core::BankLayout banks_;  ///< the observation's banks; empty: the camera image alone
  bool mobile_ = false;     ///< robot.mobile: an action is (turn, drive)
  bool drives_ = false;     ///< the infos hold the drives (experiment::has_drive_measures)
  bool started_ = false;
  std::vector<int> levels_;
  std::vector<int> drive_levels_;  ///< a mobile robot's (empty for a fixed one)
  py::array_t<bool> all_;          ///< every env: the masks of the keys every env has (read-only, shared)
  py::array_t<bool> none_;         ///< no env: the terminations (never terminated; read-only, shared)
  py::dtype leg_dtype_{"<U9"};
  std::vector<double> body_bearing_, ep_return_, ep_score_, ep_visible_, ep_attention_;  ///< [body * n + env]
  std::vector<std::uint8_t> body_visible_, body_present_, ended_;
  std::vector<std::int32_t> ep_length_;
  std::vector<py::str> names_, attention_keys_, attention_masks_;
  Keys keys_;
};

}  // namespace

void bind_envs(py::module_& m) {
  py::class_<EnvCore>(m, "EnvCore", "One environment's core (experiment/env.hpp): ArenaEnv's.")
      .def(py::init<const Config&, const RewardParts&>(), py::arg("config"), py::arg("reward"))
      .def("reset", &EnvCore::reset, py::arg("seed"),
           "A new episode of run seed `seed`; its first observation.")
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
      .def(py::init<const Config&, const RewardParts&, int, int>(), py::arg("config"), py::arg("reward"),
           py::arg("num_envs"), py::arg("threads"))
      .def("reset", &VectorEnvCore::reset, py::arg("seeds"), "Every env reset with its seed: (obs, infos).")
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
      .def_property_readonly("threads", &VectorEnvCore::threads);
}

}  // namespace autotelic::python
