#include "autotelic/learn/signals/registry.hpp"

#include <array>

#include "autotelic/learn/signals/error_centroid.hpp"
#include "autotelic/learn/signals/external_score.hpp"
#include "autotelic/learn/signals/prediction_error.hpp"
#include "autotelic/learn/signals/visual_centroid.hpp"

namespace autotelic::learn {
namespace {

const std::array<SignalEntry, 17> kRegistry = {{
    {"error-centroid",
     "the centroid of the cells of S_t - P_(t-1) above signal.error_threshold, each counted alike "
     "whatever its error (experiment 2)",
     [](const SignalParams& p, std::uint64_t) { return make_error_centroid(p.centroid, Weighting::kCount); }},
    {"error-magnitude-centroid", "the same cells, each weighted by its error",
     [](const SignalParams& p, std::uint64_t) {
       return make_error_centroid(p.centroid, Weighting::kMagnitude);
     }},
    {.name = "visual-centroid",
     .summary = "pixels of S_t above 0; learns only while the decoy is in view (experiment 1)",
     .make = [](const SignalParams& p, std::uint64_t) { return make_visual_centroid(p.centroid); },
     .counts_lit_cells = true},
    {"progress-centroid",
     "cells whose squared error fell by more than signal.progress_threshold (learning progress per pixel)",
     [](const SignalParams& p, std::uint64_t) { return make_progress_centroid(p.centroid, p.progress); }},
    {"prediction-error", "sum of (S_t - P_(t-1))^2 against a running baseline (novelty; the scalar route)",
     [](const SignalParams& p, std::uint64_t) { return make_prediction_error(p.centroid, p.comparison); }},
    {"learning-progress",
     "the fall of the error in the region (motor level x third of the view) of the transition (IAC)",
     [](const SignalParams& p, std::uint64_t) {
       return make_learning_progress(p.centroid, p.learning_progress, p.comparison);
     },
     true},
    {"rnd", "random network distillation: a predictor's miss of a fixed random network on the image",
     [](const SignalParams& p, std::uint64_t seed) {
       return make_rnd_signal(p.centroid, p.rnd, p.comparison, seed);
     },
     true},
    {.name = "external-score",
     .summary =
         "the paper's per-step score of the leg body (external: the learners' sanity check; the scalar "
         "route)",
     .make = [](const SignalParams& p,
                std::uint64_t) { return make_external_score(p.centroid, p.comparison); },
     .reads_score = true},
    {.name = "drives",
     .summary = "the change of the robot's well-being W_t (or its level: drives.reward; the scalar route)",
     .make = [](const SignalParams& p,
                std::uint64_t) { return make_drives_signal(p.centroid, p.drives, p.comparison); },
     .reads_wellbeing = true},
    {.name = "icm",
     .summary = "intrinsic curiosity: a forward model's miss in the features an inverse model of the level "
                "learns (the scalar route)",
     .make = [](const SignalParams& p,
                std::uint64_t seed) { return make_icm_signal(p.centroid, p.icm, p.comparison, seed); },
     .camera_only = true},
    {.name = "e3b",
     .summary = "elliptical episodic bonus: how unlike the trial's earlier ICM features phi(S_t) is, "
                "phi^T C^-1 phi (the scalar route)",
     .make = [](const SignalParams& p,
                std::uint64_t seed) { return make_e3b_signal(p.centroid, p.icm, p.e3b, p.comparison, seed); },
     .camera_only = true},
    {.name = "ride",
     .summary =
         "impact: how far the ICM features moved, over the root of the trial's visits of their SimHash "
         "code (the scalar route)",
     .make =
         [](const SignalParams& p, std::uint64_t seed) {
           return make_ride_signal(p.centroid, p.icm.net, p.ride, p.comparison, seed);
         },
     .camera_only = true},
    {.name = "episodic",
     .summary = "episodic novelty: the inverse kernel over phi(S_t)'s nearest of the trial's earlier ICM "
                "features (the scalar route)",
     .make =
         [](const SignalParams& p, std::uint64_t seed) {
           return make_episodic_signal(p.centroid, p.icm.net, p.episodic, p.comparison, seed);
         },
     .camera_only = true},
    {.name = "count",
     .summary = "count-based exploration: 1 / sqrt(visits) of the image's SimHash code over the run (the "
                "scalar route)",
     .make = [](const SignalParams& p,
                std::uint64_t seed) { return make_count_signal(p.centroid, p.count, p.comparison, seed); },
     .camera_only = true},
    {.name = "re3",
     .summary = "log(1 + distance) of a fixed random encoding of the image to its k-th nearest recent one "
                "(the scalar route)",
     .make = [](const SignalParams& p,
                std::uint64_t seed) { return make_re3_signal(p.centroid, p.re3, p.comparison, seed); },
     .camera_only = true},
    {.name = "disagreement",
     .summary = "the variance across an ensemble of forward models of their predictions of random features "
                "(the scalar route)",
     .make =
         [](const SignalParams& p, std::uint64_t seed) {
           return make_disagreement_signal(p.centroid, p.disagreement, p.comparison, seed);
         },
     .camera_only = true},
    {.name = "mix",
     .summary = "the signals of [signal.mix], weighed: r the sign of their weighted r, tau the largest",
     .make = [](const SignalParams& p, std::uint64_t seed) { return make_mix(p, seed); },
     .mixes = true},
}};

}  // namespace

std::span<const SignalEntry> signal_registry() { return kRegistry; }

const SignalEntry* find_signal(std::string_view name) {
  for (const SignalEntry& e : kRegistry) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

std::unique_ptr<Signal> make_signal(std::string_view name, const SignalParams& params, std::uint64_t seed) {
  for (const SignalEntry& e : kRegistry) {
    if (e.name == name) return e.make(params, seed);
  }
  return nullptr;
}

std::string signal_names() {
  std::string names;
  for (const SignalEntry& e : kRegistry) {
    if (!names.empty()) names += ", ";
    names += e.name;
  }
  return names;
}

}  // namespace autotelic::learn
