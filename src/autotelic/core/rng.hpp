#pragma once
// The project's own random generator: xoshiro256** seeded through SplitMix64.
// Its output is the same on every standard library and platform, which std::*_distribution is not.

#include <array>
#include <cstdint>
#include <string_view>

namespace autotelic::core {

/// The named random streams of a run. Each run seed gives one independent generator per stream.
enum class Stream : std::uint64_t {
  kNetworkInit = 1,  ///< initial weights and biases
  kMotor = 2,        ///< CRBP bit sampling (step 7)
  kWorld = 3,        ///< world set-up: the developing robot's initial heading
  kSignal = 4,       ///< a signal's own randomness: rnd's target and predictor networks
  kPolicyInit = 5,   ///< a learner's own networks beside the SRN: PPO's mlp actor and critic
  // The field's curiosity signals, each its own (docs/how-to/signals.md), so that two in one mix draw apart.
  kIcm = 6,           ///< icm's networks
  kDisagreement = 7,  ///< disagreement's random features, its ensemble and its bootstrap draws
  kRe3 = 8,           ///< re3's random encoder
  kE3b = 9,           ///< e3b's ICM networks
  kRide = 10,         ///< ride's ICM networks and SimHash projection
  kEpisodic = 11,     ///< episodic's ICM networks
  kCount = 12,        ///< count's SimHash projection
};

/// xoshiro256** (Blackman & Vigna). A plain value: copy it to fork, compare it to check a resume.
class Rng {
 public:
  /// A generator for `stream` of run seed `seed`; distinct (seed, stream) pairs give unrelated sequences.
  Rng(std::uint64_t seed, Stream stream);
  /// A generator from a raw seed (tests and tools).
  explicit Rng(std::uint64_t seed);

  /// The next 64 random bits.
  std::uint64_t next_u64();
  /// A uniform double in [0, 1), 53 random bits.
  double uniform();
  /// A uniform double in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  /// Two independent standard normal values (Box-Muller on two uniforms, our own transform: the same on every
  /// standard library), written to `a` and `b`.
  void normal_pair(double& a, double& b);
  /// One standard normal value: normal_pair's first (it draws the same two uniforms), without its sine.
  double normal();

  /// The four state words, for checkpoints.
  const std::array<std::uint64_t, 4>& state() const { return s_; }
  /// Restores a state read back from a checkpoint.
  void set_state(const std::array<std::uint64_t, 4>& s) { s_ = s; }

  bool operator==(const Rng&) const = default;

 private:
  std::array<std::uint64_t, 4> s_{};
};

/// 64-bit FNV-1a over bytes: golden hashes of runs, config hashes, streamed checksums (it can be continued
/// from a previous value).
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = 0xcbf29ce484222325ULL);

/// A fast 64-bit checksum of large files (saved networks, checkpoints): four multiply-xorshift lanes over
/// 8-byte little-endian words, about ten times faster than fnv1a64. Not cryptographic.
std::uint64_t checksum64(std::string_view bytes);

}  // namespace autotelic::core
