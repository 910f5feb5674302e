// FNV-1a 64-bit hashing of raw bytes (the determinism hashes of State and Specimen).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rockfrac {

class Fnv1a {
 public:
  void add_bytes(const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) value_ = (value_ ^ p[i]) * kPrime;
  }
  template <class T>
  void add(const T& v) { add_bytes(&v, sizeof v); }
  template <class T>
  void add(const std::vector<T>& v) {
    add(v.size());
    add_bytes(v.data(), v.size() * sizeof(T));
  }
  void add(const std::string& s) {
    add(s.size());
    add_bytes(s.data(), s.size());
  }
  std::uint64_t value() const { return value_; }

 private:
  static constexpr std::uint64_t kPrime = 1099511628211ull;
  std::uint64_t value_ = 1469598103934665603ull;
};

}  // namespace rockfrac
