#include "autotelic/sim/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "autotelic/core/rng.hpp"

using namespace autotelic;
using namespace autotelic::sim;

namespace {

constexpr double kPi = std::numbers::pi;

// A decoy at `range_m` from the camera at bearing `bearing_rad`, broadside to it as on its path.
Body decoy_at(double range_m, double bearing_rad, float gray = 1.0f) {
  Body b;
  b.length_m = RobotShape{}.length_m;
  b.width_m = RobotShape{}.width_m;
  b.pos = range_m * core::unit(bearing_rad);
  b.heading_rad = bearing_rad + kPi / 2;
  b.gray = gray;
  return b;
}

int touched_pixels(const core::Image& img) {
  int n = 0;
  for (float v : img.data) n += v > 0.0f;
  return n;
}

double column_centroid(const core::Image& img) {
  double sum = 0, mass = 0;
  for (int r = 0; r < img.height; ++r) {
    for (int c = 0; c < img.width; ++c) {
      sum += c * img.at(c, r);
      mass += img.at(c, r);
    }
  }
  return sum / mass;
}

}  // namespace

TEST(Camera, DecoyDeadAheadAtOneAndAHalfMetresTouchesAboutSixteenPixels) {
  CameraParams p;
  CameraFrame f = make_camera_frame(p);
  const Body b = decoy_at(1.5, 0.0);
  render(p, {0, 0}, 0.0, std::span(&b, 1), f);
  const int n = touched_pixels(f.image);
  EXPECT_GE(n, 13);
  EXPECT_LE(n, 21);
  EXPECT_NEAR(column_centroid(f.image), 19.5, 0.5);
  ASSERT_EQ(f.blob_count, 1);
  EXPECT_NEAR(f.blobs[0].range_m, 1.5 - 0.165, 1e-3) << "to its near face";
}

TEST(Camera, ImageValuesStayInTheUnitInterval) {
  CameraParams p;
  CameraFrame f = make_camera_frame(p);
  core::Rng rng(5);
  for (int i = 0; i < 500; ++i) {
    Body b = decoy_at(rng.uniform(0.4, 1.9), rng.uniform(-kPi, kPi));
    b.heading_rad = rng.uniform(-kPi, kPi);
    render(p, {0, 0}, rng.uniform(-kPi, kPi), std::span(&b, 1), f);
    for (float v : f.image.data) {
      ASSERT_GE(v, 0.0f);
      ASSERT_LE(v, 1.0f + 1e-6f);
    }
  }
}

TEST(Camera, DecoyBehindTheRobotGivesAnEmptyImage) {
  CameraParams p;
  CameraFrame f = make_camera_frame(p);
  const Body b = decoy_at(1.5, kPi);
  render(p, {0, 0}, 0.0, std::span(&b, 1), f);
  EXPECT_EQ(touched_pixels(f.image), 0);
  EXPECT_EQ(f.blob_count, 0);
  EXPECT_FALSE(body_in_view(f, 0));
}

TEST(Camera, DecoyOutsideTheLensButInFrontGivesNothing) {
  CameraParams p;
  CameraFrame f = make_camera_frame(p);
  const Body b = decoy_at(1.5, core::deg_to_rad(75.0));  // left of the 60 degree half-angle by its width
  render(p, {0, 0}, 0.0, std::span(&b, 1), f);
  EXPECT_EQ(touched_pixels(f.image), 0);
}

TEST(Camera, DecoyAtTheLeftEdgeFillsTheFirstColumnsOnly) {
  CameraParams p;
  CameraFrame f = make_camera_frame(p);
  const Body b = decoy_at(1.5, core::deg_to_rad(60.0));  // centred on the left edge: half of it in view
  render(p, {0, 0}, 0.0, std::span(&b, 1), f);
  ASSERT_EQ(f.blob_count, 1);
  EXPECT_EQ(f.blobs[0].left, 0);
  EXPECT_LT(f.blobs[0].right, 20);
  EXPECT_LT(column_centroid(f.image), 2.0);
}

TEST(Camera, DecoyAtTheRightEdgeFillsTheLastColumnsOnly) {
  CameraParams p;
  CameraFrame f = make_camera_frame(p);
  const Body b = decoy_at(1.5, core::deg_to_rad(-60.0));
  render(p, {0, 0}, 0.0, std::span(&b, 1), f);
  ASSERT_EQ(f.blob_count, 1);
  EXPECT_EQ(f.blobs[0].right, p.rays - 1);
  EXPECT_GT(f.blobs[0].left, p.rays - 20);
  EXPECT_GT(column_centroid(f.image), 37.5);
}

TEST(Camera, LeftOfTheHeadingShowsInTheLeftColumns) {
  CameraParams p;
  CameraFrame f = make_camera_frame(p);
  const Body b = decoy_at(1.5, core::deg_to_rad(30.0));
  render(p, {0, 0}, 0.0, std::span(&b, 1), f);
  // 30 degrees left of centre is a quarter of the lens: column 10 of 40.
  EXPECT_NEAR(column_centroid(f.image), 9.5, 1.0);
}

TEST(Camera, NearerDecoyLooksTaller) {
  CameraParams p;
  CameraFrame f = make_camera_frame(p);
  const Body near = decoy_at(0.8, 0.0), far = decoy_at(1.8, 0.0);
  render(p, {0, 0}, 0.0, std::span(&near, 1), f);
  const int near_rows = f.blobs[0].bottom - f.blobs[0].top;
  render(p, {0, 0}, 0.0, std::span(&far, 1), f);
  const int far_rows = f.blobs[0].bottom - f.blobs[0].top;
  EXPECT_GT(near_rows, far_rows);
  // Stage's synthetic height: 60 -/+ floor(atan2(0.3, range) / 1 degree).
  EXPECT_EQ(f.blobs[0].top, 60 - static_cast<int>(core::rad_to_deg(std::atan2(0.3, 1.8 - 0.165))));
}

TEST(Camera, NearerRobotHidesAFartherOne) {
  CameraParams p;
  CameraFrame f = make_camera_frame(p);
  const Body bodies[2] = {decoy_at(1.5, 0.0, 1.0f), decoy_at(0.8, 0.0, 0.5f)};
  render(p, {0, 0}, 0.0, bodies, f);
  EXPECT_FALSE(body_in_view(f, 0));
  EXPECT_TRUE(body_in_view(f, 1));
  for (float v : f.image.data) EXPECT_LE(v, 0.5f + 1e-6f);
}

TEST(Camera, PartlyHiddenRobotShowsBesideTheNearerOne) {
  CameraParams p;
  CameraFrame f = make_camera_frame(p);
  const Body bodies[2] = {decoy_at(1.5, core::deg_to_rad(25.0), 1.0f), decoy_at(0.8, 0.0, 0.5f)};
  render(p, {0, 0}, 0.0, bodies, f);
  EXPECT_TRUE(body_in_view(f, 0));
  EXPECT_TRUE(body_in_view(f, 1));
  // Every column showing the far robot lies left of every column showing the near one.
  int far_right = -1, near_left = p.rays;
  for (int c = 0; c < p.rays; ++c) {
    if (f.column_body[c] == 0) far_right = std::max(far_right, c);
    if (f.column_body[c] == 1) near_left = std::min(near_left, c);
  }
  EXPECT_LT(far_right, near_left);
}

// A thin pole in front of the decoy hides some of its rays: hiding one column leaves the decoy one blob,
// hiding two splits it in two.
TEST(Camera, OneColumnGapDoesNotSplitABlobTwoDo) {
  CameraParams p;
  CameraFrame f = make_camera_frame(p);
  const double step = core::deg_to_rad(p.fov_deg / p.rays);
  auto pole_at = [&](double column, double width_m) {
    Body b = decoy_at(0.75, core::deg_to_rad(p.fov_deg / 2) - (column + 0.5) * step, 0.5f);
    b.length_m = width_m;
    b.width_m = 0.005;
    return b;
  };
  auto decoy_blobs = [&]() {
    int n = 0;
    for (int i = 0; i < f.blob_count; ++i) n += f.blobs[i].body == 0;
    return n;
  };
  const double ray_gap_m = 0.75 * step;
  const Body one[2] = {decoy_at(1.5, 0.0), pole_at(80, 0.5 * ray_gap_m)};
  render(p, {0, 0}, 0.0, one, f);
  ASSERT_EQ(f.column_body[80], 1);
  ASSERT_EQ(f.column_body[79], 0);
  ASSERT_EQ(f.column_body[81], 0);
  EXPECT_EQ(decoy_blobs(), 1);
  const Body two[2] = {decoy_at(1.5, 0.0), pole_at(80.5, 1.5 * ray_gap_m)};
  render(p, {0, 0}, 0.0, two, f);
  ASSERT_EQ(f.column_body[80], 1);
  ASSERT_EQ(f.column_body[81], 1);
  EXPECT_EQ(decoy_blobs(), 2);
}

TEST(Camera, SameSceneSameImage) {
  CameraParams p;
  CameraFrame a = make_camera_frame(p), b = make_camera_frame(p);
  const Body d = decoy_at(1.4, 0.3);
  render(p, {0, 0}, 0.1, std::span(&d, 1), a);
  render(p, {0, 0}, 0.1, std::span(&d, 1), b);
  EXPECT_EQ(a.image.data, b.image.data);
}

TEST(Camera, ReportsEachBodysBearingAndWhetherItIsInView) {
  const CameraParams p;
  CameraFrame f = make_camera_frame(p);
  const Body bodies[2] = {decoy_at(1.5, core::deg_to_rad(20.0)), decoy_at(1.2, core::deg_to_rad(150.0))};
  render(p, {0.0, 0.0}, 0.0, bodies, f);
  EXPECT_NEAR(f.bearing_rad[0], core::deg_to_rad(20.0), 1e-12);
  EXPECT_NEAR(f.bearing_rad[1], core::deg_to_rad(150.0), 1e-12);
  EXPECT_TRUE(f.in_view[0]);
  EXPECT_FALSE(f.in_view[1]);  // behind the robot
  EXPECT_TRUE(body_in_view(f, 0));
  EXPECT_FALSE(body_in_view(f, 1));
  EXPECT_FALSE(body_in_view(f, 7));
}

namespace {

// A panel of `width_m` at `range_m` dead ahead, its face toward the camera.
Body panel_at(double range_m, double width_m, float gray = 1.0f) {
  Body b;
  b.length_m = width_m;
  b.width_m = 0.02;
  b.pos = {range_m, 0.0};
  b.heading_rad = kPi / 2;
  b.gray = gray;
  return b;
}

int lit_columns(const CameraFrame& f) {
  int n = 0;
  for (int c : f.column_body) n += c >= 0;
  return n;
}

}  // namespace

TEST(Camera, APanelsWidthInPixelsFollowsItsRange) {
  const CameraParams p;
  CameraFrame f = make_camera_frame(p);
  int previous = 1 << 30;
  for (double range : {0.8, 1.2, 1.6}) {
    const Body b = panel_at(range, 0.5);
    render(p, {0, 0}, 0.0, std::span(&b, 1), f);
    const int cols = lit_columns(f);
    // Its angular width is 2 atan(0.25 / range); one ray a 0.75 degree column.
    const double expected = 2.0 * core::rad_to_deg(std::atan(0.25 / range)) / (p.fov_deg / p.rays);
    EXPECT_NEAR(cols, expected, 2.0) << range;
    EXPECT_LT(cols, previous);
    previous = cols;
  }
}

TEST(Camera, EachBodyPaintsItsOwnGrayLevel) {
  const CameraParams p;
  CameraFrame f = make_camera_frame(p);
  const Body bodies[2] = {decoy_at(1.5, core::deg_to_rad(30.0), 1.0f),
                          decoy_at(1.5, core::deg_to_rad(-30.0), 0.4f)};
  render(p, {0, 0}, 0.0, bodies, f);
  float left = 0.0f, right = 0.0f;
  for (int row = 0; row < f.image.height; ++row) {
    for (int col = 0; col < 20; ++col) left = std::max(left, f.image.at(col, row));
    for (int col = 20; col < 40; ++col) right = std::max(right, f.image.at(col, row));
  }
  EXPECT_FLOAT_EQ(left, 1.0f);  // a full cell of the white body
  EXPECT_FLOAT_EQ(right, 0.4f);
}

TEST(Camera, ABodyAwayForTheTrialIsNeitherSeenNorInTheWay) {
  const CameraParams p;
  CameraFrame f = make_camera_frame(p);
  Body near = decoy_at(0.8, 0.0, 0.5f), far = decoy_at(1.5, 0.0, 1.0f);
  near.present = false;
  const Body bodies[2] = {near, far};
  render(p, {0, 0}, 0.0, bodies, f);
  EXPECT_FALSE(f.in_view[0]);
  EXPECT_TRUE(f.in_view[1]);  // the far one is no longer hidden
  float top = 0.0f;
  for (float v : f.image.data) top = std::max(top, v);
  EXPECT_FLOAT_EQ(top, 1.0f);
}

TEST(Camera, NoiseHasItsMeanAndSpreadAndDropoutItsRate) {
  CameraParams p;
  p.noise_sigma = 0.1;
  core::Rng rng(9);
  double sum = 0.0, sum2 = 0.0;
  long n = 0;
  for (int k = 0; k < 500; ++k) {
    core::Image img(40, 10);
    core::fill(img, 0.5f);  // away from the clipping at 0 and 1
    add_noise(p, rng, img);
    for (float v : img.data) {
      sum += v - 0.5;
      sum2 += (v - 0.5) * (v - 0.5);
      ++n;
    }
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.002);  // 200k draws: the standard error of the mean is 0.0002
  EXPECT_NEAR(sd, 0.1, 0.002);
  p.noise_sigma = 0.0;
  p.dropout = 0.25;
  long zeros = 0;
  for (int k = 0; k < 500; ++k) {
    core::Image img(40, 10);
    core::fill(img, 1.0f);
    add_noise(p, rng, img);
    for (float v : img.data) zeros += v == 0.0f;
  }
  EXPECT_NEAR(static_cast<double>(zeros) / n, 0.25, 0.005);
}

TEST(Camera, NoiseIsClippedToTheUnitInterval) {
  CameraParams p;
  p.noise_sigma = 0.5;
  core::Rng rng(3);
  core::Image img(40, 10);
  for (int k = 0; k < 200; ++k) {
    add_noise(p, rng, img);
    for (float v : img.data) {
      ASSERT_GE(v, 0.0f);
      ASSERT_LE(v, 1.0f);
    }
  }
}

// quick_blob_rows: the blob's range and half-height from a box frame, or false where the exact way must
// decide.
TEST(Camera, QuickBlobRowsMatchTheExactRangeAndAtan2) {
  constexpr double kRangeTolerance_m = 1e-12;
  CameraParams p;
  core::Rng rng(7);
  int quick = 0;
  for (int i = 0; i < 2000; ++i) {
    const double bearing = (rng.uniform() - 0.5) * kPi;
    const Body b = decoy_at(0.6 + 1.6 * rng.uniform(), bearing);
    const double dir_rad = bearing + 0.05 * (rng.uniform() - 0.5);
    const double exact = ray_box_range({0, 0}, dir_rad, b);
    double range = 0.0;
    int half = -1;
    if (!quick_blob_rows(p, box_frame(b), {0, 0}, core::unit(dir_rad), range, half)) continue;
    ++quick;
    EXPECT_NEAR(range, exact, kRangeTolerance_m);
    const int exact_half = static_cast<int>(
        std::floor(core::rad_to_deg(std::atan2(0.5 * p.robot_height_m, exact)) / p.deg_per_row));
    EXPECT_EQ(half, exact_half) << "range " << exact;
  }
  EXPECT_GT(quick, 1900) << "almost every ray takes the quick way";
}

TEST(Camera, QuickBlobRowsLeaveAWholeRowCountToTheExactWay) {
  CameraParams p;
  // A panel face-on dead ahead whose near face is where the half-height is exactly 8 rows.
  const double face_m = 0.5 * p.robot_height_m / std::tan(core::deg_to_rad(8.0 * p.deg_per_row));
  Body b;
  b.length_m = 0.5;
  b.width_m = 0.02;
  b.heading_rad = kPi / 2;
  b.pos = {face_m + 0.01, 0.0};
  double range = 0.0;
  int half = -1;
  EXPECT_FALSE(quick_blob_rows(p, box_frame(b), {0, 0}, {1.0, 0.0}, range, half));
  b.pos.x += 0.05;
  EXPECT_TRUE(quick_blob_rows(p, box_frame(b), {0, 0}, {1.0, 0.0}, range, half));
  EXPECT_EQ(half, 7);
}

TEST(Camera, QuickBlobRowsLeaveAGrazingRayOrAMissToTheExactWay) {
  CameraParams p;
  Body b;
  b.length_m = 0.4;
  b.width_m = 0.2;
  b.heading_rad = 0.3;
  // Its lowest corner on the ray y = 0, the rest of it above.
  b.pos = {1.5, 0.5 * b.length_m * std::sin(0.3) + 0.5 * b.width_m * std::cos(0.3)};
  double range = 0.0;
  int half = -1;
  EXPECT_FALSE(quick_blob_rows(p, box_frame(b), {0, 0}, {1.0, 0.0}, range, half)) << "grazing";
  b.pos.y = 0.3;
  EXPECT_FALSE(quick_blob_rows(p, box_frame(b), {0, 0}, {1.0, 0.0}, range, half)) << "a miss";
}

// Overlapping spans decided by bounding circles (or range tests where they cannot decide): each column
// shows the body whose box its ray meets first, as range-testing every body would find.
TEST(Camera, EachColumnShowsTheBodyItsRayMeetsFirst) {
  constexpr double kClear_m = 1e-6;  // columns nearer than this to a tie or an edge are not checked
  CameraParams p;
  CameraFrame f = make_camera_frame(p);
  core::Rng rng(11);
  int checked = 0;
  for (int scene = 0; scene < 300; ++scene) {
    std::array<Body, 4> bodies;
    for (Body& b : bodies) {
      b = decoy_at(0.5 + 1.5 * rng.uniform(), (rng.uniform() - 0.5) * 2.2);
      b.heading_rad = 2.0 * kPi * rng.uniform();
    }
    const double heading = 0.3 * (rng.uniform() - 0.5);
    render(p, {0, 0}, heading, bodies, f);
    for (int c = 0; c < p.rays; ++c) {
      const double fov = core::deg_to_rad(p.fov_deg);
      const double dir_rad = heading + 0.5 * fov - (c + 0.5) * fov / p.rays;
      int best = -1;
      double best_r = std::numeric_limits<double>::infinity(), second_r = best_r;
      for (int b = 0; b < 4; ++b) {
        const double r = ray_box_range({0, 0}, dir_rad, bodies[b]);
        if (r < best_r) {
          second_r = best_r;
          best_r = r;
          best = b;
        } else {
          second_r = std::min(second_r, r);
        }
      }
      // Skip rays that graze a box (a nudge would change what they meet) or meet two at one range.
      bool grazing = false;
      for (const Body& b : bodies) {
        for (double nudge : {-kClear_m, kClear_m}) {
          const bool hit = ray_box_range({0, 0}, dir_rad, b) < 1e300;
          grazing = grazing || hit != (ray_box_range({0, 0}, dir_rad + nudge, b) < 1e300);
        }
      }
      if (grazing || second_r - best_r < kClear_m) continue;
      ++checked;
      EXPECT_EQ(f.column_body[c], best) << "scene " << scene << " column " << c;
    }
  }
  EXPECT_GT(checked, 5000);
}

// A body near an edge of the lens, on either side: the render finds it in view exactly when some column's
// ray meets it (the out-of-view shortcut by its bounding circle must never hide a body a ray meets).
TEST(Camera, ABodyByTheLensEdgeIsInViewExactlyWhenARayMeetsIt) {
  CameraParams p;
  CameraFrame f = make_camera_frame(p);
  core::Rng rng(5);
  const double fov = core::deg_to_rad(p.fov_deg);
  int in = 0, out = 0;
  for (int scene = 0; scene < 4000; ++scene) {
    const double range = 0.45 + 1.6 * rng.uniform();
    const double side = rng.uniform() < 0.5 ? -1.0 : 1.0;
    Body b = decoy_at(range, side * (0.5 * fov + 0.4 * (rng.uniform() - 0.3)));
    b.heading_rad = 2.0 * kPi * rng.uniform();
    const Body one[] = {b};
    render(p, {0, 0}, 0.0, one, f);
    bool met = false, grazing = false;
    for (int c = 0; c < p.rays; ++c) {
      const double dir_rad = 0.5 * fov - (c + 0.5) * fov / p.rays;
      const bool hit = ray_box_range({0, 0}, dir_rad, b) < 1e300;
      met = met || hit;
      for (double nudge : {-1e-9, 1e-9}) {
        grazing = grazing || hit != (ray_box_range({0, 0}, dir_rad + nudge, b) < 1e300);
      }
    }
    if (grazing) continue;
    EXPECT_EQ(body_in_view(f, 0), met) << "scene " << scene;
    (met ? in : out) += 1;
  }
  EXPECT_GT(in, 500);
  EXPECT_GT(out, 500);
}

// A lens of very narrow columns (1 degree over 16000 rays, 1.1e-6 rad each), where the approximate span's
// error would be too many columns: each body must still own exactly the columns its rays meet. A box is
// convex, so they are one blob; its ends are checked column by column.
TEST(Camera, NarrowColumnsStillShowTheBodyEachRayMeets) {
  CameraParams p;
  p.fov_deg = 1.0;
  p.rays = 16000;
  CameraFrame f = make_camera_frame(p);
  core::Rng rng(3);
  const double fov = core::deg_to_rad(p.fov_deg);
  const auto meets = [&](const Body& b, int c) {
    return c >= 0 && c < p.rays && ray_box_range({0, 0}, 0.5 * fov - (c + 0.5) * fov / p.rays, b) < 1e300;
  };
  const auto grazes = [&](const Body& b, int c) {
    const double dir_rad = 0.5 * fov - (c + 0.5) * fov / p.rays;
    const bool hit = ray_box_range({0, 0}, dir_rad, b) < 1e300;
    return hit != (ray_box_range({0, 0}, dir_rad - 1e-12, b) < 1e300) ||
           hit != (ray_box_range({0, 0}, dir_rad + 1e-12, b) < 1e300);
  };
  int ends = 0;
  for (int scene = 0; scene < 40000; ++scene) {
    // Near the eye and off to one side: a corner seen some 20-25 degrees from the body's centre (where the
    // approximate atan is least exact) may fall inside the lens.
    Body b = decoy_at(0.56 + 0.5 * rng.uniform(), 0.9 * (rng.uniform() - 0.5));
    b.heading_rad = 2.0 * kPi * rng.uniform();
    const Body one[] = {b};
    render(p, {0, 0}, 0.0, one, f);
    ASSERT_LE(f.blob_count, 1) << "scene " << scene;
    const int first = f.blob_count == 1 ? f.blobs[0].left : -1,
              last = f.blob_count == 1 ? f.blobs[0].right : -2;
    if (first < 0) {
      ASSERT_FALSE(meets(b, 0) && !grazes(b, 0)) << "scene " << scene;  // cheap: one ray of a tiny lens
      continue;
    }
    for (int c : {first - 1, first, last, last + 1}) {
      if (c < 0 || c >= p.rays || grazes(b, c)) continue;
      ++ends;
      ASSERT_EQ(meets(b, c), c >= first && c <= last) << "scene " << scene << " column " << c;
      ASSERT_EQ(f.column_body[c], meets(b, c) ? 0 : -1) << "scene " << scene << " column " << c;
    }
  }
  EXPECT_GT(ends, 10000);
}
