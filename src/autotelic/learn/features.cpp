#include "autotelic/learn/features.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "autotelic/core/check.hpp"

namespace autotelic::learn {
namespace {

std::size_t n(int a) { return static_cast<std::size_t>(a); }

}  // namespace

SimHash make_simhash(int dim, int bits, core::Rng& init) {
  AUTOTELIC_ASSERT(dim >= 1 && bits >= 1 && bits <= 24);
  SimHash h;
  h.dim = dim;
  h.bits = bits;
  h.a.resize(n(dim) * n(bits));
  for (float& v : h.a) v = static_cast<float>(init.normal());
  return h;
}

std::uint32_t simhash(const SimHash& h, std::span<const float> x) {
  AUTOTELIC_ASSERT(static_cast<int>(x.size()) == h.dim);
  std::uint32_t code = 0;
  for (int b = 0; b < h.bits; ++b) {
    const float* row = &h.a[n(b) * n(h.dim)];
    float s = 0.0f;
    for (std::size_t i = 0; i < x.size(); ++i) s += row[i] * x[i];
    if (s > 0.0f) code |= 1u << b;
  }
  return code;
}

CodeCounts make_code_counts(int bits) {
  AUTOTELIC_ASSERT(bits >= 1 && bits <= 24);
  CodeCounts c;
  c.bits = bits;
  c.n.assign(std::size_t{1} << bits, 0);
  c.touched.reserve(std::size_t{1} << bits);
  return c;
}

std::uint32_t count_visit(CodeCounts& c, std::uint32_t code) {
  AUTOTELIC_ASSERT(code < c.n.size());
  std::uint32_t& k = c.n[code];
  if (k == 0) c.touched.push_back(code);  // within the reserved room: no allocation
  if (k < std::numeric_limits<std::uint32_t>::max()) ++k;
  return k;
}

void clear_counts(CodeCounts& c) {
  for (std::uint32_t code : c.touched) c.n[code] = 0;
  c.touched.clear();
}

void save_counts(const CodeCounts& c, core::ByteWriter& out) {
  out.put<std::int32_t>(c.bits);
  out.put<std::uint64_t>(c.touched.size());
  for (std::uint32_t code : c.touched) {
    out.put(code);
    out.put(c.n[code]);
  }
}

std::string restore_counts(CodeCounts& c, core::ByteReader& in) {
  std::int32_t bits = 0;
  std::uint64_t touched = 0;
  if (!in.get(bits) || !in.get(touched)) return "truncated visit counts";
  if (bits != c.bits) return "visit counts of another code length";
  if (touched > c.n.size()) return "more visited codes than codes";
  CodeCounts r = make_code_counts(c.bits);
  for (std::uint64_t k = 0; k < touched; ++k) {
    std::uint32_t code = 0, count = 0;
    if (!in.get(code) || !in.get(count)) return "truncated visit counts";
    if (code >= r.n.size() || count == 0 || r.n[code] != 0) return "bad visit count";
    r.n[code] = count;
    r.touched.push_back(code);
  }
  c = std::move(r);
  return "";
}

VectorMemory make_vector_memory(int dim, int capacity) {
  AUTOTELIC_ASSERT(dim >= 1 && capacity >= 1);
  VectorMemory m;
  m.dim = dim;
  m.capacity = capacity;
  m.data.assign(n(dim) * n(capacity), 0.0f);
  m.d2.assign(n(capacity), 0.0f);
  return m;
}

void memory_add(VectorMemory& m, std::span<const float> v) {
  AUTOTELIC_ASSERT(static_cast<int>(v.size()) == m.dim);
  std::copy(v.begin(), v.end(), m.data.begin() + static_cast<std::ptrdiff_t>(n(m.next) * n(m.dim)));
  m.next = (m.next + 1) % m.capacity;
  m.size = std::min(m.size + 1, m.capacity);
}

void memory_clear(VectorMemory& m) {
  m.size = 0;
  m.next = 0;
}

int nearest_d2(VectorMemory& m, std::span<const float> q, int k, std::span<float> out) {
  AUTOTELIC_ASSERT(static_cast<int>(q.size()) == m.dim && k >= 0 && static_cast<int>(out.size()) >= k);
  const std::size_t dim = n(m.dim);
  for (int j = 0; j < m.size; ++j) {
    const float* v = &m.data[n(j) * dim];
    float s = 0.0f;
    for (std::size_t i = 0; i < dim; ++i) {
      const float d = q[i] - v[i];
      s += d * d;
    }
    m.d2[n(j)] = s;
  }
  // The k smallest by insertion into the sorted front of `out`: k is small (3, 10) beside the memory, and
  // most distances fail the first comparison.
  int found = 0;
  for (int j = 0; j < m.size && k > 0; ++j) {
    const float d = m.d2[n(j)];
    if (found == k && !(d < out[n(k - 1)])) continue;
    int at = found < k ? found++ : k - 1;
    while (at > 0 && d < out[n(at - 1)]) {
      out[n(at)] = out[n(at - 1)];
      --at;
    }
    out[n(at)] = d;
  }
  return found;
}

void save_memory(const VectorMemory& m, core::ByteWriter& out) {
  out.put<std::int32_t>(m.dim);
  out.put<std::int32_t>(m.capacity);
  out.put<std::int32_t>(m.size);
  out.put<std::int32_t>(m.next);
  // The vectors held: slots 0..size-1 (until the ring is full, next == size).
  out.put_raw(
      std::string_view(reinterpret_cast<const char*>(m.data.data()), n(m.size) * n(m.dim) * sizeof(float)));
}

std::string restore_memory(VectorMemory& m, core::ByteReader& in) {
  std::int32_t dim = 0, capacity = 0, size = 0, next = 0;
  if (!in.get(dim) || !in.get(capacity) || !in.get(size) || !in.get(next)) return "truncated vector memory";
  if (dim != m.dim || capacity != m.capacity) return "vector memory of other sizes";
  if (size < 0 || size > capacity || next < 0 || next >= capacity || (size < capacity && next != size))
    return "bad vector memory position";
  std::vector<float> data(m.data.size(), 0.0f);
  if (!in.take(data.data(), n(size) * n(dim) * sizeof(float))) return "truncated vector memory";
  for (float v : data) {
    if (!std::isfinite(v)) return "non-finite vector in memory";
  }
  m.data = std::move(data);
  m.size = size;
  m.next = next;
  return "";
}

}  // namespace autotelic::learn
