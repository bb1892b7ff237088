#pragma once
// The saved-network file (network.bin in a run folder): a trained SRN's weights and momentum terms.
//
// Layout, little-endian: magic "ATLSRN\r\n" (8 bytes), u32 format version, u32 count of int32 sizes (6),
// the sizes motor_in, state, context, hidden, motor_out, prediction; f32 init_range, momentum, flat_spot;
// then the eight tensors of SrnTensors in declaration order for the weights, then the same for their last
// changes, as f32; last a u64 core::checksum64 of every byte before it.

#include <string>

#include "autotelic/core/bytes.hpp"
#include "autotelic/learn/srn.hpp"

namespace autotelic::run {

inline constexpr unsigned kNetworkFormatVersion = 2;  // 2: core::checksum64 in place of FNV-1a

/// The file's bytes for `net`.
std::string encode_network(const learn::Srn& net);

/// Appends the file's bytes for `net` to `out` (to embed a network without a copy).
void append_network(const learn::Srn& net, core::ByteWriter& out);

/// Reads a network from `bytes`; on failure returns false and says why in `error` (never crashes).
bool decode_network(const std::string& bytes, learn::Srn& net, std::string& error);

/// Writes `net` to `path` atomically (temporary file, then rename). Returns "" or an error.
std::string save_network(const std::string& path, const learn::Srn& net);

/// The name of the first tensor of `net` (weights, then the last activations) holding a NaN or an infinity,
/// or "" when all are finite: the run's numeric guard, checked after every trial.
std::string first_non_finite_tensor(const learn::Srn& net);

/// Reads `path` into `net`. Returns "" or an error naming the file.
std::string load_network(const std::string& path, learn::Srn& net);

}  // namespace autotelic::run
