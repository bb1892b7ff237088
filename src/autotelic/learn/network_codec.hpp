#pragma once
// The saved network's bytes (network.bin in a run folder, and the learner's part of a checkpoint): a
// trained SRN's weights and momentum terms. The file itself is io/network_file.hpp's.
//
// Layout, little-endian: magic "ATLSRN\r\n" (8 bytes), u32 format version, u32 count of int32 sizes (6 in
// version 2, 7 in version 3), the sizes motor_in (1, or 2 for a mobile robot), state, context, hidden,
// motor_out, prediction [, value];
// f32 init_range, momentum, flat_spot; then the tensors of SrnTensors in declaration order for the weights
// (eight, and in version 3 the value unit's w_h_v and b_v), then the same for their last changes, as f32;
// last a u64 core::checksum64 of every byte before it.
//
// A network without a value unit (every crbp run) is written as version 2, byte for byte what earlier
// builds wrote; one with a value unit (actor-critic) as version 3. Both are read; a version-2 file read
// into an actor-critic learner gives it V = 0 (agent::adopt_network).

#include <span>
#include <string>

#include "autotelic/core/bytes.hpp"
#include "autotelic/learn/srn.hpp"

namespace autotelic::learn {

inline constexpr unsigned kNetworkFormatVersion = 3;  // 2: core::checksum64 in place of FNV-1a; 3: value unit
inline constexpr unsigned kNetworkFormatNoValue = 2;  ///< the version written for a network without V
/// The version written for a network of several banks (Srn::banks not empty): version 2's or 3's sizes
/// (their count, 6 or 7, says whether V is there), then the banks (u32 count; each a u32-length name, i32
/// width, i32 height, u8 predicted). A camera-alone network keeps version 2 or 3, byte for byte.
inline constexpr unsigned kNetworkFormatBanks = 4;
/// The version written with a learner's own tensors beside the SRN (PPO's mlp): version 4's layout (banks
/// always listed, perhaps none), then after the last changes a u32 count of named tensors, each a u32-length
/// name and a u64 count of f32 values. Every other network keeps version 2, 3 or 4, byte for byte.
inline constexpr unsigned kNetworkFormatExtra = 5;

/// The file's bytes for `net`, with `extra` (a learner's own tensors) beside it when there are any.
std::string encode_network(const Srn& net, std::span<const NamedTensor> extra = {});

/// Appends a bank layout's names, shapes and predicted flags (what a file records of its banks).
void put_banks(core::ByteWriter& out, const core::BankLayout& layout);
/// Reads what put_banks wrote (offsets recomputed); false when it is malformed.
bool get_banks(core::ByteReader& in, core::BankLayout& layout);

/// Appends the file's bytes for `net` (and `extra`) to `out` (to embed a network without a copy).
void append_network(const Srn& net, core::ByteWriter& out, std::span<const NamedTensor> extra = {});

/// Reads a network from `bytes` (its extra tensors into net.extra); on failure returns false and says why in `error` (never crashes).
bool decode_network(const std::string& bytes, Srn& net, std::string& error);

/// The name of the first tensor of `net` (weights, then the last activations) holding a NaN or an infinity,
/// or "" when all are finite: the run's numeric guard, checked after every trial.
std::string first_non_finite_tensor(const Srn& net);

}  // namespace autotelic::learn
