// --frames: the first steps' camera images kept by an observer (experiment/frames.hpp) and written as
// PNGs (io/frames.hpp).

#include "autotelic/io/frames.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "autotelic/experiment/run.hpp"
#include "test_support.hpp"

using namespace autotelic;
namespace fs = std::filesystem;

TEST(Frames, TheKeeperHoldsTheImagesOfTheFirstSteps) {
  experiment::Config c;
  c.run.trials = 1;
  c.run.frames = 3;
  experiment::Run run(c);
  for (int k = 0; k < 3; ++k) {
    experiment::step(run.state);
    // step k + 1 was observed from this state's world before it acted: its frame is that image
    EXPECT_EQ(run.frames.frames()[k].data.size(), 400u);
  }
  experiment::RunState again = experiment::start_run(c);
  sim::observe(again.world, again.world_rng);
  EXPECT_EQ(run.frames.frames()[0].data, again.world.frame.image.data);
  for (int k = 0; k < 10; ++k) experiment::step(run.state);  // later steps are not kept
  EXPECT_EQ(run.frames.frames().size(), 3u);
}

TEST(Frames, PngsAreNamedByStepAndAreEnlargedGrayImages) {
  const fs::path dir = fs::path(testing::TempDir()) / ("frames-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::vector<core::Image> frames(3, core::Image(40, 10));
  frames[1].at(5, 5) = 1.0f;
  ASSERT_EQ(io::write_frames(dir.string(), frames, 1, 3), "");  // steps 2 and 3 only
  EXPECT_FALSE(fs::exists(dir / "frames" / "step-000001.png"));
  const std::string png = testing_support::slurp(dir / "frames" / "step-000002.png");
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) | (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_EQ(be32(16), 40 * io::kFrameScale);  // IHDR width
  EXPECT_EQ(be32(20), 10 * io::kFrameScale);  // IHDR height
  EXPECT_TRUE(fs::exists(dir / "frames" / "step-000003.png"));
  EXPECT_FALSE(fs::exists(dir / "frames" / "step-000002.png.tmp"));
  fs::remove_all(dir);
}

namespace {

experiment::Config camera_and_sonar() {
  const experiment::ConfigResult r =
      experiment::config_from_overrides({"senses=[\"camera\", \"sonar\"]", "run.trials=1", "run.frames=3"});
  EXPECT_TRUE(r.ok());
  return r.config;
}

}  // namespace

TEST(Frames, TheSonarIsARingAroundTheRobotBesideTheCamera) {
  const experiment::BankPicture pic = experiment::bank_picture(camera_and_sonar().learning.banks, false);
  // camera 40 x 10, a column of gap, the ring's 6 x 4 block centred down the camera's rows
  EXPECT_EQ(pic.width, 47);
  EXPECT_EQ(pic.height, 10);
  const experiment::BankTile* ring = pic.find("sonar");
  ASSERT_NE(ring, nullptr);
  EXPECT_TRUE(ring->ring);
  EXPECT_EQ(ring->x, 41);
  EXPECT_EQ(ring->y, 3);
  // S's cells of the sonar start at 400, in sim::kSonarBearingDeg's order: front row 50 .. -50 deg left to
  // right, +-90 on the sides (front cell above the back one), 130 .. -130 across the back.
  const int top = ring->y, x0 = ring->x;
  EXPECT_EQ(pic.at(x0 + 0, top), 400 + 6);       // 50 deg
  EXPECT_EQ(pic.at(x0 + 2, top), 400 + 4);       // 10 deg
  EXPECT_EQ(pic.at(x0 + 3, top), 400 + 3);       // -10 deg
  EXPECT_EQ(pic.at(x0 + 5, top), 400 + 1);       // -50 deg
  EXPECT_EQ(pic.at(x0 + 0, top + 1), 400 + 7);   // 90 deg, front
  EXPECT_EQ(pic.at(x0 + 0, top + 2), 400 + 8);   // 90 deg, back
  EXPECT_EQ(pic.at(x0 + 5, top + 1), 400 + 0);   // -90 deg, front
  EXPECT_EQ(pic.at(x0 + 5, top + 2), 400 + 15);  // -90 deg, back
  EXPECT_EQ(pic.at(x0 + 2, top + 3), 400 + 11);  // 170 deg
  EXPECT_EQ(pic.at(x0 + 3, top + 3), 400 + 12);  // -170 deg
  EXPECT_EQ(pic.at(x0 + 2, top + 1), experiment::BankPicture::kRobot);
  EXPECT_EQ(pic.at(40, 0), experiment::BankPicture::kEmpty);
  EXPECT_EQ(pic.at(7, 2), 2 * 40 + 7);  // the camera as it is
}

TEST(Frames, WithSeveralBanksAFrameHoldsEveryBank) {
  const experiment::Config c = camera_and_sonar();
  experiment::Run run(c);
  experiment::step(run.state);
  const core::Image& f = run.frames.frames()[0];
  ASSERT_EQ(f.width, 47);
  ASSERT_EQ(f.height, 10);
  experiment::RunState again = experiment::start_run(c);
  sim::observe(again.world, again.world_rng);
  const std::span<const float> s = sim::sensed(again.world);
  ASSERT_EQ(s.size(), 416u);
  const experiment::BankPicture pic = experiment::bank_picture(c.learning.banks, false);
  int sonar_cells = 0;
  for (int row = 0; row < pic.height; ++row) {
    for (int col = 0; col < pic.width; ++col) {
      const int at = pic.at(col, row);
      EXPECT_EQ(f.at(col, row), at >= 0 ? s[static_cast<std::size_t>(at)] : 0.0f) << col << "," << row;
      sonar_cells += at >= 400;
    }
  }
  EXPECT_EQ(sonar_cells, 16);
  EXPECT_GT(f.at(41, 3), 0.0f);  // the wall is in the sonar's range
}
