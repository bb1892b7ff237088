// The senses as the step sees them (sim/senses/registry.hpp, docs/how-to/senses.md): the layout of S and P,
// every bank observed into S, the error bank as E_(t-1), the bearing fusion of the map route, the network's
// gradient over several banks, and the refusals of bad senses.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "autotelic/core/rng.hpp"
#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/step.hpp"
#include "autotelic/learn/signals/centroid_rule.hpp"
#include "autotelic/learn/srn.hpp"
#include "autotelic/sim/senses/registry.hpp"
#include "autotelic/sim/world.hpp"

using namespace autotelic;

namespace {

sim::SensesParams senses_of(std::vector<std::string> names) {
  sim::SensesParams s;
  s.names = std::move(names);
  return s;
}

experiment::Config config_of(const std::vector<std::string>& overrides) {
  const experiment::ConfigResult r = experiment::config_from_overrides(overrides);
  EXPECT_TRUE(r.ok()) << (r.errors.empty() ? "" : r.errors.front());
  return r.config;
}

// The first error of a config built from `overrides`, or "".
std::string first_error(const std::vector<std::string>& overrides) {
  const experiment::ConfigResult r = experiment::config_from_overrides(overrides);
  return r.errors.empty() ? "" : r.errors.front();
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST(BankLayout, ConcatenatesTheBanksInOrderAndPredictsOnlyThePredictedOnes) {
  const core::BankLayout l = sim::make_bank_layout(senses_of({"heading", "camera", "sonar", "error"}), {});
  ASSERT_EQ(l.banks.size(), 4u);
  EXPECT_EQ(l.banks[0].name, "heading");
  EXPECT_EQ(l.banks[0].size(), 12);
  EXPECT_FALSE(l.banks[0].predicted);
  EXPECT_EQ(l.banks[1].s_offset, 12);
  EXPECT_EQ(l.banks[1].p_offset, 0);
  EXPECT_EQ(l.banks[2].s_offset, 412);
  EXPECT_EQ(l.banks[2].p_offset, 400);
  EXPECT_EQ(l.p_size, 416);
  EXPECT_EQ(l.banks[3].size(), 416);  // E_(t-1) of every predicted bank
  EXPECT_EQ(l.banks[3].s_offset, 428);
  EXPECT_EQ(l.s_size, 12 + 400 + 16 + 416);
}

TEST(BankLayout, CameraCellsCarryTheirColumnsBearingAndSonarCellsTheirs) {
  const core::BankLayout l = sim::make_bank_layout(senses_of({"camera", "sonar"}), {});
  constexpr double kTol = 1e-12;
  const double column = std::numbers::pi * 120.0 / 180.0 / 40.0;
  EXPECT_NEAR(l.banks[0].cell_bearing_rad[0], 60.0 * std::numbers::pi / 180.0 - 0.5 * column, kTol);
  EXPECT_NEAR(l.banks[0].cell_bearing_rad[39], -60.0 * std::numbers::pi / 180.0 + 0.5 * column, kTol);
  EXPECT_EQ(l.banks[0].cell_bearing_rad[40], l.banks[0].cell_bearing_rad[0]);  // row 1, column 0
  EXPECT_NEAR(l.banks[1].cell_bearing_rad[0], sim::kSonarBearingDeg[0] * std::numbers::pi / 180.0, kTol);
  EXPECT_TRUE(sim::make_bank_layout(senses_of({"heading", "camera"}), {}).banks[0].cell_bearing_rad.empty());
}

TEST(World, ObservesEveryBankIntoSInTheLayoutsOrder) {
  const experiment::Config c = config_of({"senses=[\"sonar\",\"camera\",\"heading\"]"});
  experiment::RunState s = experiment::start_run(c);
  experiment::step(s);  // a step later the decoy has moved a little
  core::Rng rng(3);
  sim::observe(s.world, rng);
  const std::span<const float> all = sim::sensed(s.world);
  ASSERT_EQ(all.size(), 16u + 400u + 12u);
  std::vector<float> sonar(16), heading(12);
  core::Rng unused(0);
  sim::sense_sonar(c.senses.sonar_ring, c.world.wall_radius_m, {0.0, 0.0}, s.world.state.heading_rad,
                   s.world.state.bodies, unused, sonar);
  sim::sense_heading(c.senses.compass, s.world.state.heading_rad, heading);
  for (int i = 0; i < 16; ++i) EXPECT_EQ(all[i], sonar[i]) << i;
  for (int i = 0; i < 400; ++i) EXPECT_EQ(all[16 + i], s.world.frame.image.data[i]) << i;
  for (int i = 0; i < 12; ++i) EXPECT_EQ(all[416 + i], heading[i]) << i;
}

TEST(World, TheCameraAloneIsTheFramesImageItself) {
  const experiment::Config c;
  experiment::RunState s = experiment::start_run(c);
  experiment::step(s);
  EXPECT_TRUE(s.world.s.empty());
  EXPECT_EQ(sim::sensed(s.world).data(), s.world.frame.image.data.data());
}

// The error bank of S_(t+1) is E_t = S_t - P_(t-1) over the predicted banks, cell for cell; zeros at a
// leg's first step (no prediction yet).
// Every cell a sense writes lies within its entry's bounds, over a run that moves: the camera's, sonar's and
// compass's in [0, 1], the error bank's in [-1, 1] (S and P in [0, 1]).
TEST(SenseEntry, EveryBanksCellsLieWithinItsBounds) {
  const experiment::Config c =
      config_of({"senses=camera,sonar,heading,error", "signal.fusion=bearing", "camera.noise_sigma=0.3"});
  experiment::RunState s = experiment::start_run(c);
  const core::BankLayout& l = s.world.layout;
  for (int t = 0; t < 200; ++t) {
    experiment::step(s);
    experiment::observe_ahead(s);
    for (int b = 0; b < static_cast<int>(l.banks.size()); ++b) {
      const sim::SenseEntry* e = sim::find_sense(l.banks[static_cast<std::size_t>(b)].name);
      ASSERT_NE(e, nullptr);
      for (float v : sim::bank_cells(s.world, b)) {
        ASSERT_GE(v, e->low) << e->name << " at t " << t;
        ASSERT_LE(v, e->high) << e->name << " at t " << t;
      }
    }
  }
  EXPECT_EQ(sim::find_sense("error")->low, -1.0f);
  EXPECT_EQ(sim::find_sense("camera")->low, 0.0f);
}

// Only the error sense is fed from the learner's last error; the others from the world.
TEST(SenseEntry, TheErrorSenseAloneReadsTheLastError) {
  for (const sim::SenseEntry& e : sim::sense_registry()) {
    EXPECT_EQ(e.source == sim::SenseSource::kLastError, e.name == "error") << e.name;
  }
  const core::BankLayout with = sim::make_bank_layout(senses_of({"camera", "error"}), sim::CameraParams{});
  const core::BankLayout without = sim::make_bank_layout(senses_of({"camera", "sonar"}), sim::CameraParams{});
  EXPECT_TRUE(sim::reads_last_error(with));
  EXPECT_FALSE(sim::reads_last_error(without));
  EXPECT_EQ(sim::source_of(with.banks[1]), sim::SenseSource::kLastError);
  EXPECT_EQ(with.banks[1].width, 40);  // shaped like P, the one predicted bank (the camera's image)
  EXPECT_EQ(with.banks[1].height, 10);
}

TEST(ErrorSense, IsTheLastStepsErrorOfThePredictedBanks) {
  // The compass first: S's offsets and P's differ, so P's cells must be gathered from S.
  const experiment::Config c = config_of({"senses=heading,camera,sonar,error", "signal.fusion=bearing"});
  experiment::RunState s = experiment::start_run(c);
  const core::BankLayout& l = s.world.layout;
  constexpr int kError = 3, kFirstPredicted = 12;
  ASSERT_EQ(l.banks[kError].name, "error");
  experiment::step(s);
  experiment::observe_ahead(s);  // S_2: the error bank is E_1, zeros (step 1 had no prediction)
  for (float v : sim::bank_cells(s.world, kError)) ASSERT_EQ(v, 0.0f);
  int checked = 0;
  for (int t = 0; t < 30; ++t) {
    // S_t's predicted banks, before step() compares them with P_(t-1).
    std::vector<float> predicted(sim::sensed(s.world).begin() + kFirstPredicted,
                                 sim::sensed(s.world).begin() + kFirstPredicted + l.p_size);
    experiment::step(s);
    const std::span<const float> p_used = s.controller->prediction_used();
    if (s.world.state.leg_steps == 0) break;  // a leg ended: the next S starts a leg with zeros
    experiment::observe_ahead(s);
    ASSERT_EQ(p_used.size(), static_cast<std::size_t>(l.p_size));
    const std::span<const float> e = sim::bank_cells(s.world, kError);
    for (int i = 0; i < l.p_size; ++i)
      ASSERT_EQ(e[i], predicted[i] - p_used[i]) << "t " << t << " cell " << i;
    ++checked;
  }
  EXPECT_EQ(checked, 30);
}

TEST(BearingFusion, GivesTheSameCentroidFromOneBankOrSplitAcrossTwo) {
  const double a = 0.3, b = -0.1, behind = 2.0;
  learn::CentroidParams one;
  one.cell_bearing_rad = {a, b, behind, 0.0};
  one.cell_weight = {1.0f, 1.0f, 1.0f, 1.0f};
  learn::CentroidParams two = one;  // the same bearings, the cells in two banks (different weights' order)
  two.cell_bearing_rad = {b, 0.0, a, behind};
  learn::set_fusion_cells(one);
  learn::set_fusion_cells(two);
  const std::vector<float> map_one = {0.9f, 0.5f, 0.0f, 0.1f};  // cells a and b above 0.2
  const std::vector<float> map_two = {0.5f, 0.1f, 0.9f, 0.0f};
  long long cells_one = 0, cells_two = 0;
  const learn::Centroid c1 = learn::bearing_centroid(one, map_one, 0.2f, false, cells_one);
  const learn::Centroid c2 = learn::bearing_centroid(two, map_two, 0.2f, false, cells_two);
  ASSERT_TRUE(c1.present);
  EXPECT_EQ(cells_one, 2);
  EXPECT_EQ(cells_two, 2);
  constexpr double kTol = 1e-12;
  EXPECT_NEAR(c1.col, c2.col, kTol);
  EXPECT_NEAR(c1.col, one.center_col - 0.1 / one.column_rad, kTol);  // the mean of 0.3 and -0.1
  EXPECT_EQ(c1.row, one.center_row);
}

TEST(BearingFusion, AveragesBearingsRoundTheCircleAndWeighsEachBank) {
  learn::CentroidParams p;
  p.cell_bearing_rad = {170.0 * std::numbers::pi / 180.0, -170.0 * std::numbers::pi / 180.0, 0.1};
  p.cell_weight = {1.0f, 1.0f, 0.0f};  // the third bank weighs nothing
  learn::set_fusion_cells(p);
  const std::vector<float> map = {1.0f, 1.0f, 1.0f};
  long long cells = 0;
  const learn::Centroid c = learn::bearing_centroid(p, map, 0.2f, false, cells);
  ASSERT_TRUE(c.present);
  constexpr double kTol = 1e-9;
  // Behind the robot (+-180 degrees), not ahead of it as an arithmetic mean would say.
  EXPECT_NEAR(std::abs(c.col - p.center_col), std::numbers::pi / p.column_rad, kTol);
  EXPECT_EQ(cells, 3);
}

TEST(BearingFusion, NoCellAboveTheThresholdGivesNoCentroid) {
  learn::CentroidParams p;
  p.cell_bearing_rad = {0.1, 0.2};
  p.cell_weight = {1.0f, 1.0f};
  learn::set_fusion_cells(p);
  const std::vector<float> map = {0.2f, -0.5f};
  long long cells = 0;
  EXPECT_FALSE(learn::bearing_centroid(p, map, 0.2f, false, cells).present);
  EXPECT_EQ(cells, 0);
}

// Step 6 over several banks: the prediction weights follow the finite-difference gradient of the squared
// error toward S's predicted banks gathered (camera and sonar, with the compass as input only).
TEST(SensesNetwork, PredictionBackpropOverSeveralBanksFollowsTheGradient) {
  const experiment::Config c = config_of(
      {"senses=camera,heading,sonar", "network.hidden=6", "network.flat_spot=0", "network.momentum=0"});
  core::Rng rng(11);
  learn::Srn net = learn::make_srn(c.network, rng);
  ASSERT_EQ(c.network.state, 428);
  ASSERT_EQ(c.network.prediction, 416);
  std::vector<float> s(428), ctx(6), target(416);
  for (float& v : s) v = static_cast<float>(rng.uniform());
  for (float& v : ctx) v = static_cast<float>(rng.uniform());
  core::gather_predicted(c.learning.banks, s, target);
  EXPECT_EQ(target[400], s[412]);  // the sonar's first cell, after the camera's 400
  const float min = 0.5f;
  auto loss = [&](learn::Srn& n) {
    learn::predict_forward(n, min, s, ctx);
    double sum = 0.0;
    for (std::size_t i = 0; i < target.size(); ++i) sum += 0.5 * std::pow(n.prediction[i] - target[i], 2.0);
    return sum;
  };
  constexpr float kEta = 1e-3f;
  constexpr double kStep = 1e-3, kRelTol = 0.05;
  learn::Srn after = net;
  learn::predict_backprop(after, min, s, ctx, target, kEta);
  // A few weights of the hidden-to-prediction matrix, in the camera's and in the sonar's rows.
  for (std::size_t w : {std::size_t{3}, std::size_t{6 * 401 + 2}, std::size_t{6 * 410 + 5}}) {
    learn::Srn plus = net, minus = net;
    plus.w.w_h_p[w] += static_cast<float>(kStep);
    minus.w.w_h_p[w] -= static_cast<float>(kStep);
    ++plus.weight_version;
    ++minus.weight_version;
    const double grad = (loss(plus) - loss(minus)) / (2.0 * kStep);
    const double moved = (after.w.w_h_p[w] - net.w.w_h_p[w]) / -kEta;
    EXPECT_NEAR(moved, grad, kRelTol * std::abs(grad) + 1e-4) << "weight " << w;
  }
}

TEST(SensesRun, SameSeedGivesTheSameTrialsAndSonarNoiseDrawsFromTheWorldStream) {
  const experiment::Config quiet =
      config_of({"senses=camera,sonar", "signal.fusion=bearing", "run.trials=2"});
  const experiment::Config noisy =
      config_of({"senses=camera,sonar", "signal.fusion=bearing", "run.trials=2", "sonar.noise_sigma=0.05"});
  auto trials = [](const experiment::Config& c) {
    experiment::RunState s = experiment::start_run(c);
    experiment::run_to_end(s);
    return s.trials;
  };
  const auto a = trials(noisy), b = trials(noisy), q = trials(quiet);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[1].tss, b[1].tss);
  EXPECT_EQ(a[1].score, b[1].score);
  EXPECT_NE(a[1].bank_tss[1], q[1].bank_tss[1]);  // the sonar's error differs with noise on
  EXPECT_EQ(a[1].banks, 2);
}

TEST(SensesConfig, RefusesAnUnknownSenseNamingIt) {
  const std::string e = first_error({"senses=camera,nose"});
  EXPECT_TRUE(has(e, "senses") && has(e, "\"nose\"")) << e;
}

TEST(SensesConfig, RefusesASenseListedTwice) {
  const std::string e = first_error({"senses=camera,sonar,camera"});
  EXPECT_TRUE(has(e, "senses") && has(e, "twice")) << e;
}

TEST(SensesConfig, RefusesAPredictedErrorBank) {
  const std::string e = first_error({"senses=camera,error", "sense.error.predict=true"});
  EXPECT_TRUE(has(e, "sense.error.predict") && has(e, "input only")) << e;
}

TEST(SensesConfig, RefusesBearingFusionWithoutABearingCarryingBank) {
  const experiment::ConfigResult r =
      experiment::config_from_overrides({"senses=heading", "signal.fusion=bearing"});
  bool named = false;
  for (const std::string& e : r.errors) named = named || (has(e, "signal.fusion") && has(e, "bearing"));
  EXPECT_TRUE(named);
}

TEST(SensesConfig, RefusesCameraFusionWithoutAPredictedCamera) {
  const std::string e = first_error({"senses=sonar"});
  EXPECT_TRUE(has(e, "signal.fusion") && has(e, "camera")) << e;
}

TEST(SensesConfig, RefusesASignalThatReadsTheCameraImageAlone) {
  const std::string e = first_error({"senses=camera,sonar", "learning.signal=rnd"});
  EXPECT_TRUE(has(e, "learning.signal") && has(e, "rnd")) << e;
}

TEST(SensesConfig, EverySignalOfTheRegistryRunsWithEverySenseOrIsRefusedByName) {
  for (const learn::SignalEntry& signal : learn::signal_registry()) {
    for (const char* fusion : {"camera", "bearing"}) {
      std::vector<std::string> overrides = {"senses=camera,sonar,heading,error",
                                            "signal.fusion=" + std::string(fusion),
                                            "learning.signal=" + std::string(signal.name), "run.trials=1"};
      if (signal.name == "mix") {  // a map-route and a scalar-route part
        overrides.insert(overrides.end(), {"signal.mix.error-centroid=1", "signal.mix.prediction-error=0.5"});
      }
      const experiment::ConfigResult r = experiment::config_from_overrides(overrides);
      if (!r.ok()) {
        EXPECT_TRUE(signal.camera_only ||
                    (signal.name == "visual-centroid" && std::string(fusion) == "bearing"))
            << signal.name << ": " << r.errors.front();
        EXPECT_TRUE(has(r.errors.front(), std::string(signal.name))) << r.errors.front();
        continue;
      }
      experiment::RunState s = experiment::start_run(r.config);
      experiment::run_to_end(s);
      ASSERT_EQ(s.trials.size(), 1u) << signal.name;
      const experiment::TrialRecord& t = s.trials[0];
      ASSERT_EQ(t.banks, 2) << signal.name;  // camera and sonar
      constexpr double kSumTol = 1e-9;       // the banks' squared errors add up to P's
      EXPECT_NEAR(t.bank_tss[0] + t.bank_tss[1], t.tss, kSumTol * t.tss) << signal.name;
      EXPECT_GT(t.bank_tss[0], 0.0) << signal.name;
    }
  }
}

TEST(SensesRun, TheCameraAloneFusedByBearingRunsTheOneDimensionalRule) {
  const experiment::Config c = config_of({"signal.fusion=bearing", "run.trials=3"});
  ASSERT_EQ(c.signal.centroid.cell_bearing_rad.size(), 400u);
  const experiment::Config paper = config_of({"run.trials=3"});
  experiment::RunState s = experiment::start_run(c), p = experiment::start_run(paper);
  experiment::run_to_end(s);
  experiment::run_to_end(p);
  bool differs = false;  // not the paper's 2-D rule: the rows no longer count
  for (int k = 0; k < 3; ++k) {
    differs = differs || s.trials[k].reward_pos != p.trials[k].reward_pos ||
              s.trials[k].reward_neg != p.trials[k].reward_neg ||
              s.trials[k].tau_mean != p.trials[k].tau_mean;
  }
  EXPECT_TRUE(differs);
}

TEST(SensesRun, ASingleBankOtherThanTheCameraHasItsOwnTss) {
  const experiment::Config c = config_of({"senses=sonar", "signal.fusion=bearing", "run.trials=1"});
  experiment::RunState s = experiment::start_run(c);
  experiment::run_to_end(s);
  ASSERT_EQ(s.trials[0].banks, 1);
  EXPECT_GT(s.trials[0].bank_tss[0], 0.0);
  EXPECT_EQ(s.trials[0].bank_tss[0], s.trials[0].tss);
}

TEST(SensesConfig, RefusesBearingFusionWhoseEveryWeightIsZero) {
  const std::string e = first_error(
      {"senses=camera,sonar", "signal.fusion=bearing", "sense.camera.weight=0", "sense.sonar.weight=0"});
  EXPECT_TRUE(has(e, "signal.fusion") && has(e, "weight")) << e;
}

TEST(SensesConfig, RefusesTheVisualCentroidOfTheSonarRing) {
  const std::string e =
      first_error({"senses=camera,sonar", "signal.fusion=bearing", "learning.signal=visual-centroid"});
  EXPECT_TRUE(has(e, "learning.signal") && has(e, "visual-centroid")) << e;
}

TEST(SensesConfig, ResolvedConfigReadsBackTheSameSenses) {
  const experiment::Config c = config_of({"senses=sonar,camera", "sense.sonar.weight=4", "sonar.rays=3"});
  const experiment::ConfigResult back = experiment::load_config_text(experiment::to_toml(c), "resolved", {});
  ASSERT_TRUE(back.ok()) << back.errors.front();
  EXPECT_EQ(back.config.senses.names, c.senses.names);
  EXPECT_EQ(back.config.senses.sonar.weight, 4.0);
  EXPECT_EQ(back.config.senses.sonar_ring.rays, 3);
  EXPECT_EQ(experiment::to_toml(back.config), experiment::to_toml(c));
}
