#include "autotelic/io/network_file.hpp"

#include "autotelic/io/atomic_file.hpp"

namespace autotelic::io {

std::string save_network(const std::string& path, const learn::Srn& net,
                         std::span<const learn::NamedTensor> extra) {
  return write_atomic(path, learn::encode_network(net, extra));
}

std::string load_network(const std::string& path, learn::Srn& net) {
  std::string bytes;
  if (std::string e = read_file(path, bytes); !e.empty()) return e;
  std::string error;
  if (!learn::decode_network(bytes, net, error)) return path + ": " + error;
  return "";
}

std::string adopt_initial_network(const std::string& path, agent::Controller& controller) {
  learn::Srn loaded;
  if (std::string e = load_network(path, loaded); !e.empty()) return "run.init_network: " + e;
  if (std::string e = controller.adopt_network(loaded); !e.empty())
    return "run.init_network: " + path + ": " + e;
  return "";
}

}  // namespace autotelic::io
