#include "autotelic/agent/forager.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <numbers>
#include <span>
#include <string>

#include "alloc_counter.hpp"
#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/step.hpp"
#include "autotelic/sim/motor.hpp"
#include "scenes.hpp"

using namespace autotelic;
using namespace autotelic::agent;

namespace {

constexpr float kFood = 0.8f;
constexpr float kDecoy = 1.0f;
constexpr int kStop = sim::kStopLevel;

// Columns [left, right] of a body of `gray` as the camera paints it (sim/camera.hpp), `above` blob rows of
// it above the horizon and one more below, pooled in blocks of 12 rows: the row below the horizon holds
// gray (above + 1) / 12, the row above it gray above / 12 (both full from 12 rows on).
void paint(core::Image& img, int left, int right, float gray, int above = 11) {
  const float below_share = std::min(above + 1, 12) / 12.0f, above_share = std::min(above, 12) / 12.0f;
  for (int col = left; col <= right; ++col) {
    img.at(col, 5) = gray * below_share;
    img.at(col, 4) = gray * above_share;
  }
}

core::Image with_blob(int left, int right, float gray = kFood, int above = 11) {
  core::Image img(40, 10);
  paint(img, left, right, gray, above);
  return img;
}

const std::string kHomeostasis = std::string(AUTOTELIC_CONFIGS) + "/homeostasis.toml";
const ForagerCamera kCam = forager_camera(sim::CameraParams{});

// One decision of a fresh forager: the turn level, and the drive level in `drive`.
int decide_once(const core::Image& img, int& drive) {
  ForagerState st = make_forager_state(kCam);
  return forager_level(ForagerParams{}, kCam, st, img, drive);
}

// A food body (as sim/arena.cpp makes one) at `range_m` and `bearing_rad` (left positive) from a camera at
// the origin facing east, its face toward the camera.
sim::Body food_ahead(double range_m, double bearing_rad = 0.0) {
  sim::Body b;
  b.length_m = b.width_m = 0.2;
  b.height_m = 0.2;
  b.gray = kFood;
  b.pos = range_m * core::unit(bearing_rad);
  b.heading_rad = bearing_rad + 0.5 * std::numbers::pi;
  return b;
}

}  // namespace

TEST(Forager, FoodLeftOfCentreTurnsLeftInPlace) {
  int drive = -1;
  EXPECT_LT(decide_once(with_blob(4, 7), drive), kStop);
  EXPECT_EQ(drive, kStop);
}

TEST(Forager, FoodRightOfCentreTurnsRightInPlace) {
  int drive = -1;
  EXPECT_GT(decide_once(with_blob(30, 33), drive), kStop);
  EXPECT_EQ(drive, kStop);
}

TEST(Forager, CentredFoodDrivesForward) {
  int drive = -1;
  EXPECT_EQ(decide_once(with_blob(18, 21), drive), kStop);
  EXPECT_EQ(drive, sim::kMotorBits);
}

TEST(Forager, FoodJustOffCentreDrivesForwardWhileTurningTowardIt) {
  int drive = -1;
  EXPECT_GT(decide_once(with_blob(20, 23), drive), kStop);  // centre 21.5: two columns right of 19.5
  EXPECT_EQ(drive, sim::kMotorBits);
}

TEST(Forager, NoFoodTurnsInPlaceTowardWhereFoodWasLastSeen) {
  const ForagerParams p;
  ForagerState st = make_forager_state(kCam);
  const core::Image empty(40, 10);
  int drive = -1;
  forager_level(p, kCam, st, with_blob(34, 36), drive);
  EXPECT_EQ(forager_level(p, kCam, st, empty, drive), kStop + p.search_levels);
  EXPECT_EQ(drive, kStop);
  forager_level(p, kCam, st, with_blob(2, 4), drive);
  EXPECT_EQ(forager_level(p, kCam, st, empty, drive), kStop - p.search_levels);
  EXPECT_EQ(drive, kStop);
}

TEST(Forager, OfTwoFoodsTheWiderNearerOneWins) {
  core::Image img(40, 10);
  paint(img, 3, 4, kFood, 3);     // far, on the left
  paint(img, 28, 35, kFood, 11);  // near, on the right
  int drive = -1;
  EXPECT_GT(decide_once(img, drive), kStop);
  core::Image mirrored(40, 10);
  paint(mirrored, 3, 10, kFood, 11);
  paint(mirrored, 34, 35, kFood, 3);
  EXPECT_LT(decide_once(mirrored, drive), kStop);
}

TEST(Forager, TheDecoysGrayIsNotFood) {
  int drive = -1;
  const ForagerParams p;
  ForagerState st = make_forager_state(kCam);
  st.last_seen_left = false;
  EXPECT_EQ(forager_level(p, kCam, st, with_blob(16, 23, kDecoy), drive), kStop + p.search_levels);
  EXPECT_EQ(drive, kStop);  // it searches, not chases
  core::Image both = with_blob(16, 27, kDecoy);
  paint(both, 2, 4, kFood, 5);
  EXPECT_LT(decide_once(both, drive), kStop);  // the narrower food, not the wide decoy
}

// column_gray reads a body's own gray from the camera's real image at every range in the arena, where the
// brightest pixel of food falls from 0.8 (near) to a sixth of it (across the arena). The body sits on the
// centre of column 10 (28.5 degrees left), so that it fills that column at every range.
TEST(Forager, ColumnGrayReadsTheBodysGrayAtEveryRange) {
  const sim::CameraParams cam;
  sim::CameraFrame frame = sim::make_camera_frame(cam);
  constexpr double kTolerance = 1e-4;
  const double column_10_rad = core::deg_to_rad(28.5);
  for (double range_m = 0.3; range_m < 3.75; range_m += 0.1) {
    sim::Body body = food_ahead(range_m, column_10_rad);
    sim::render(cam, {0, 0}, 0.0, std::span(&body, 1), frame);
    EXPECT_NEAR(column_gray(kCam, frame.image, 10), kFood, kTolerance) << range_m;
    EXPECT_NEAR(column_gray(kCam, frame.image, 30), 0.0, kTolerance) << range_m;
    body.gray = kDecoy;  // the decoy's gray, a robot's height and size
    body.height_m = 0.0;
    body.length_m = 0.44;
    body.width_m = 0.33;
    sim::render(cam, {0, 0}, 0.0, std::span(&body, 1), frame);
    EXPECT_NEAR(column_gray(kCam, frame.image, 10), kDecoy, kTolerance) << range_m;
  }
}

TEST(Forager, RenderedFoodBesideTheDecoyIsTheOneItTurnsTo) {
  const sim::CameraParams cam;
  sim::CameraFrame frame = sim::make_camera_frame(cam);
  std::array<sim::Body, 2> bodies = {food_ahead(2.0, -0.4), food_ahead(1.0, 0.3)};
  bodies[1].length_m = 0.44;  // the decoy, left and nearer
  bodies[1].width_m = 0.33;
  bodies[1].height_m = 0.0;
  bodies[1].gray = kDecoy;
  sim::render(cam, {0, 0}, 0.0, bodies, frame);
  int drive = -1;
  EXPECT_GT(decide_once(frame.image, drive), kStop);  // the food is right of centre
}

TEST(Forager, AnUnchangedImageWhileDrivingForwardIsABumpAndItBacksOff) {
  ForagerParams p;
  p.stuck_steps = 2;
  p.backoff_steps = 3;
  ForagerState st = make_forager_state(kCam);
  const core::Image ahead = with_blob(18, 21);
  int drive = -1;
  forager_level(p, kCam, st, ahead, drive);
  ASSERT_EQ(drive, sim::kMotorBits);
  forager_level(p, kCam, st, ahead, drive);  // unchanged once
  ASSERT_EQ(drive, sim::kMotorBits);
  for (int k = 0; k < p.backoff_steps; ++k) {  // unchanged twice: a bump
    forager_level(p, kCam, st, ahead, drive);
    EXPECT_EQ(drive, 0) << k;
  }
  forager_level(p, kCam, st, ahead, drive);
  EXPECT_EQ(drive, sim::kMotorBits);
}

TEST(Forager, TurningToAndFroWhileDrivingForwardIsABump) {
  ForagerParams p;
  p.stuck_steps = 2;
  ForagerState st = make_forager_state(kCam);
  const core::Image a = with_blob(18, 21), b = with_blob(19, 22);  // pinned, it swings across the food
  int drive = -1;
  forager_level(p, kCam, st, a, drive);
  forager_level(p, kCam, st, b, drive);
  forager_level(p, kCam, st, a, drive);  // back to the image before: once
  ASSERT_EQ(drive, sim::kMotorBits);
  forager_level(p, kCam, st, b, drive);  // twice: a bump
  EXPECT_EQ(drive, 0);
}

TEST(Forager, AChangingImageWhileDrivingForwardIsNoBump) {
  const ForagerParams p;
  ForagerState st = make_forager_state(kCam);
  int drive = -1;
  for (int k = 0; k < 10; ++k) {
    forager_level(p, kCam, st, with_blob(19 - k / 2, 20 + k / 2, kFood, 11 + k), drive);
    EXPECT_EQ(drive, sim::kMotorBits) << k;
  }
}

TEST(Forager, TurningInPlaceBeforeAnUnchangedImageIsNoBump) {
  const ForagerParams p;
  ForagerState st = make_forager_state(kCam);
  const core::Image empty(40, 10);
  int drive = -1;
  for (int k = 0; k < 5; ++k) forager_level(p, kCam, st, empty, drive);
  EXPECT_EQ(drive, kStop);
  EXPECT_EQ(st.backoff_left, 0);
}

TEST(Forager, ControllerStateSurvivesSaveAndRestore) {
  ForagerParams p;
  p.stuck_steps = 1;
  ForagerController a(p, sim::CameraParams{});
  agent::StepInfo info;
  a.decide(with_blob(18, 21), info);
  a.decide(with_blob(18, 21), info);  // a bump: backing off
  core::ByteWriter out;
  a.save(out);
  ForagerController b(p, sim::CameraParams{});
  core::ByteReader in(out.bytes());
  ASSERT_EQ(b.restore(in), "");
  EXPECT_EQ(in.remaining(), 0u);
  agent::StepInfo ia, ib;
  const core::Image img = with_blob(18, 21);
  for (int k = 0; k < 12; ++k) {
    EXPECT_EQ(a.decide(img, ia), b.decide(img, ib)) << k;
    EXPECT_EQ(ia.drive_level, ib.drive_level) << k;
  }
  std::string bad = out.bytes();
  bad[0] = 7;
  core::ByteReader bad_in(bad);
  EXPECT_NE(b.restore(bad_in), "");
  core::ByteReader short_in(std::string_view(out.bytes()).substr(0, 20));
  EXPECT_NE(b.restore(short_in), "");
}

TEST(Forager, DecideDoesNotAllocate) {
  ForagerController c(ForagerParams{}, sim::CameraParams{});
  const core::Image a = with_blob(18, 21), b = with_blob(3, 9), empty(40, 10);
  agent::StepInfo info;
  c.decide(a, info);
  const long before = testing_support::allocations();
  for (int k = 0; k < 100; ++k) c.decide(k % 3 == 0 ? a : (k % 3 == 1 ? b : empty), info);
  EXPECT_EQ(testing_support::allocations(), before);
}

TEST(Forager, KeysRefuseValuesOutOfRange) {
  for (const char* bad : {"forager.food_gray=0", "forager.food_gray=1.5", "forager.gray_tolerance=-0.1",
                          "forager.centre_columns=-1", "forager.search_levels=0", "forager.search_levels=5",
                          "forager.backoff_steps=-1", "forager.stuck_steps=0", "forager.gain=-1"}) {
    const experiment::ConfigResult r = experiment::load_config(kHomeostasis, {"run.controller=forager", bad});
    ASSERT_EQ(r.errors.size(), 1u) << bad;
    const std::string key = std::string(bad).substr(0, std::string(bad).find('='));
    EXPECT_NE(r.errors.front().find(key), std::string::npos) << r.errors.front();
  }
}

TEST(Forager, AFixedRobotIsRefusedByName) {
  const experiment::ConfigResult r = experiment::config_from_overrides({"run.controller=forager"});
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors.front().find("run.controller"), std::string::npos) << r.errors.front();
  EXPECT_NE(r.errors.front().find("robot.mobile"), std::string::npos) << r.errors.front();
}

TEST(Forager, ACameraWithoutARowBoundaryAtTheHorizonIsRefused) {
  const experiment::ConfigResult r = experiment::load_config(
      kHomeostasis, {"run.controller=forager", "camera.height=5", "camera.blob_rows=115"});
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors.front().find("camera.height"), std::string::npos) << r.errors.front();
  EXPECT_TRUE(agent::camera_reads_gray(sim::CameraParams{}));
}

TEST(Forager, EatsOnTheHomeostasisWorld) {
  experiment::Config c = scenes::with(scenes::homeostasis(), 2, 1);
  c.run.controller = "forager";
  ASSERT_TRUE(experiment::validate(c).empty());
  experiment::RunState r = experiment::start_run(c);
  experiment::run_to_end(r);
  ASSERT_EQ(r.trials.size(), 2u);
  int meals = 0;
  for (const auto& t : r.trials) meals += t.meals;
  EXPECT_GE(meals, 1);
}
