// libFuzzer target: the config parser (TOML text, keys, types, ranges) must answer every input with a config
// or error messages, never a crash.

#include <cstddef>
#include <cstdint>
#include <string>

#include "autotelic/experiment/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const autotelic::experiment::ConfigResult r =
      autotelic::experiment::load_config_text(text, "fuzz.toml", {});
  if (r.ok()) (void)autotelic::experiment::to_toml(r.config);
  return 0;
}
