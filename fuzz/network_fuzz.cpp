// libFuzzer target: the saved-network loader must refuse any damaged or foreign input with a message, never
// crash. Built with AUTOTELIC_FUZZING, which skips the checksum so the fuzzer reaches the parser.

#include <cstddef>
#include <cstdint>
#include <string>

#include "autotelic/learn/network_codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  autotelic::learn::Srn net;
  std::string error;
  if (autotelic::learn::decode_network(std::string(reinterpret_cast<const char*>(data), size), net, error)) {
    (void)autotelic::learn::encode_network(net);
  }
  return 0;
}
