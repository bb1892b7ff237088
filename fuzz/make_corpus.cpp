// Writes the binary seeds of the fuzz corpus (a checkpoint and a network of the fuzzers' small world):
// make_corpus DIR writes DIR/checkpoint/seed.bin and DIR/network/seed.bin.

#include <cstdio>
#include <fstream>
#include <string>

#include "autotelic/io/checkpoint.hpp"
#include "autotelic/learn/network_codec.hpp"
#include "fuzz_common.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_corpus DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  const autotelic::experiment::ConfigResult c =
      autotelic::experiment::config_from_overrides(autotelic::fuzz::small_overrides());
  if (!c.ok()) {
    std::fprintf(stderr, "make_corpus: %s\n", c.errors.front().c_str());
    return 2;
  }
  autotelic::experiment::RunState s = autotelic::experiment::start_run(c.config);
  autotelic::experiment::run_trial(s);
  std::ofstream(dir + "/checkpoint/seed.bin", std::ios::binary) << autotelic::io::encode_checkpoint(s);
  std::ofstream(dir + "/network/seed.bin", std::ios::binary)
      << autotelic::learn::encode_network(*s.controller->network());
  return 0;
}
