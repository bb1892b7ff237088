#include "autotelic/experiment/vector_env.hpp"

#include <sched.h>

#include <algorithm>
#include <chrono>
#include <numbers>
#include <string_view>
#include <type_traits>

#include "autotelic/core/check.hpp"
#include "autotelic/core/vec2.hpp"

namespace autotelic::experiment {

namespace {

// How long a worker spins for the next batch before it sleeps (and the caller for the workers' last chunks):
// longer than the caller's usual time between two steps of a batch, short beside a scheduler's quantum.
constexpr auto kSpin = std::chrono::microseconds(50);

void relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

}  // namespace

WorkerPool::WorkerPool(int threads, bool adaptive) : adaptive_(adaptive && threads > 1) {
  ranges_ = std::make_unique<Range[]>(threads);
  for (int k = 1; k < threads; ++k) workers_.emplace_back([this, k] { work(k); });
  probe_left_ = adaptive_ ? kProbeBatches : 0;
}

WorkerPool::~WorkerPool() {
  stop_.store(true);
  generation_.fetch_add(1);
  generation_.notify_all();
  for (std::thread& t : workers_) t.join();
}

namespace {

// A slice [next, end) packed in one word, so that its owner (taking chunks from the front) and a thief
// (taking them from the back) never take the same index.
std::uint64_t pack(int next, int end) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(next)) << 32) |
         static_cast<std::uint32_t>(end);
}
int next_of(std::uint64_t s) { return static_cast<int>(s >> 32); }
int end_of(std::uint64_t s) { return static_cast<int>(s & 0xffffffffu); }

}  // namespace

void WorkerPool::take_chunks(int self) {
  // Its own slice first, from the front: the same envs as at every batch, whose memory is in this core's
  // cache. Then the others' from their back, so that what moves between cores is a slice's tail only.
  const int t = threads();
  for (int k = 0; k < t; ++k) {
    std::atomic<std::uint64_t>& slice = ranges_[(self + k) % t].slice;
    const bool own = k == 0;
    for (;;) {
      std::uint64_t s = slice.load(std::memory_order_relaxed);
      int begin = 0, end = 0;
      do {
        const int next = next_of(s), last = end_of(s);
        begin = end = 0;  // nothing taken unless this try succeeds
        if (next >= last) break;
        begin = own ? next : std::max(next, last - chunk_);
        end = own ? std::min(next + chunk_, last) : last;
      } while (!slice.compare_exchange_weak(s, own ? pack(end, end_of(s)) : pack(next_of(s), begin),
                                            std::memory_order_relaxed));
      if (begin >= end) break;
      (*fn_)(begin, end);
    }
  }
}

void WorkerPool::work(int self) {
  std::uint64_t seen = 0;
  for (;;) {
    const auto until = std::chrono::steady_clock::now() + kSpin;
    while (generation_.load(std::memory_order_acquire) == seen && std::chrono::steady_clock::now() < until)
      relax();
    generation_.wait(seen);
    if (stop_.load()) return;
    seen = generation_.load();
    // Counted in before looking: either the caller sees this worker active, or this worker sees the batch
    // closed and leaves it alone (both sequentially consistent).
    active_.fetch_add(1);
    if (open_.load() == seen) take_chunks(self);
    if (active_.fetch_sub(1) == 1) active_.notify_one();
  }
}

void WorkerPool::run(int n, const std::function<void(int, int)>& fn) {
  if (workers_.empty()) {
    fn(0, n);
    return;
  }
  if (!adaptive_) {
    run_on_pool(n, fn);
    return;
  }
  if (probe_left_ == 0) {
    if (serial_) {
      fn(0, n);
    } else {
      run_on_pool(n, fn);
    }
    if (++since_probe_ >= kReprobeEvery) probe_left_ = kProbeBatches;
    return;
  }
  // Probing: odd batches on the caller alone, even ones on the pool.
  const bool alone = probe_left_ % 2 == 1;
  const auto t0 = std::chrono::steady_clock::now();
  if (alone) {
    fn(0, n);
  } else {
    run_on_pool(n, fn);
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  --probe_left_;
  probe_s_[alone ? 0 : 1][probe_left_ / 2] = s;
  if (probe_left_ == 0) {
    double median[2];
    for (int k = 0; k < 2; ++k) {
      double* v = probe_s_[k];
      constexpr int m = kProbeBatches / 2;
      std::sort(v, v + m);
      median[k] = (v[m / 2 - 1] + v[m / 2]) / 2;
    }
    serial_ = median[0] <= median[1];
    since_probe_ = 0;
  }
}

void WorkerPool::run_on_pool(int n, const std::function<void(int, int)>& fn) {
  fn_ = &fn;
  n_ = n;
  const int t = threads();
  chunk_ = std::max(1, n / (4 * t));  // small enough that a late or preempted thread costs little
  for (int k = 0; k < t; ++k) {
    ranges_[k].slice.store(pack(n * k / t, n * (k + 1) / t), std::memory_order_relaxed);
  }
  const std::uint64_t batch = generation_.load() + 1;
  open_.store(batch);
  generation_.store(batch);
  generation_.notify_all();
  take_chunks(0);
  open_.store(0);  // closed: a worker that wakes from now on does nothing
  // The workers still in a chunk finish within a chunk's time: spin for them, then sleep.
  const auto until = std::chrono::steady_clock::now() + kSpin;
  while (active_.load() != 0 && std::chrono::steady_clock::now() < until) relax();
  for (int left = active_.load(); left != 0; left = active_.load()) active_.wait(left);
}

BatchBuffers::BatchBuffers(int num_envs, int s_size, int bodies, bool drives)
    : num_envs(num_envs), bodies(bodies) {
  const std::size_t n = num_envs, nb = static_cast<std::size_t>(bodies) * n;
  obs.assign(n * s_size, 0.0f);
  for (std::vector<double>* v :
       {&reward, &bearing_deg, &interest, &tss, &episode_return, &episode_score, &episode_visible})
    v->assign(n, 0.0);
  body_bearing_deg.assign(nb, 0.0);
  episode_attention.assign(nb, 0.0);
  for (std::unique_ptr<bool[]>* v : {&terminated, &truncated, &visible, &ended})
    *v = std::make_unique<bool[]>(n);
  body_visible = std::make_unique<bool[]>(nb);
  body_present = std::make_unique<bool[]>(nb);
  leg.assign(n, 0);
  step.assign(n, 0);
  episode_length.assign(n, 0);
  episode_row.assign(n, TrialRecord{});
  if (drives) {
    drive_reals.assign(kDriveFields * n, 0.0);
    drive_flags = std::make_unique<bool[]>(kDriveFields * n);
    drive_counts.assign(kDriveFields * n, 0);
  }
}

BatchOut BatchBuffers::out() {
  BatchOut o;
  o.obs = obs.empty() ? nullptr : obs.data();  // no S kept: not written
  o.reward = reward.data();
  o.terminated = terminated.get();
  o.truncated = truncated.get();
  o.bearing_deg = bearing_deg.data();
  o.visible = visible.get();
  o.leg = leg.data();
  o.step = step.data();
  o.interest = interest.data();
  o.tss = tss.data();
  o.body_bearing_deg = body_bearing_deg.data();
  o.body_visible = body_visible.get();
  o.body_present = body_present.get();
  o.ended = ended.get();
  o.episode_return = episode_return.data();
  o.episode_length = episode_length.data();
  o.episode_score = episode_score.data();
  o.episode_visible = episode_visible.data();
  o.episode_attention = episode_attention.data();
  o.episode_row = episode_row.data();
  if (drive_reals.empty()) return o;
  const std::size_t n = num_envs;
  std::size_t k = 0;
  for_each_drive_field([&](std::string_view, auto member, auto) {
    using T = std::remove_pointer_t<std::remove_reference_t<decltype(o.*member)>>;
    if constexpr (std::is_same_v<T, double>) {
      o.*member = drive_reals.data() + k * n;
    } else if constexpr (std::is_same_v<T, bool>) {
      o.*member = drive_flags.get() + k * n;
    } else {
      o.*member = drive_counts.data() + k * n;
    }
    ++k;
  });
  return o;
}

namespace {

// The cores this process may run on (its affinity: a Slurm task's share, not the machine's).
int usable_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace

VectorEnv::VectorEnv(const Config& config, const std::vector<RewardTerm>& terms, int num_envs, int threads,
                     learn::RewardScaling reward_scale)
    : pool(std::max(1, std::min(threads > 0 ? threads : usable_cores(), num_envs)), threads == 0) {
  AUTOTELIC_ASSERT(num_envs >= 1);
  envs.reserve(num_envs);
  for (int i = 0; i < num_envs; ++i) envs.push_back(make_env(config, terms, reward_scale));
  autoreset.assign(num_envs, 0);
  bodies = static_cast<int>(config.world.bodies.size());
  leg_body = sim::has_leg_body(config.world);
}

namespace {
void write_obs(const VectorEnv& v, int i, const BatchOut& out);
}  // namespace

void write_env(const VectorEnv& v, int i, const BatchOut& out) {
  const Env& env = v.envs[i];
  const RunState& run = *env.run;
  const sim::World& world = run.world;
  const std::size_t n = v.envs.size();
  write_obs(v, i, out);
  if (v.leg_body) {  // without one there is no bearing: 0 would read as "centred"
    if (out.bearing_deg) out.bearing_deg[i] = core::rad_to_deg(sim::seen_decoy_bearing_rad(world));
    if (out.visible) out.visible[i] = sim::decoy_in_view(world);
  }
  if (out.leg) out.leg[i] = world.state.leg == sim::Leg::kLeftward ? 0 : 1;
  if (out.step) out.step[i] = run.in_trial || !run.trials.empty() ? run.step_in_trial : 0;
  if (out.interest) out.interest[i] = env.last.interest;
  if (out.tss) out.tss[i] = env.last.tss;
  const int bodies = std::min<int>(v.bodies, static_cast<int>(world.state.bodies.size()));
  for (int b = 0; b < bodies; ++b) {
    const std::size_t k = static_cast<std::size_t>(b) * n + i;
    if (out.body_bearing_deg) out.body_bearing_deg[k] = core::rad_to_deg(sim::seen_bearing_rad(world, b));
    if (out.body_visible) out.body_visible[k] = sim::in_view(world, b);
    if (out.body_present) out.body_present[k] = world.state.bodies[b].present;
  }
  for_each_drive_field([&](std::string_view, auto member, auto value) {
    if (out.*member) (out.*member)[i] = value(world.state);
  });
  const bool ended = !run.trials.empty();
  if (out.ended) out.ended[i] = ended;
  if (!ended) return;
  const TrialRecord& row = run.trials.back();
  if (out.episode_return) out.episode_return[i] = env.episode_return;
  if (out.episode_length) out.episode_length[i] = row.steps;
  if (out.episode_score) out.episode_score[i] = row.score;
  if (out.episode_visible) out.episode_visible[i] = row.visible;
  if (out.episode_row) out.episode_row[i] = row;
  for (int b = 0; b < std::min(bodies, row.bodies); ++b) {
    if (out.episode_attention)
      out.episode_attention[static_cast<std::size_t>(b) * n + i] = row.body[b].attention;
  }
}

namespace {

void write_obs(const VectorEnv& v, int i, const BatchOut& out) {
  if (!out.obs) return;
  // Every bank of S (the camera alone: its image).
  const std::span<const float> s = sim::sensed(v.envs[i].run->world);
  std::copy(s.begin(), s.end(), out.obs + static_cast<std::size_t>(i) * s.size());
}

// The small outputs (a value each) of envs [begin, end), in one burst after their steps: the short arrays
// of several slices share cache lines, which the threads would otherwise pass back and forth at every env.
void write_slice(VectorEnv& v, int begin, int end, const BatchOut& out) {
  BatchOut small = out;
  small.obs = nullptr;
  for (int i = begin; i < end; ++i) {
    const EnvStep& last = v.envs[i].last;
    v.autoreset[i] = last.truncated;
    if (out.reward) out.reward[i] = last.reward;
    if (out.terminated) out.terminated[i] = false;
    if (out.truncated) out.truncated[i] = last.truncated;
    write_env(v, i, small);
  }
}

}  // namespace

void reset_all(VectorEnv& v, std::span<const std::uint64_t> seeds, const BatchOut& out,
               std::span<const std::uint8_t> restart) {
  AUTOTELIC_ASSERT(seeds.size() == v.envs.size());
  AUTOTELIC_ASSERT(restart.empty() || restart.size() == v.envs.size());
  v.pool.run(static_cast<int>(v.envs.size()), [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      const bool fresh = !restart.empty() && restart[i] != 0;
      reset_env(v.envs[i], seeds[i], fresh ? ModuleReset::kRestart : ModuleReset::kKeep);
      write_obs(v, i, out);
    }
    write_slice(v, begin, end, out);
  });
}

namespace {

// What a batch step's chunks read: one reference for the pool's function to capture, so that it fits in
// std::function's own storage (a step allocates nothing).
struct StepArgs {
  VectorEnv& v;
  std::span<const int> levels, drive_levels;
  std::span<const std::uint64_t> reset_seeds;
  const BatchOut& out;
};

void step_chunk(const StepArgs& a, int begin, int end) {
  for (int i = begin; i < end; ++i) {
    Env& env = a.v.envs[i];
    if (a.v.autoreset[i]) {
      reset_env(env, a.reset_seeds[i]);  // its last step is zero: reward 0, not truncated
    } else {
      step_env(env, a.levels[i], a.drive_levels.empty() ? sim::kStopLevel : a.drive_levels[i]);
    }
    write_obs(a.v, i, a.out);
  }
  write_slice(a.v, begin, end, a.out);
}

}  // namespace

void step_all(VectorEnv& v, std::span<const int> levels, std::span<const int> drive_levels,
              std::span<const std::uint64_t> reset_seeds, const BatchOut& out) {
  AUTOTELIC_ASSERT(levels.size() == v.envs.size() && reset_seeds.size() == v.envs.size());
  AUTOTELIC_ASSERT(drive_levels.empty() || drive_levels.size() == v.envs.size());
  const StepArgs args{v, levels, drive_levels, reset_seeds, out};
  v.pool.run(static_cast<int>(v.envs.size()), [&args](int begin, int end) { step_chunk(args, begin, end); });
}

}  // namespace autotelic::experiment
