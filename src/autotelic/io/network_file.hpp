#pragma once
// network.bin on disk: the bytes of learn/network_codec.hpp, written atomically and read back.

#include <span>
#include <string>

#include "autotelic/agent/controller.hpp"
#include "autotelic/learn/network_codec.hpp"
#include "autotelic/learn/srn.hpp"

namespace autotelic::io {

/// Writes `net` (and a learner's own tensors beside it) to `path` atomically (io/atomic_file.hpp). Returns ""
/// or an error.
std::string save_network(const std::string& path, const learn::Srn& net,
                         std::span<const learn::NamedTensor> extra = {});

/// Reads `path` into `net`. Returns "" or an error naming the file.
std::string load_network(const std::string& path, learn::Srn& net);

/// Gives `controller` the weights of the network.bin at `path` (run.init_network): "" or an error naming
/// the key and the file (missing, damaged, or of other sizes).
std::string adopt_initial_network(const std::string& path, agent::Controller& controller);

}  // namespace autotelic::io
