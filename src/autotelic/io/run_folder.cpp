#include "autotelic/io/run_folder.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <span>
#include <system_error>

#include "autotelic/agent/learners.hpp"
#include "autotelic/core/version.hpp"
#include "autotelic/experiment/controllers.hpp"
#include "autotelic/experiment/step.hpp"
#include "autotelic/experiment/trial_spec.hpp"
#include "autotelic/io/atomic_file.hpp"
#include "autotelic/io/recording_file.hpp"

namespace autotelic::io {
using experiment::Config;
using experiment::TrialRecord;
namespace fs = std::filesystem;
// ordered_json keeps keys in insertion (and file) order: summary.json's order is part of its layout.
using Json = nlohmann::ordered_json;
namespace {

std::string fixed(double v, int digits = 6) {
  if (std::isnan(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Rounded to 6 decimals, a double's shortest decimal form (what nlohmann writes) has at most 6 decimals.
double round6(double v) { return std::round(v * 1e6) / 1e6; }

double mean_score(const std::vector<TrialRecord>& t, std::size_t from) {
  double sum = 0.0;
  for (std::size_t i = from; i < t.size(); ++i) sum += t[i].score;
  return t.size() > from ? sum / static_cast<double>(t.size() - from) : 0.0;
}

bool parse_double(std::string_view s, double& out) {
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && std::isfinite(out);
}

bool parse_int(std::string_view s, int& out) {
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

std::vector<std::string_view> split(std::string_view line, char sep) {
  std::vector<std::string_view> out;
  while (true) {
    const std::size_t at = line.find(sep);
    out.push_back(line.substr(0, at));
    if (at == std::string_view::npos) return out;
    line.remove_prefix(at + 1);
  }
}

// "path:line:column: " for byte `pos` of `text` (line and column from 1).
std::string where(const std::string& path, std::string_view text, std::size_t pos) {
  pos = std::min(pos, text.size());
  const std::string_view before = text.substr(0, pos);
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
  const std::size_t line_start = before.rfind('\n');
  const std::size_t column = pos - (line_start == std::string_view::npos ? 0 : line_start + 1) + 1;
  return path + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
}

bool is_run_folder(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / kTrialsFile, ec) || fs::is_regular_file(dir / kSummaryFile, ec);
}

// seed-K/ folders of `dir`, by K.
std::vector<std::pair<long long, fs::path>> seed_folders(const fs::path& dir) {
  std::vector<std::pair<long long, fs::path>> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("seed-", 0) != 0 || !e.is_directory(ec)) continue;
    long long k = 0;
    const std::string_view digits = std::string_view(name).substr(5);
    const auto [end, err] = std::from_chars(digits.data(), digits.data() + digits.size(), k);
    if (err != std::errc() || end != digits.data() + digits.size()) continue;
    out.emplace_back(k, e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string trial_list(const std::vector<int>& trials) {
  std::string s;
  for (int t : trials) s += (s.empty() ? "" : ", ") + std::to_string(t);
  return s;
}

// One field of a row as trials.csv writes it: an int column's integer, a real's 6 decimals ("" for NaN).
std::string field_text(const experiment::TrialColumn& c, double v) {
  return c.kind == experiment::ColumnKind::kInt ? std::to_string(static_cast<long long>(v)) : fixed(v);
}

// Where a column of a header reads into a record: the file's column, the table's column and its item.
struct Slot {
  std::size_t at;
  const experiment::TrialColumnGroup* group;
  const experiment::TrialColumn* column;
  int item;
  std::string_view name;  ///< as the header spells it
};

// The item of `name` in a group repeated per name, appended to `names` when new; -1 when the group is full.
int item_of(std::vector<std::string>& names, std::string_view name, int max_items) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it != names.end()) return static_cast<int>(it - names.begin());
  if (static_cast<int>(names.size()) >= max_items) return -1;
  names.emplace_back(name);
  return static_cast<int>(names.size()) - 1;
}

// The table's column that header field `name` names, after the paper's: an exact name first (interest_mean
// before the interest_ of the parts), then a prefix of a group repeated per name. Unknown: false.
bool find_slot(std::string_view name, std::size_t at, experiment::TrialColumnSet& set, Slot& out) {
  const std::span<const experiment::TrialColumnGroup* const> groups(experiment::kCsvGroups);
  for (const experiment::TrialColumnGroup* g : groups.subspan(experiment::kPaperGroups)) {
    if (g->names) continue;
    for (const experiment::TrialColumn& c : g->columns) {
      if (c.name != name) continue;
      if (g->present) set.*g->present = true;
      out = {at, g, &c, 0, name};
      return true;
    }
  }
  for (const experiment::TrialColumnGroup* g : groups.subspan(experiment::kPaperGroups)) {
    if (!g->names) continue;
    for (const experiment::TrialColumn& c : g->columns) {
      if (name.substr(0, c.name.size()) != c.name) continue;
      const int item = item_of(set.*g->names, name.substr(c.name.size()), g->max_items);
      if (item < 0) return false;
      out = {at, g, &c, item, name};
      return true;
    }
  }
  return false;
}

}  // namespace

std::vector<std::string> body_names(const Config& config) {
  std::vector<std::string> names;
  for (const sim::BodyParams& b : config.world.bodies) {
    if (b.enabled) names.push_back(b.name);
  }
  return names;
}

bool has_value_columns(const Config& config) {
  const agent::LearnerEntry* learner = agent::find_learner(config.learning.learner);
  return experiment::controller_learns(config.run.controller) && learner != nullptr && learner->value_columns;
}

bool has_ppo_columns(const Config& config) { return experiment::has_ppo_measures(config); }

std::vector<std::string> tss_bank_names(const Config& config) {
  std::vector<std::string> names;
  if (sim::camera_alone(config.senses)) return names;
  for (const core::Bank& b : config.learning.banks.banks) {
    if (b.predicted) names.push_back(b.name);
  }
  return names;
}

experiment::TrialColumnSet trial_column_set(const Config& config, bool drives,
                                            const std::vector<std::string>& mix_parts) {
  experiment::TrialColumnSet set;
  set.bodies = body_names(config);
  set.value = has_value_columns(config);
  set.tss_banks = tss_bank_names(config);
  set.drives = drives;
  set.mix_parts = mix_parts;
  set.ppo = has_ppo_columns(config);
  return set;
}

std::vector<std::string> mix_part_names(const Config& config) {
  std::vector<std::string> names;
  if (config.learning.signal != "mix") return names;
  for (const auto& [name, weight] : config.signal.mix.parts) names.push_back(name);
  return names;
}

experiment::TrialColumnSet trial_column_set(const Config& config) {
  return trial_column_set(config, experiment::has_drive_measures(config), mix_part_names(config));
}

experiment::TrialColumnSet agent_column_set(const Config& config) {
  experiment::TrialColumnSet set = trial_column_set(config, experiment::has_drive_measures(config), {});
  set.value = false;
  set.ppo = false;
  return set;
}

std::string agent_json(const AgentInfo& info) {
  Json j;
  j["agent"] = info.name;
  j["reward"] = info.reward;
  j["reward_scale"] = info.reward_scale;
  j["num_envs"] = info.num_envs;
  j["columns"] = info.columns;
  j["settings"] = Json::object();
  for (const auto& [name, value] : info.settings) j["settings"][name] = value;
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

std::string parse_agent_json(std::string_view text, const std::string& path, AgentInfo& out) {
  std::vector<std::pair<std::string, std::string>> keys;
  if (std::string e = parse_summary_json(text, path, keys); !e.empty()) return e;
  const Json j = Json::parse(text);
  out = AgentInfo{};
  const auto text_of = [&](const char* key, std::string& v) -> std::string {
    if (!j.contains(key) || !j[key].is_string()) return path + ": " + key + ": expected a string";
    v = j[key].get<std::string>();
    return "";
  };
  if (std::string e = text_of("agent", out.name); !e.empty()) return e;
  if (std::string e = text_of("reward", out.reward); !e.empty()) return e;
  if (std::string e = text_of("reward_scale", out.reward_scale); !e.empty()) return e;
  if (!j.contains("num_envs") || !j["num_envs"].is_number_integer() || j["num_envs"].get<long long>() < 1 ||
      j["num_envs"].get<long long>() > std::numeric_limits<int>::max())
    return path + ": num_envs: expected an integer of 1 or more";
  out.num_envs = j["num_envs"].get<int>();
  if (!j.contains("columns") || !j["columns"].is_array())
    return path + ": columns: expected an array of names";
  for (const Json& c : j["columns"]) {
    if (!c.is_string()) return path + ": columns: expected an array of names";
    out.columns.push_back(c.get<std::string>());
  }
  if (j.contains("settings")) {  // absent: none
    if (!j["settings"].is_object()) return path + ": settings: expected an object of names to strings";
    for (const auto& [name, value] : j["settings"].items()) {
      if (!value.is_string()) return path + ": settings: " + name + ": expected a string";
      out.settings.emplace_back(name, value.get<std::string>());
    }
  }
  return "";
}

std::string trials_csv_header(const experiment::TrialColumnSet& columns) {
  std::string h;
  for (const experiment::TrialColumnGroup* g : experiment::kCsvGroups) {
    for (int item = 0; item < g->repeats(columns); ++item) {
      for (const experiment::TrialColumn& c : g->columns) {
        if (!h.empty()) h += ',';
        h += g->column_name(c, columns, item);
      }
    }
  }
  return h;
}

std::string trials_csv(const std::vector<TrialRecord>& trials, const experiment::TrialColumnSet& columns) {
  std::string out = trials_csv_header(columns) + "\n";
  append_trials_csv_rows(trials, 0, out, columns);
  return out;
}

void append_trials_csv_rows(const std::vector<TrialRecord>& trials, std::size_t from, std::string& out,
                            const experiment::TrialColumnSet& columns) {
  for (std::size_t i = from; i < trials.size(); ++i) {
    bool first = true;
    for (const experiment::TrialColumnGroup* g : experiment::kCsvGroups) {
      for (int item = 0; item < g->repeats(columns); ++item) {
        for (const experiment::TrialColumn& c : g->columns) {
          if (!first) out += ',';
          out += field_text(c, g->value(c, trials[i], item));
          first = false;
        }
      }
    }
    out += '\n';
  }
}

std::string trials_csv(const std::vector<TrialRecord>& trials) {
  return trials_csv(trials, experiment::paper_columns_only());
}

void append_trials_csv_rows(const std::vector<TrialRecord>& trials, std::size_t from, std::string& out) {
  append_trials_csv_rows(trials, from, out, experiment::paper_columns_only());
}

std::string parse_trials_csv(std::string_view text, const std::string& path, std::vector<TrialRecord>& out) {
  experiment::TrialColumnSet columns;
  return parse_trials_csv(text, path, out, columns);
}

std::string parse_trials_csv(std::string_view text, const std::string& path, std::vector<TrialRecord>& out,
                             std::vector<std::string>& bodies) {
  experiment::TrialColumnSet columns;
  std::string e = parse_trials_csv(text, path, out, columns);
  bodies = std::move(columns.bodies);
  return e;
}

std::string parse_trials_csv(std::string_view text, const std::string& path, std::vector<TrialRecord>& out,
                             experiment::TrialColumnSet& columns) {
  out.clear();
  columns = experiment::paper_columns_only();
  std::vector<Slot> slots;  // the header's known columns, in the file's order
  const std::vector<std::string_view> expected = split(kTrialsCsvHeader, ',');
  std::size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string at = path + ":" + std::to_string(line_no) + ": ";
    const std::vector<std::string_view> fields = split(line, ',');
    // Columns added at the end by a later version are allowed (kTrialsCsvHeader's contract) and ignored.
    if (line_no == 1) {
      if (fields.size() < expected.size() || !std::equal(expected.begin(), expected.end(), fields.begin())) {
        return at + "expected the header " + std::string(kTrialsCsvHeader);
      }
      std::size_t c = 0;
      for (const experiment::TrialColumnGroup* g :
           std::span(experiment::kCsvGroups, experiment::kPaperGroups)) {
        for (const experiment::TrialColumn& column : g->columns) {
          slots.push_back({c, g, &column, 0, fields[c]});
          ++c;
        }
      }
      for (; c < fields.size(); ++c) {
        Slot s;
        if (find_slot(fields[c], c, columns, s)) slots.push_back(s);
      }
      continue;
    }
    if (line.empty() && pos >= text.size()) break;
    if (fields.size() < expected.size()) {
      return at + "expected " + std::to_string(expected.size()) + " fields, got " +
             std::to_string(fields.size()) + " (is the file truncated?)";
    }
    TrialRecord r;
    for (const experiment::TrialColumnGroup* g : experiment::kCsvGroups) {
      if (g->flag) r.*g->flag = g->repeats(columns) > 0;
      if (g->count) r.*g->count = g->repeats(columns);
    }
    for (const Slot& s : slots) {
      const bool paper = s.at < expected.size();  // a paper column's message shows the field
      const std::string_view f = s.at < fields.size() ? fields[s.at] : std::string_view();
      const std::string got = paper ? ", got \"" + std::string(f) + "\"" : "";
      if (s.column->kind == experiment::ColumnKind::kInt) {
        if (s.at >= fields.size() || !parse_int(f, s.column->int_at(r, s.item)))
          return at + "column " + std::string(s.name) + ": expected an integer" + got;
      } else if (s.at < fields.size() && f.empty() && s.column->may_be_empty) {
        s.column->real_at(r, s.item) = std::numeric_limits<double>::quiet_NaN();
      } else if (s.at >= fields.size() || !parse_double(f, s.column->real_at(r, s.item))) {
        return at + "column " + std::string(s.name) + ": expected a number" + got;
      }
    }
    if (r.trial != static_cast<int>(out.size()) + 1) {
      return at + "trial " + std::to_string(r.trial) + " where trial " + std::to_string(out.size() + 1) +
             " was expected";
    }
    if (r.steps < 1 || r.reward_pos < 0 || r.reward_neg < 0 || r.reward_zero < 0) {
      return at + "steps and reward counts must be non-negative (steps >= 1)";
    }
    out.push_back(r);
  }
  if (line_no == 0)
    return path + ":1: empty file (expected the header " + std::string(kTrialsCsvHeader) + ")";
  return "";
}

std::string summary_json(const Config& config, const std::vector<TrialRecord>& trials) {
  const std::size_t n = trials.size();
  const std::size_t last10 = n > 10 ? n - 10 : 0;
  double best = 0.0;
  int best_trial = 0;
  for (const TrialRecord& r : trials) {
    if (r.score > best) {
      best = r.score;
      best_trial = r.trial;
    }
  }
  Json j;
  j["version"] = kVersion;
  j["seed"] = config.run.seed;
  j["controller"] = config.run.controller;
  j["signal"] = config.learning.signal;
  j["trials"] = n;
  // Without a leg body the score is 0 every trial: null says there is none rather than a score of 0.
  const bool scored = sim::has_leg_body(config.world);
  j["mean_score"] = scored ? Json(round6(mean_score(trials, 0))) : Json(nullptr);
  j["mean_score_last10"] = scored ? Json(round6(mean_score(trials, last10))) : Json(nullptr);
  j["final_score"] = scored ? Json(round6(n ? trials.back().score : 0.0)) : Json(nullptr);
  j["best_score"] = scored ? Json(round6(best)) : Json(nullptr);
  j["best_trial"] = scored ? Json(best_trial) : Json(nullptr);
  // `replace`: a config string that is not UTF-8 is written with U+FFFD rather than throwing.
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

std::string parse_summary_json(std::string_view text, const std::string& path,
                               std::vector<std::pair<std::string, std::string>>& out) {
  out.clear();
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::parse_error& e) {
    // e.byte counts the bytes read up to and including the last one (the end of an unexpected token, or one
    // past the text at its end): the position nlohmann's own message names. That message repeats it ("parse
    // error at line L, column C: ..."); only what follows is kept, after our path:line:column.
    const std::string_view what = e.what();
    const std::size_t colon = what.find(": ", what.find("parse error"));
    return where(path, text, e.byte > 0 ? e.byte - 1 : 0) +
           std::string(colon == std::string_view::npos ? what : what.substr(colon + 2));
  }
  if (!j.is_object()) {
    const std::size_t first = text.find_first_not_of(" \t\r\n");
    return where(path, text, first == std::string_view::npos ? 0 : first) + "expected a JSON object";
  }
  for (const auto& [key, value] : j.items()) {
    out.emplace_back(key, value.dump(-1, ' ', false, Json::error_handler_t::replace));
  }
  return "";
}

std::string find_run_folders(const std::vector<std::string>& args, std::vector<std::string>& dirs) {
  dirs.clear();
  std::error_code ec;
  for (const std::string& a : args) {
    const fs::path p(a);
    if (!fs::is_directory(p, ec)) return a + ": no such folder";
    if (is_run_folder(p)) {
      dirs.push_back(a);
      continue;
    }
    std::size_t found = 0;
    for (const auto& [k, d] : seed_folders(p)) {
      if (is_run_folder(d)) {
        dirs.push_back(d.string());
        ++found;
      }
    }
    if (found == 0) return a + ": not a run folder (no trials.csv, and no seed-K/ run folders in it)";
  }
  if (dirs.empty()) return "no run folders given";
  return "";
}

std::string read_run_folder(const std::string& dir, RunFolder& out) {
  out = RunFolder{};
  out.dir = dir;
  const fs::path d(dir);
  std::error_code ec;
  for (const char* f : {kConfigFile, kTrialsFile, kSummaryFile}) {
    if (!fs::is_regular_file(d / f, ec)) {
      return (d / f).string() +
             ": missing: not a finished run folder (`autotelic run` writes config.toml, "
             "trials.csv and, when the run is done, summary.json)";
    }
  }
  const std::string config_path = (d / kConfigFile).string();
  if (std::string e = read_file(config_path, out.config_toml); !e.empty()) return e;
  const experiment::ConfigResult loaded = experiment::load_config(config_path, {});
  if (!loaded.ok()) return loaded.errors.front();
  out.config = loaded.config;

  const std::string trials_path = (d / kTrialsFile).string();
  std::string text;
  if (std::string e = read_file(trials_path, text); !e.empty()) return e;
  experiment::TrialColumnSet columns;
  if (std::string e = parse_trials_csv(text, trials_path, out.trials, columns); !e.empty()) return e;
  out.bodies = std::move(columns.bodies);
  out.mix_parts = std::move(columns.mix_parts);
  if (fs::is_regular_file(d / kAgentFile, ec)) {
    const std::string agent_path = (d / kAgentFile).string();
    AgentInfo agent;
    if (std::string e = read_file(agent_path, text); !e.empty()) return e;
    if (std::string e = parse_agent_json(text, agent_path, agent); !e.empty()) return e;
    out.agent = std::move(agent);
  }
  if (static_cast<int>(out.trials.size()) != out.config.run.trials) {
    return trials_path + ":" + std::to_string(out.trials.size() + 1) + ": " +
           std::to_string(out.trials.size()) +
           " trials, but config.toml says run.trials = " + std::to_string(out.config.run.trials) +
           " (is the file truncated?)";
  }
  const std::string summary_path = (d / kSummaryFile).string();
  if (std::string e = read_file(summary_path, text); !e.empty()) return e;
  if (std::string e = parse_summary_json(text, summary_path, out.summary); !e.empty()) return e;

  // A config.toml written before recordings existed has no record.trials and references no recording.
  const auto record_line = loaded.file_lines.find("record.trials");
  std::vector<int> recorded;
  if (record_line != loaded.file_lines.end()) {
    experiment::parse_recorded_trials(out.config.record.trials.text, out.config.run.trials, recorded);
  }
  if (recorded.empty()) return "";
  const std::string rec_path = (d / kRecordingFile).string();
  const std::string referenced = config_path + ":" + std::to_string(record_line->second) +
                                 ": record.trials names trials " + trial_list(recorded);
  if (!fs::is_regular_file(rec_path, ec)) return rec_path + ": missing (" + referenced + ")";
  experiment::Recording rec;
  if (std::string e = read_recording_file(rec_path, rec); !e.empty()) return e;
  std::vector<int> in_file;
  for (const experiment::TrialRecording& tr : rec.trials) {
    in_file.push_back(tr.trial);
    const bool has_row = tr.trial >= 1 && tr.trial <= static_cast<int>(out.trials.size());
    if (!has_row || tr.steps != out.trials[tr.trial - 1].steps) {
      // trials.csv's line of trial K is K + 1 (the header is line 1).
      return rec_path + ": trial " + std::to_string(tr.trial) + " has " + std::to_string(tr.steps) +
             " recorded steps, but trials.csv:" + std::to_string(tr.trial + 1) + " gives it " +
             (has_row ? std::to_string(out.trials[tr.trial - 1].steps) : std::string("no row"));
    }
  }
  if (in_file != recorded)
    return rec_path + ": holds trials " + trial_list(in_file) + " (" + referenced + ")";
  out.recording = std::move(rec);
  return "";
}

namespace {

// The keys of table `t` under `prefix` ("" or "a.b."); [[body]] tables by their name.
void named_keys(const toml::table& t, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix + std::string(k.str());
    if (const toml::table* sub = v.as_table()) {
      named_keys(*sub, key + ".", out);
      continue;
    }
    const toml::array* list = v.as_array();
    if (list == nullptr || list->empty() || !list->is_array_of_tables()) {
      out.push_back(key);
      continue;
    }
    for (const toml::node& item : *list) {
      const toml::table& body = *item.as_table();
      const std::string name = body["name"].value_or(std::string());
      std::vector<std::string> fields;
      named_keys(body, key + "." + name + ".", fields);
      for (std::string& f : fields) {
        if (f != key + "." + name + ".name") out.push_back(std::move(f));
      }
    }
  }
}

}  // namespace

std::string config_toml_keys(std::string_view text, const std::string& path, std::vector<std::string>& out) {
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    return path + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description());
  }
  out.clear();
  named_keys(root, "", out);
  return "";
}

std::string resumed_log_line(int trials_done, const std::string& version, const std::string& started_by) {
  return "after trial " + std::to_string(trials_done) + ": resumed by autotelic " + version +
         ", the folder was started by autotelic " + started_by +
         "; its files may differ from an unbroken run's";
}

std::string check_out_dir(const std::string& dir, bool force) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return "";
  if (!fs::is_directory(dir, ec)) return dir + ": exists and is not a folder";
  if (fs::is_empty(dir, ec) || force) return "";
  return dir + ": folder exists and is not empty (use --force to replace it)";
}

}  // namespace autotelic::io
