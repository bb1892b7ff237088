// libFuzzer target: the checkpoint loader must refuse any damaged or foreign input with a message, never
// crash. Built with AUTOTELIC_FUZZING, which skips the checksum so the fuzzer reaches the parser.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "autotelic/io/checkpoint.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const autotelic::experiment::Config config =
      autotelic::experiment::config_from_overrides(autotelic::fuzz::small_overrides()).config;
  autotelic::experiment::RunState s = autotelic::experiment::start_run(config);
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  if (autotelic::io::decode_checkpoint(bytes, s).empty()) {
    // A checkpoint that loads must run on.
    autotelic::experiment::run_trial(s);
  }
  return 0;
}
