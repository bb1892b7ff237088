// external-score (learn/signals/external_score.hpp): the leg body's score of S_t as the interest of the
// scalar route, whatever the images; and through the open step, the score the measures count.

#include "autotelic/learn/signals/external_score.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "autotelic/experiment/step.hpp"
#include "scenes.hpp"
#include "signal_test_support.hpp"

using namespace autotelic;
using namespace autotelic::learn;
using namespace autotelic::signal_testing;

namespace {

Feedback step_with_score(Driver& d, double score, const std::vector<float>& s = kNothing) {
  return d.signal->step({s, kNothing, kNothing, 4, score}, d.map);
}

}  // namespace

TEST(ExternalScore, InterestIsTheGivenScoreWhateverTheImages) {
  Driver d("external-score");
  EXPECT_EQ(step_with_score(d, 0.75, square(3, 3)).interest, 0.75);
  EXPECT_EQ(step_with_score(d, 0.0, square(20, 5)).interest, 0.0);
  EXPECT_EQ(step_with_score(d, 1.0).interest, 1.0);
}

TEST(ExternalScore, IsOnTheScalarRouteAndDrawsTheErrorMap) {
  Driver d("external-score");
  EXPECT_EQ(d.signal->route(), Route::kScalar);
  EXPECT_EQ(d.signal->map_info().kind, MapKind::kError);
  step_with_score(d, 0.5, square(3, 3));
  EXPECT_FLOAT_EQ(d.map[3 * kWidth + 3], 1.0f);  // E_t = S_t - P_(t-1)
  EXPECT_EQ(make_signal("error-centroid", SignalParams{})->route(), Route::kMap);
}

TEST(ExternalScore, AHigherScoreThanUsualIsRewardedAndALowerPunished) {
  Driver d("external-score");
  for (int k = 0; k < 200; ++k) step_with_score(d, k % 2 ? 0.4 : 0.6);  // baseline about 0.5
  EXPECT_EQ(step_with_score(d, 1.0).r, 1);
  EXPECT_EQ(step_with_score(d, 0.0).r, -1);
}

TEST(ExternalScore, StateSurvivesSaveAndRestore) {
  Driver a("external-score"), b("external-score");
  for (int k = 0; k < 50; ++k) step_with_score(a, 0.1 * (k % 7));
  core::ByteWriter out;
  a.signal->save(out);
  core::ByteReader in(out.bytes());
  ASSERT_EQ(b.signal->restore(in), "");
  for (int k = 0; k < 20; ++k) {
    const Feedback fa = step_with_score(a, 0.05 * k), fb = step_with_score(b, 0.05 * k);
    EXPECT_EQ(fa.r, fb.r);
    EXPECT_EQ(fa.tau, fb.tau);
  }
}

// Through experiment::step the signal sees the score the measures count: over a trial, the interest's sum
// (every step but each leg's first) is the score's sum over the in-view steps, less at most those two steps.
TEST(ExternalScore, TheOpenStepHandsItTheLegBodysScore) {
  experiment::Config c = scenes::paper_internal();
  c.learning.signal = "external-score";
  experiment::RunState s = experiment::start_run(c);
  for (int t = 0; t < 5; ++t) experiment::run_trial(s);
  double seen = 0.0;
  for (const experiment::TrialRecord& r : s.trials) {
    const double interest_sum = r.interest_mean * (r.steps - 2);
    const double score_sum = r.score * r.visible * r.steps;
    EXPECT_LE(std::abs(interest_sum - score_sum), 2.0 + 1e-9) << r.trial;
    seen += score_sum;
  }
  EXPECT_GT(seen, 10.0);  // the decoy was seen: the bound says something
}
