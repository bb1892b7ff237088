#include "autotelic/io/sweep.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <toml++/toml.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

#include "autotelic/core/version.hpp"
#include "autotelic/experiment/toml_node.hpp"
#include "autotelic/experiment/toml_value.hpp"
#include "autotelic/io/agent_task.hpp"
#include "autotelic/io/atomic_file.hpp"
#include "autotelic/io/run_folder.hpp"

namespace autotelic::io {
namespace fs = std::filesystem;
namespace {

// The keys of a table, flattened to "a.b.c" (a dotted or nested key and a quoted one are the same), each
// with its node, in file order.
void flatten(const toml::table& t, const std::string& prefix,
             std::vector<std::pair<std::string, const toml::node*>>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = v.as_table()) {
      flatten(*sub, key, out);
    } else {
      out.emplace_back(key, &v);
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    const auto& sa = a.second->source().begin;
    const auto& sb = b.second->source().begin;
    return std::tie(sa.line, sa.column) < std::tie(sb.line, sb.column);
  });
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string out;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (k > 0) out += sep;
    out += v[k];
  }
  return out;
}

std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::string claim_path(const std::string& claims_dir, int task, int generation) {
  return claims_dir + "/" + std::to_string(task) + "." + std::to_string(generation);
}

std::string claim_text(const std::string& state, const ClaimParams& params, const std::string& note) {
  std::ostringstream o;
  o << "host=" << host_name() << "\npid=" << getpid()
    << "\nlease_until=" << (std::time(nullptr) + params.lease_s) << "\nstate=" << state << "\n";
  if (!note.empty()) o << "note=" << note << "\n";
  return o.str();
}

bool is_agent_key(const std::string& override_or_key) {
  return override_or_key.rfind(kAgentKeyPrefix, 0) == 0;
}

ClaimInfo parse_claim(const std::string& text, int generation) {
  ClaimInfo c;
  c.generation = generation;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string k = line.substr(0, eq), v = line.substr(eq + 1);
    if (k == "host") c.host = v;
    if (k == "pid") c.pid = std::atoll(v.c_str());
    if (k == "lease_until") c.lease_until = static_cast<std::time_t>(std::atoll(v.c_str()));
    if (k == "state") c.state = v;
    if (k == "note") c.note = v;
  }
  return c;
}

}  // namespace

std::vector<std::string> read_sweep_file(const std::string& path, SweepSpec& out) {
  std::string text;
  if (std::string e = read_file(path, text); !e.empty()) return {e};
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    return {path + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description())};
  }
  std::vector<std::string> errors;
  const auto at = [&](const toml::node& n, const std::string& key) {
    return path + ":" + std::to_string(n.source().begin.line) + ": " + key;
  };
  out = SweepSpec{};
  std::string base_path;
  for (const auto& [k, v] : root) {
    const std::string key(k.str());
    if (key == "base") {
      if (!v.is_string())
        errors.push_back(at(v, key) + ": expected a string (a config file)");
      else
        base_path = v.as_string()->get();
    } else if (key == "agent") {
      if (!v.is_string() || v.as_string()->get().empty()) {
        errors.push_back(at(v, key) + ": expected a string (the agent program)");
      } else {
        const fs::path agent(v.as_string()->get());
        out.agent = fs::absolute(agent.is_absolute() ? agent : fs::path(path).parent_path() / agent)
                        .lexically_normal()
                        .string();
      }
    } else if (key == "seeds") {
      if (v.is_string())
        out.seeds = v.as_string()->get();
      else if (v.is_integer())
        out.seeds = std::to_string(v.as_integer()->get());
      else
        errors.push_back(at(v, key) + ": expected \"A-B\" or one seed");
    } else if (key == "trials") {
      if (!v.is_integer() || v.as_integer()->get() < 1 || v.as_integer()->get() > 1000000000) {
        errors.push_back(at(v, key) + ": expected an integer from 1");
      } else {
        out.trials = static_cast<int>(v.as_integer()->get());
      }
    } else if (key == "grid" || key == "set") {
      if (!v.is_table()) {
        errors.push_back(at(v, key) + ": expected a table");
        continue;
      }
      std::vector<std::pair<std::string, const toml::node*>> keys;
      flatten(*v.as_table(), "", keys);
      for (const auto& [name, node] : keys) {
        if (key == "set") {
          out.sets.push_back(name + "=" + experiment::toml_text(*node));
          continue;
        }
        const toml::array* list = node->as_array();
        if (list == nullptr) {
          errors.push_back(at(*node, "grid." + name) + ": expected a list of values");
          continue;
        }
        if (list->empty())
          errors.push_back(at(*node, "grid." + name) + ": empty list (a grid key needs a value)");
        SweepAxis axis{name, {}};
        for (const toml::node& value : *list) {
          const std::string t = experiment::toml_text(value);
          if (std::find(axis.values.begin(), axis.values.end(), t) != axis.values.end()) {
            errors.push_back(at(value, "grid." + name) + ": " + t + " is listed twice");
          }
          axis.values.push_back(t);
        }
        out.grid.push_back(std::move(axis));
      }
    } else if (key != "format" && key != "version") {
      errors.push_back(at(v, key) +
                       ": unknown key (a sweep file has base, seeds, trials, agent, [grid], [set])");
    }
  }
  if (base_path.empty()) errors.push_back(path + ": base: missing (the config file the sweep starts from)");
  if (out.seeds.empty()) errors.push_back(path + ": seeds: missing (\"A-B\")");
  if (!errors.empty()) return errors;
  const fs::path base =
      fs::path(base_path).is_absolute() ? fs::path(base_path) : fs::path(path).parent_path() / base_path;
  const experiment::ConfigResult loaded = experiment::load_config(base.string(), {});
  if (!loaded.ok()) {
    for (const auto& e : loaded.errors) errors.push_back(path + ": base: " + e);
    return errors;
  }
  out.base_toml = experiment::to_toml(loaded.config);
  if (out.trials == 0) out.trials = loaded.config.run.trials;
  return errors;
}

std::vector<std::string> override_sweep(SweepSpec& spec, const SweepOverrides& o) {
  std::vector<std::string> errors;
  if (!o.seeds.empty()) {
    std::vector<std::uint64_t> seeds;
    if (parse_seed_range(o.seeds, seeds)) {
      spec.seeds = o.seeds;
    } else {
      errors.push_back("--seeds " + o.seeds + ": expected A-B with A <= B (or one seed A)");
    }
  }
  if (o.trials < 0 || o.trials > 1000000000) {
    errors.push_back("--trials " + std::to_string(o.trials) + ": expected an integer from 1");
  } else if (o.trials > 0) {
    spec.trials = o.trials;
  }
  for (const std::string& set : o.sets) {
    const auto eq = set.find('=');
    if (eq == std::string::npos || eq == 0) {
      errors.push_back("--set " + set + ": expected key=value");
      continue;
    }
    const std::string key = set.substr(0, eq), text = set.substr(eq + 1);
    if (key == "run.seed" || key == "run.trials") {
      errors.push_back("--set " + set + ": " + key + " is set by the sweep's `" +
                       (key == "run.seed" ? "seeds` (use --seeds)" : "trials` (use --trials)"));
      continue;
    }
    if (std::any_of(spec.grid.begin(), spec.grid.end(), [&](const SweepAxis& a) { return a.key == key; })) {
      errors.push_back("--set " + set + ": " + key +
                       " is a key of the sweep's [grid], which gives its values");
      continue;
    }
    // As `run --set` reads it, kept as TOML text for sweep.toml.
    const std::string entry = key + "=" + experiment::set_value_toml(text);
    const auto same = std::find_if(spec.sets.begin(), spec.sets.end(),
                                   [&](const std::string& s) { return s.substr(0, s.find('=')) == key; });
    if (same != spec.sets.end()) {
      *same = entry;
    } else {
      spec.sets.push_back(entry);
    }
  }
  return errors;
}

std::vector<std::string> plan_sweep(const SweepSpec& spec, const std::string& source, SweepPlan& out) {
  std::vector<std::string> errors;
  out = SweepPlan{spec, {}, {}, kVersion};
  std::vector<std::uint64_t> seeds;
  if (!parse_seed_range(spec.seeds, seeds)) {
    errors.push_back(source + ": seeds: \"" + spec.seeds +
                     "\": expected \"A-B\" with A <= B (or one seed A)");
  }
  if (spec.trials < 1) errors.push_back(source + ": trials: expected an integer from 1");
  std::set<std::string> seen;
  const auto key_of = [](const std::string& o) { return o.substr(0, o.find('=')); };
  for (const auto& s : spec.sets) {
    if (!seen.insert(key_of(s)).second) errors.push_back(source + ": set." + key_of(s) + ": given twice");
  }
  for (const auto& a : spec.grid) {
    if (a.values.empty())
      errors.push_back(source + ": grid." + a.key + ": empty list (a grid key needs a value)");
    if (!seen.insert(a.key).second)
      errors.push_back(source + ": grid." + a.key + ": also in [set] or the grid");
  }
  for (const char* k : {"run.seed", "run.trials"}) {
    if (seen.count(k))
      errors.push_back(source + ": " + k + ": set by the sweep's `" +
                       (std::string(k) == "run.seed" ? "seeds" : "trials") + "`, not [grid] or [set]");
  }
  if (spec.agent.empty()) {
    for (const std::string& k : seen) {
      if (is_agent_key(k))
        errors.push_back(source + ": " + k + ": an agent's argument, but the sweep names no `agent`");
    }
  } else {
    std::error_code ec;
    if (!fs::is_regular_file(spec.agent, ec)) {
      errors.push_back(source + ": agent: " + spec.agent + ": no such file");
    } else if (spec.agent.size() < 3 || spec.agent.compare(spec.agent.size() - 3, 3, ".py") != 0) {
      if (::access(spec.agent.c_str(), X_OK) != 0)
        errors.push_back(source + ": agent: " + spec.agent + ": not executable (nor a .py file)");
    }
    std::vector<std::string> args;
    for (const auto& s : spec.sets) {
      if (std::string e = agent_arguments({s}, args); !e.empty()) errors.push_back(source + ": set." + e);
    }
    for (const auto& a : spec.grid) {
      for (const auto& v : a.values) {
        if (std::string e = agent_arguments({a.key + "=" + v}, args); !e.empty())
          errors.push_back(source + ": grid." + e);
      }
    }
  }
  if (!errors.empty()) return errors;
  std::size_t points = 1;
  for (const auto& a : spec.grid) {
    points *= a.values.size();
    if (points * seeds.size() > 1000000) return {source + ": grid x seeds: more than 1,000,000 tasks"};
  }
  const int width = std::max<int>(3, static_cast<int>(std::to_string(points - 1).size()));
  for (std::size_t p = 0; p < points; ++p) {
    SweepPoint point;
    std::string id = std::to_string(p);
    point.id = "p";
    point.id.append(width - id.size(), '0');
    point.id += id;
    std::size_t rest = p;
    std::vector<std::size_t> pick(spec.grid.size());
    for (std::size_t a = spec.grid.size(); a-- > 0;) {  // the last key varies fastest
      pick[a] = rest % spec.grid[a].values.size();
      rest /= spec.grid[a].values.size();
    }
    for (std::size_t a = 0; a < spec.grid.size(); ++a) {
      point.overrides.push_back(spec.grid[a].key + "=" + spec.grid[a].values[pick[a]]);
    }
    out.points.push_back(std::move(point));
  }
  for (std::size_t p = 0; p < out.points.size(); ++p) {
    for (const std::uint64_t seed : seeds) {
      out.tasks.push_back({static_cast<int>(out.tasks.size()), static_cast<int>(p), seed});
    }
    // Every point's config is validated as `autotelic run` would (the seed does not change what is valid).
    const experiment::ConfigResult c = task_config(out, out.tasks.back());
    for (const auto& e : c.errors) {
      errors.push_back(source + ": point " + out.points[p].id + " (" + join(out.points[p].overrides, ", ") +
                       "): " + e);
    }
    if (errors.size() > 20) break;
  }
  return errors;
}

experiment::ConfigResult task_config(const SweepPlan& plan, const SweepTask& task) {
  std::vector<std::string> overrides;
  for (const auto* list : {&plan.spec.sets, &plan.points[task.point].overrides}) {
    for (const std::string& o : *list) {
      if (!is_agent_key(o)) overrides.push_back(o);
    }
  }
  overrides.push_back("run.seed=" + std::to_string(task.seed));
  overrides.push_back("run.trials=" + std::to_string(plan.spec.trials));
  return experiment::load_config_text(plan.spec.base_toml, kSweepBaseFile, overrides);
}

std::vector<std::string> task_agent_arguments(const SweepPlan& plan, const SweepTask& task) {
  std::vector<std::string> overrides = plan.spec.sets, args;
  const auto& point = plan.points[task.point].overrides;
  overrides.insert(overrides.end(), point.begin(), point.end());
  agent_arguments(overrides, args);  // plan_sweep checked them
  return args;
}

std::string sweep_toml(const SweepSpec& spec) {
  using experiment::toml_string;  // strings as config.toml writes them
  std::ostringstream o;
  o << "# A sweep as `autotelic sweep plan` resolved it; tasks.tsv lists its tasks.\n"
    << "format = " << kSweepFormat << "\nversion = " << toml_string(kVersion)
    << "\nbase = " << toml_string(kSweepBaseFile) << "\nseeds = " << toml_string(spec.seeds)
    << "\ntrials = " << spec.trials << "\n";
  if (!spec.agent.empty()) o << "agent = " << toml_string(spec.agent) << "\n";
  o << "\n[grid]\n";
  for (const auto& a : spec.grid) o << toml_string(a.key) << " = [" << join(a.values, ", ") << "]\n";
  o << "\n[set]\n";
  for (const auto& s : spec.sets) {
    const auto eq = s.find('=');
    o << toml_string(s.substr(0, eq)) << " = " << s.substr(eq + 1) << "\n";
  }
  return o.str();
}

std::string tasks_tsv(const SweepPlan& plan) {
  std::string out = "task\tpoint\tseed\toverrides\n";
  for (const SweepTask& t : plan.tasks) {
    out += std::to_string(t.id) + "\t" + plan.points[t.point].id + "\t" + std::to_string(t.seed) + "\t" +
           join(plan.points[t.point].overrides, " ") + "\n";
  }
  return out;
}

std::string write_sweep_folder(const std::string& dir_text, const SweepPlan& plan, bool& already,
                               bool& bad_input) {
  already = false;
  bad_input = true;
  fs::path dir = fs::path(dir_text).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();  // "runs/s/" is runs/s
  const std::string sweep = sweep_toml(plan.spec), tasks = tasks_tsv(plan);
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) return dir_text + ": exists and is not a folder";
    if (fs::exists(dir / kSweepFile, ec)) {
      std::string old_sweep, old_base, old_tasks;
      read_file((dir / kSweepFile).string(), old_sweep);
      read_file((dir / kSweepBaseFile).string(), old_base);
      read_file((dir / kTasksFile).string(), old_tasks);
      if (old_sweep == sweep && old_base == plan.spec.base_toml && old_tasks == tasks) {
        already = true;
        return "";
      }
      SweepPlan other;
      if (const std::string e = open_sweep(dir_text, other); !e.empty()) return e;
      if (other.planned_by != kVersion) {
        return dir_text + ": version: planned by autotelic " + other.planned_by + ", this is " + kVersion +
               "; plan into a new folder";
      }
      return dir_text + ": holds another sweep (its sweep.toml differs); plan into a new folder";
    }
    if (!fs::is_empty(dir, ec)) return dir_text + ": exists, is not empty and holds no sweep";
  }
  bad_input = false;
  // Built beside the target and renamed into place: no half-planned folder, ever.
  const fs::path tmp = dir.string() + ".plan-" + std::to_string(getpid()) + ".tmp";
  fs::remove_all(tmp, ec);
  fs::create_directories(tmp, ec);
  if (ec) return "cannot create " + tmp.string() + ": " + ec.message();
  std::string e = write_atomic((tmp / kSweepBaseFile).string(), plan.spec.base_toml);
  if (e.empty()) e = write_atomic((tmp / kTasksFile).string(), tasks);
  if (e.empty()) e = write_atomic((tmp / kSweepFile).string(), sweep);
  if (e.empty() && fs::exists(dir, ec)) fs::remove(dir, ec);  // empty, as checked
  if (e.empty()) {
    fs::rename(tmp, dir, ec);
    if (ec) e = "cannot rename " + tmp.string() + " to " + dir_text + ": " + ec.message();
  }
  if (e.empty()) e = sync_folder(dir.parent_path().empty() ? "." : dir.parent_path().string());
  if (!e.empty()) fs::remove_all(tmp, ec);
  return e;
}

std::string open_sweep(const std::string& dir_text, SweepPlan& out) {
  const fs::path dir(dir_text);
  const std::string path = (dir / kSweepFile).string();
  std::error_code ec;
  if (!fs::exists(path, ec))
    return dir_text + ": not a sweep folder (no sweep.toml; see `autotelic sweep plan`)";
  std::string text;
  if (std::string e = read_file(path, text); !e.empty()) return e;
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    return path + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description());
  }
  const auto format = root["format"].value<std::int64_t>();
  if (!format || *format != kSweepFormat) {
    return path + ": format: " + (format ? std::to_string(*format) : std::string("missing")) +
           ", this build reads sweep folders of format " + std::to_string(kSweepFormat);
  }
  const auto version = root["version"].value<std::string>();
  if (!version || version->empty()) return path + ": version: missing (the build that planned the sweep)";
  SweepSpec spec;
  if (auto errors = read_sweep_file(path, spec); !errors.empty()) return errors.front();
  if (auto errors = plan_sweep(spec, path, out); !errors.empty()) return errors.front();
  std::string tasks;
  if (std::string e = read_file((dir / kTasksFile).string(), tasks); !e.empty()) return e;
  if (tasks != tasks_tsv(out)) return (dir / kTasksFile).string() + ": does not match sweep.toml's plan";
  out.planned_by = *version;
  return "";
}

std::string version_warning(const std::string& dir, const SweepPlan& plan) {
  if (plan.planned_by == kVersion) return "";
  return dir + ": planned by autotelic " + plan.planned_by + ", run by autotelic " + kVersion +
         "; its runs may differ byte for byte from the planner's (each resumed run's resumed.log says so)";
}

std::string sweep_resumed_log_line(const std::string& version, const std::string& planned_by) {
  return "sweep run by autotelic " + version + "; planned by autotelic " + planned_by;
}

std::string note_sweep_version(const std::string& dir, const SweepPlan& plan) {
  if (plan.planned_by == kVersion) return "";
  const std::string path = dir + "/" + kResumedLogFile;
  const std::string line = sweep_resumed_log_line(kVersion, plan.planned_by) + "\n";
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return path + ": " + std::strerror(errno);
  const ssize_t n = ::write(fd, line.data(), line.size());
  const int write_errno = errno;
  ::close(fd);
  if (n != static_cast<ssize_t>(line.size())) return path + ": " + std::strerror(n < 0 ? write_errno : EIO);
  return "";
}

std::string task_dir(const std::string& dir, const SweepPlan& plan, const SweepTask& task) {
  return dir + "/" + kPointsDir + "/" + plan.points[task.point].id + "/seed-" + std::to_string(task.seed);
}

bool task_done(const std::string& run_dir) {
  struct stat st {};
  return ::stat((run_dir + "/" + kSummaryFile).c_str(), &st) == 0;
}

ClaimInfo read_claim(const std::string& claims_dir, int task) {
  int g = 0;
  struct stat st {};
  while (::stat(claim_path(claims_dir, task, g).c_str(), &st) == 0) ++g;
  if (g == 0) return {};
  const std::string path = claim_path(claims_dir, task, g - 1);
  std::string text;
  read_file(path, text);
  ClaimInfo c = parse_claim(text, g - 1);
  if (c.state.empty()) {
    // Not a claim take_claim wrote (they appear whole): it holds for one lease from its creation.
    c.state = "running";
    c.lease_until = ::stat(path.c_str(), &st) == 0 ? st.st_mtime + ClaimParams{}.lease_s : 0;
  }
  return c;
}

bool claim_holds(const ClaimInfo& claim, std::time_t now) {
  if (claim.generation < 0) return false;
  if (claim.state == "failed" || claim.state == "done") return true;
  if (claim.state != "running" || now >= claim.lease_until) return false;
  if (claim.host == host_name() && claim.pid > 0 && ::kill(static_cast<pid_t>(claim.pid), 0) != 0 &&
      errno == ESRCH) {
    return false;
  }
  return true;
}

std::string take_claim(const std::string& claims_dir, int task, const ClaimParams& params) {
  const ClaimInfo newest = read_claim(claims_dir, task);
  if (claim_holds(newest, std::time(nullptr))) return "";
  const std::string path = claim_path(claims_dir, task, newest.generation + 1);
  // Written whole beside it, then linked into place: link() fails when the name exists (on NFS too), so of
  // several takers one wins, and nobody ever sees the claim half-written.
  const std::string tmp = path + "." + host_name() + "." + std::to_string(getpid()) + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return "";
  const std::string text = claim_text("running", params, "");
  const bool written =
      ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()) && ::fsync(fd) == 0;
  ::close(fd);
  const bool won = written && ::link(tmp.c_str(), path.c_str()) == 0;
  ::unlink(tmp.c_str());
  return won ? path : "";
}

std::string renew_claim(const std::string& path, const std::string& state, const ClaimParams& params,
                        const std::string& note) {
  std::string flat = note;
  std::replace(flat.begin(), flat.end(), '\n', ' ');
  return write_atomic(path, claim_text(state, params, flat), false);
}

namespace {

// Task `task` of an agent sweep, from the start: its folder (of a run begun before) removed, its config
// written to DIR/agent/task-T.toml, the agent run with its log in DIR/agent/task-T.log.
SessionResult run_agent_task(const std::string& dir, const SweepPlan& plan, const SweepTask& task,
                             const std::atomic<int>* stop) {
  const std::string run_dir = task_dir(dir, plan, task), agent_dir = dir + "/" + kAgentDir;
  const std::string stem = agent_dir + "/task-" + std::to_string(task.id);
  std::error_code ec;
  fs::remove_all(run_dir, ec);
  if (ec) return {kExitIo, "cannot remove the unfinished " + run_dir + ": " + ec.message()};
  fs::create_directories(fs::path(run_dir).parent_path(), ec);
  if (!ec) fs::create_directories(agent_dir, ec);
  if (ec) return {kExitIo, "cannot create " + agent_dir + ": " + ec.message()};
  const experiment::ConfigResult c = task_config(plan, task);
  if (!c.ok()) return {kExitBadInput, c.errors.front()};
  if (std::string e = write_atomic(stem + ".toml", experiment::to_toml(c.config)); !e.empty()) {
    return {kExitIo, e};
  }
  std::vector<std::string> args = {"--config",  stem + ".toml", "--seed", std::to_string(task.seed),
                                   "--run-dir", run_dir};
  const std::vector<std::string> own = task_agent_arguments(plan, task);
  args.insert(args.end(), own.begin(), own.end());
  SessionResult r = run_agent(agent_argv(plan.spec.agent, args), stem + ".log", stop);
  if (r.exit_code == 0 && !task_done(run_dir)) {
    r = {kExitIo, "agent " + plan.spec.agent + " exited 0 but left no " + run_dir + "/" + kSummaryFile};
  }
  return r;
}

}  // namespace

SweepRunResult run_sweep(const std::string& dir, const SweepPlan& plan, const SweepRunOptions& options) {
  const std::string claims_dir = dir + "/" + kClaimsDir;
  std::error_code ec;
  fs::create_directories(claims_dir, ec);
  if (ec) return {{kExitIo, "cannot create " + claims_dir + ": " + ec.message()}};
  std::vector<int> todo = options.only;
  if (todo.empty()) {
    for (const SweepTask& t : plan.tasks) todo.push_back(t.id);
  }
  SweepRunResult result;
  std::mutex mu;
  std::set<std::string> held;  // our claims, renewed by the heartbeat
  std::condition_variable wake;
  bool finished = false;
  std::thread heartbeat([&] {
    std::unique_lock lock(mu);
    while (!wake.wait_for(lock, std::chrono::seconds(options.claims.heartbeat_s), [&] { return finished; })) {
      for (const std::string& path : held) renew_claim(path, "running", options.claims);
    }
  });
  std::atomic<std::size_t> next{0};
  SessionOptions per_task = options.session;  // on_trial is called from the worker threads
  per_task.watch = nullptr;
  auto worker = [&] {
    for (std::size_t i = next++; i < todo.size(); i = next++) {
      if (options.session.stop && options.session.stop->load() != 0) break;
      const SweepTask& task = plan.tasks[todo[i]];
      const std::string run_dir = task_dir(dir, plan, task);
      if (task_done(run_dir)) {
        std::lock_guard lock(mu);
        ++result.skipped_done;
        continue;
      }
      const std::string claim = take_claim(claims_dir, task.id, options.claims);
      if (claim.empty()) {
        std::lock_guard lock(mu);
        ++result.held_elsewhere;
        continue;
      }
      if (task_done(run_dir)) {  // finished between our look and our claim
        renew_claim(claim, "done", options.claims);
        std::lock_guard lock(mu);
        ++result.skipped_done;
        continue;
      }
      {
        std::lock_guard lock(mu);
        held.insert(claim);
      }
      SessionResult r;
      if (!plan.spec.agent.empty()) {
        r = run_agent_task(dir, plan, task, options.session.stop);
      } else if (fs::exists(fs::path(run_dir) / kConfigFile, ec)) {
        r = resume(run_dir, 1, per_task);
      } else {
        const experiment::ConfigResult c = task_config(plan, task);
        r = c.ok() ? run_new(run_dir, c.config, per_task) : SessionResult{kExitBadInput, c.errors.front()};
      }
      std::lock_guard lock(mu);
      held.erase(claim);
      const bool stopped = r.exit_code >= 128;
      if (r.exit_code == 0) {
        renew_claim(claim, "done", options.claims);
        ++result.ran;
      } else {
        renew_claim(claim, stopped ? "released" : "failed", options.claims,
                    stopped ? "" : "exit " + std::to_string(r.exit_code) + ": " + r.message);
        SessionResult& worst = result.session;
        if (worst.exit_code == 0 || (worst.exit_code >= 128 && !stopped)) worst = r;
      }
      if (options.on_task) options.on_task(task, r);
    }
  };
  std::vector<std::thread> pool;
  const int n = std::max(1, std::min<int>(options.jobs, static_cast<int>(todo.size())));
  for (int k = 0; k < n; ++k) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  {
    std::lock_guard lock(mu);
    finished = true;
  }
  wake.notify_all();
  heartbeat.join();
  if (options.session.stop && options.session.stop->load() != 0 && result.session.exit_code == 0) {
    result.session = {128 + options.session.stop->load(), ""};
  }
  if (result.session.exit_code >= 128) {
    result.session.message = dir + ": stopped; the unfinished tasks " +
                             (plan.spec.agent.empty() ? "continue from their checkpoints"
                                                      : "start anew (an agent has no checkpoint)") +
                             " with `autotelic sweep run " + dir + "`";
  }
  return result;
}

SweepStatus sweep_status(const std::string& dir, const SweepPlan& plan) {
  SweepStatus s;
  const std::string claims_dir = dir + "/" + kClaimsDir;
  const std::time_t now = std::time(nullptr);
  for (const SweepTask& t : plan.tasks) {
    if (task_done(task_dir(dir, plan, t))) {
      ++s.done;
      continue;
    }
    const ClaimInfo c = read_claim(claims_dir, t.id);
    if (c.state == "failed") {
      ++s.failed;
      s.failures.push_back("task " + std::to_string(t.id) + " (" + plan.points[t.point].id + " seed " +
                           std::to_string(t.seed) + "): " + c.note);
    } else if (claim_holds(c, now)) {
      ++s.running;
    } else {
      ++s.pending;
    }
  }
  return s;
}

ArrayPacking pack_array(int tasks, int max_array_size, int requested) {
  ArrayPacking p;
  const int max_elements = std::max(1, max_array_size);
  p.tasks_per_element = std::max({1, requested, (tasks + max_elements - 1) / max_elements});
  p.elements = (tasks + p.tasks_per_element - 1) / p.tasks_per_element;
  return p;
}

std::vector<int> element_tasks(int element, int tasks_per_element, int tasks) {
  std::vector<int> out;
  const long long first = static_cast<long long>(element) * tasks_per_element;
  for (long long t = first; t < std::min<long long>(tasks, first + tasks_per_element); ++t) {
    out.push_back(static_cast<int>(t));
  }
  return out;
}

int parse_max_array_size(std::string_view text) {
  std::istringstream in{std::string(text)};
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("MaxArraySize", 0) != 0) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    const int v = std::atoi(line.c_str() + eq + 1);
    if (v > 0) return v;
  }
  return kDefaultMaxArraySize;
}

std::string sweep_sbatch(const std::string& dir, const std::string& bin, const SlurmParams& params,
                         const ArrayPacking& packing) {
  // Single-quoted for the shell; a quote inside becomes '\''.
  const auto sh = [](const std::string& s) {
    std::string out = "'";
    for (const char ch : s) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return out + "'";
  };
  std::ostringstream o;
  o << "#!/bin/bash\n"
    << "# Written by `autotelic sweep slurm`: the sweep in " << dir << " as a job array, "
    << packing.tasks_per_element << " task(s) per element.\n"
    << "#SBATCH --job-name=autotelic-sweep\n"
    << "#SBATCH --array=0-" << packing.elements - 1;
  if (params.max_parallel > 0) o << "%" << params.max_parallel;
  o << "\n#SBATCH --cpus-per-task=" << params.cpus_per_task << "\n";
  if (!params.partition.empty()) o << "#SBATCH --partition=" << params.partition << "\n";
  if (!params.time.empty()) o << "#SBATCH --time=" << params.time << "\n";
  o << "#SBATCH --signal=B:USR1@" << params.signal_before_s << "\n"
    << "#SBATCH --requeue\n"
    << "#SBATCH --open-mode=append\n"
    << "#SBATCH --output=" << dir << "/slurm/%A_%a.out\n"
    << "set -u\n"
    << "# Before the time limit Slurm signals this shell; the runs checkpoint at their next trial boundary,\n"
    << "# and the element goes back in the queue to continue from there.\n"
    << "warned=0\n"
    << "on_warning() { warned=1; kill -USR1 \"$child\" 2>/dev/null; }\n"
    << "trap on_warning USR1\n"
    << sh(bin) << " sweep run " << sh(dir) << " --array-task --tasks-per-element "
    << packing.tasks_per_element << " --jobs " << params.cpus_per_task << " &\n"
    << "child=$!\n"
    << "while :; do\n"
    << "  wait \"$child\"; rc=$?\n"
    << "  kill -0 \"$child\" 2>/dev/null || break  # wait returned for the signal, not for the end\n"
    << "done\n"
    << "if [ \"$warned\" = 1 ]; then\n"
    << "  scontrol requeue \"$SLURM_JOB_ID\"\n"
    << "  exit 0\n"
    << "fi\n"
    << "exit \"$rc\"\n";
  return o.str();
}

}  // namespace autotelic::io
