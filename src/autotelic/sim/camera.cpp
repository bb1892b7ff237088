#include "autotelic/sim/camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "autotelic/core/check.hpp"
#include "autotelic/core/slots.hpp"

namespace autotelic::sim {
namespace {

using core::Vec2;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Angle of ray `i`, relative to the heading, counter-clockwise positive: the rays run clockwise from the
// lens's left edge, each through the centre of its column.
double ray_angle(const CameraParams& p, int i) {
  const double fov = core::deg_to_rad(p.fov_deg);
  return 0.5 * fov - (i + 0.5) * fov / p.rays;
}

// atan(t) within 2e-8 rad for every t: the Taylor series to t^15 on |t| <= tan(pi/8), whose remainder is
// below tan(pi/8)^17 / 17 < 2e-8, after atan(t) = pi/4 + atan((t - 1) / (t + 1)) or pi/2 - atan(1 / t).
double approx_atan(double t) {
  constexpr double kTanPi8 = std::numbers::sqrt2 - 1.0, kTan3Pi8 = std::numbers::sqrt2 + 1.0;
  const double a = std::abs(t);
  double base = 0.0, u = a;
  if (a > kTan3Pi8) {
    base = 0.5 * std::numbers::pi;
    u = -1.0 / a;
  } else if (a > kTanPi8) {
    base = 0.25 * std::numbers::pi;
    u = (a - 1.0) / (a + 1.0);
  }
  // The series in x = u^2 by Estrin's scheme: pairs of terms, then pairs of pairs, so that the additions
  // do not wait on one another in a chain of eight (the rounding differs from Horner's by a few ulps).
  const double x = u * u, x2 = x * x, x4 = x2 * x2;
  const double p01 = 1.0 - x * (1.0 / 3.0), p23 = 1.0 / 5.0 - x * (1.0 / 7.0);
  const double p45 = 1.0 / 9.0 - x * (1.0 / 11.0), p67 = 1.0 / 13.0 - x * (1.0 / 15.0);
  const double series = (p01 + x2 * p23) + x4 * (p45 + x2 * p67);
  const double r = base + u * series;
  return t < 0.0 ? -r : r;
}

// How far `x` lies from the nearest whole number, |x - round(x)|: floor is inlined where round is a call.
double whole_distance(double x) {
  const double d = x - std::floor(x);  // exact, in [0, 1)
  return std::min(d, 1.0 - d);
}

// The square of a box's half diagonal: the radius of its bounding circle, squared.
double half_diagonal_sq(const Body& b) { return 0.25 * (b.length_m * b.length_m + b.width_m * b.width_m); }

// A first column's (or last column's) position within this many columns of a column edge is left to the
// exact span: a thousand times the approximate span's error (2e-8 rad, under 2e-6 columns) at the default
// column of 0.013 rad, and at least a hundred times it for any column the quick span serves.
constexpr double kSpanMargin_cols = 1e-3;
// Columns narrower than this get the exact span only: 1e-3 of one is 2e-6 rad, a hundred times 2e-8.
constexpr double kQuickSpanMinColumn_rad = 2e-3;

// column_span's columns from cheap corner angles, when they are sure to be the same: each corner's angle
// from the centre is approx_atan(cross / dot) (one sine and cosine for the box, no atan2), and each end of
// the span must lie more than kSpanMargin_cols from a column edge, so the floor and ceiling below are
// those of the exact angles. Only for a box well clear of the eye (farther than twice its half-diagonal,
// every corner within 30 degrees of the centre); false leaves `first` and `last` to the exact span. `along`
// is core::unit(b.heading_rad).
bool quick_column_span(const CameraParams& p, Vec2 rel, double centre, const Body& b, Vec2 along, int& first,
                       int& last) {
  const double fov = core::deg_to_rad(p.fov_deg);
  const double step = fov / p.rays;
  if (step < kQuickSpanMinColumn_rad) return false;
  if (dot(rel, rel) <= 4.0 * half_diagonal_sq(b)) return false;
  const Vec2 ax = (0.5 * b.length_m) * along;
  const Vec2 ay = (0.5 * b.width_m) * Vec2{-along.y, along.x};
  // Every corner lies within 30 degrees of the centre, where atan is increasing: the span's ends are the
  // angles of the least and the greatest tangent, so two atans serve the four corners.
  double t_lo = 0.0, t_hi = 0.0;
  for (int sx = -1; sx <= 1; sx += 2) {
    for (int sy = -1; sy <= 1; sy += 2) {
      const Vec2 c = rel + (double(sx) * ax + double(sy) * ay);
      const double t = cross(rel, c) / dot(rel, c);
      t_lo = std::min(t_lo, t);
      t_hi = std::max(t_hi, t);
    }
  }
  const double lo = centre + approx_atan(t_lo), hi = centre + approx_atan(t_hi);
  const double first_at = (0.5 * fov - hi) / step - 0.5, last_at = (0.5 * fov - lo) / step - 0.5;
  if (whole_distance(first_at) < kSpanMargin_cols || whole_distance(last_at) < kSpanMargin_cols) {
    return false;
  }
  first = std::max(0, static_cast<int>(std::ceil(first_at)));
  last = std::min(p.rays - 1, static_cast<int>(std::floor(last_at)));
  return true;
}

// True when no ray of the lens can meet the box: its bounding circle, seen from the eye (outside it, at
// `rel` from it), lies wholly beyond an edge of the lens. The circle's angular radius asin(R / d) is at most
// its tangent R / sqrt(d^2 - R^2); the margin covers the rounding of both sides, far below a column.
bool out_of_view(const CameraParams& p, Vec2 rel, double centre, const Body& b) {
  constexpr double kViewMargin_rad = 1e-9;
  const double radius_sq = half_diagonal_sq(b);
  const double beyond = std::abs(centre) - 0.5 * core::deg_to_rad(p.fov_deg) - kViewMargin_rad;
  if (beyond <= 0.0) return false;
  const double clear_sq = dot(rel, rel) - radius_sq;  // d^2 - R^2
  if (clear_sq <= radius_sq) return false;  // d <= sqrt(2) R: the circle spans 90 degrees or more, no bound
  return beyond * beyond * clear_sq > radius_sq;  // beyond > R / sqrt(d^2 - R^2)
}

// The columns whose rays can meet a convex box: seen from outside it, a ray meets the box exactly when
// its direction lies within the angular span of the box's corners.
// Returns the bearing of the box's centre from the heading.
// A box out of view gets first > last; otherwise `along` is set to core::unit(b.heading_rad), worked out
// only then. `quick`, when given, is set true when the quick span served (each of its rays meets the box
// well inside).
double column_span(const CameraParams& p, Vec2 eye, double heading_rad, const Body& b, Vec2& along,
                   int& first, int& last, bool* quick = nullptr) {
  const Vec2 rel = b.pos - eye;
  // From the eye at +0 rel has the bits of b.pos (x - +0 is x, -0 too), so the body's polar memo serves.
  const bool at_origin = detail::same_bits(eye.x, 0.0) && detail::same_bits(eye.y, 0.0);
  const double centre =
      core::wrap_angle((at_origin ? polar_angle(b) : std::atan2(rel.y, rel.x)) - heading_rad);
  if (out_of_view(p, rel, centre, b)) {
    first = 0;
    last = -1;
    if (quick != nullptr) *quick = false;
    return centre;
  }
  along = heading_unit(b);
  const bool fast = quick_column_span(p, rel, centre, b, along, first, last);
  if (quick != nullptr) *quick = fast;
  if (fast) return centre;
  const Vec2 ax = (0.5 * b.length_m) * along;
  const Vec2 ay = (0.5 * b.width_m) * core::unit(b.heading_rad + 0.5 * std::numbers::pi);
  double lo = 0.0, hi = 0.0;
  for (int sx = -1; sx <= 1; sx += 2) {
    for (int sy = -1; sy <= 1; sy += 2) {
      const Vec2 c = rel + (double(sx) * ax + double(sy) * ay);
      const double off = core::wrap_angle(std::atan2(c.y, c.x) - heading_rad - centre);
      lo = std::min(lo, off);
      hi = std::max(hi, off);
    }
  }
  lo += centre;
  hi += centre;
  const double fov = core::deg_to_rad(p.fov_deg);
  const double step = fov / p.rays;
  first = std::max(0, static_cast<int>(std::ceil((0.5 * fov - hi) / step - 0.5)));
  last = std::min(p.rays - 1, static_cast<int>(std::floor((0.5 * fov - lo) / step - 0.5)));
  return centre;
}

// Range at the blob's centre column, to the blob's own robot. A bridged gap column misses the robot, so its
// neighbours stand in.
double blob_range(const CameraParams& p, Vec2 eye, double heading_rad, const Body& b, const Blob& blob) {
  const int mid = (blob.left + blob.right) / 2;
  for (int c : {mid, mid + 1, mid - 1}) {
    const double r = ray_box_range(eye, heading_rad + ray_angle(p, c), b);
    if (r < kInf) return r;
  }
  return norm(b.pos - eye);
}

}  // namespace

bool quick_blob_rows(const CameraParams& p, const BoxFrame& box, Vec2 eye, Vec2 dir, double& range_m,
                     int& half_rows, double height_m) {
  const double height = height_m > 0.0 ? height_m : p.robot_height_m;
  // The quick range differs from the exact one by a few ulps: a ray that runs this far inside the box
  // meets it in both, and a row count this far from a whole number rounds the same way in both.
  constexpr double kDepthMargin_m = 1e-9;
  constexpr double kRowMargin_rows = 1e-3;
  if (p.deg_per_row < 0.01) return false;  // approx_atan's 2e-8 rad would be too many rows
  double depth = 0.0;
  const double r = ray_box_range(box, eye, dir, &depth);
  if (!(r < kInf) || depth <= kDepthMargin_m || r <= 0.0) return false;
  const double rows = core::rad_to_deg(approx_atan(0.5 * height / r)) / p.deg_per_row;
  if (whole_distance(rows) < kRowMargin_rows) return false;
  range_m = r;
  half_rows = static_cast<int>(std::floor(rows));
  return true;
}

CameraFrame make_camera_frame(const CameraParams& p) {
  CameraFrame f;
  f.image = core::Image(p.width, p.height);
  f.column_body.assign(p.rays, -1);
  f.column_range.assign(p.rays, 0.0);
  f.column_gray.assign(p.rays, 0.0f);
  f.column_top.assign(p.rays, -1);
  f.column_bottom.assign(p.rays, -1);
  f.ray_unit.resize(p.rays);
  for (int c = 0; c < p.rays; ++c) f.ray_unit[c] = core::unit(ray_angle(p, c));
  return f;
}

void render(const CameraParams& p, Vec2 eye, double heading_rad, std::span<const Body> bodies,
            CameraFrame& f) {
  AUTOTELIC_ASSERT(static_cast<int>(f.column_body.size()) == p.rays);
  AUTOTELIC_ASSERT(static_cast<int>(bodies.size()) <= kMaxBodies);
  // Only the columns the last render wrote hold anything but the empty values: those are reset.
  if (f.dirty_lo <= f.dirty_hi) {
    const int lo = f.dirty_lo, end = f.dirty_hi + 1;
    std::fill(f.column_body.begin() + lo, f.column_body.begin() + end, -1);
    std::fill(f.column_range.begin() + lo, f.column_range.begin() + end, 0.0);
    std::fill(f.column_gray.begin() + lo, f.column_gray.begin() + end, 0.0f);
    std::fill(f.column_top.begin() + lo, f.column_top.begin() + end, -1);
    std::fill(f.column_bottom.begin() + lo, f.column_bottom.begin() + end, -1);
  }

  // Each ray returns the first robot it meets: where two robots' spans overlap, the nearer one wins.
  // Columns outside every body's span stay empty, so the loops below visit [lo_col, hi_col] only: the
  // same columns in the same order as a sweep over all rays, without the empty ones.
  int lo_col = p.rays, hi_col = -1;
  // Boxes in their own frames, made when a column first needs them (a lone body never does) from each body's
  // unit heading, worked out once for its span and its frame; a column's ray is its direction relative to
  // the heading, turned by the heading.
  const Vec2 turn = core::unit(heading_rad);
  core::Slots<Vec2, kMaxBodies> along;
  core::Slots<BoxFrame, kMaxBodies> frames;
  std::array<bool, kMaxBodies> framed{};
  const auto frame_of = [&](int b) -> const BoxFrame& {
    if (!framed[b]) {
      frames.set(b, box_frame(bodies[b], along[b]));
      framed[b] = true;
    }
    return frames[b];
  };
  const auto ray_dir = [&](int c) {
    const Vec2 rel = f.ray_unit[c];
    return Vec2{turn.x * rel.x - turn.y * rel.y, turn.y * rel.x + turn.x * rel.y};
  };
  // Where two spans overlap and every point of one box lies nearer than every point of the other, it wins
  // without a range test, if its span is a quick one (every ray in it meets the box well inside its edges,
  // so the exact test would find it too, and nearer). Otherwise both are range-tested. A box's points lie
  // between its distance from the eye and its farthest corner's (the margin covers their rounding).
  constexpr double kBoxMargin_m = 1e-9;
  std::array<double, kMaxBodies> near_m, far_m;
  std::array<bool, kMaxBodies> sure{};
  std::array<bool, kMaxBodies> unseen_in_lens{};  // a gray-0 body whose span lies in the lens
  for (int b = 0; b < static_cast<int>(bodies.size()); ++b) {
    int first = 0, last = -1;
    f.bearing_rad[b] = column_span(p, eye, heading_rad, bodies[b], along.set(b, {}), first, last, &sure[b]);
    if (!bodies[b].present || first > last) continue;  // away this trial, or out of view: no ray meets it
    if (bodies[b].gray == 0.0f) {  // gray 0: invisible, rays pass it by; only the sonar feels it
      unseen_in_lens[b] = true;
      continue;
    }
    lo_col = std::min(lo_col, first);
    hi_col = std::max(hi_col, last);
    const Body& body = bodies[b];
    const Vec2 from = eye - body.pos;  // the eye in the box's frame: along its length and across it
    const double ax = std::abs(dot(along[b], from)), ay = std::abs(cross(along[b], from));
    const double hx = 0.5 * body.length_m, hy = 0.5 * body.width_m;
    const double gap_x = std::max(ax - hx, 0.0), gap_y = std::max(ay - hy, 0.0);
    near_m[b] = std::sqrt(gap_x * gap_x + gap_y * gap_y) - kBoxMargin_m;
    far_m[b] = std::sqrt((ax + hx) * (ax + hx) + (ay + hy) * (ay + hy)) + kBoxMargin_m;
    for (int c = first; c <= last; ++c) {
      const int other = f.column_body[c];
      if (other < 0) {
        f.column_body[c] = b;
        continue;
      }
      if (sure[other] && far_m[other] < near_m[b]) continue;  // the other stays in front
      if (sure[b] && far_m[b] < near_m[other]) {
        f.column_body[c] = b;
        f.column_range[c] = 0.0;  // its range not worked out yet
        continue;
      }
      const Vec2 dir = ray_dir(c);
      if (f.column_range[c] == 0.0) f.column_range[c] = ray_box_range(frame_of(other), eye, dir);
      const double r = ray_box_range(frame_of(b), eye, dir);
      if (r < f.column_range[c]) {
        f.column_body[c] = b;
        f.column_range[c] = r;
      }
    }
  }

  // Blobs: runs of one robot's columns; a gap of one column does not split a run.
  f.blob_count = 0;
  std::array<int, kMaxBlobs> open;
  open.fill(-1);
  f.in_view = unseen_in_lens;  // a gray-0 body is "in view" when the robot faces it, though nothing shows it
  // Each open blob's last column is kept here too, so a run does not wait on its own store to the blob. A
  // run of one body's columns is taken whole: its first column joins or opens a blob, the rest extend it.
  std::array<int, kMaxBlobs> open_right;
  for (int c = lo_col; c <= hi_col; ++c) {
    const int b = f.column_body[c];
    if (b < 0) continue;
    int end = c;
    while (end < hi_col && f.column_body[end + 1] == b) ++end;
    f.in_view[b] = true;
    if (open[b] >= 0 && c - open_right[b] <= 2) {
      f.blobs[open[b]].right = end;
      open_right[b] = end;
    } else if (f.blob_count < kMaxBlobs) {
      open[b] = f.blob_count++;
      open_right[b] = end;
      f.blobs[open[b]] = Blob{b, c, end, 0, 0, 0.0, bodies[b].gray};
    }
    c = end;
  }

  // Synthetic height: rows centre -/+ floor(atan2(height / 2, range) / deg_per_row), clipped. Each blob's
  // range and rows come first from its box frame and the centre column's ray (quick_blob_rows); where that
  // is not sure to give the same rows, or two blobs' ranges are too close to be sure of their painting
  // order, every blob takes the exact range and atan2.
  const int centre_row = p.blob_rows / 2;
  std::array<int, kMaxBlobs> half_rows;
  bool quick = true;
  for (int i = 0; i < f.blob_count && quick; ++i) {
    Blob& blob = f.blobs[i];
    const int mid = (blob.left + blob.right) / 2;
    quick = quick_blob_rows(p, frame_of(blob.body), eye, ray_dir(mid), blob.range_m, half_rows[i],
                            bodies[blob.body].height_m);
  }
  constexpr double kOrderMargin_m = 1e-9;
  for (int i = 0; i < f.blob_count && quick; ++i) {
    for (int j = i + 1; j < f.blob_count && quick; ++j) {
      quick = std::abs(f.blobs[i].range_m - f.blobs[j].range_m) > kOrderMargin_m;
    }
  }
  for (int i = 0; i < f.blob_count; ++i) {
    Blob& blob = f.blobs[i];
    if (!quick) {
      blob.range_m = blob_range(p, eye, heading_rad, bodies[blob.body], blob);
      const double height = bodies[blob.body].height_m > 0.0 ? bodies[blob.body].height_m : p.robot_height_m;
      half_rows[i] = static_cast<int>(
          std::floor(core::rad_to_deg(std::atan2(0.5 * height, blob.range_m)) / p.deg_per_row));
    }
    blob.top = std::max(0, centre_row - half_rows[i]);
    blob.bottom = std::min(p.blob_rows - 1, centre_row + half_rows[i]);
  }

  // Paint the rectangles far to near, so a nearer blob covers a farther one where bridging made them meet.
  std::array<int, kMaxBlobs> order;
  for (int i = 0; i < f.blob_count; ++i) order[i] = i;
  std::sort(order.begin(), order.begin() + f.blob_count, [&](int a, int b) {
    return f.blobs[a].range_m > f.blobs[b].range_m || (f.blobs[a].range_m == f.blobs[b].range_m && a < b);
  });
  f.dirty_lo = lo_col;
  f.dirty_hi = hi_col;
  for (int k = 0; k < f.blob_count; ++k) {
    const Blob& blob = f.blobs[order[k]];
    for (int c = blob.left; c <= blob.right; ++c) {
      f.column_gray[c] = blob.gray;
      f.column_top[c] = blob.top;
      f.column_bottom[c] = blob.bottom;
    }
  }

  // Pool the blob image into width x height blocks, each cell the mean of its block. The image is cleared to
  // 0 first (std::fill) because only the cells under some blob are written below.
  std::fill(f.image.data.begin(), f.image.data.end(), 0.0f);
  const int block_w = p.rays / p.width;
  const int block_h = p.blob_rows / p.height;
  const float inv_area = 1.0f / static_cast<float>(block_w * block_h);
  // Each cell adds its block's columns left to right into a register, then stores the sum: the same sums
  // as adding each column into the image, without each addition waiting on the last one's store. Inside a
  // blob a block's columns are alike (one rectangle, one gray), so each row's share is worked out once.
  // A cell alike the alike cell just before it (the same rectangle and gray) has that cell's sums.
  int last_alike = -2;  // the last alike cell; none yet (-1 would be "the cell before cell 0")
  const auto pool_cell = [&](int cell_col) {
    const int first = cell_col * block_w, end = first + block_w;
    const int top = f.column_top[first], bottom = f.column_bottom[first];
    const float gray = f.column_gray[first];
    bool alike = top >= 0;
    for (int c = first + 1; c < end && alike; ++c) {
      alike = f.column_top[c] == top && f.column_bottom[c] == bottom && f.column_gray[c] == gray;
    }
    if (alike && last_alike == cell_col - 1 && f.column_top[first - 1] == top &&
        f.column_bottom[first - 1] == bottom && f.column_gray[first - 1] == gray) {
      for (int row = top / block_h; row <= bottom / block_h; ++row) {
        f.image.at(cell_col, row) = f.image.at(cell_col - 1, row);
      }
      last_alike = cell_col;
      return;
    }
    if (alike) {
      last_alike = cell_col;
      for (int row = top / block_h; row <= bottom / block_h; ++row) {
        const int count = std::min(bottom, row * block_h + block_h - 1) - std::max(top, row * block_h) + 1;
        const float share = gray * static_cast<float>(count) * inv_area;
        float sum = 0.0f;
        for (int c = first; c < end; ++c) sum += share;
        f.image.at(cell_col, row) = sum;
      }
      return;
    }
    int rows_top = p.blob_rows, rows_bottom = -1;
    for (int c = first; c < end; ++c) {
      if (f.column_top[c] < 0) continue;
      rows_top = std::min(rows_top, f.column_top[c]);
      rows_bottom = std::max(rows_bottom, f.column_bottom[c]);
    }
    if (rows_bottom < 0) return;
    for (int row = rows_top / block_h; row <= rows_bottom / block_h; ++row) {
      float sum = 0.0f;
      for (int c = first; c < end; ++c) {
        if (f.column_top[c] < 0) continue;
        const int count = std::min(f.column_bottom[c], row * block_h + block_h - 1) -
                          std::max(f.column_top[c], row * block_h) + 1;
        if (count > 0) sum += f.column_gray[c] * static_cast<float>(count) * inv_area;
      }
      f.image.at(cell_col, row) = sum;
    }
  };
  // Only the cells under some blob are visited (the others stay 0), left to right: the blobs were opened
  // left to right, so their first columns increase, and each blob's cells follow the last cell visited.
  int next_cell = 0;  // cells before this one are done
  for (int i = 0; i < f.blob_count; ++i) {
    const int blob_last_cell = f.blobs[i].right / block_w;
    for (int cell_col = std::max(next_cell, f.blobs[i].left / block_w); cell_col <= blob_last_cell;
         ++cell_col) {
      pool_cell(cell_col);
    }
    next_cell = std::max(next_cell, blob_last_cell + 1);
  }
}

void add_noise(const CameraParams& p, core::Rng& rng, core::Image& image) {
  std::vector<float>& v = image.data;
  if (p.noise_sigma > 0.0) {
    // One Box-Muller pair serves two pixels.
    for (std::size_t i = 0; i < v.size(); i += 2) {
      double a = 0.0, b = 0.0;
      rng.normal_pair(a, b);
      v[i] = static_cast<float>(std::clamp(v[i] + p.noise_sigma * a, 0.0, 1.0));
      if (i + 1 < v.size()) v[i + 1] = static_cast<float>(std::clamp(v[i + 1] + p.noise_sigma * b, 0.0, 1.0));
    }
  }
  if (p.dropout > 0.0) {
    for (float& x : v) {
      if (rng.uniform() < p.dropout) x = 0.0f;
    }
  }
}

bool body_in_view(const CameraFrame& f, int index) {
  return index >= 0 && index < kMaxBodies && f.in_view[index];
}

}  // namespace autotelic::sim
