#pragma once
// network.bin on disk: the bytes of learn/network_codec.hpp, written atomically and read back.

#include <string>

#include "autotelic/learn/network_codec.hpp"
#include "autotelic/learn/srn.hpp"

namespace autotelic::io {

/// Writes `net` to `path` atomically (io/atomic_file.hpp). Returns "" or an error.
std::string save_network(const std::string& path, const learn::Srn& net);

/// Reads `path` into `net`. Returns "" or an error naming the file.
std::string load_network(const std::string& path, learn::Srn& net);

}  // namespace autotelic::io
