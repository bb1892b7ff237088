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
