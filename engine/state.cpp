#include "engine/state.h"

#include "engine/hash.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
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
#define ROCKFRAC_FIELD_INFO(name, unit, doc) {#name, unit, doc, &State::name, false},
      ROCKFRAC_STATE_FIELDS(ROCKFRAC_FIELD_INFO)
#undef ROCKFRAC_FIELD_INFO
  };
  // The tensile channel's fields are hashed only where some value is non-zero.
  static const std::vector<StateFieldInfo> marked = [] {
    std::vector<StateFieldInfo> all = fields;
#define ROCKFRAC_MARK_CHANNEL_FIELD(name, unit, doc) \
  for (auto& f : all)                                \
    if (f.member == &State::name) f.hashed_only_when_nonzero = true;
    ROCKFRAC_TENSILE_CHANNEL_FIELDS(ROCKFRAC_MARK_CHANNEL_FIELD)
#undef ROCKFRAC_MARK_CHANNEL_FIELD
    return all;
  }();
  return marked;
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
    if (f.hashed_only_when_nonzero && std::all_of(v.begin(), v.end(), [](double x) { return x == 0.0; }))
      continue;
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

namespace {

// Reads n doubles into v in pieces of at most 1 MiB, so a particle count claimed by a corrupt
// header allocates no more than the bytes the stream really holds (plus one piece).
void read_doubles(std::istream& in, std::uint64_t n, std::vector<double>& v, const char* field) {
  constexpr std::uint64_t piece = (1u << 20) / sizeof(double);
  v.clear();
  for (std::uint64_t done = 0; done < n;) {
    const std::uint64_t k = std::min(piece, n - done);
    v.resize(static_cast<std::size_t>(done + k));
    if (!in.read(reinterpret_cast<char*>(v.data() + done),
                 static_cast<std::streamsize>(k * sizeof(double))))
      throw std::runtime_error("truncated in field " + std::string(field) + " (" +
                               std::to_string(n) + " particles announced)");
    done += k;
  }
}

std::string number_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// The admissible range of each field's values; every value must be finite besides.
struct FieldRange {
  double lo, hi;
  bool lo_open;  // lo itself excluded (a density must be positive)
};

FieldRange field_range(const std::string& name) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (name == "rho") return {0.0, inf, true};              // rho > 0 [kg/m^3]
  if (name == "damage" || name == "shear_damage" || name == "tensile_damage")
    return {0.0, 1.0, false};                              // D, D_s, d_t in [0, 1]
  if (name == "crack_normal_x" || name == "crack_normal_y") return {-1.0, 1.0, false};
  if (name == "plastic_strain") return {0.0, inf, false};  // accumulated: never negative
  return {-inf, inf, false};
}

std::string range_text(const FieldRange& r) {
  if (std::isfinite(r.hi)) return "in [" + number_text(r.lo) + ", " + number_text(r.hi) + "]";
  if (std::isfinite(r.lo)) return (r.lo_open ? "> " : ">= ") + number_text(r.lo);
  return "finite";
}

void check_scalar(bool ok, const char* what, double v, const char* range) {
  if (!ok)
    throw std::runtime_error(std::string(what) + " = " + number_text(v) + " (must be " + range +
                             ")");
}

}  // namespace

void check_state_values(const State& s) {
  check_scalar(std::isfinite(s.time) && s.time >= 0.0, "time", s.time, "finite and >= 0");
  check_scalar(s.step >= 0, "step", static_cast<double>(s.step), ">= 0");
  for (int k = 0; k < 2; ++k)
    check_scalar(std::isfinite(s.platen_y[k]), k == 0 ? "platen_y[0]" : "platen_y[1]",
                 s.platen_y[k], "finite");
  for (const auto& f : state_fields()) {
    const std::vector<double>& v = s.*f.member;
    if (v.size() != s.size())
      throw std::runtime_error(std::string("field ") + f.name + " holds " +
                               std::to_string(v.size()) + " values, x " + std::to_string(s.size()));
    const FieldRange r = field_range(f.name);
    for (std::size_t i = 0; i < v.size(); ++i) {
      const bool ok =
          std::isfinite(v[i]) && (r.lo_open ? v[i] > r.lo : v[i] >= r.lo) && v[i] <= r.hi;
      if (!ok)
        throw std::runtime_error(std::string("field ") + f.name + ", particle " +
                                 std::to_string(i) + ": " + number_text(v[i]) + " (must be " +
                                 range_text(r) + ")");
    }
  }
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
  s.time = get<double>(in, "time");
  s.step = get<std::int64_t>(in, "step");
  s.platen_y[0] = get<double>(in, "platen_y[0]");
  s.platen_y[1] = get<double>(in, "platen_y[1]");
  for (const auto& f : state_fields()) {
    const auto len = get<std::uint32_t>(in, "field name length");
    if (len != std::strlen(f.name))
      throw std::runtime_error(std::string("checkpoint field mismatch: expected ") + f.name);
    std::string name(len, '\0');
    if (!in.read(name.data(), len) || name != f.name)
      throw std::runtime_error(std::string("checkpoint field mismatch: expected ") + f.name);
    read_doubles(in, n, s.*f.member, f.name);
  }
  check_state_values(s);
  return s;
}

}  // namespace rockfrac
