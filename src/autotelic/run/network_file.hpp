#pragma once
// The saved-network file (network.bin in a run folder): a trained SRN's weights and momentum terms.
//
// Layout, little-endian: magic "ATLSRN\r\n" (8 bytes), u32 format version, u32 count of int32 sizes (6),
// the sizes motor_in, state, context, hidden, motor_out, prediction; f32 init_range, momentum, flat_spot;
// then the eight tensors of SrnTensors in declaration order for the weights, then the same for their last
// changes, as f32; last a u64 FNV-1a checksum of every byte before it.

#include <string>

#include "autotelic/learn/srn.hpp"

namespace autotelic::run {

inline constexpr unsigned kNetworkFormatVersion = 1;

/// The file's bytes for `net`.
std::string encode_network(const learn::Srn& net);

/// Reads a network from `bytes`; on failure returns false and says why in `error` (never crashes).
bool decode_network(const std::string& bytes, learn::Srn& net, std::string& error);

/// Writes `net` to `path` atomically (temporary file, then rename). Returns "" or an error.
std::string save_network(const std::string& path, const learn::Srn& net);

/// Reads `path` into `net`. Returns "" or an error naming the file.
std::string load_network(const std::string& path, learn::Srn& net);

}  // namespace autotelic::run
