#include "autotelic/io/agent_task.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <toml++/toml.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace autotelic::io {
namespace {

constexpr auto kPoll = std::chrono::milliseconds(20);

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// `name` as execvp would find it: itself when it holds a '/', else the first executable on PATH; "" when none.
std::string find_program(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path != nullptr ? path : "/usr/local/bin:/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

// Waits for `pid` until it ends or `deadline` passes; true when it ended (its status in `status`).
bool wait_until(pid_t pid, std::chrono::steady_clock::time_point deadline, int& status) {
  while (true) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid || (r < 0 && errno != EINTR)) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(kPoll);
  }
}

}  // namespace

std::string agent_arguments(const std::vector<std::string>& overrides, std::vector<std::string>& out) {
  const std::string prefix = kAgentKeyPrefix;
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    const std::string key = o.substr(0, eq), text = o.substr(eq + 1);
    if (key.rfind(prefix, 0) != 0) continue;
    const std::string name = key.substr(prefix.size());
    toml::table t;
    try {
      t = toml::parse("v = " + text);
    } catch (const toml::parse_error&) {
      return key + ": " + text + " is not a TOML value";
    }
    const toml::node& v = *t.get("v");
    if (const auto* b = v.as_boolean()) {
      out.push_back((b->get() ? "--" : "--no-") + name);
    } else if (const auto* s = v.as_string()) {
      out.push_back("--" + name);
      out.push_back(s->get());
    } else if (v.is_integer() || v.is_floating_point()) {
      out.push_back("--" + name);
      out.push_back(text);
    } else {
      return key + ": " + text + ": an agent's argument is a string, a number or a boolean";
    }
  }
  return "";
}

std::vector<std::string> agent_argv(const std::string& agent, const std::vector<std::string>& args) {
  std::vector<std::string> argv;
  if (ends_with(agent, ".py")) {
    const char* python = std::getenv(kAgentPythonVariable);
    argv.emplace_back(python != nullptr && *python != '\0' ? python : "python3");
  }
  argv.push_back(agent);
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

SessionResult run_agent(const std::vector<std::string>& argv, const std::string& log_path,
                        const std::atomic<int>* stop) {
  const std::string agent = argv.size() > 1 && ends_with(argv[1], ".py") ? argv[1] : argv[0];
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // Resolved before fork(): the child of a threaded process may only make async-signal-safe calls.
  const std::string program = find_program(argv[0]);
  if (program.empty()) return {kExitIo, "agent " + agent + ": cannot start " + argv[0] + ": not found"};
  const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log < 0) return {kExitIo, log_path + ": " + std::strerror(errno)};
  const int null_in = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    // A process group of its own (a ^C meant for the sweep is not the agent's: the sweep stops it), killed
    // with the sweep's thread that waits for it (a sweep killed with SIGKILL leaves no agent writing on).
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    for (const int sig : {SIGINT, SIGTERM, SIGUSR1, SIGHUP, SIGPIPE}) ::sigaction(sig, &dfl, nullptr);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::dup2(log, STDOUT_FILENO);
    ::dup2(log, STDERR_FILENO);
    if (null_in >= 0) ::dup2(null_in, STDIN_FILENO);
    ::execve(program.c_str(), args.data(), environ);
    constexpr char kFailed[] = "autotelic: the agent could not be executed (execve failed)\n";
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, kFailed, sizeof kFailed - 1);
    ::_exit(127);
  }
  ::close(log);
  if (null_in >= 0) ::close(null_in);
  if (pid < 0) return {kExitIo, "agent " + agent + ": cannot start " + argv[0] + ": " + std::strerror(errno)};
  int status = 0;
  bool ended = false;
  while (!ended) {
    ended = wait_until(pid, std::chrono::steady_clock::now() + std::chrono::milliseconds(200), status);
    if (!ended && stop != nullptr && stop->load() != 0) {
      ::kill(-pid, SIGTERM);
      if (!wait_until(pid, std::chrono::steady_clock::now() + std::chrono::seconds(kAgentGraceS), status)) {
        ::kill(-pid, SIGKILL);
        wait_until(pid, std::chrono::steady_clock::time_point::max(), status);
      }
      return {128 + stop->load(), ""};
    }
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {};
  // Stopped with the sweep (Slurm's requeue signals every process of the job, the agent too): not a failure.
  if (stop != nullptr && stop->load() != 0) return {128 + stop->load(), ""};
  const std::string tail = log_tail(log_path, 5);
  const std::string how = WIFEXITED(status)     ? "exited " + std::to_string(WEXITSTATUS(status))
                          : WIFSIGNALED(status) ? "was killed by signal " + std::to_string(WTERMSIG(status))
                                                : "failed";
  const int code = WIFEXITED(status) && WEXITSTATUS(status) < 128 ? WEXITSTATUS(status) : kExitIo;
  return {code, "agent " + agent + " " + how + (tail.empty() ? " (its log is empty)" : ": " + tail)};
}

std::string log_tail(const std::string& path, int lines) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff from = size > 8192 ? size - 8192 : 0;
  in.seekg(from);
  std::ostringstream buf;
  buf << in.rdbuf();
  std::istringstream text(buf.str());
  std::vector<std::string> kept;
  std::string line;
  while (std::getline(text, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    kept.push_back(line);
  }
  std::string out;
  const std::size_t first = kept.size() > static_cast<std::size_t>(lines) ? kept.size() - lines : 0;
  for (std::size_t k = first; k < kept.size(); ++k) out += (out.empty() ? "" : " | ") + kept[k];
  constexpr std::size_t kMax = 400;
  return out.size() > kMax ? "..." + out.substr(out.size() - kMax) : out;
}

}  // namespace autotelic::io
