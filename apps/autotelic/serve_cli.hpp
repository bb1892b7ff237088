#pragma once
// The browser page from the command line (view/serve.hpp; docs/how-to/see.md): `autotelic run ... --serve
// [PORT]` serves a page of the run while it goes, `autotelic serve DIR` one of any run, seeds or sweep folder
// until ^C.

#include <CLI/CLI.hpp>
#include <atomic>
#include <functional>
#include <string>

#include "autotelic/io/session.hpp"
#include "autotelic/view/serve_data.hpp"

namespace autotelic::cli {

/// The page's flags, of `run --serve` and of `serve`.
struct ServeArgs {
  CLI::Option* serve = nullptr;  ///< `run --serve`; given when its count is 1
  CLI::Option *fps_opt = nullptr, *wait_opt = nullptr, *host_opt = nullptr;  ///< `run`'s, which need --serve
  int port = 8765;                                                           ///< view::kDefaultServePort
  std::string host = "127.0.0.1";
  double fps = 10.0;  ///< view::kDefaultServeFps
  bool wait = false;  ///< `run --serve-wait`: keep serving after the run until ^C
  std::string dir;    ///< `serve DIR`
};

/// Adds --serve [PORT], --serve-fps, --serve-wait and --host to `run`.
void add_serve_flags(CLI::App& run, ServeArgs& args);

/// Adds `serve DIR [--port PORT] [--host HOST]` to `app`; returns it.
CLI::App* add_serve_command(CLI::App& app, ServeArgs& args);

/// `autotelic serve DIR`: serves the folder's page until `stop` holds a signal. The exit code: 0, or 2 for a
/// folder that is not a run, seeds or sweep folder or a port that cannot be bound (nothing is served).
int serve_command(const ServeArgs& args, const std::atomic<int>& stop);

/// `autotelic run ... --serve`: binds the page's port for `folder` (exit 2 naming it when it cannot: before
/// `session` touches anything), then runs `session` with options whose watch_run feeds the page. When the
/// run ends the page is told, and the server stops, unless --serve-wait keeps it until `stop` holds a signal.
/// `steps_per_s` > 0 paces the run (`--live-rate`). Returns the session's exit code.
int serve_run(const ServeArgs& args, const view::ServedFolder& folder, double steps_per_s,
              const std::atomic<int>& stop, io::SessionOptions options,
              const std::function<io::SessionResult(const io::SessionOptions&)>& session,
              const std::function<int(const io::SessionResult&)>& finish);

}  // namespace autotelic::cli
