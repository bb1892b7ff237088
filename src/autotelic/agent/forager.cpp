#include "autotelic/agent/forager.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <utility>

#include "autotelic/sim/motor.hpp"

namespace autotelic::agent {

ForagerCamera forager_camera(const sim::CameraParams& camera) {
  ForagerCamera cam;
  cam.width = camera.width;
  cam.height = camera.height;
  cam.rows_per_block = camera.height > 0 ? std::max(1, camera.blob_rows / camera.height) : 1;
  cam.rays_per_column = camera.width > 0 ? std::max(1, camera.rays / camera.width) : 1;
  cam.horizon_row = (camera.blob_rows / 2) / cam.rows_per_block;
  return cam;
}

bool camera_reads_gray(const sim::CameraParams& camera) {
  if (camera.height < 2 || camera.blob_rows % camera.height != 0) return false;
  const int rows_per_block = camera.blob_rows / camera.height;
  return (camera.blob_rows / 2) % rows_per_block == 0;
}

double column_gray(const ForagerCamera& cam, const core::Image& s, int col) {
  const double below = s.at(col, cam.horizon_row);
  const double above = cam.horizon_row > 0 ? s.at(col, cam.horizon_row - 1) : 0.0;
  // The pooled sums round in float: a difference this small is two full rows, not one blob row of gray.
  constexpr double kSameRows = 1e-4;
  const double step = below - above;
  return step > kSameRows ? cam.rows_per_block * step : below;
}

double food_fill(const ForagerParams& p, const ForagerCamera& cam, const core::Image& s, int col) {
  const double gray = column_gray(cam, s, col);
  const double per_ray = p.food_gray / cam.rays_per_column;
  const long rays = std::lround(gray / per_ray);
  if (rays < 1 || rays > cam.rays_per_column) return 0.0;
  if (std::abs(gray - rays * per_ray) > p.gray_tolerance) return 0.0;
  return static_cast<double>(rays) / cam.rays_per_column;
}

namespace {

// Calls f(run) for every run of food columns, left to right. A column food fills less of than both its
// neighbours ends a run: two foods side by side, with a column between them that each fills a part of,
// are two runs (one food fills its inner columns whole).
template <class F>
void for_each_food(const ForagerParams& p, const ForagerCamera& cam, const core::Image& s, F&& f) {
  FoodBlob run;
  double moment = 0.0;
  double before = 0.0, fill = cam.width > 0 ? food_fill(p, cam, s, 0) : 0.0;
  for (int col = 0; col < cam.width; ++col) {
    const double after = col + 1 < cam.width ? food_fill(p, cam, s, col + 1) : 0.0;
    if (fill > 0.0) {
      if (!run.found()) run.left = col;
      run.right = col;
      run.width += fill;
      moment += fill * col;
    }
    const bool dip = fill > 0.0 && fill < before && fill < after;
    if (run.found() && (fill == 0.0 || dip || col + 1 == cam.width)) {
      run.centre = moment / run.width;
      f(run);
      run = FoodBlob{};
      moment = 0.0;
    }
    before = fill;
    fill = after;
  }
}

}  // namespace

FoodBlob widest_food(const ForagerParams& p, const ForagerCamera& cam, const core::Image& s) {
  FoodBlob best;
  const double centre = 0.5 * (cam.width - 1);
  for_each_food(p, cam, s, [&](const FoodBlob& run) {
    const bool wider = run.width > best.width;
    const bool as_wide_nearer_centre =
        run.width == best.width && std::abs(run.centre - centre) < std::abs(best.centre - centre);
    if (wider || as_wide_nearer_centre) best = run;
  });
  return best;
}

FoodBlob target_food(const ForagerParams& p, const ForagerCamera& cam, const core::Image& s,
                     double target_centre) {
  const FoodBlob widest = widest_food(p, cam, s);
  if (target_centre < 0.0 || !widest.found()) return widest;
  FoodBlob tracked;
  double tracked_off = kTrackColumns;
  for_each_food(p, cam, s, [&](const FoodBlob& run) {
    const double off = std::abs(run.centre - target_centre);
    if (off <= tracked_off) {
      tracked = run;
      tracked_off = off;
    }
  });
  if (!tracked.found() || widest.width >= tracked.width + p.switch_columns) return widest;
  return tracked;
}

ForagerState make_forager_state(const ForagerCamera& cam) {
  ForagerState s;
  s.last_image.assign(static_cast<std::size_t>(cam.width) * cam.height, 0.0f);
  s.image_before = s.last_image;
  return s;
}

namespace {

// A bump is not in what the forager is given; a robot pushing against the wall or a body stays where it
// is, so its image does not change while it drives forward, or, turning to and fro across the food it
// steers to, goes back to the one before. Keeps this image for the next steps.
bool bumped(const ForagerParams& p, ForagerState& st, const core::Image& s) {
  const auto same_as = [&](const std::vector<float>& kept) {
    return std::equal(s.data.begin(), s.data.end(), kept.begin(), kept.end());
  };
  const bool same =
      (st.images_kept >= 1 && same_as(st.last_image)) || (st.images_kept >= 2 && same_as(st.image_before));
  st.unchanged_steps = st.drove_forward && same ? st.unchanged_steps + 1 : 0;
  std::swap(st.image_before, st.last_image);
  std::copy(s.data.begin(), s.data.end(), st.last_image.begin());
  st.images_kept = std::min(st.images_kept + 1, 2);
  if (st.unchanged_steps < p.stuck_steps) return false;
  st.unchanged_steps = 0;
  return true;
}

int search_level(const ForagerParams& p, const ForagerState& st) {
  return st.last_seen_left ? sim::kStopLevel - p.search_levels : sim::kStopLevel + p.search_levels;
}

}  // namespace

int forager_level(const ForagerParams& p, const ForagerCamera& cam, ForagerState& st, const core::Image& s,
                  int& drive_level) {
  if (bumped(p, st, s)) st.backoff_left = p.backoff_steps;
  st.drove_forward = false;
  if (st.backoff_left > 0) {  // backward at full speed, turning as it searches: it comes back at a new angle
    --st.backoff_left;
    st.target_centre = -1.0;
    drive_level = 0;
    return search_level(p, st);
  }
  const FoodBlob food = target_food(p, cam, s, st.target_centre);
  st.target_centre = food.found() ? food.centre : -1.0;
  if (!food.found()) {
    drive_level = sim::kStopLevel;
    return search_level(p, st);
  }
  // Offset in columns, right positive; food right of centre needs a right turn, a level above 4.
  const double offset = food.centre - 0.5 * (cam.width - 1);
  st.last_seen_left = offset < 0.0;
  st.drove_forward = std::abs(offset) <= p.centre_columns;
  drive_level = st.drove_forward ? sim::kMotorBits : sim::kStopLevel;
  const int level = sim::kStopLevel + static_cast<int>(std::lround(p.gain * offset));
  return std::clamp(level, 0, sim::kMotorBits);
}

void ForagerController::save(core::ByteWriter& out) const {
  out.put<std::uint8_t>(state_.last_seen_left ? 1 : 0);
  out.put<double>(state_.target_centre);
  out.put<std::uint8_t>(state_.drove_forward ? 1 : 0);
  out.put<std::int32_t>(state_.unchanged_steps);
  out.put<std::int32_t>(state_.backoff_left);
  out.put<std::uint8_t>(static_cast<std::uint8_t>(state_.images_kept));
  out.put_floats(state_.last_image);
  out.put_floats(state_.image_before);
}

std::string ForagerController::restore(core::ByteReader& in) {
  std::uint8_t left = 0, forward = 0, kept = 0;
  std::int32_t unchanged = 0, backoff = 0;
  double target = -1.0;
  ForagerState s = make_forager_state(cam_);
  if (!in.get(left) || !in.get(target) || !in.get(forward) || !in.get(unchanged) || !in.get(backoff) ||
      !in.get(kept) || !in.get_floats(s.last_image) || !in.get_floats(s.image_before)) {
    return "forager state cut short";
  }
  if (left > 1 || forward > 1 || kept > 2 || unchanged < 0 || backoff < 0 || !(target < cam_.width)) {
    return "bad forager state";
  }
  s.last_seen_left = left == 1;
  s.target_centre = target;
  s.drove_forward = forward == 1;
  s.unchanged_steps = unchanged;
  s.backoff_left = backoff;
  s.images_kept = kept;
  state_ = std::move(s);
  return "";
}

}  // namespace autotelic::agent
