#pragma once
// Helpers shared by the tests that drive the autotelic binary and read the files it writes.

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "autotelic/core/rng.hpp"

namespace autotelic::testing_support {

/// A fixture file of tests/data.
inline std::string data(const std::string& name) { return std::string(AUTOTELIC_TEST_DATA) + "/" + name; }

/// What a command did.
struct Outcome {
  int code = -1;
  std::string output;  ///< stdout and stderr
};

#ifdef AUTOTELIC_BIN
/// Runs `autotelic ARGS` in a shell.
inline Outcome sh(const std::string& args) {
  const std::string cmd = std::string(AUTOTELIC_BIN) + " " + args + " 2>&1";
  Outcome o;
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) o.output.append(buf, n);
  const int status = pclose(p);
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}
#endif

/// A whole file's bytes ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A truncated, bit-flipped or shuffled copy of `good`, different for every `i`.
inline std::string damaged(const std::string& good, int i, core::Rng& rng) {
  std::string bad = good;
  const std::size_t at = static_cast<std::size_t>(rng.uniform() * static_cast<double>(bad.size()));
  switch (i % 3) {
    case 0:
      bad.resize(at);
      break;
    case 1:
      bad[at] = static_cast<char>(bad[at] ^ (1 << (i % 8)));
      break;
    default:
      for (int k = 0; k < 8; ++k)
        bad[static_cast<std::size_t>(rng.uniform() * bad.size())] = static_cast<char>(rng.next_u64());
  }
  return bad;
}

}  // namespace autotelic::testing_support
