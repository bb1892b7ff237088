#pragma once
// The browser page's server (`autotelic run --serve`, `autotelic serve DIR`): cpp-httplib on threads of its
// own, answering GET only, and only with
//   /, /serve.js, /serve.css           the page itself, built into the program (view/serve_page.hpp)
//   /api/index                         the folder's runs and how far each is (view/serve_data.hpp)
//   /api/trials?run=ID                 a run's trials.csv (the live rows while it runs)
//   /api/frame?run=ID                  a live run's last frame
//   /files/PATH                        a regular file inside the served folder, read only
//                                      (view/serve_paths.hpp)
// Everything else is a 404. Pages poll (no open streams), so a browser that goes away costs one request
// that fails to be written. A Host header that names neither a loopback address nor the host bound to is
// refused (403), so that another site's page cannot read the data through a name that resolves here.

#include <atomic>
#include <chrono>
#include <memory>
#include <string>

#include "autotelic/view/serve_data.hpp"

namespace autotelic::view {

/// The port `--serve` and `serve` bind when none is given.
inline constexpr int kDefaultServePort = 8765;
/// Frames a second a live page gets at most when `--serve-fps` is not given.
inline constexpr double kDefaultServeFps = 10.0;

/// True for "localhost", 127.0.0.0/8 and ::1.
bool is_loopback_host(const std::string& host);

/// The page's server over one served folder and, for a run going on, its live feeds (not owned: the hub
/// must outlive the server).
class PageServer {
 public:
  PageServer(ServedFolder folder, const LiveHub* hub);
  /// Stops the server if it still runs.
  ~PageServer();
  PageServer(const PageServer&) = delete;
  PageServer& operator=(const PageServer&) = delete;

  /// Binds `host`:`port` (port 0: a free one). Returns "" or why not, naming both.
  std::string bind(const std::string& host, int port);
  /// The port bound.
  int port() const { return port_; }
  /// Starts answering requests on a thread of its own (after bind).
  void start();
  /// Stops answering and joins its threads.
  void stop();
  /// Waits up to `most` for a page that polled within the last few seconds to fetch the index once more,
  /// so that it can say the run has ended before the server goes; returns at once when no page polled.
  void let_pages_see_the_end(std::chrono::milliseconds most);
  /// Requests answered so far.
  long long requests() const { return requests_.load(); }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int port_ = 0;
  std::atomic<long long> requests_{0};
};

}  // namespace autotelic::view
