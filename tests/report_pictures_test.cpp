// The report's pictures (view/report_pictures.hpp) on hand-made recordings: the arena drawing every body
// where the recording puts it, the choice of strip rows, the paper's phases and the PNG data URIs.

#include "autotelic/view/report_pictures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

using namespace autotelic;
using experiment::RecordedPose;
using experiment::RecordedStep;
using experiment::TrialRecording;

namespace {

constexpr double kSvgRounding = 1e-3;  // coordinates are written with 3 decimals

int count(const std::string& s, const std::string& part) {
  int n = 0;
  for (std::size_t at = s.find(part); at != std::string::npos; at = s.find(part, at + 1)) ++n;
  return n;
}

// The mean of the corners in the points attribute of the first <polygon> of class `cls`, in SVG units.
std::pair<double, double> polygon_centre(const std::string& svg, const std::string& cls) {
  const std::size_t at = svg.find("<polygon class=\"" + cls + "\"");
  const std::size_t from = svg.find("points=\"", at) + 8;
  std::istringstream in(svg.substr(from, svg.find('"', from) - from));
  double sx = 0.0, sy = 0.0;
  int n = 0;
  for (std::string pt; in >> pt; ++n) {
    sx += std::stod(pt.substr(0, pt.find(',')));
    sy += std::stod(pt.substr(pt.find(',') + 1));
  }
  return {sx / n, sy / n};
}

// A recorded trial of `steps` steps of one leg, every body at the arena centre, the leg body in view and
// predicted at every step, its bearing from the heading given per step.
TrialRecording trial_with_bearings(const std::vector<double>& bearing_rad, int bodies, int leg_body) {
  TrialRecording tr;
  tr.trial = 1;
  tr.steps = tr.capacity = static_cast<int>(bearing_rad.size());
  tr.bodies = bodies;
  tr.leg_body = leg_body;
  tr.step.resize(tr.steps);
  tr.pose.resize(static_cast<std::size_t>(tr.steps) * bodies);
  for (int k = 0; k < tr.steps; ++k) {
    tr.step[k].flags = RecordedStep::kDecoyInView | RecordedStep::kHasPrediction | RecordedStep::kHasFeedback;
    tr.pose[static_cast<std::size_t>(k) * bodies + leg_body].bearing_rad = static_cast<float>(bearing_rad[k]);
  }
  return tr;
}

}  // namespace

TEST(Arena, DrawsEveryBodyOfTheWorld) {
  experiment::Config c;
  c.world.bodies[1].enabled = true;  // the paper's stationary decoy
  sim::BodyParams crate;
  crate.name = "crate";
  crate.gray = 0.3f;
  crate.x_m = -1.0;
  c.world.bodies.push_back(crate);
  const std::string svg = view::arena_svg(c, nullptr, 0, "arena");
  EXPECT_EQ(count(svg, "data-body="), 3);
  EXPECT_EQ(count(svg, "class=\"decoy\""), 1);
  EXPECT_EQ(count(svg, "class=\"stationary-decoy\""), 2);  // the crate is stationary too
  EXPECT_EQ(count(svg, "data-body=\"crate\""), 1);
  EXPECT_EQ(count(svg, "class=\"robot\""), 1);
}

TEST(Arena, BodiesAreWhereTheRecordingPutsThem) {
  experiment::Config c;
  c.world.bodies[1].enabled = true;
  TrialRecording tr = trial_with_bearings({0.0, 0.0, 0.0}, 2, 0);
  tr.pose[2 * 2 + 0] = RecordedPose{1.25f, -0.5f, 0.0f, 0.0f, 1};  // step 2, the leg body
  tr.pose[2 * 2 + 1] = RecordedPose{-0.75f, 1.0f, 0.0f, 0.0f, 0};  // step 2, the stationary decoy
  const std::string svg = view::arena_svg(c, &tr, 2, "arena");
  const auto [dx, dy] = polygon_centre(svg, "decoy");
  EXPECT_NEAR(dx, 1.25, kSvgRounding);
  EXPECT_NEAR(dy, 0.5, kSvgRounding);  // SVG's y points south
  const auto [sx, sy] = polygon_centre(svg, "stationary-decoy");
  EXPECT_NEAR(sx, -0.75, kSvgRounding);
  EXPECT_NEAR(sy, -1.0, kSvgRounding);
}

TEST(Strips, StartWhereTheLegBodyIsClosestToTheCentreOfView) {
  const TrialRecording tr = trial_with_bearings({0.9, 0.8, 0.7, 0.1, 0.0, 0.1, 0.0, 0.6, 0.9, 0.9}, 1, 0);
  EXPECT_EQ(view::strip_start(tr), 3);  // steps 4-7 sum to 0.2, the least
}

TEST(Strips, StepsOutOfViewAreNotShownWhenBetterOnesExist) {
  TrialRecording tr = trial_with_bearings({0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 0.5, 0.5, 0.5}, 1, 0);
  tr.step[1].flags = 0;  // the leg body out of view at step 2
  EXPECT_EQ(view::strip_start(tr), 2);
}

TEST(Strips, PhasesFollowThePaper) {
  EXPECT_STREQ(view::phase_of(35), "early phase");
  EXPECT_STREQ(view::phase_of(36), "middle phase");
  EXPECT_STREQ(view::phase_of(60), "middle phase");
  EXPECT_STREQ(view::phase_of(61), "late phase");
}

TEST(Png, Base64OfTheRfc4648Vectors) {
  EXPECT_EQ(view::base64(""), "");
  EXPECT_EQ(view::base64("f"), "Zg==");
  EXPECT_EQ(view::base64("fo"), "Zm8=");
  EXPECT_EQ(view::base64("foo"), "Zm9v");
  EXPECT_EQ(view::base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(view::base64(std::string("\xff\x00\x10", 3)), "/wAQ");
}

TEST(Png, DataUriHoldsAPng) {
  const std::vector<unsigned char> rgb(2 * 3 * 3, 128);
  const std::string uri = view::png_data_uri(rgb, 2, 3);
  // "iVBORw0KGgo" is base64 of the PNG signature 89 50 4E 47 0D 0A 1A 0A.
  EXPECT_EQ(uri.rfind("data:image/png;base64,iVBORw0KGgo", 0), 0u) << uri;
}
