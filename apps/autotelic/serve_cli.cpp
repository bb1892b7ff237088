#include "serve_cli.hpp"

#include <chrono>
#include <cstdio>
#include <thread>

#include "autotelic/view/serve.hpp"
#include "whole_number.hpp"

namespace autotelic::cli {
namespace {

// Binds and starts `server`, saying where; "" or the reason it cannot.
std::string open_page(view::PageServer& server, const ServeArgs& a, const std::string& what) {
  if (!view::is_loopback_host(a.host)) {
    std::fprintf(stderr,
                 "autotelic: warning: --host %s is not a loopback address: anyone who can reach this machine "
                 "can read the page and the folder's files\n",
                 a.host.c_str());
  }
  if (std::string e = server.bind(a.host, a.port); !e.empty()) return e;
  server.start();
  const bool v6 = a.host.find(':') != std::string::npos;
  std::fprintf(stderr, "autotelic: serving %s at http://%s%s%s:%d/ (^C stops)\n", what.c_str(), v6 ? "[" : "",
               a.host.c_str(), v6 ? "]" : "", server.port());
  return "";
}

void wait_for(const std::atomic<int>& stop) {
  while (stop.load() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

view::LiveState live_state(const io::SessionResult& r) {
  if (r.exit_code == 0) return view::LiveState::kFinished;
  return r.exit_code >= 128 ? view::LiveState::kStopped : view::LiveState::kFailed;
}

}  // namespace

void add_serve_flags(CLI::App& run, ServeArgs& a) {
  a.serve = run.add_option("--serve", a.port,
                           "Serve a page of the run on localhost while it goes (camera, prediction, error "
                           "map, arena, curves of every seed) at PORT (default 8765; 0: any free port)")
                ->expected(0, 1)
                ->default_str("8765")
                ->check(whole_number(0, 65535));
  a.fps_opt =
      run.add_option("--serve-fps", a.fps, "With --serve: frames a second the page gets at most (default 10)")
          ->check(CLI::Range(0.1, 1000.0));
  a.wait_opt =
      run.add_flag("--serve-wait", a.wait, "With --serve: keep serving after the run ends, until ^C");
  a.host_opt =
      run.add_option("--host", a.host,
                     "With --serve: the address to listen on (default 127.0.0.1; another than a loopback "
                     "address is warned about)");
}

CLI::App* add_serve_command(CLI::App& app, ServeArgs& a) {
  CLI::App* cmd = app.add_subcommand(
      "serve",
      "Serve a page of a run, seeds or sweep folder on localhost (curves, median and band), until ^C");
  cmd->add_option("dir", a.dir, "A run folder, a folder of seed-K run folders, or a sweep folder")
      ->required();
  cmd->add_option("--port", a.port, "The port to listen on (default 8765; 0: any free port)")
      ->check(whole_number(0, 65535));
  cmd->add_option(
      "--host", a.host,
      "The address to listen on (default 127.0.0.1; another than a loopback address is warned about)");
  return cmd;
}

int serve_command(const ServeArgs& a, const std::atomic<int>& stop) {
  view::ServedFolder folder;
  if (std::string e = view::open_served_folder(a.dir, folder); !e.empty()) {
    std::fprintf(stderr, "autotelic: serve: %s\n", e.c_str());
    return io::kExitBadInput;
  }
  view::PageServer server(folder, nullptr);
  if (std::string e = open_page(server, a, a.dir); !e.empty()) {
    std::fprintf(stderr, "autotelic: serve: %s\n", e.c_str());
    return io::kExitBadInput;
  }
  wait_for(stop);
  server.stop();
  std::fprintf(stderr, "autotelic: stopped serving %s\n", a.dir.c_str());
  return 0;
}

int serve_run(const ServeArgs& a, const view::ServedFolder& folder, double steps_per_s,
              const std::atomic<int>& stop, io::SessionOptions options,
              const std::function<io::SessionResult(const io::SessionOptions&)>& session,
              const std::function<int(const io::SessionResult&)>& finish) {
  view::LiveHub hub(folder.dir.string(), a.fps, steps_per_s);
  view::PageServer server(folder, &hub);
  if (std::string e = open_page(server, a, "the run " + folder.dir.string()); !e.empty()) {
    std::fprintf(stderr, "autotelic: run: --serve %d: %s\n", a.port, e.c_str());
    return io::kExitBadInput;
  }
  options.watch_run = [&hub](const std::string& dir, const experiment::Config& config) {
    return hub.watch(dir, config);
  };
  const io::SessionResult r = session(options);
  hub.end(live_state(r), r.message);
  const int code = finish(r);
  // A page that is open learns that the run has ended (it polls about once a second) before the server goes.
  constexpr std::chrono::milliseconds kPageSeesTheEnd{3000};
  server.let_pages_see_the_end(kPageSeesTheEnd);
  if (a.wait && r.exit_code < 128 && stop.load() == 0) {
    std::fprintf(stderr, "autotelic: the run has ended; serving until ^C\n");
    wait_for(stop);
  }
  server.stop();
  return code;
}

}  // namespace autotelic::cli
