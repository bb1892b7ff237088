#include "autotelic/io/agent_run.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string_view>
#include <system_error>

#include "autotelic/core/version.hpp"
#include "autotelic/experiment/config.hpp"
#include "autotelic/io/atomic_file.hpp"

namespace autotelic::io {
namespace fs = std::filesystem;
using experiment::Config;
using experiment::TrialRecord;
namespace {

std::string path_in(const fs::path& dir, const char* file) { return (dir / file).string(); }

// The config an agent run's config.toml holds: the env's, recording no trials (an agent run has no
// recording.bin).
Config written_config(const Config& config) {
  Config c = config;
  c.record.trials = experiment::TrialSpec{""};
  return c;
}

// The config as two agent runs of one world compare it: run.trials is the rows, which grow.
std::string compared_toml(Config c) {
  c.run.trials = 1;
  return experiment::to_toml(written_config(c));
}

std::string fixed6(double v) {
  if (std::isnan(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return buf;
}

std::string write_all(int fd, std::string_view bytes, const std::string& path) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return path + ": cannot write: " + std::strerror(errno);
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return "";
}

// The folder made whole in a temporary sibling, then renamed into place: `dir` holds all of it or nothing.
std::string make_folder(const fs::path& dir, const Config& config, const AgentInfo& info,
                        const std::string& header) {
  std::error_code ec;
  const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
  fs::create_directories(parent, ec);  // as `autotelic run --out` makes a folder's parents
  if (ec) return "cannot create " + dir.string() + ": " + ec.message();
  const fs::path tmp = parent / (".starting-" + dir.filename().string() + "-" + std::to_string(::getpid()));
  return write_folder(dir.string(), tmp.string(),
                      {{kVersionFile, std::string(kVersion) + "\n"},
                       {kConfigFile, experiment::to_toml(written_config(config))},
                       {kAgentFile, agent_json(info)},
                       {kTrialsFile, header + "\n"}},
                      false);
}

}  // namespace

std::string check_agent_column(const std::string& name, const experiment::TrialColumnSet& columns) {
  const auto bad = [&](const std::string& why) { return "agent column \"" + name + "\": " + why; };
  if (name.empty()) return "agent column \"\": a column needs a name";
  const auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  if (std::isdigit(static_cast<unsigned char>(name[0])) || !std::all_of(name.begin(), name.end(), word))
    return bad("expected letters, digits and _ (not starting with a digit)");
  for (const char* c : kAgentRunColumns) {
    if (name == c) return bad("every agent run has it already");
  }
  for (const std::string_view prefix : {"in_view_", "centred_", "attention_", "tss_", "interest_"}) {
    if (name.starts_with(prefix))
      return bad("the prefix " + std::string(prefix) +
                 " names a column of the world's (trials.csv's parser reads it so)");
  }
  std::string header = ",";  // appended, not "," + ...: g++ 12 warns falsely of the latter (-Wrestrict)
  header += trials_csv_header(columns);
  header += ',';
  std::string field = ",";
  field += name;
  field += ',';
  if (header.find(field) != std::string::npos) return bad("a column of the world's");
  return "";
}

std::string agent_trials_header(const experiment::TrialColumnSet& columns,
                                const std::vector<std::string>& agent_columns) {
  std::string h = trials_csv_header(columns);
  for (const char* c : kAgentRunColumns) h += std::string(",") + c;
  for (const std::string& c : agent_columns) h += "," + c;
  return h;
}

AgentRunWriter::~AgentRunWriter() {
  if (fd_ >= 0) ::close(fd_);
}

std::string AgentRunWriter::open(const std::string& dir_text, const Config& config, const AgentInfo& info) {
  if (fd_ >= 0) return dir_ + ": already open";
  const experiment::TrialColumnSet columns = agent_column_set(config);
  if (info.num_envs < 1) return "num_envs: expected 1 or more, got " + std::to_string(info.num_envs);
  for (std::size_t k = 0; k < info.columns.size(); ++k) {
    if (std::string e = check_agent_column(info.columns[k], columns); !e.empty()) return e;
    if (std::find(info.columns.begin(), info.columns.begin() + k, info.columns[k]) !=
        info.columns.begin() + k)
      return "agent column \"" + info.columns[k] + "\": named twice";
  }
  if (dir_text.empty()) return "run_dir: expected a folder's path, got \"\"";
  const fs::path dir(dir_text);
  const std::string header = agent_trials_header(columns, info.columns);
  std::error_code ec;
  std::vector<TrialRecord> trials;
  long long last_step = 0;
  if (fs::exists(dir, ec) && !(fs::is_directory(dir, ec) && fs::is_empty(dir, ec))) {
    if (!fs::is_directory(dir, ec)) return dir_text + ": exists and is not a folder";
    if (fs::exists(dir / kSummaryFile, ec))
      return dir_text + ": a finished run folder (it has summary.json); record into another folder";
    if (!fs::is_regular_file(dir / kAgentFile, ec) || !fs::is_regular_file(dir / kConfigFile, ec) ||
        !fs::is_regular_file(dir / kTrialsFile, ec))
      return dir_text +
             ": folder exists and is not an unfinished agent run (no agent.json, config.toml or "
             "trials.csv); record into an empty or new folder";
    std::string text;
    const std::string agent_path = path_in(dir, kAgentFile);
    AgentInfo was;
    if (std::string e = read_file(agent_path, text); !e.empty()) return e;
    if (std::string e = parse_agent_json(text, agent_path, was); !e.empty()) return e;
    if (!(was == info))
      return agent_path + ": another agent, reward or columns (agent \"" + was.name + "\", reward \"" +
             was.reward + "\"); record into another folder";
    const experiment::ConfigResult loaded = experiment::load_config(path_in(dir, kConfigFile), {});
    if (!loaded.ok()) return loaded.errors.front();
    if (compared_toml(loaded.config) != compared_toml(config))
      return path_in(dir, kConfigFile) + ": another config than the env's; record into another folder";
    const std::string trials_path = path_in(dir, kTrialsFile);
    if (std::string e = read_file(trials_path, text); !e.empty()) return e;
    // A kill inside a row's write leaves part of it: the rows end at the last line break.
    const std::size_t whole = text.rfind('\n');
    const std::size_t keep = whole == std::string::npos ? 0 : whole + 1;
    const std::string_view first_line = std::string_view(text).substr(0, text.find('\n'));
    if (first_line != header)
      return trials_path + ":1: expected the header " + header + " (the env's world and the agent's columns)";
    text.resize(keep);
    experiment::TrialColumnSet read_columns;
    if (std::string e = parse_trials_csv(text, trials_path, trials, read_columns); !e.empty()) return e;
    if (!trials.empty()) {
      // The line's global_step: after the world's columns and env.
      const std::size_t end = text.size() - 1, start = text.rfind('\n', end - 1) + 1;
      std::string_view last(text.data() + start, end - start);
      const std::size_t world = static_cast<std::size_t>(std::count(header.begin(), header.end(), ',') + 1 -
                                                         info.columns.size() - 2);
      for (std::size_t k = 0; k < world + 1; ++k) last.remove_prefix(last.find(',') + 1);
      last_step = std::strtoll(std::string(last.substr(0, last.find(','))).c_str(), nullptr, 10);
    }
    fs::resize_file(dir / kTrialsFile, keep, ec);
    if (ec) return trials_path + ": cannot drop its cut last row: " + ec.message();
  } else {
    if (std::string e = make_folder(dir, config, info, header); !e.empty()) return e;
  }
  const std::string trials_path = path_in(dir, kTrialsFile);
  fd_ = ::open(trials_path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) return trials_path + ": cannot open: " + std::strerror(errno);
  dir_ = dir_text;
  config_ = config;
  info_ = info;
  columns_ = columns;
  trials_ = std::move(trials);
  last_global_step_ = last_step;
  return "";
}

std::string AgentRunWriter::append(const TrialRecord& row, int env, long long global_step,
                                   std::span<const double> agent_values) {
  const std::string trials_path = path_in(dir_, kTrialsFile);
  if (fd_ < 0) return trials_path + ": not open";
  if (agent_values.size() != info_.columns.size())
    return trials_path + ": " + std::to_string(agent_values.size()) + " agent values for " +
           std::to_string(info_.columns.size()) + " agent columns";
  trials_.push_back(row);
  TrialRecord& r = trials_.back();
  r.trial = static_cast<int>(trials_.size());
  line_.clear();
  append_trials_csv_rows(trials_, trials_.size() - 1, line_, columns_);
  line_.pop_back();  // the row's line break, after the agent's fields
  // Field by field (operator+ on a temporary makes g++ 12 warn falsely, -Wrestrict).
  for (const std::string& f : {std::to_string(env), std::to_string(global_step)}) {
    line_ += ',';
    line_ += f;
  }
  for (const double v : agent_values) {
    line_ += ',';
    line_ += fixed6(v);
  }
  line_ += '\n';
  if (std::string e = write_all(fd_, line_, trials_path); !e.empty()) {
    // Part of the row may be in the file: no row may follow it. Opened again, the folder drops it.
    trials_.pop_back();
    ::close(fd_);
    fd_ = -1;
    return e;
  }
  // summary.json reads the score as written, so that a folder appended after a kill (whose earlier rows are
  // read back from trials.csv) has the summary of one that never stopped.
  r.score = std::strtod(fixed6(r.score).c_str(), nullptr);
  last_global_step_ = global_step;
  return "";
}

std::string AgentRunWriter::close() {
  if (fd_ < 0) return dir_ + ": not open";
  if (trials_.empty()) return dir_ + ": no finished episode yet; a run folder needs one trial or more";
  const fs::path dir(dir_);
  if (::fsync(fd_) != 0) return path_in(dir, kTrialsFile) + ": cannot sync: " + std::strerror(errno);
  ::close(fd_);
  fd_ = -1;
  Config written = written_config(config_);
  written.run.trials = rows();
  if (std::string e = write_atomic(path_in(dir, kConfigFile), experiment::to_toml(written)); !e.empty())
    return e;
  // summary.json names the agent where a C++ run names its controller, and its reward where its signal.
  Config named = written;
  named.run.controller = info_.name;
  named.learning.signal = info_.reward;
  return write_atomic(path_in(dir, kSummaryFile), summary_json(named, trials_));
}

}  // namespace autotelic::io
