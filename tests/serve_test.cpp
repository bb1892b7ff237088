// The browser page's server end to end, through the autotelic binary (`run --serve`, `serve DIR`;
// view/serve.hpp): it refuses every way out of the folder it serves, answers 200 concurrent and bad
// requests while a run goes without changing the run's bytes, stops when the run ends and on SIGINT (the
// folder resumes to the same bytes), and refuses a port in use and a folder that is not a run's with exit
// code 2.

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "serve_support.hpp"

namespace fs = std::filesystem;
namespace ts = autotelic::testing_support;

namespace {

// Each trial of tiny_learner.toml is about 360 steps: paced at this rate a trial takes about 0.7 s, long
// enough for requests and a SIGINT to land while the run goes.
constexpr const char* kPace = "500";

fs::path work_dir() {
  static const fs::path d = ts::fresh_dir("serve");
  return d;
}

std::vector<std::string> run_args(const fs::path& out, int trials, std::vector<std::string> more = {}) {
  std::vector<std::string> a = {"run",   ts::data("tiny_learner.toml"), "--trials", std::to_string(trials),
                                "--set", "run.checkpoint_every=1",      "--out",    out.string()};
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

// A finished run of `trials` trials with no page: the bytes the others must have.
const fs::path& reference(int trials) {
  static std::map<int, fs::path> made;
  if (!made.count(trials)) {
    const fs::path out = work_dir() / ("reference-" + std::to_string(trials));
    std::string cmd;
    for (const std::string& a : run_args(out, trials)) cmd += " '" + a + "'";
    EXPECT_EQ(ts::sh(cmd).code, 0);
    made[trials] = out;
  }
  return made[trials];
}

// Every file of a finished folder but VERSION and config.toml, which the reference has alike.
void expect_same_bytes(const fs::path& got, const fs::path& want) {
  EXPECT_EQ(ts::folder_bytes(got), ts::folder_bytes(want)) << got << " differs from " << want;
}

// A finished seeds folder to serve, with a secret beside it and a symlink out of it.
const fs::path& seeds_folder() {
  static const fs::path dir = [] {
    const fs::path d = work_dir() / "served" / "seeds";
    EXPECT_EQ(
        ts::sh("run " + ts::data("tiny_learner.toml") + " --seeds 1-2 --trials 2 --out " + d.string()).code,
        0);
    std::ofstream(work_dir() / "served" / "secret.txt") << "secret\n";
    fs::create_symlink(work_dir() / "served" / "secret.txt", d / "secret-link.txt");
    fs::create_symlink(work_dir() / "served", d / "up");
    return d;
  }();
  return dir;
}

TEST(Serve, EveryWayOutOfTheFolderGets404) {
  ts::Served s =
      ts::start_autotelic({"serve", seeds_folder().string(), "--port", "0"}, work_dir() / "paths.log");
  ASSERT_GT(s.port, 0) << ts::slurp(s.log);
  EXPECT_EQ(ts::get(s.port, "/files/seed-1/trials.csv").status, 200);
  EXPECT_EQ(ts::get(s.port, "/files/seeds.txt").body, "1-2\n");
  const char* refused[] = {
      "/files/../secret.txt",
      "/files/seed-1/../../secret.txt",
      "/files/%2e%2e/secret.txt",
      "/files/%2E%2E%2Fsecret.txt",
      "/files/..%2fsecret.txt",
      "/files/%252e%252e/secret.txt",
      "/files/%252e%252e%252fsecret.txt",
      "/files/..\\secret.txt",
      "/files/..%5csecret.txt",
      "/files/seed-1%5c..%5c..%5csecret.txt",
      "/files//etc/passwd",
      "/files/%2fetc%2fpasswd",
      "/files/secret-link.txt",
      "/files/up/secret.txt",
      "/files/seed-1",
      "/files/",
      "/files/seed-1/trials.csv%00",
      "/../secret.txt",
      "/%2e%2e/secret.txt",
      "/etc/passwd",
      "/api/trials?run=..",
      "/api/trials?run=../seeds/seed-1",
      "/api/trials?run=%2e%2e",
      "/api/trials?run=/etc",
      "/api/frame?run=seed-1",
  };
  for (const char* target : refused) {
    const ts::Reply r = ts::get(s.port, target);
    EXPECT_EQ(r.status, 404) << target;
    EXPECT_EQ(r.body.find("secret"), std::string::npos) << target;
  }
  // A page elsewhere cannot read it through a name that resolves here.
  EXPECT_EQ(
      ts::send_raw(s.port, "GET /api/index HTTP/1.1\r\nHost: evil.example:80\r\nConnection: close\r\n\r\n")
          .status,
      403);
  kill(s.pid, SIGINT);
  EXPECT_EQ(ts::wait_exit(s), 0);
}

TEST(Serve, TwoHundredConcurrentAndBadRequestsLeaveTheRunsBytesAlone) {
  const fs::path out = work_dir() / "busy";
  ts::Served s =
      ts::start_autotelic(run_args(out, 4, {"--serve", "0", "--live-rate", kPace}), work_dir() / "busy.log");
  ASSERT_GT(s.port, 0) << ts::slurp(s.log);
  const std::vector<std::string> targets = {"/",
                                            "/serve.js",
                                            "/serve.css",
                                            "/api/index",
                                            "/api/trials?run=.",
                                            "/api/frame?run=.",
                                            "/files/config.toml",
                                            "/files/../x",
                                            "/nope"};
  std::atomic<int> answered{0}, ok{0};
  std::vector<std::thread> clients;
  for (int k = 0; k < 200; ++k) {
    clients.emplace_back([&, k] {
      const ts::Reply r = ts::get(s.port, targets[static_cast<std::size_t>(k) % targets.size()]);
      answered += r.status != 0;
      ok += r.status == 200 || r.status == 404;
    });
  }
  // Bad requests, and clients that go away before or while their answer is written.
  for (const std::string& bad : std::vector<std::string>{
           "GARBAGE\r\n\r\n", "GET\r\n\r\n", "GET / HTTP/9.9\r\n\r\n",
           "POST /api/index HTTP/1.1\r\nHost: x\r\nContent-Length: 5\r\n\r\nhello",
           "GET /" + std::string(20000, 'a') + " HTTP/1.1\r\n\r\n",
           "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n" + std::string(100000, 'h') + "\r\n\r\n"})
    ts::send_raw(s.port, bad);
  for (int k = 0; k < 20; ++k) {
    const int fd = ts::connect_local(s.port);
    const std::string req = "GET /serve.js HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
    if (k % 2 == 0) ::send(fd, req.data(), req.size(), MSG_NOSIGNAL);
    ::close(fd);
  }
  for (auto& c : clients) c.join();
  EXPECT_EQ(answered.load(), 200);
  EXPECT_EQ(ok.load(), 200);
  EXPECT_EQ(ts::wait_exit(s), 0) << ts::slurp(s.log);  // the server stops with the run
  EXPECT_LT(ts::connect_local(s.port), 0);
  expect_same_bytes(out, reference(4));
}

TEST(Serve, SigintStopsTheRunAndTheServerAndTheFolderResumesToTheSameBytes) {
  const fs::path out = work_dir() / "stopped";
  ts::Served s =
      ts::start_autotelic(run_args(out, 3, {"--serve", "0", "--live-rate", kPace}), work_dir() / "stop.log");
  ASSERT_GT(s.port, 0) << ts::slurp(s.log);
  std::this_thread::sleep_for(std::chrono::milliseconds(900));  // into the second trial
  EXPECT_EQ(ts::get(s.port, "/api/index").status, 200);
  kill(s.pid, SIGINT);
  EXPECT_EQ(ts::wait_exit(s), 130) << ts::slurp(s.log);
  EXPECT_LT(ts::connect_local(s.port), 0);
  EXPECT_TRUE(fs::exists(out / "checkpoint.bin"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  ts::Served resumed =
      ts::start_autotelic({"run", "--resume", out.string(), "--serve", "0"}, work_dir() / "resume.log");
  EXPECT_GT(resumed.port, 0) << ts::slurp(resumed.log);
  EXPECT_EQ(ts::wait_exit(resumed), 0) << ts::slurp(resumed.log);
  expect_same_bytes(out, reference(3));
}

TEST(Serve, ServeWaitKeepsThePageUntilSigintAndItSaysTheRunHasEnded) {
  const fs::path out = work_dir() / "waited";
  ts::Served s =
      ts::start_autotelic(run_args(out, 1, {"--serve", "0", "--serve-wait"}), work_dir() / "wait.log");
  ASSERT_GT(s.port, 0) << ts::slurp(s.log);
  for (int k = 0; k < 500 && ts::slurp(s.log).find("serving until ^C") == std::string::npos; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const ts::Reply index = ts::get(s.port, "/api/index");
  EXPECT_NE(index.body.find("\"state\":\"finished\""), std::string::npos) << index.body;
  EXPECT_NE(index.body.find("\"finished\":true"), std::string::npos) << index.body;
  kill(s.pid, SIGINT);
  EXPECT_EQ(ts::wait_exit(s), 0);
  expect_same_bytes(out, reference(1));
}

TEST(Serve, APortInUseExitsTwoNamingItAndStartsNoRun) {
  const int holder = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(holder, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  ASSERT_EQ(::listen(holder, 1), 0);
  socklen_t len = sizeof a;
  getsockname(holder, reinterpret_cast<sockaddr*>(&a), &len);
  const std::string port = std::to_string(ntohs(a.sin_port));
  const fs::path out = work_dir() / "never";
  std::string cmd;
  for (const std::string& arg : run_args(out, 1, {"--serve", port})) cmd += " '" + arg + "'";
  const ts::Outcome run = ts::sh(cmd);
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_NE(run.output.find("port " + port), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out));
  const ts::Outcome serve = ts::sh("serve " + seeds_folder().string() + " --port " + port);
  EXPECT_EQ(serve.code, 2) << serve.output;
  EXPECT_NE(serve.output.find("port " + port), std::string::npos) << serve.output;
  ::close(holder);
}

TEST(Serve, AFolderThatIsNotARunSeedsOrSweepFolderExitsTwo) {
  const fs::path empty = work_dir() / "empty";
  fs::create_directories(empty);
  std::ofstream(work_dir() / "plain.txt") << "x";
  for (const fs::path& dir : {empty, work_dir() / "missing", work_dir() / "plain.txt"}) {
    const ts::Outcome o = ts::sh("serve " + dir.string() + " --port 0");
    EXPECT_EQ(o.code, 2) << dir << o.output;
    EXPECT_NE(o.output.find(dir.string()), std::string::npos) << o.output;
  }
}

TEST(Serve, ATrialsCsvReplacedWhileReadIsServedWholeOrNotAtAll) {
  const fs::path dir = work_dir() / "replaced";
  fs::create_directories(dir);
  std::ofstream(dir / "config.toml") << "[run]\ntrials = 2\n";
  const std::string a = "trial,score\n1,0.25\n2,0.5\n", b = "trial,score\n1,0.75\n";
  std::ofstream(dir / "trials.csv") << a;
  ts::Served s = ts::start_autotelic({"serve", dir.string(), "--port", "0"}, work_dir() / "replaced.log");
  ASSERT_GT(s.port, 0) << ts::slurp(s.log);
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (int k = 0; !done; ++k) {  // replaced whole (as a run does) and rewritten in place
      std::ofstream(dir / "next.csv") << (k % 2 ? a : b);
      fs::rename(dir / "next.csv", dir / "trials.csv");
      if (k % 5 == 0) std::ofstream(dir / "trials.csv", std::ios::trunc) << (k % 2 ? b : a);
    }
  });
  int whole = 0;
  for (int k = 0; k < 300; ++k) {
    const ts::Reply r = ts::get(s.port, "/api/trials?run=.");
    EXPECT_TRUE(r.status == 200 || r.status == 404) << r.status;
    whole += r.body == a || r.body == b;
  }
  done = true;
  writer.join();
  EXPECT_GT(whole, 0);
  EXPECT_EQ(ts::get(s.port, "/api/index").status, 200);
  kill(s.pid, SIGINT);
  EXPECT_EQ(ts::wait_exit(s), 0);
}

TEST(Serve, ANonLoopbackHostIsWarnedAboutAndThePagesFlagsNeedServe) {
  ts::Served s = ts::start_autotelic({"serve", seeds_folder().string(), "--port", "0", "--host", "0.0.0.0"},
                                     work_dir() / "host.log");
  ASSERT_GT(s.port, 0) << ts::slurp(s.log);
  EXPECT_NE(ts::slurp(s.log).find("warning: --host 0.0.0.0 is not a loopback address"), std::string::npos);
  kill(s.pid, SIGINT);
  EXPECT_EQ(ts::wait_exit(s), 0);
  for (const char* flag : {"--serve-wait", "--serve-fps 5", "--host 127.0.0.1"}) {
    const fs::path out = work_dir() / "unserved";
    const ts::Outcome o =
        ts::sh("run " + ts::data("tiny_learner.toml") + " " + flag + " --out " + out.string());
    EXPECT_EQ(o.code, 2) << flag << o.output;
    EXPECT_NE(o.output.find("goes with --serve"), std::string::npos) << o.output;
    EXPECT_FALSE(fs::exists(out));
  }
}

}  // namespace
