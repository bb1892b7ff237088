#include "autotelic/view/serve_feed.hpp"

#include <algorithm>
#include <filesystem>
#include <thread>

#include "autotelic/experiment/step.hpp"
#include "autotelic/view/live.hpp"

namespace autotelic::view {
namespace {

// S_t's and P's cells: the camera image alone, or the banks of the layout.
std::size_t s_cells(const experiment::Config& c) {
  const core::BankLayout& b = c.learning.banks;
  return static_cast<std::size_t>(b.banks.empty() ? c.camera.width * c.camera.height : b.s_size);
}
std::size_t p_cells(const experiment::Config& c) {
  const core::BankLayout& b = c.learning.banks;
  return static_cast<std::size_t>(b.banks.empty() ? c.camera.width * c.camera.height : b.p_size);
}

std::size_t enabled_bodies(const experiment::Config& c) {
  return static_cast<std::size_t>(
      std::count_if(c.world.bodies.begin(), c.world.bodies.end(), [](const auto& b) { return b.enabled; }));
}

// Copies `from` into `to` when both have its size (a frame's buffers never change size in a run).
template <class T, class Span>
void copy_same(const Span& from, std::vector<T>& to) {
  if (from.size() == to.size()) std::copy(from.begin(), from.end(), to.begin());
}

}  // namespace

LiveFrame sized_frame(const experiment::Config& config) {
  LiveFrame f;
  f.s.assign(s_cells(config), 0.0f);
  f.prediction.assign(p_cells(config), 0.0f);
  f.map.assign(p_cells(config), 0.0f);
  f.bodies.assign(enabled_bodies(config), sim::Body{});
  f.path.assign(kLivePathSteps, core::Vec2{});
  return f;
}

LiveFeed::LiveFeed(const experiment::Config& config, double max_per_s, double steps_per_s)
    : config_(config),
      frame_(sized_frame(config)),
      rows_(static_cast<std::size_t>(std::max(config.run.trials, 0))),
      path_(kLivePathSteps),
      interval_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(1.0 / std::max(max_per_s, 0.1)))),
      steps_per_s_(steps_per_s) {}

void LiveFeed::on_step(const experiment::RunState& state, const experiment::StepView& step) {
  if (steps_per_s_ > 0.0) {
    if (steps_seen_ == 0) paced_from_ = std::chrono::steady_clock::now();
    std::this_thread::sleep_until(live_step_due(paced_from_, steps_seen_, steps_per_s_));
    ++steps_seen_;
  }
  const sim::ArenaState& a = step.world->state;
  const bool own_path = config_.world.mobile.mobile || a.leg_body < 0;
  path_[static_cast<std::size_t>(path_head_)] =
      own_path ? a.robot_pos : a.bodies[static_cast<std::size_t>(a.leg_body)].pos;
  path_head_ = (path_head_ + 1) % kLivePathSteps;
  path_len_ = std::min(path_len_ + 1, kLivePathSteps);
  // The clock is read only every few steps: often enough to keep to the frame rate, seldom enough that a
  // fast run does not pay for it (a clock read may cost a good part of a step).
  if (++since_check_ < check_every_) return;
  const auto now = std::chrono::steady_clock::now();
  const double per_step =
      static_cast<double>((now - checked_at_).count()) / static_cast<double>(since_check_);
  checked_at_ = now;
  since_check_ = 0;
  if (now >= next_) {
    std::unique_lock lock(mu_, std::try_to_lock);
    if (lock.owns_lock()) {  // else the server is copying the last frame out: take the next one
      next_ = now + interval_;
      take(state, step);
    }
  }
  // Next read a quarter of the time left from here, at this pace of steps.
  const double left = static_cast<double>(std::max(next_ - now, interval_ / 4).count());
  check_every_ = static_cast<long long>(std::clamp(left / 4.0 / std::max(per_step, 1.0), 1.0, 4096.0));
}

void LiveFeed::take(const experiment::RunState& state, const experiment::StepView& v) {
  LiveFrame& f = frame_;
  const sim::World& w = *v.world;
  ++f.seq;
  f.trial = v.trial;
  f.step_in_trial = v.step_in_trial;
  f.steps_done = state.steps_done;
  f.level = v.level;
  f.has_feedback = v.info->has_feedback;
  f.r = v.info->r;
  f.tau = v.info->tau;
  f.interest = v.info->interest;
  f.has_prediction = v.info->has_prediction && v.prediction.size() == f.prediction.size();
  f.centroid_present = v.info->centroid.present;
  f.centroid_col = v.info->centroid.col;
  f.centroid_row = v.info->centroid.row;
  const LiveLayout layout = live_layout(state);
  f.map_kind = layout.map_kind;
  f.map_threshold = layout.error_threshold;
  if (w.s.empty()) {
    copy_same(w.frame.image.data, f.s);
  } else {
    copy_same(w.s, f.s);
  }
  if (f.has_prediction) {
    copy_same(v.prediction, f.prediction);
    copy_same(v.map, f.map);
  }
  f.heading_rad = w.state.heading_rad;
  f.robot_pos = w.state.robot_pos;
  copy_same(w.state.bodies, f.bodies);
  f.drives = w.state.drives;
  f.path_len = path_len_;
  // Oldest first: the ring from its head.
  for (int k = 0; k < path_len_; ++k) {
    const int at = (path_head_ - path_len_ + k + kLivePathSteps) % kLivePathSteps;
    f.path[static_cast<std::size_t>(k)] = path_[static_cast<std::size_t>(at)];
  }
}

void LiveFeed::on_trial_done(const experiment::RunState& state) {
  std::unique_lock lock(mu_, std::try_to_lock);
  if (!lock.owns_lock()) return;  // caught up at the next trial boundary
  // Every row not yet copied (a resumed run's earlier trials at its first boundary).
  const std::size_t upto = std::min(state.trials.size(), rows_.size());
  for (auto k = static_cast<std::size_t>(rows_done_); k < upto; ++k) rows_[k] = state.trials[k];
  rows_done_ = static_cast<int>(upto);
}

bool LiveFeed::read_frame(LiveFrame& out) const {
  std::lock_guard lock(mu_);
  if (frame_.seq == 0) return false;
  out = frame_;
  return true;
}

void LiveFeed::read_rows(std::vector<experiment::TrialRecord>& out) const {
  std::lock_guard lock(mu_);
  out.assign(rows_.begin(), rows_.begin() + rows_done_);
}

int LiveFeed::rows_done() const {
  std::lock_guard lock(mu_);
  return rows_done_;
}

LiveHub::LiveHub(std::string root, double max_per_s, double steps_per_s)
    : root_(std::move(root)), max_per_s_(max_per_s), steps_per_s_(steps_per_s) {}

experiment::Observer* LiveHub::watch(const std::string& dir, const experiment::Config& config) {
  namespace fs = std::filesystem;
  const fs::path rel = fs::path(dir).lexically_relative(root_);
  const std::string id = rel.empty() ? std::string(".") : rel.generic_string();
  std::lock_guard lock(mu_);
  auto& feed = feeds_[id];
  if (!feed) feed = std::make_unique<LiveFeed>(config, max_per_s_, steps_per_s_);
  return feed.get();
}

const LiveFeed* LiveHub::find(const std::string& id) const {
  std::lock_guard lock(mu_);
  const auto it = feeds_.find(id);
  return it == feeds_.end() ? nullptr : it->second.get();
}

std::vector<std::string> LiveHub::ids() const {
  std::lock_guard lock(mu_);
  std::vector<std::string> out;
  for (const auto& [id, feed] : feeds_) out.push_back(id);
  return out;
}

void LiveHub::end(LiveState state, const std::string& message) {
  std::lock_guard lock(mu_);
  state_ = state;
  message_ = message;
}

LiveState LiveHub::state() const {
  std::lock_guard lock(mu_);
  return state_;
}

std::string LiveHub::message() const {
  std::lock_guard lock(mu_);
  return message_;
}

}  // namespace autotelic::view
