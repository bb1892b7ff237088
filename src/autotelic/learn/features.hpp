#pragma once
// What the field's curiosity signals share beside their networks (docs/how-to/signals.md): SimHash codes of a
// vector, visit counts of those codes, and a memory of feature vectors with the squared distances to a
// query's nearest ones. The networks are learn/mlp.hpp's (a fixed random encoder is an Mlp never trained) and
// learn/icm_net.hpp's (the trained encoder).
//
// Float32 vectors; every sum is taken in increasing index order (the same bits on every build, as mlp.hpp).
// Every buffer is sized when made; no per-step function allocates.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "autotelic/core/bytes.hpp"
#include "autotelic/core/rng.hpp"

namespace autotelic::learn {

/// SimHash (Charikar 2002; Tang et al. 2017): a fixed Gaussian projection A of `bits` rows and `dim` columns;
/// bit b of a vector's code is 1 when row b's dot product with it is positive.
struct SimHash {
  int dim = 0;
  int bits = 0;
  std::vector<float> a;  ///< bits x dim, row-major: float(init.normal()) in storage order
};

/// A projection of `bits` (1..24) rows on vectors of `dim` values, drawn from `init`.
SimHash make_simhash(int dim, int bits, core::Rng& init);

/// The code of `x` (dim values): bit b = (sum over i, increasing, of a[b][i] x[i]) > 0.
std::uint32_t simhash(const SimHash& h, std::span<const float> x);

/// Visit counts of `bits`-bit codes: one counter per code (2^bits of them), and the codes seen since the last
/// clear, so that a clear costs what was touched, not the table.
struct CodeCounts {
  int bits = 0;
  std::vector<std::uint32_t> n;        ///< 2^bits counters
  std::vector<std::uint32_t> touched;  ///< the codes whose counter is not 0, in the order first seen
};

/// A table for codes of `bits` (1..24) bits, every count 0. `touched` has room for every code.
CodeCounts make_code_counts(int bits);

/// Counts one more visit of `code` and returns its count, this visit included (saturates at 2^32 - 1).
std::uint32_t count_visit(CodeCounts& c, std::uint32_t code);

/// Every count back to 0.
void clear_counts(CodeCounts& c);

/// Appends the touched codes and their counts.
void save_counts(const CodeCounts& c, core::ByteWriter& out);

/// Reads what save_counts wrote into `c`, made with the same bits: "" or what is wrong (`c` then unchanged).
std::string restore_counts(CodeCounts& c, core::ByteReader& in);

/// The last `capacity` vectors of `dim` values (a ring: a new vector replaces the oldest when full).
struct VectorMemory {
  int dim = 0;
  int capacity = 0;
  int size = 0;             ///< vectors held, at most capacity
  int next = 0;             ///< the slot the next vector goes to
  std::vector<float> data;  ///< capacity x dim
  std::vector<float> d2;    ///< capacity: scratch of nearest_d2
};

/// An empty memory.
VectorMemory make_vector_memory(int dim, int capacity);

/// Stores `v` (dim values).
void memory_add(VectorMemory& m, std::span<const float> v);

/// Forgets every vector.
void memory_clear(VectorMemory& m);

/// The min(k, size) smallest squared Euclidean distances from `q` to the stored vectors, ascending, written
/// to the front of `out` (at least k values); returns how many. Each distance is
/// sum over i, increasing, of (q[i] - v[i])^2 in float.
int nearest_d2(VectorMemory& m, std::span<const float> q, int k, std::span<float> out);

/// Appends dim, capacity, size, next and the vectors held (size of them).
void save_memory(const VectorMemory& m, core::ByteWriter& out);

/// Reads what save_memory wrote into `m`, made with the same dim and capacity: "" or what is wrong (`m` then
/// unchanged).
std::string restore_memory(VectorMemory& m, core::ByteReader& in);

}  // namespace autotelic::learn
