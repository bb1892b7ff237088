#pragma once
// Counts heap allocations, so that a test can check that a per-step call makes none (CONTRIBUTING.md: the
// per-step path never allocates). Link tests/alloc_counter.cpp, which replaces operator new, into the test.

namespace autotelic::testing_support {

/// Allocations made through operator new so far in this process.
long allocations();

}  // namespace autotelic::testing_support
