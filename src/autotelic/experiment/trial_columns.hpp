#pragma once
// The columns of a trial's record in one table: trials.csv's writer and parser (io/run_folder), the
// checkpoint's trial records (io/checkpoint) and Python's trial columns (python/bindings.cpp) all read it.
// A new column is one row in its group here; a new group is one array here, a line in kCsvGroups and one in
// the checkpoint's record layout (kRecordGroups, or kRunRecordGroups for a group only some runs have).

#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "autotelic/experiment/measures.hpp"

namespace autotelic::experiment {

/// How a column's value is held: an int (written as an integer) or a double (written with 6 decimals, NaN
/// as an empty field).
enum class ColumnKind { kInt, kReal };

/// Where a column's value is in a record; `item` is the body, bank or part of a group repeated per name
/// (0 elsewhere).
using IntAt = int& (*)(TrialRecord&, int item);
using RealAt = double& (*)(TrialRecord&, int item);

/// One column: its name (a prefix before NAME in a group repeated per name), its kind and where its value is.
struct TrialColumn {
  constexpr TrialColumn(std::string_view name_, IntAt at, bool may_be_empty_ = false)
      : name(name_), kind(ColumnKind::kInt), int_at(at), may_be_empty(may_be_empty_) {}
  constexpr TrialColumn(std::string_view name_, RealAt at, bool may_be_empty_ = false)
      : name(name_), kind(ColumnKind::kReal), real_at(at), may_be_empty(may_be_empty_) {}

  /// The value of item `item` as a double (an int column's exactly).
  double get(const TrialRecord& r, int item) const {
    // The accessors take a mutable record for the parsers; reading through them changes nothing.
    TrialRecord& m = const_cast<TrialRecord&>(r);
    return kind == ColumnKind::kInt ? int_at(m, item) : real_at(m, item);
  }

  std::string_view name;
  ColumnKind kind;
  IntAt int_at = nullptr;     ///< kInt
  RealAt real_at = nullptr;   ///< kReal
  bool may_be_empty = false;  ///< an empty field reads as NaN (tss of a trial without predictions)
};

/// Which of the conditional groups a trials.csv has, and the names of those repeated per name. A run's is
/// io::trial_column_set; io::parse_trials_csv reads one from a header.
struct TrialColumnSet {
  std::vector<std::string> bodies;     ///< in_view_NAME, centred_NAME, attention_NAME for each (camera order)
  bool interest = true;                ///< interest_mean (every run's file; not the paper-only trials_csv)
  bool value = false;                  ///< value_mean, td_error_mean (the actor-critic)
  std::vector<std::string> tss_banks;  ///< tss_BANK for each predicted bank (senses beyond the camera)
  bool drives = false;                 ///< energy_mean .. restless_mean (a robot with drives)
  std::vector<std::string> mix_parts;  ///< interest_NAME for each part of a mixed signal
  bool ppo = false;                    ///< ppo_value_mean .. ppo_entropy (a learner with ppo_columns)
};

/// The paper's columns only (io::kTrialsCsvHeader, as the golden runs' hashes read them).
inline TrialColumnSet paper_columns_only() {
  TrialColumnSet set;
  set.interest = false;
  return set;
}

/// Columns written together: always, when the file has the group (`present`), or once per name (`names`,
/// NAME after each column's prefix, item by item). In a record the group is marked by its `flag` or has
/// `count` items (at most `max_items`; an item a row lacks is written as `missing`).
struct TrialColumnGroup {
  std::span<const TrialColumn> columns;
  bool TrialColumnSet::*present = nullptr;
  std::vector<std::string> TrialColumnSet::*names = nullptr;
  bool TrialRecord::*flag = nullptr;
  int TrialRecord::*count = nullptr;
  int max_items = 1;
  double missing = 0.0;

  /// How many times the group's columns are written in a file with column set `set`.
  int repeats(const TrialColumnSet& set) const {
    if (names) return static_cast<int>((set.*names).size());
    return !present || set.*present ? 1 : 0;
  }
  /// The name of column `c` for item `item` in a file with column set `set`.
  std::string column_name(const TrialColumn& c, const TrialColumnSet& set, int item) const {
    std::string n(c.name);
    if (names) n += (set.*names)[static_cast<std::size_t>(item)];
    return n;
  }
  /// Column `c`'s value of item `item` in `r`; `missing` when r has fewer items.
  double value(const TrialColumn& c, const TrialRecord& r, int item) const {
    return count && item >= r.*count ? missing : c.get(r, item);
  }
};

namespace trial_columns {

/// The accessors of the table's rows: a member of the record, a measure of body `b`, item `k` of an array.
template <auto Field>
constexpr auto& field(TrialRecord& r, int) {
  return r.*Field;
}
template <double BodyMeasures::*Measure>
constexpr double& body(TrialRecord& r, int b) {
  return r.body[static_cast<std::size_t>(b)].*Measure;
}
template <auto Array>
constexpr double& item(TrialRecord& r, int k) {
  return (r.*Array)[static_cast<std::size_t>(k)];
}

/// The paper's columns (docs/model.md, Measures), in three groups because the checkpoint keeps them in
/// another order than trials.csv.
inline constexpr TrialColumn kView[] = {
    {"trial", field<&TrialRecord::trial>},     {"steps", field<&TrialRecord::steps>},
    {"score", field<&TrialRecord::score>},     {"bearing_score", field<&TrialRecord::bearing_score>},
    {"visible", field<&TrialRecord::visible>}, {"tss", field<&TrialRecord::tss>, true},
};
inline constexpr TrialColumn kRewards[] = {
    {"reward_pos", field<&TrialRecord::reward_pos>},
    {"reward_neg", field<&TrialRecord::reward_neg>},
    {"reward_zero", field<&TrialRecord::reward_zero>},
};
inline constexpr TrialColumn kTau[] = {{"tau_mean", field<&TrialRecord::tau_mean>}};

/// Where the robot looked at each body (docs/how-to/run-folder.md).
inline constexpr TrialColumn kBodies[] = {
    {"in_view_", body<&BodyMeasures::in_view>},
    {"centred_", body<&BodyMeasures::centred>},
    {"attention_", body<&BodyMeasures::attention>},
};
/// The signal's mean interest (docs/how-to/signals.md).
inline constexpr TrialColumn kInterest[] = {{"interest_mean", field<&TrialRecord::interest_mean>}};
/// The actor-critic's mean V(S_t, C_t) and mean TD error.
inline constexpr TrialColumn kValue[] = {
    {"value_mean", field<&TrialRecord::value_mean>},
    {"td_error_mean", field<&TrialRecord::td_error_mean>},
};
/// Each predicted bank's tss (docs/how-to/senses.md); empty for a trial without predictions.
inline constexpr TrialColumn kBanks[] = {{"tss_", item<&TrialRecord::bank_tss>, true}};
/// The drives' measures (docs/how-to/drives.md).
inline constexpr TrialColumn kDrives[] = {
    {"energy_mean", field<&TrialRecord::energy_mean>},
    {"energy_min", field<&TrialRecord::energy_min>},
    {"starving", field<&TrialRecord::starving>},
    {"bumps", field<&TrialRecord::bumps>},
    {"meals", field<&TrialRecord::meals>},
    {"distance_m", field<&TrialRecord::distance_m>},
    {"restless_mean", field<&TrialRecord::restless_mean>},
};
/// Each part's mean interest in a mixed signal (docs/how-to/drives.md).
inline constexpr TrialColumn kParts[] = {{"interest_", item<&TrialRecord::part_interest>, true}};
/// PPO's mean V and its updates' statistics (docs/how-to/learners.md); the latter empty for a trial in which
/// no update ended.
inline constexpr TrialColumn kPpo[] = {
    {"ppo_value_mean", field<&TrialRecord::ppo_value_mean>},
    {"ppo_approx_kl", field<&TrialRecord::ppo_approx_kl>, true},
    {"ppo_clip_fraction", field<&TrialRecord::ppo_clip_fraction>, true},
    {"ppo_entropy", field<&TrialRecord::ppo_entropy>, true},
};

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace trial_columns

inline constexpr TrialColumnGroup kViewGroup{.columns = trial_columns::kView};
inline constexpr TrialColumnGroup kRewardGroup{.columns = trial_columns::kRewards};
inline constexpr TrialColumnGroup kTauGroup{.columns = trial_columns::kTau};
inline constexpr TrialColumnGroup kBodyGroup{.columns = trial_columns::kBodies,
                                             .names = &TrialColumnSet::bodies,
                                             .count = &TrialRecord::bodies,
                                             .max_items = sim::kMaxBodies};
inline constexpr TrialColumnGroup kInterestGroup{.columns = trial_columns::kInterest,
                                                 .present = &TrialColumnSet::interest};
inline constexpr TrialColumnGroup kValueGroup{
    .columns = trial_columns::kValue, .present = &TrialColumnSet::value, .flag = &TrialRecord::has_value};
inline constexpr TrialColumnGroup kBankGroup{.columns = trial_columns::kBanks,
                                             .names = &TrialColumnSet::tss_banks,
                                             .count = &TrialRecord::banks,
                                             .max_items = agent::kMaxBanks,
                                             .missing = trial_columns::kNaN};
inline constexpr TrialColumnGroup kDriveGroup{
    .columns = trial_columns::kDrives, .present = &TrialColumnSet::drives, .flag = &TrialRecord::has_drives};
inline constexpr TrialColumnGroup kPartGroup{.columns = trial_columns::kParts,
                                             .names = &TrialColumnSet::mix_parts,
                                             .count = &TrialRecord::parts,
                                             .max_items = agent::kMaxMixParts,
                                             .missing = trial_columns::kNaN};
inline constexpr TrialColumnGroup kPpoGroup{
    .columns = trial_columns::kPpo, .present = &TrialColumnSet::ppo, .flag = &TrialRecord::has_ppo};

/// The groups of trials.csv in its order: the paper's columns (the first kPaperGroups), the bodies',
/// interest_mean, the actor-critic's, tss_BANK, the drives', interest_NAME, PPO's. Python's columns keep it
/// too.
inline constexpr const TrialColumnGroup* kCsvGroups[] = {
    &kViewGroup,  &kRewardGroup, &kTauGroup,   &kBodyGroup, &kInterestGroup,
    &kValueGroup, &kBankGroup,   &kDriveGroup, &kPartGroup, &kPpoGroup,
};
/// The first groups of kCsvGroups, every file's first columns: the paper's (io::kTrialsCsvHeader).
inline constexpr int kPaperGroups = 3;

}  // namespace autotelic::experiment
