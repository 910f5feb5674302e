#include "engine/state.h"

#include "engine/hash.h"

#include <cstring>
#include <istream>
#include <ostream>
#include <stdexcept>

namespace rockfrac {

void State::resize(std::size_t n) {
#define ROCKFRAC_RESIZE_FIELD(name, unit, doc) name.assign(n, 0.0);
  ROCKFRAC_STATE_FIELDS(ROCKFRAC_RESIZE_FIELD)
#undef ROCKFRAC_RESIZE_FIELD
}

const std::vector<StateFieldInfo>& state_fields() {
  static const std::vector<StateFieldInfo> fields = {
#define ROCKFRAC_FIELD_INFO(name, unit, doc) {#name, unit, doc, &State::name},
      ROCKFRAC_STATE_FIELDS(ROCKFRAC_FIELD_INFO)
#undef ROCKFRAC_FIELD_INFO
  };
  return fields;
}

namespace {

constexpr char kMagic[8] = {'R', 'F', 'S', 'T', 'A', 'T', 'E', '1'};

template <class T>
void put(std::ostream& out, const T& v) {
  out.write(reinterpret_cast<const char*>(&v), sizeof(T));
}

template <class T>
T get(std::istream& in, const char* what) {
  T v{};
  if (!in.read(reinterpret_cast<char*>(&v), sizeof(T)))
    throw std::runtime_error(std::string("checkpoint truncated while reading ") + what);
  return v;
}

}  // namespace

std::uint64_t state_hash(const State& s) {
  Fnv1a h;
  h.add(s.time);
  h.add(s.step);
  h.add(s.platen_y);
  for (const auto& f : state_fields()) {
    const auto& v = s.*f.member;
    h.add_bytes(v.data(), v.size() * sizeof(double));
  }
  return h.value();
}

std::string hash_hex(std::uint64_t hash) {
  static const char* digits = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, hash >>= 4) s[i] = digits[hash & 0xf];
  return s;
}

void write_state(std::ostream& out, const State& s) {
  out.write(kMagic, sizeof kMagic);
  const std::uint64_t n = s.size();
  const std::uint32_t field_count = static_cast<std::uint32_t>(state_fields().size());
  put(out, n);
  put(out, field_count);
  put(out, s.time);
  put(out, s.step);
  put(out, s.platen_y[0]);
  put(out, s.platen_y[1]);
  for (const auto& f : state_fields()) {
    const std::uint32_t len = static_cast<std::uint32_t>(std::strlen(f.name));
    put(out, len);
    out.write(f.name, len);
    out.write(reinterpret_cast<const char*>((s.*f.member).data()),
              static_cast<std::streamsize>(n * sizeof(double)));
  }
  if (!out) throw std::runtime_error("could not write the state checkpoint");
}

State read_state(std::istream& in) {
  char magic[sizeof kMagic];
  if (!in.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof kMagic) != 0)
    throw std::runtime_error("not a rockfrac state checkpoint (bad magic)");
  const auto n = get<std::uint64_t>(in, "particle count");
  const auto field_count = get<std::uint32_t>(in, "field count");
  if (field_count != state_fields().size())
    throw std::runtime_error("checkpoint has " + std::to_string(field_count) +
                             " fields, this build expects " +
                             std::to_string(state_fields().size()));
  State s;
  s.resize(n);
  s.time = get<double>(in, "time");
  s.step = get<std::int64_t>(in, "step");
  s.platen_y[0] = get<double>(in, "platen_y[0]");
  s.platen_y[1] = get<double>(in, "platen_y[1]");
  for (const auto& f : state_fields()) {
    const auto len = get<std::uint32_t>(in, "field name length");
    std::string name(len, '\0');
    if (len > 64 || !in.read(name.data(), len) || name != f.name)
      throw std::runtime_error(std::string("checkpoint field mismatch: expected ") + f.name);
    auto& v = s.*f.member;
    if (!in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(double))))
      throw std::runtime_error(std::string("checkpoint truncated in field ") + f.name);
  }
  return s;
}

}  // namespace rockfrac
