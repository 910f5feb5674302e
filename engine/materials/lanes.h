// Two particles' values, one per lane, for the materials' elastic screens (issue 12): GCC/Clang
// vector extension of 16 bytes, SSE2's own registers on any x86-64 (32-byte vectors there are
// lowered to spills and lane-by-lane compares, measured slower than the scalar code). Each lane
// does the operations of the scalar expression it stands for, in the same order (no fused
// multiply-add: -ffp-contract=off), so its results and comparisons are bitwise the scalar code's.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace rockfrac::lanes {

inline constexpr int kCount = 2;
using Lanes = double __attribute__((vector_size(16)));
using Mask = std::int64_t __attribute__((vector_size(16)));  // a comparison's lanes: -1 or 0

// p[0], p[1]
[[gnu::always_inline]] inline Lanes load(const double* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// value(i), value(i + 1): a per-particle quantity read where it is kept.
template <class Value>
[[gnu::always_inline]] inline Lanes gather(int i, Value&& value) {
  return Lanes{value(i), value(i + 1)};
}

// std::sqrt of each lane (correctly rounded, as the scalar one).
[[gnu::always_inline]] inline Lanes sqrt(const Lanes& v) {
  return Lanes{std::sqrt(v[0]), std::sqrt(v[1])};
}

// std::abs of each lane: the sign bit cleared.
[[gnu::always_inline]] inline Lanes abs(const Lanes& v) {
  constexpr std::int64_t magnitude = 0x7fffffffffffffff;
  return std::bit_cast<Lanes>(std::bit_cast<Mask>(v) & magnitude);
}

// Bit l set where lane l of m is set.
[[gnu::always_inline]] inline int bits(const Mask& m) { return (m[0] != 0) | (m[1] != 0) << 1; }

// The particles [begin, end) kCount at a time: screen(i) gives the bits (bits()) of the
// particles i, i + 1 that need no more than on_passed, the others get on_full; the tail gets
// on_full.
template <class Screen, class Passed, class Full>
[[gnu::always_inline]] inline void screen_in_lanes(int begin, int end, Screen&& screen,
                                                   Passed&& on_passed, Full&& on_full) {
  int i = begin;
  for (; i + kCount <= end; i += kCount) {
    const int passed = screen(i);
    for (int l = 0; l < kCount; ++l) {
      if (passed >> l & 1)
        on_passed(i + l);
      else
        on_full(i + l);
    }
  }
  for (; i < end; ++i) on_full(i);
}

}  // namespace rockfrac::lanes
