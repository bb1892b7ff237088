#pragma once
// Headless Chromium (Debian's chromium, which scripts/deps installs) as the browser tests drive it: the
// report's (report_browser_test) and the served page's (serve_browser_test).

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

namespace autotelic::testing_support {

inline constexpr const char* kChromium = "/usr/bin/chromium";

/// Runs headless Chromium on `url` with `args` and a fresh profile in `profile`; stdout to `out`, stderr
/// (its log) to `log`. Returns the exit code (124 when it ran past 120 s).
inline int run_chromium(const std::string& url, const std::string& args, const std::filesystem::path& profile,
                        const std::filesystem::path& out, const std::filesystem::path& log) {
  std::filesystem::create_directories(profile);
  const std::string cmd = std::string("timeout 120 ") + kChromium +
                          " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                          " --disable-background-networking --disable-component-update --disable-sync"
                          " --hide-scrollbars --user-data-dir=" +
                          profile.string() + " " + args + " '" + url + "' >" + out.string() + " 2>" +
                          log.string();
  return WEXITSTATUS(std::system(cmd.c_str()));
}

/// Console errors in Chromium's log: uncaught exceptions and console.error lines.
inline std::string console_errors(const std::string& log) {
  std::string found;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    const bool console = line.find("CONSOLE") != std::string::npos;
    if (console &&
        (line.find("Uncaught") != std::string::npos || line.find("ERROR:CONSOLE") != std::string::npos))
      found += line + "\n";
  }
  return found;
}

}  // namespace autotelic::testing_support
