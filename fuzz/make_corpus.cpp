// Writes the binary seeds of the fuzz corpus (a checkpoint and a network of the fuzzers' small world):
// make_corpus DIR writes DIR/checkpoint/seed.bin and DIR/network/seed.bin.

#include <cstdio>
#include <fstream>
#include <string>

#include "autotelic/io/checkpoint.hpp"
#include "autotelic/io/network_file.hpp"
#include "fuzz_common.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_corpus DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  const autotelic::run::ConfigResult c =
      autotelic::run::config_from_overrides(autotelic::fuzz::small_overrides());
  if (!c.ok()) {
    std::fprintf(stderr, "make_corpus: %s\n", c.errors.front().c_str());
    return 2;
  }
  autotelic::run::RunState s = autotelic::run::start_run(c.config, {});
  autotelic::run::run_trial(s, {});
  std::ofstream(dir + "/checkpoint/seed.bin", std::ios::binary) << autotelic::run::encode_checkpoint(s);
  std::ofstream(dir + "/network/seed.bin", std::ios::binary)
      << autotelic::run::encode_network(*s.controller->network());
  return 0;
}
