#include "autotelic/learn/signals/registry.hpp"

#include <array>

#include "autotelic/learn/signals/error_centroid.hpp"
#include "autotelic/learn/signals/visual_centroid.hpp"

namespace autotelic::learn {
namespace {

const std::array<SignalEntry, 3> kRegistry = {{
    {"error-centroid", "cells of S_t - P_(t-1) above signal.error_threshold weigh 1 (experiment 2)",
     [](const SignalParams& p) { return make_error_centroid(p.centroid, Weighting::kCount); }},
    {"error-magnitude-centroid", "the same cells weighed by their error",
     [](const SignalParams& p) { return make_error_centroid(p.centroid, Weighting::kMagnitude); }},
    {"visual-centroid", "pixels of S_t above 0; learns only while the decoy is in view (experiment 1)",
     [](const SignalParams& p) { return make_visual_centroid(p.centroid); }},
}};

}  // namespace

std::span<const SignalEntry> signal_registry() { return kRegistry; }

std::unique_ptr<Signal> make_signal(std::string_view name, const SignalParams& params) {
  for (const SignalEntry& e : kRegistry) {
    if (e.name == name) return e.make(params);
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
