// recording.bin (io/recording_file.hpp): round trips, damaged and older files, the file on disk.

#include "autotelic/io/recording_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include "autotelic/core/rng.hpp"
#include "autotelic/experiment/run.hpp"
#include "recorded_runs.hpp"
#include "scenes.hpp"
#include "test_support.hpp"

using namespace autotelic;
using namespace autotelic::experiment;
using autotelic::testing_support::Ran;
using autotelic::testing_support::short_run;
using namespace autotelic::io;

TEST(RecordingFile, RoundTripGivesTheSameBytes) {
  const Ran r(short_run("1,3"));
  const std::string bytes = encode_recording(r.recording);
  Recording back;
  std::string error;
  ASSERT_TRUE(decode_recording(bytes, back, error)) << error;
  ASSERT_EQ(back.trials.size(), 2u);
  EXPECT_EQ(back.trials[1].steps, r.recording.trials[1].steps);
  EXPECT_EQ(encode_recording(back), bytes);
}

TEST(RecordingFile, TruncatedFlippedOrForeignFilesAreRejected) {
  const Ran r(short_run("1", 1));
  const std::string good = encode_recording(r.recording);
  Recording rec;
  std::string error;
  core::Rng rng(11);
  for (int i = 0; i < 200; ++i) {
    EXPECT_FALSE(decode_recording(autotelic::testing_support::damaged(good, i, rng), rec, error))
        << "case " << i;
    EXPECT_FALSE(error.empty());
  }
  EXPECT_FALSE(decode_recording("hello, world", rec, error));
  EXPECT_FALSE(decode_recording("", rec, error));
}

TEST(RecordingFile, RestoreFillsTheBuffersOfAFreshRecording) {
  const Config c = short_run("1,3");
  const Ran r(c);
  Recording back;
  std::string error;
  ASSERT_TRUE(decode_recording(encode_recording(r.recording), back, error)) << error;
  Recording fresh = make_recording(c);
  EXPECT_EQ(restore_recording(fresh, back), "");
  EXPECT_EQ(fresh.trials[0].capacity, 2 * c.world.max_leg_steps);
  EXPECT_EQ(encode_recording(fresh), encode_recording(r.recording));
  Recording other = make_recording(short_run("2"));
  EXPECT_NE(restore_recording(other, back), "");
}

TEST(RecordingFile, WrittenFileHoldsTheEncodedBytes) {
  const Ran r(short_run("1,3"));
  const std::string path = testing::TempDir() + "/recording-file-" + std::to_string(::getpid()) + ".bin";
  ASSERT_EQ(write_recording_file(path, r.recording), "");
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(bytes, encode_recording(r.recording));
  std::remove(path.c_str());
  EXPECT_NE(write_recording_file("/no/such/folder/recording.bin", r.recording), "");
}

TEST(RecordingFile, AnOlderFormatIsRefusedWithAMessageSayingSo) {
  const Ran r(short_run("1", 1));
  std::string bytes = encode_recording(r.recording);
  const std::uint32_t old_version = 1;
  std::memcpy(bytes.data() + 8, &old_version, sizeof old_version);
  Recording back;
  std::string error;
  EXPECT_FALSE(decode_recording(bytes, back, error));
  EXPECT_NE(error.find("format version 1"), std::string::npos) << error;
  EXPECT_NE(error.find("older"), std::string::npos) << error;
}

TEST(RecordingFile, KeepsTheBodiesNamesAndPoses) {
  Config c = short_run("1", 1);
  c.world.bodies[1].enabled = true;
  const Ran r(c);
  Recording back;
  std::string error;
  ASSERT_TRUE(decode_recording(encode_recording(r.recording), back, error)) << error;
  EXPECT_EQ(back.body_names, r.recording.body_names);
  EXPECT_EQ(back.leg_body, 0);
  const TrialRecording& a = r.recording.trials[0];
  const TrialRecording& b = back.trials[0];
  ASSERT_EQ(a.steps, b.steps);
  for (int k = 0; k < a.steps; ++k) {
    for (int body = 0; body < 2; ++body) {
      EXPECT_EQ(a.at(k, body).x_m, b.at(k, body).x_m);
      EXPECT_EQ(a.at(k, body).bearing_rad, b.at(k, body).bearing_rad);
      EXPECT_EQ(a.at(k, body).in_view, b.at(k, body).in_view);
    }
  }
}

namespace {

// The paper's learner with the camera and the sonar ring (docs/how-to/senses.md), recording trial 1.
Config camera_and_sonar() {
  const ConfigResult r = config_from_overrides(
      {"senses=[\"camera\", \"sonar\"]", "run.trials=1", "run.seed=2", "record.trials=\"1\""});
  EXPECT_TRUE(r.ok());
  return r.config;
}

std::uint32_t version_of(const std::string& bytes) {
  std::uint32_t v = 0;
  std::memcpy(&v, bytes.data() + 8, sizeof v);
  return v;
}

}  // namespace

TEST(RecordingFile, CameraAndSonarRoundTripWithTheirBanks) {
  const Ran r(camera_and_sonar());
  const std::string bytes = encode_recording(r.recording);
  EXPECT_EQ(version_of(bytes), kRecordingFormatBanks);
  Recording back;
  std::string error;
  ASSERT_TRUE(decode_recording(bytes, back, error)) << error;
  EXPECT_EQ(back.layout.describe(), "camera 40x10 (predicted), sonar 16x1 (predicted)");
  EXPECT_EQ(back.s_cells(), 416);
  EXPECT_EQ(back.p_cells(), 416);
  ASSERT_EQ(back.trials.size(), 1u);
  const TrialRecording& tr = back.trials[0];
  ASSERT_GT(tr.steps, 2);
  EXPECT_EQ(tr.s.size(), static_cast<std::size_t>(tr.steps) * 416);
  // The wall is within the sonar's range all around: every sonar cell of S_t reads something.
  for (int i = 400; i < 416; ++i) EXPECT_GT(tr.s[static_cast<std::size_t>(416 + i)], 0) << i;
  EXPECT_EQ(encode_recording(back), bytes);
  Recording fresh = make_recording(camera_and_sonar());
  EXPECT_EQ(restore_recording(fresh, back), "");
  EXPECT_EQ(encode_recording(fresh), bytes);
}

TEST(RecordingFile, ARecordingOfOtherBanksIsRefusedNamingBoth) {
  const Ran sonar(camera_and_sonar());
  Recording with_sonar;
  std::string error;
  ASSERT_TRUE(decode_recording(encode_recording(sonar.recording), with_sonar, error)) << error;
  Config camera = short_run("1", 1);
  Recording camera_alone = make_recording(camera);
  const std::string e = restore_recording(camera_alone, with_sonar);
  EXPECT_NE(e.find("camera 40x10 (predicted), sonar 16x1 (predicted)"), std::string::npos) << e;
  EXPECT_NE(e.find("the camera alone"), std::string::npos) << e;
  Recording other = make_recording(camera_and_sonar());
  const Ran paper(camera);
  const std::string back = restore_recording(other, paper.recording);
  EXPECT_NE(back.find("the recorded banks are the camera alone"), std::string::npos) << back;
  EXPECT_NE(back.find("but the config's are camera 40x10 (predicted), sonar 16x1"), std::string::npos)
      << back;
}

TEST(RecordingFile, TheCameraAloneKeepsVersionTwosBytes) {
  // Version 2's layout exactly: no banks in the header, 3 x 400 values a step.
  const Ran r(short_run("1", 1));
  const std::string bytes = encode_recording(r.recording);
  EXPECT_EQ(version_of(bytes), 2u);
  const TrialRecording& tr = r.recording.trials.at(0);
  std::size_t names = 0;
  for (const std::string& n : r.recording.body_names) names += 4 + n.size();
  const std::size_t header = 8 + 4 * 4 + names + 4 + 4 + 8;  // ..., leg body, trial count; trial, steps
  const std::size_t per_step = 4 + 4 * 4 + tr.bodies * (4 * 4 + 1) + 3 * 400;
  EXPECT_EQ(bytes.size(), header + tr.steps * per_step + 8);
}

namespace {

// configs/homeostasis.toml (a mobile robot with drives and food) for 2 short trials, both recorded.
Config homeostasis_run() {
  Config c = scenes::with(scenes::homeostasis(), 2, 3);
  c.world.trial_steps = 80;
  c.record.trials.text = "1,2";
  return c;
}

}  // namespace

TEST(RecordingFile, AMobileRobotKeepsItsPathAndDrivesInVersionFour) {
  const Ran r(homeostasis_run());
  ASSERT_TRUE(r.recording.mobile);
  const std::string bytes = encode_recording(r.recording);
  EXPECT_EQ(version_of(bytes), kRecordingFormatMobile);
  Recording back;
  std::string error;
  ASSERT_TRUE(decode_recording(bytes, back, error)) << error;
  EXPECT_TRUE(back.mobile);
  EXPECT_TRUE(back.trials.at(0).mobile);
  EXPECT_TRUE(back.layout.banks.empty());
  ASSERT_EQ(back.trials.size(), 2u);
  const TrialRecording& a = r.recording.trials[1];
  const TrialRecording& b = back.trials[1];
  ASSERT_EQ(a.steps, b.steps);
  bool moved = false, energy_changed = false;
  for (int k = 0; k < a.steps; ++k) {
    EXPECT_EQ(a.step[k].x_m, b.step[k].x_m);
    EXPECT_EQ(a.step[k].y_m, b.step[k].y_m);
    EXPECT_EQ(a.step[k].energy, b.step[k].energy);
    EXPECT_EQ(a.step[k].pain, b.step[k].pain);
    EXPECT_EQ(a.step[k].restless, b.step[k].restless);
    for (int body = 0; body < a.bodies; ++body) EXPECT_EQ(a.at(k, body).present, b.at(k, body).present);
    moved |= b.step[k].x_m != b.step[0].x_m || b.step[k].y_m != b.step[0].y_m;
    energy_changed |= b.step[k].energy != b.step[0].energy;
  }
  EXPECT_TRUE(moved);
  EXPECT_TRUE(energy_changed);
  EXPECT_EQ(encode_recording(back), bytes);
  Recording fresh = make_recording(homeostasis_run());
  EXPECT_EQ(restore_recording(fresh, back), "");
  EXPECT_EQ(encode_recording(fresh), bytes);
}

TEST(RecordingFile, AFixedRobotsRecordingReadsWithoutPathOrDrives) {
  const Ran r(short_run("1", 1));
  Recording back;
  std::string error;
  ASSERT_TRUE(decode_recording(encode_recording(r.recording), back, error)) << error;
  EXPECT_FALSE(back.mobile);
  const TrialRecording& tr = back.trials.at(0);
  ASSERT_GT(tr.steps, 0);
  EXPECT_EQ(tr.step[0].x_m, 0.0f);
  EXPECT_EQ(tr.step[0].energy, 0.0f);
  EXPECT_EQ(tr.at(0, 0).present, 1);
  Recording mobile = make_recording(homeostasis_run());
  EXPECT_NE(restore_recording(mobile, back), "");
}
