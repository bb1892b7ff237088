#pragma once
// A sweep task run by an agent program of its own (a PyTorch PPO, say) instead of a C++ learner. The sweep
// starts the agent once per task as
//
//   AGENT --config CONFIG --seed K --run-dir RUN_DIR [--NAME VALUE ...]
//
// where CONFIG is the task's resolved config (the world the agent's envs are made from), K the task's seed,
// RUN_DIR the task's run folder (which the agent writes, autotelic.RunRecorder for one, ending with
// summary.json) and each `agent.NAME` key of the sweep's [set] and [grid] one more argument. A ".py" agent runs
// under $AUTOTELIC_PYTHON (python3 on PATH when unset), any other file is run itself. The agent's stdout and
// stderr go to a log file; it runs in a process group of its own, which a stopped sweep ends.

#include <atomic>
#include <string>
#include <vector>

#include "autotelic/io/session.hpp"

namespace autotelic::io {

/// The prefix of the sweep keys that are an agent's arguments, not config keys.
inline constexpr const char* kAgentKeyPrefix = "agent.";
/// The variable naming the interpreter of a ".py" agent.
inline constexpr const char* kAgentPythonVariable = "AUTOTELIC_PYTHON";
/// How long a stopped agent has between SIGTERM and SIGKILL.
inline constexpr int kAgentGraceS = 5;

/// The arguments for the overrides `agent.NAME=TOML` (TOML text, as a sweep keeps them): `--NAME VALUE` for
/// a string (unquoted) or a number, `--NAME` for true and `--no-NAME` for false. Appends to `out`; returns
/// "" or an error naming the key (a list or a table is no argument).
std::string agent_arguments(const std::vector<std::string>& overrides, std::vector<std::string>& out);

/// The program and arguments that start `agent` with `args`: a ".py" file under the interpreter
/// $AUTOTELIC_PYTHON names (python3 on PATH when unset), any other file itself.
std::vector<std::string> agent_argv(const std::string& agent, const std::vector<std::string>& args);

/// Runs `argv` (argv[0] looked up on PATH) with stdout and stderr into `log_path` (truncated), in a process
/// group of its own, until it ends or `*stop` holds a signal number N: then the group gets SIGTERM, and
/// SIGKILL kAgentGraceS seconds later. Returns 0 when it exited 0; 128 + N when stopped; else the exit code
/// (1 for a program killed by a signal or that could not start) with a message that names the agent and
/// ends with the log's last lines.
SessionResult run_agent(const std::vector<std::string>& argv, const std::string& log_path,
                        const std::atomic<int>* stop);

/// The last `lines` lines of the file at `path` that are not blank, joined by " | ", at most 400 characters
/// (the end of it); "" when the file is empty or missing.
std::string log_tail(const std::string& path, int lines);

}  // namespace autotelic::io
