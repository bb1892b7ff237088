#include "autotelic/core/rng.hpp"

#include <algorithm>
#include <cmath>

namespace autotelic::core {
namespace {

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace

Rng::Rng(std::uint64_t seed) {
  std::uint64_t x = seed;
  for (auto& w : s_) w = splitmix64(x);
}

// The stream id is mixed in through its own SplitMix64 draw so that seed 1 / stream 2 and
// seed 2 / stream 1 do not collide.
Rng::Rng(std::uint64_t seed, Stream stream) {
  std::uint64_t x = static_cast<std::uint64_t>(stream) * 0xd1342543de82ef95ULL;
  std::uint64_t mixed = seed ^ splitmix64(x);
  for (auto& w : s_) w = splitmix64(mixed);
}

std::uint64_t Rng::next_u64() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;
}  // namespace

void Rng::normal_pair(double& a, double& b) {
  const double u1 = 1.0 - uniform();  // in (0, 1]: its log is finite
  const double u2 = uniform();
  const double radius = std::sqrt(-2.0 * std::log(u1));
  a = radius * std::cos(kTwoPi * u2);
  b = radius * std::sin(kTwoPi * u2);
}

double Rng::normal() {
  // cos alone gives the bits of the cosine normal_pair's sincos gives (glibc works both out the same way;
  // the rng test checks it).
  const double u1 = 1.0 - uniform();
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::uint64_t checksum64(std::string_view bytes) {
  constexpr std::uint64_t kMul = 0xff51afd7ed558ccdULL;
  const auto mix = [](std::uint64_t h, std::uint64_t w) {
    h = (h ^ w) * kMul;
    return h ^ (h >> 32);
  };
  const auto word = [&](std::size_t at, std::size_t n) {
    std::uint64_t w = 0;
    for (std::size_t k = 0; k < n; ++k)
      w |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + k])) << (8 * k);
    return w;
  };
  std::uint64_t lane[4] = {0x9e3779b97f4a7c15ULL, 0xbf58476d1ce4e5b9ULL, 0x94d049bb133111ebULL,
                           0xd6e8feb86659fd93ULL ^ bytes.size()};
  std::size_t i = 0;
  for (; i + 32 <= bytes.size(); i += 32) {
    for (int l = 0; l < 4; ++l) lane[l] = mix(lane[l], word(i + 8 * l, 8));
  }
  for (int l = 0; i < bytes.size(); ++l, i += 8)
    lane[l] = mix(lane[l], word(i, std::min<std::size_t>(8, bytes.size() - i)));
  std::uint64_t h = mix(mix(lane[0], lane[1]), mix(lane[2], lane[3]));
  h ^= h >> 29;
  h *= 0xc4ceb9fe1a85ec53ULL;
  return h ^ (h >> 32);
}

}  // namespace autotelic::core
