#pragma once
// Experiments side by side (docs/beyond.md): the experiments of a report that share a world (its
// bodies and camera) are compared in one section, each labelled by the keys in which it differs from the
// others (the signal, a control's rates, a sensitivity study's value), with the score per signal, the
// attention on each body per signal, and a table of score, visible and attention shares per phase.

#include <string>
#include <vector>

#include "autotelic/view/report_stats.hpp"

namespace autotelic::view {

/// Trials first..last (from 1) of a run, named for the table.
struct Phase {
  std::string name;
  int first = 1, last = 1;
  std::vector<int> bodies;  ///< the bodies (index in trials.csv's order) in the world in some trial of it
};

/// The phases of runs of `trials` trials of `config`'s world: the first tenth, the tenth before and the
/// tenth from each trial where a body appears or vanishes, and the last tenth; each with the bodies there.
std::vector<Phase> phases_of(const experiment::Config& config, int trials);

/// Per group, the keys in which `groups` differ from one another, "key = value, ..." in config order (the
/// bookkeeping keys run.* and record.* left out; a hand-coded tracker by its run.* and tracker.* keys only, a
/// learner among trackers without them); past `max_keys` keys (0: no limit) the rest are counted ("and 3 more
/// keys"). A group that differs in no key is named by its folder.
std::vector<std::string> difference_labels(const std::vector<const Group*>& groups, int max_keys = 0);

/// Experiments that share a world.
struct Comparison {
  std::string world;                 ///< the world in words: its bodies
  std::vector<const Group*> groups;  ///< in the report's order
  std::vector<std::string> labels;   ///< per group: the keys that differ among the groups, "key = value"
  int trials = 0;                    ///< the longest run's
};

/// The report's groups by world (the world.*, body.* and camera.* keys), in the order of each world's first
/// group; worlds of one group are left out.
std::vector<Comparison> compare_groups(const std::vector<Group>& groups);

/// Per seed the mean over trials first..last of `value`, then the median and quartiles across seeds.
struct Quartiles {
  double q1 = kNoValue, median = kNoValue, q3 = kNoValue;
};
Quartiles across_seeds(const Group& group, int first, int last, BodyMeasure value, int body);

/// One row of a comparison's table: an experiment's score and visible over the whole run, and its
/// attention on each body in each phase (phase-major: phase 0's bodies, then phase 1's, ...).
struct ComparisonRow {
  std::string label;
  int seeds = 0;
  Quartiles score, visible;
  std::vector<Quartiles> attention;
};
std::vector<ComparisonRow> comparison_rows(const Comparison& comparison, const std::vector<Phase>& phases);

/// The comparison tables as Markdown, a "### world" heading and a table per world (`autotelic report
/// --tables`; docs/beyond.md is made of them).
std::string comparison_markdown(const std::vector<Group>& groups);

/// The comparison section of the report ("" when no world has two experiments).
std::string comparison_html(const std::vector<Group>& groups);

}  // namespace autotelic::view
