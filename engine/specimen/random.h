// Reproducible uniform random numbers for the specimen generator (docs/specimen.md §2, §5, §6).
//
// Generator: std::mt19937_64, whose output sequence the C++ standard fixes exactly. No
// std::*_distribution is used (their output is implementation-defined); doubles are made from
// the top 53 bits of one raw output u:
//   half-open  [0, 1):  (u >> 11) * 2^-53
//   open       (0, 1):  ((u >> 11) + 0.5) * 2^-53      (never 0 or 1: safe under log)
//
// Independent sub-streams: each stage draws from its own generator, seeded with
//   stream_seed(seed, k) = splitmix64(splitmix64(seed) + k),   k = the RandomStream value,
// so changing how many numbers one stage consumes (e.g. more RSA trials) shifts no other stage.
// splitmix64 is Steele, Lea, Flood 2014 (the seeding mixer of the xoshiro family).
#pragma once

#include <cstdint>
#include <random>

namespace rockfrac {

enum class RandomStream : std::uint64_t {
  seed_points = 0,  // RSA trial points (docs/specimen.md §2)
  minerals = 1,     // one u per grain and classification draw (2.5)
  strength = 2,     // one Weibull xi per N1 particle for the strength scale (2.8)
  modulus = 3,      // one Weibull xi per N1 particle for the modulus scale (2.8, optional)
};

// Text recorded with every specimen so the streams can be regenerated elsewhere.
inline constexpr const char* kRandomStreamsDescription =
    "std::mt19937_64 per stream k, seeded with splitmix64(splitmix64(seed) + k): "
    "k = 0 seed points, 1 minerals, 2 strength Weibull, 3 modulus Weibull; "
    "uniform double = (u >> 11) * 2^-53, Weibull xi = ((u >> 11) + 0.5) * 2^-53";

constexpr std::uint64_t splitmix64(std::uint64_t x) {
  std::uint64_t z = x + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

constexpr std::uint64_t stream_seed(std::uint64_t seed, RandomStream stream) {
  return splitmix64(splitmix64(seed) + static_cast<std::uint64_t>(stream));
}

class UniformStream {
 public:
  UniformStream(std::uint64_t seed, RandomStream stream) : engine_(stream_seed(seed, stream)) {}

  double half_open() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double open() { return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace rockfrac
