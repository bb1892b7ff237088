#pragma once
// Many environments stepped at once (python/'s VectorArenaEnv): each Env as env.hpp steps it, the
// batch spread over a fixed pool of threads, with Gymnasium 1.0's next-step autoreset. Every env is
// independent (its own run, stream and curiosity module), so the results do not depend on the threads.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <span>
#include <thread>
#include <vector>

#include "autotelic/experiment/env.hpp"

namespace autotelic::experiment {

/// A fixed pool: run(n, fn) calls fn(begin, end) on chunks of [0, n) (each index once) and returns when all
/// are done. Each thread (the caller is thread 0) takes the chunks of its own slice first, the same slice at
/// every batch, then takes what is left of the others' from their back: a thread that is late (asleep, or
/// preempted by another process) only misses chunks. Workers spin briefly, then sleep, between batches.
///
/// An adaptive pool picks by the batch's cost: for a batch so cheap that waking the workers costs more than
/// they save, the caller alone is faster. It times kProbeBatches batches, alternately on the caller alone and
/// on the whole pool, uses whichever has the lower median, and probes again every kReprobeEvery batches (the
/// load of the machine and the cost of a batch change). Which it uses never changes what fn computes.
class WorkerPool {
 public:
  static constexpr int kProbeBatches = 16;    ///< 8 on the caller alone, 8 on the pool, interleaved
  static constexpr int kReprobeEvery = 4096;  ///< batches between two probes
  explicit WorkerPool(int threads, bool adaptive = false);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  bool adaptive() const { return adaptive_; }
  /// The threads the next batch will use: threads(), or 1 when an adaptive pool found the caller alone faster.
  int threads_in_use() const { return serial_ ? 1 : threads(); }
  /// fn must not throw.
  void run(int n, const std::function<void(int, int)>& fn);

 private:
  void run_on_pool(int n, const std::function<void(int, int)>& fn);
  /// One thread's slice of a batch; a cache line each, since every thread takes from every slice.
  struct alignas(64) Range {
    std::atomic<std::uint64_t> slice{0};  ///< what is left of it, [next, end): next << 32 | end
  };
  void work(int self);
  void take_chunks(int self);  ///< calls fn_ on chunks of the open batch until none is left
  std::vector<std::thread> workers_;
  std::unique_ptr<Range[]> ranges_;  ///< one per thread
  const std::function<void(int, int)>* fn_ = nullptr;
  int n_ = 0, chunk_ = 1;
  std::atomic<std::uint64_t> generation_{0};  ///< bumped when a batch opens (and at the end)
  std::atomic<std::uint64_t> open_{0};        ///< the generation of the open batch; 0 when closed
  std::atomic<int> active_{0};                ///< workers inside a batch
  std::atomic<bool> stop_{false};
  bool adaptive_ = false;
  bool serial_ = false;                        ///< an adaptive pool's choice: the caller alone
  int probe_left_ = 0;                         ///< batches of the current probe still to time
  int since_probe_ = 0;                        ///< batches since the last probe ended
  double probe_s_[2][kProbeBatches / 2] = {};  ///< [0]: the caller alone, [1]: the pool; seconds
};

/// The per-env outputs of one batch step, each an array of num_envs (obs: num_envs * S's cells, every bank
/// of the senses in order; the camera alone: num_envs * height * width), the caller's memory; a null
/// pointer is not written.
struct BatchOut {
  float* obs = nullptr;
  double* reward = nullptr;
  bool* terminated = nullptr;
  bool* truncated = nullptr;
  double* bearing_deg = nullptr;  ///< the leg body's seen bearing (not written in a world without one)
  bool* visible = nullptr;        ///< the leg body in view (not written in a world without one)
  std::int8_t* leg = nullptr;     ///< 0 leftward, 1 rightward
  std::int32_t* step = nullptr;   ///< steps of the episode so far
  double* interest = nullptr;
  double* tss = nullptr;
  double* body_bearing_deg = nullptr;  ///< [body * num_envs + env], for every body of the world
  bool* body_visible = nullptr;        ///< the same layout
  bool* body_present = nullptr;        ///< the same layout
  bool* ended = nullptr;               ///< the episode ended at this step (the measures below are set)
  double* episode_return = nullptr;
  std::int32_t* episode_length = nullptr;
  double* episode_score = nullptr;
  double* episode_visible = nullptr;
  double* episode_attention = nullptr;  ///< [body * num_envs + env]
  TrialRecord* episode_row = nullptr;   ///< the ended episode's trials.csv row (env.hpp, step_env)
  // The drives and the robot's place (docs/how-to/drives.md): sim::ArenaState's drives, events and robot_pos.
  double* energy = nullptr;
  double* pain = nullptr;
  double* restless = nullptr;
  double* wellbeing = nullptr;
  bool* bumped = nullptr;         ///< the last step pushed against the wall or a body
  std::int32_t* meals = nullptr;  ///< food eaten in the last step
  double* moved_m = nullptr;      ///< distance gone in the last step, m
  double* x_m = nullptr;          ///< the robot's centre, m
  double* y_m = nullptr;
};

/// The drives and the robot's place (docs/how-to/drives.md) as the infos hold them, the one table of them:
/// calls f(name, member, value) for each, in the infos' order, with `name` its info key, `member` its
/// BatchOut array (a pointer to member) and `value` a function from sim::ArenaState to its value.
template <class F>
constexpr void for_each_drive_field(F&& f) {
  using S = sim::ArenaState;
  f("energy", &BatchOut::energy, [](const S& s) { return s.drives.energy; });
  f("pain", &BatchOut::pain, [](const S& s) { return s.drives.pain; });
  f("restless", &BatchOut::restless, [](const S& s) { return s.drives.restless; });
  f("wellbeing", &BatchOut::wellbeing, [](const S& s) { return s.drives.wellbeing; });
  f("bumped", &BatchOut::bumped, [](const S& s) { return static_cast<bool>(s.events.bumped); });
  f("meals", &BatchOut::meals, [](const S& s) { return static_cast<std::int32_t>(s.events.meals); });
  f("moved_m", &BatchOut::moved_m, [](const S& s) { return s.events.moved_m; });
  f("x_m", &BatchOut::x_m, [](const S& s) { return s.robot_pos.x; });
  f("y_m", &BatchOut::y_m, [](const S& s) { return s.robot_pos.y; });
}

/// How many fields for_each_drive_field lists.
inline constexpr int kDriveFields = 9;

/// Memory of its own for every output of a batch of `num_envs` envs in a world of `bodies` bodies (the
/// drives' only with `drives`), sized once: what a caller writes into when it copies the outputs out (a
/// single env's info, a vector env's per-body and per-episode values). out() points a BatchOut at it.
struct BatchBuffers {
  int num_envs = 0, bodies = 0;
  std::vector<float> obs;
  std::vector<double> reward, bearing_deg, interest, tss, episode_return, episode_score, episode_visible;
  std::vector<double> body_bearing_deg, episode_attention;  ///< [body * num_envs + env]
  std::unique_ptr<bool[]> terminated, truncated, visible, ended;
  std::unique_ptr<bool[]> body_visible, body_present;  ///< [body * num_envs + env]
  std::vector<std::int8_t> leg;
  std::vector<std::int32_t> step, episode_length;
  std::vector<TrialRecord> episode_row;
  /// The drives' fields, kDriveFields slots of num_envs values in each type (empty without drives).
  std::vector<double> drive_reals;
  std::unique_ptr<bool[]> drive_flags;
  std::vector<std::int32_t> drive_counts;

  /// S's cells per env (the camera alone: its image), bodies, and whether the drives are kept.
  BatchBuffers(int num_envs, int s_size, int bodies, bool drives);
  BatchOut out();
};

/// The batch: its envs, which of them reset at the next step, and the pool.
struct VectorEnv {
  std::vector<Env> envs;
  std::vector<std::uint8_t> autoreset;  ///< env i's episode ended: the next step resets it
  int bodies = 0;                       ///< bodies of the world (per-body outputs)
  bool leg_body = false;                ///< the world has a leg body (sim::has_leg_body): a bearing to write
  WorkerPool pool;
  /// `threads` 0: the machine's cores in an adaptive pool (WorkerPool), which uses one when a batch is too
  /// cheap to share; else that many (at most num_envs).
  VectorEnv(const Config& config, const std::vector<RewardTerm>& terms, int num_envs, int threads,
            learn::RewardScaling reward_scale = learn::RewardScaling::kNone);
};

/// Every env reset with seeds[i]; writes the observations and infos (reward 0, flags false). Env i's
/// curiosity module and reward scaling are made new from seeds[i] where restart[i] is nonzero (a seeded
/// reset, ModuleReset::kRestart) and keep learning elsewhere; an empty `restart` keeps every env's.
void reset_all(VectorEnv& v, std::span<const std::uint64_t> seeds, const BatchOut& out,
               std::span<const std::uint8_t> restart = {});

/// One step of every env: env i performs levels[i] (0..8, checked by the caller), or, when its episode
/// ended at the last step, is reset with reset_seeds[i] instead (its level ignored, reward 0, both flags
/// false; its curiosity module keeps learning), as Gymnasium 1.0's next-step autoreset does. A mobile robot drives at drive_levels[i] (0..8;
/// empty: every env still).
void step_all(VectorEnv& v, std::span<const int> levels, std::span<const int> drive_levels,
              std::span<const std::uint64_t> reset_seeds, const BatchOut& out);

/// The same, every robot still (a fixed robot's).
inline void step_all(VectorEnv& v, std::span<const int> levels, std::span<const std::uint64_t> reset_seeds,
                     const BatchOut& out) {
  step_all(v, levels, {}, reset_seeds, out);
}

/// Writes env i's observation and infos (not its reward or flags) into `out`.
void write_env(const VectorEnv& v, int i, const BatchOut& out);

}  // namespace autotelic::experiment
