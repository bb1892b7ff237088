#include "autotelic/learn/rnd_net.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "autotelic/core/bytes.hpp"
#include "autotelic/core/rng.hpp"

namespace {

using autotelic::core::ByteReader;
using autotelic::core::ByteWriter;
using autotelic::core::Rng;
using namespace autotelic::learn;

using Tensor = std::vector<float> RndLayers::*;

struct NamedTensor {
  const char* name;
  Tensor tensor;
};

constexpr NamedTensor kLayerTensors[] = {
    {"w_xh", &RndLayers::w_xh},
    {"b_h", &RndLayers::b_h},
    {"w_ho", &RndLayers::w_ho},
    {"b_o", &RndLayers::b_o},
};

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

bool same_bits(const RndLayers& a, const RndLayers& b) {
  for (const NamedTensor& t : kLayerTensors) {
    if (!same_bits(a.*t.tensor, b.*t.tensor)) return false;
  }
  return true;
}

std::string saved(const RndNet& net) {
  ByteWriter out;
  save_rnd(net, out);
  return out.bytes();
}

// A camera-like image: every pixel uniform in [0, 1].
std::vector<float> random_image(int n, Rng& rng) {
  std::vector<float> s(n);
  for (float& v : s) v = static_cast<float>(rng.uniform());
  return s;
}

// One step as the signal takes it: statistics, the normalised input, interest, training.
double full_step(RndNet& net, const std::vector<float>& s) {
  rnd_observe(net, s);
  rnd_normalise(net, s);
  const double interest = rnd_forward(net);
  rnd_train(net);
  return interest;
}

// Default shape with its normaliser warmed up on `images` random images.
RndNet warmed_net(Rng& init, Rng& images, int warmup) {
  RndNet net = make_rnd(RndParams{}, init);
  for (int t = 0; t < warmup; ++t) rnd_observe(net, random_image(net.params.inputs, images));
  return net;
}

// A network small enough to check every weight by finite differences.
RndParams small_params() {
  RndParams p;
  p.inputs = 12;
  p.hidden = 5;
  p.outputs = 4;
  p.rate = 0.1f;
  return p;
}

// Compares the predictor's weight change of one rnd_train with -rate times the central finite
// difference of the loss L = rnd_forward (mean over outputs of (g - f)^2), every `stride`-th weight.
void expect_follows_gradient(const RndNet& start, int stride) {
  constexpr float kStep = 2e-3f;    // finite-difference half step in weight units
  constexpr double kAbsTol = 3e-5;  // float rounding of the loss and of the weight change, gradient units
  constexpr double kRelTol = 2e-3;  // truncation error of the central difference
  RndNet after = start;
  rnd_forward(after);
  rnd_train(after);
  const double rate = start.params.rate;
  int checked = 0, nonzero = 0;
  for (const NamedTensor& t : kLayerTensors) {
    const std::vector<float>& before = start.predictor.*t.tensor;
    for (std::size_t i = 0; i < before.size(); i += stride) {
      RndNet probe = start;
      float& w = (probe.predictor.*t.tensor)[i];
      const float plus = before[i] + kStep, minus = before[i] - kStep;
      w = plus;
      const double loss_plus = rnd_forward(probe);
      w = minus;
      const double loss_minus = rnd_forward(probe);
      const double numeric = (loss_plus - loss_minus) / (static_cast<double>(plus) - minus);
      const double analytic = -(static_cast<double>((after.predictor.*t.tensor)[i]) - before[i]) / rate;
      EXPECT_NEAR(analytic, numeric, kAbsTol + kRelTol * std::abs(numeric)) << t.name << "[" << i << "]";
      ++checked;
      nonzero += analytic != 0.0;
    }
  }
  EXPECT_GT(nonzero, checked * 9 / 10);  // the check is not passed by weights that never move
}

TEST(MakeRnd, SameSeedGivesTheSameNets) {
  Rng a(7), b(7);
  const RndNet na = make_rnd(RndParams{}, a), nb = make_rnd(RndParams{}, b);
  EXPECT_TRUE(same_bits(na.target, nb.target));
  EXPECT_TRUE(same_bits(na.predictor, nb.predictor));
  EXPECT_EQ(saved(na), saved(nb));
  EXPECT_EQ(a, b);
}

TEST(MakeRnd, DifferentSeedsGiveDifferentNets) {
  Rng a(7), b(8);
  const RndNet na = make_rnd(RndParams{}, a), nb = make_rnd(RndParams{}, b);
  for (const NamedTensor& t : kLayerTensors) {
    EXPECT_FALSE(same_bits(na.target.*t.tensor, nb.target.*t.tensor)) << t.name;
    EXPECT_FALSE(same_bits(na.predictor.*t.tensor, nb.predictor.*t.tensor)) << t.name;
  }
}

TEST(MakeRnd, DrawsTheTargetFirstThenThePredictorWithBoundOneOverSqrtFanIn) {
  const RndParams p = small_params();
  Rng rng(11), replay(11);
  const RndNet net = make_rnd(p, rng);
  const double a_in = 1.0 / std::sqrt(double{12}), a_hidden = 1.0 / std::sqrt(double{5});
  const double bounds[] = {a_in, a_in, a_hidden, a_hidden};
  for (const RndLayers* layers : {&net.target, &net.predictor}) {
    for (int t = 0; t < 4; ++t) {
      for (float w : layers->*kLayerTensors[t].tensor) {
        ASSERT_EQ(w, static_cast<float>(replay.uniform(-bounds[t], bounds[t]))) << kLayerTensors[t].name;
      }
    }
  }
  EXPECT_EQ(rng, replay);  // and draws nothing else
}

TEST(MakeRnd, WeightsFillTheirBounds) {
  Rng rng(3);
  const RndNet net = make_rnd(RndParams{}, rng);
  const float a_in = 0.05f;  // 1 / sqrt(400)
  const float a_hidden = 1.0f / std::sqrt(32.0f);
  for (const std::vector<float>* v : {&net.target.w_xh, &net.predictor.w_xh}) {
    const auto [lo, hi] = std::minmax_element(v->begin(), v->end());
    EXPECT_GE(*lo, -a_in);
    EXPECT_LE(*hi, a_in);
    EXPECT_LT(*lo, -0.99f * a_in);
    EXPECT_GT(*hi, 0.99f * a_in);
  }
  for (const std::vector<float>* v : {&net.target.w_ho, &net.predictor.w_ho}) {
    const auto [lo, hi] = std::minmax_element(v->begin(), v->end());
    EXPECT_GE(*lo, -a_hidden);
    EXPECT_LE(*hi, a_hidden);
    EXPECT_LT(*lo, -0.9f * a_hidden);
    EXPECT_GT(*hi, 0.9f * a_hidden);
  }
}

TEST(RndTrain, NeverChangesTheTarget) {
  Rng init(5), replay(5), images(6);
  RndNet net = warmed_net(init, images, 20);
  const RndLayers target = net.target;
  for (int t = 0; t < 300; ++t) full_step(net, random_image(net.params.inputs, images));
  EXPECT_TRUE(same_bits(net.target, target));
  EXPECT_FALSE(same_bits(net.predictor.w_xh, make_rnd(RndParams{}, replay).predictor.w_xh));  // g learned
}

TEST(RndTrain, FollowsTheFiniteDifferenceGradientOfTheMeanSquaredError) {
  Rng rng(21);
  RndNet net = make_rnd(small_params(), rng);
  for (float& v : net.x) v = static_cast<float>(rng.uniform(-2.0, 2.0));
  expect_follows_gradient(net, 1);
}

TEST(RndTrain, FollowsTheFiniteDifferenceGradientOnThePaperShape) {
  Rng init(22), images(23);
  RndNet net = warmed_net(init, images, 50);
  rnd_normalise(net, random_image(net.params.inputs, images));
  expect_follows_gradient(net, 37);  // every 37th weight: some of every row and column of each layer
}

TEST(RndForward, InterestIsTheMeanSquaredDifferenceOfTheOutputs) {
  Rng rng(24);
  RndNet net = make_rnd(small_params(), rng);
  for (float& v : net.x) v = static_cast<float>(rng.uniform(-1.0, 1.0));
  const double interest = rnd_forward(net);
  double sum = 0.0;
  for (int k = 0; k < 4; ++k) {
    const double e = double{net.pred_out[k]} - double{net.target_out[k]};
    sum += e * e;
  }
  EXPECT_DOUBLE_EQ(interest, sum / 4);
  EXPECT_GT(interest, 0.0);
}

TEST(RndTrain, InterestFallsOnOneImageShownAgainAndAgain) {
  Rng init(31), images(32);
  RndNet net = warmed_net(init, images, 1000);
  const std::vector<float> s = random_image(net.params.inputs, images);
  const double first = full_step(net, s);
  double last = first;
  for (int t = 0; t < 500; ++t) last = full_step(net, s);
  EXPECT_LT(last, 0.1 * first);
}

// Training on one image also learns what g and f differ by on every image (mostly a constant offset at
// the start), so interest on other images falls too, to 0.16 to 0.42 of its start over seeds 1 to 8, but
// stays thousands of times above the interest of the image trained on.
TEST(RndTrain, InterestStaysHighOnImagesNotTrainedOn) {
  constexpr int kFresh = 100;
  constexpr double kKeptFraction = 0.1;  // of the mean interest over the fresh images before training
  constexpr double kAboveSeen = 1000.0;  // fresh images against the trained one, after training
  Rng init(33), images(34);
  RndNet net = warmed_net(init, images, 1000);
  std::vector<std::vector<float>> fresh;
  for (int i = 0; i < kFresh; ++i) fresh.push_back(random_image(net.params.inputs, images));
  const auto mean_interest = [&] {
    double sum = 0.0;
    for (const std::vector<float>& s : fresh) {
      rnd_normalise(net, s);
      sum += rnd_forward(net);
    }
    return sum / kFresh;
  };
  const double before = mean_interest();
  const std::vector<float> seen = random_image(net.params.inputs, images);
  for (int t = 0; t < 500; ++t) {
    rnd_normalise(net, seen);
    rnd_forward(net);
    rnd_train(net);
  }
  rnd_normalise(net, seen);
  const double on_seen = rnd_forward(net);
  const double after = mean_interest();
  EXPECT_GT(after, kKeptFraction * before);
  EXPECT_GT(after, kAboveSeen * on_seen);
}

TEST(RndObserve, MeanAndVarianceMatchATwoPassComputation) {
  constexpr int kInputs = 7, kImages = 300;
  constexpr double kTol = 1e-12;
  RndParams p;
  p.inputs = kInputs;
  Rng init(41), data(42);
  RndNet net = make_rnd(p, init);
  std::vector<std::vector<float>> seq;
  for (int t = 0; t < kImages; ++t) {
    std::vector<float> s(kInputs);
    for (int i = 0; i < kInputs; ++i)
      s[i] = static_cast<float>(0.9 + 0.1 * i * data.uniform());  // mean far from 0
    seq.push_back(s);
    rnd_observe(net, s);
  }
  ASSERT_EQ(net.count, static_cast<std::uint64_t>(kImages));
  for (int i = 0; i < kInputs; ++i) {
    double mean = 0.0;
    for (const auto& s : seq) mean += s[i];
    mean /= kImages;
    double var = 0.0;
    for (const auto& s : seq) var += (s[i] - mean) * (s[i] - mean);
    var /= kImages;  // population variance
    EXPECT_NEAR(net.mean[i], mean, kTol) << i;
    EXPECT_NEAR(net.m2[i] / static_cast<double>(net.count), var, kTol) << i;
  }
}

TEST(RndNormalise, DividesByThePopulationStandardDeviation) {
  RndParams p;
  p.inputs = 1;
  Rng init(43);
  RndNet net = make_rnd(p, init);
  rnd_observe(net, std::vector<float>{0.0f});
  rnd_observe(net, std::vector<float>{2.0f});  // mean 1, population variance 1
  rnd_normalise(net, std::vector<float>{3.0f});
  EXPECT_EQ(net.x[0], static_cast<float>(2.0 / std::sqrt(1.0 + 1e-8)));
}

TEST(RndNormalise, GivesZeroBeforeAnyObservation) {
  Rng init(44);
  RndNet net = make_rnd(RndParams{}, init);
  std::fill(net.x.begin(), net.x.end(), 1.0f);
  rnd_normalise(net, std::vector<float>(400, 0.7f));
  EXPECT_TRUE(std::all_of(net.x.begin(), net.x.end(), [](float v) { return v == 0.0f; }));
}

TEST(RndNormalise, ClipsAtPlusAndMinusFive) {
  RndParams p;
  p.inputs = 3;
  Rng init(45);
  RndNet net = make_rnd(p, init);
  for (int t = 0; t < 99; ++t) rnd_observe(net, std::vector<float>{0.5f, 0.5f, 0.0f});
  rnd_observe(net, std::vector<float>{0.6f, 0.4f, 0.0f});  // sigma about 0.01
  rnd_normalise(net, std::vector<float>{1.0f, 0.0f, 0.0f});
  EXPECT_EQ(net.x[0], 5.0f);
  EXPECT_EQ(net.x[1], -5.0f);
  EXPECT_EQ(net.x[2], 0.0f);  // a constant pixel seen again is 0, not 0 / 0
  rnd_normalise(net, std::vector<float>{0.51f, 0.49f, 1.0f});
  EXPECT_GT(net.x[0], 0.5f);
  EXPECT_LT(net.x[0], 5.0f);
  EXPECT_LT(net.x[1], -0.5f);
  EXPECT_GT(net.x[1], -5.0f);
  EXPECT_EQ(net.x[2], 5.0f);
}

TEST(SaveRnd, RestoreIntoAFreshNetGivesTheSameBytesAndTheSameInterests) {
  Rng init(51), images(52), other(53);
  RndNet net = warmed_net(init, images, 30);
  for (int t = 0; t < 40; ++t) full_step(net, random_image(400, images));
  const std::string bytes = saved(net);
  RndNet copy = make_rnd(RndParams{}, other);
  ByteReader in(bytes);
  ASSERT_EQ(restore_rnd(copy, in), "");
  EXPECT_EQ(in.remaining(), 0u);
  EXPECT_EQ(saved(copy), bytes);
  for (int t = 0; t < 50; ++t) {
    const std::vector<float> s = random_image(400, images);
    ASSERT_EQ(full_step(copy, s), full_step(net, s)) << t;
  }
  EXPECT_EQ(saved(copy), saved(net));
}

TEST(SaveRnd, TruncatedBytesGiveAnErrorAndLeaveTheNetAlone) {
  Rng init(54), images(55), other(56);
  RndNet net = warmed_net(init, images, 10);
  const std::string bytes = saved(net);
  RndNet fresh = make_rnd(RndParams{}, other);
  const std::string fresh_bytes = saved(fresh);
  for (std::size_t cut : {std::size_t{0}, std::size_t{5}, std::size_t{12}, std::size_t{13}, bytes.size() / 2,
                          bytes.size() - 8, bytes.size() - 1}) {
    ByteReader in(std::string_view(bytes).substr(0, cut));
    EXPECT_NE(restore_rnd(fresh, in), "") << cut;
    EXPECT_EQ(saved(fresh), fresh_bytes) << cut;
  }
}

TEST(SaveRnd, BytesOfAnotherShapeGiveAnError) {
  Rng a(57), b(58);
  RndParams other = RndParams{};
  other.hidden = 31;
  const std::string bytes = saved(make_rnd(other, a));
  RndNet net = make_rnd(RndParams{}, b);
  ByteReader in(bytes);
  EXPECT_NE(restore_rnd(net, in).find("400-31-16"), std::string::npos);
}

TEST(SaveRnd, NonFiniteValuesGiveAnError) {
  Rng a(59), b(60);
  RndNet net = make_rnd(RndParams{}, a);
  net.predictor.b_o[3] = std::nanf("");
  const std::string bytes = saved(net);
  RndNet fresh = make_rnd(RndParams{}, b);
  ByteReader in(bytes);
  EXPECT_NE(restore_rnd(fresh, in), "");
}

// A seeded run pinned by a hash of its saved state: any change of arithmetic, draw order or update
// changes it.
TEST(RndNet, GoldenHashOfASeededRun) {
  Rng init(2018), images(2019);
  RndNet net = make_rnd(RndParams{}, init);
  for (int t = 0; t < 200; ++t) full_step(net, random_image(400, images));
  EXPECT_EQ(autotelic::core::fnv1a64(saved(net)), 5277918790759382844ULL);
}

TEST(RndNet, StepsDoNotAllocate) {
  Rng init(61), images(62);
  RndNet net = warmed_net(init, images, 5);
  const std::vector<float> s = random_image(400, images);
  const long before = autotelic::testing_support::allocations();
  rnd_observe(net, s);
  rnd_normalise(net, s);
  rnd_forward(net);
  rnd_train(net);
  EXPECT_EQ(autotelic::testing_support::allocations(), before);
}

}  // namespace
