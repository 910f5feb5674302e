#include "app/run/checkpoint.h"

#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <streambuf>
#include <tuple>
#include <type_traits>

#include "app/sys/atomic_file.h"
#include "app/sys/resources.h"

namespace rockfrac::app {

namespace fs = std::filesystem;

namespace {

// Format 4: the tracker's first gap, damage onset and platen balance (issue 11). 3: the header
// below and a crc32 of the payload. 2: PeakRecord::strain_rate.
constexpr char kMagicPrefix[] = "rockfrac run checkpoint ";
constexpr int kFormat = 4;
constexpr std::size_t kHeaderBytes = sizeof kMagicPrefix - 1 + 2 + 8 + 4;  // magic "3\n", size, crc

// Caps of the app's strings: far above any real value, far below what would hurt.
constexpr std::uint64_t kMaxShortText = 4096;        // version, scenario file, VTK file names
constexpr std::uint64_t kMaxConfigText = 64u << 20;  // the dumped configuration [bytes]

[[noreturn]] void fail_field(const char* field, const std::string& problem) {
  throw CheckpointError(std::string(field) + ": " + problem);
}

std::string magic() { return kMagicPrefix + std::to_string(kFormat) + "\n"; }

std::string number_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::uint32_t crc_of(std::string_view bytes) {
  return static_cast<std::uint32_t>(crc32_z(
      crc32_z(0, nullptr, 0), reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()));
}

// Host-order binary records (the engine's state checkpoint is host order too).
class Writer {
 public:
  explicit Writer(std::ostream& out) : out_(out) {}
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.write(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void put(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    out_.write(s.data(), static_cast<std::streamsize>(s.size()));
  }

 private:
  std::ostream& out_;
};

// Reads the payload in memory; every read is bounds-checked and every count is checked
// against the bytes left before anything is sized by it.
class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}
  template <class T>
  T get(const char* what) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (left() < sizeof(T)) fail(what, "truncated");
    T v;
    std::memcpy(&v, bytes_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  double finite(const char* what) {
    const double v = get<double>(what);
    if (!std::isfinite(v)) fail(what, number_text(v) + " is not finite");
    return v;
  }
  std::string text(const char* what, std::uint64_t limit) {
    const auto n = get<std::uint64_t>(what);
    if (n > limit) fail(what, "length " + std::to_string(n) + " above " + std::to_string(limit));
    if (n > left()) fail(what, "truncated");
    std::string s(bytes_.substr(at_, n));
    at_ += n;
    if (s.find('\0') != std::string::npos) fail(what, "holds a NUL byte");
    return s;
  }
  // A record count, each record at least `record_bytes` long.
  std::size_t count(const char* what, std::size_t record_bytes) {
    const auto n = get<std::uint64_t>(what);
    if (n > left() / record_bytes)
      fail(what, std::to_string(n) + " records announced, the file holds at most " +
                     std::to_string(left() / record_bytes));
    return static_cast<std::size_t>(n);
  }
  std::size_t left() const { return bytes_.size() - at_; }
  std::string_view rest() const { return bytes_.substr(at_); }

 private:
  [[noreturn]] void fail(const char* what, const std::string& problem) const {
    fail_field(what, problem + " (payload byte " + std::to_string(at_) + ")");
  }
  std::string_view bytes_;
  std::size_t at_ = 0;
};

// An istream over bytes in memory, for engine/state.h read_state.
class MemoryBuffer : public std::streambuf {
 public:
  explicit MemoryBuffer(std::string_view bytes) {
    char* p = const_cast<char*>(bytes.data());  // never written: a read-only get area
    setg(p, p, p + bytes.size());
  }
  std::size_t unread() const { return static_cast<std::size_t>(egptr() - gptr()); }
};

void put_crack(Writer& w, const CrackRecord& c) {
  w.put(static_cast<std::uint8_t>(c.found));
  for (const double v : {c.time, c.nominal_strain, c.force}) w.put(v);
  w.put(c.step);
  w.put(static_cast<std::int32_t>(c.particles));
}

void put_tracker(Writer& w, const TrackerState& t) {
  const PeakRecord& p = t.peak;
  for (const double v :
       {p.force, p.stress, p.time, p.nominal_strain, p.mean_pressure, p.strain_rate})
    w.put(v);
  w.put(p.step);
  put_crack(w, t.first_crack);
  put_crack(w, t.first_gap);
  const OnsetRecord& o = t.onset;
  w.put(static_cast<std::uint8_t>(o.found));
  for (const double v : {o.time, o.nominal_strain, o.force, o.x, o.y, o.distance_over_width})
    w.put(v);
  w.put(o.step);
  w.put(static_cast<std::int32_t>(o.particles));
  w.put(t.balance.max_difference);
  w.put(t.balance.max_difference_to_peak);
  w.put(std::string(stop_reason_name(t.stop)));
}

StopReason stop_reason(Reader& r) {
  const std::string name = r.text("the stop reason", kMaxShortText);
  const StopReason reason = stop_reason_from_name(name);
  if (reason == StopReason::none && name != stop_reason_name(StopReason::none))
    fail_field("the stop reason", "unknown reason '" + name + "'");
  return reason;
}

bool found_flag(Reader& r, const char* field) {
  const std::uint8_t found = r.get<std::uint8_t>(field);
  if (found > 1) fail_field(field, "found flag " + std::to_string(found));
  return found == 1;
}

CrackRecord get_crack(Reader& r, const char* field) {
  CrackRecord c;
  c.found = found_flag(r, field);
  for (double* v : {&c.time, &c.nominal_strain, &c.force}) *v = r.finite(field);
  c.step = r.get<std::int64_t>(field);
  c.particles = r.get<std::int32_t>(field);
  return c;
}

TrackerState get_tracker(Reader& r) {
  TrackerState t;
  PeakRecord& p = t.peak;
  for (double* v :
       {&p.force, &p.stress, &p.time, &p.nominal_strain, &p.mean_pressure, &p.strain_rate})
    *v = r.finite("the peak record");
  p.step = r.get<std::int64_t>("the peak record");
  t.first_crack = get_crack(r, "the crack record");
  t.first_gap = get_crack(r, "the gap record");
  OnsetRecord& o = t.onset;
  o.found = found_flag(r, "the onset record");
  for (double* v : {&o.time, &o.nominal_strain, &o.force, &o.x, &o.y, &o.distance_over_width})
    *v = r.finite("the onset record");
  o.step = r.get<std::int64_t>("the onset record");
  o.particles = r.get<std::int32_t>("the onset record");
  t.balance.max_difference = r.finite("the balance record");
  t.balance.max_difference_to_peak = r.finite("the balance record");
  t.stop = stop_reason(r);
  return t;
}

void put_row(Writer& w, const CurveRow& row) {
  for (const double v :
       {row.time, row.platen_displacement, row.nominal_strain, row.force_top, row.force_bottom,
        row.force_average, row.stress_average, row.mean_pressure, row.damaged_fraction,
        row.kinetic_energy, row.internal_energy, row.any_damage_fraction})
    w.put(v);
  w.put(row.step);
}

constexpr std::size_t kRowBytes = 12 * sizeof(double) + sizeof(std::int64_t);

CurveRow get_row(Reader& r) {
  CurveRow row;
  for (double* v :
       {&row.time, &row.platen_displacement, &row.nominal_strain, &row.force_top, &row.force_bottom,
        &row.force_average, &row.stress_average, &row.mean_pressure, &row.damaged_fraction,
        &row.kinetic_energy, &row.internal_energy, &row.any_damage_fraction})
    *v = r.finite("a curve row");
  row.step = r.get<std::int64_t>("a curve row");
  return row;
}

// ---------------------------------------------------------------- checks across fields

void require(bool ok, const char* field, const std::string& problem) {
  if (!ok) fail_field(field, problem);
}

void check_tracker(const TrackerState& t, const State& s) {
  require(t.peak.step >= -1 && t.peak.step <= s.step, "the peak record",
          "step " + std::to_string(t.peak.step) + " outside [-1, " + std::to_string(s.step) + "]");
  const CrackRecord& c = t.first_crack;
  require(c.step >= -1 && c.step <= s.step, "the crack record",
          "step " + std::to_string(c.step) + " outside [-1, " + std::to_string(s.step) + "]");
  require(c.particles >= 0 && static_cast<std::size_t>(c.particles) <= s.size(), "the crack record",
          "crack of " + std::to_string(c.particles) + " particles in a state of " +
              std::to_string(s.size()));
  // a gap counts pairs: at most 4 per particle (the 8 lattice neighbours, each pair once)
  for (const auto& [step, count, most, field] :
       {std::tuple{t.first_gap.step, t.first_gap.particles, 4 * s.size(), "the gap record"},
        std::tuple{t.onset.step, t.onset.particles, s.size(), "the onset record"}}) {
    require(step >= -1 && step <= s.step, field,
            "step " + std::to_string(step) + " outside [-1, " + std::to_string(s.step) + "]");
    require(count >= 0 && static_cast<std::size_t>(count) <= most, field,
            "count " + std::to_string(count) + " outside [0, " + std::to_string(most) + "]");
  }
}

void check_curves(const std::vector<CurveRow>& rows, const State& s) {
  const CurveRow* before = nullptr;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const CurveRow& row = rows[k];
    const std::string which = "row " + std::to_string(k) + ": ";
    require(row.step >= 0 && row.step <= s.step && (!before || row.step >= before->step),
            "a curve row",
            which + "step " + std::to_string(row.step) +
                " not in order or beyond the state's step " + std::to_string(s.step));
    require(row.time >= 0 && row.time <= s.time && (!before || row.time >= before->time),
            "a curve row",
            which + "time " + number_text(row.time) + " not in order or beyond the state's time " +
                number_text(s.time));
    for (const double f : {row.damaged_fraction, row.any_damage_fraction})
      require(f >= 0 && f <= 1, "a curve row",
              which + "damage fraction " + number_text(f) + " outside [0, 1]");
    before = &row;
  }
}

// "vtk/state_00012.vtu": relative, inside the run folder, printable (it goes into states.pvd).
bool plain_relative_name(const std::string& name) {
  if (name.empty() || name.front() == '/' || name.find("..") != std::string::npos) return false;
  for (const char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.' &&
        c != '/')
      return false;
  return true;
}

void check_vtk_index(const std::vector<VtkEntry>& entries, const State& s,
                     std::int64_t next_frame) {
  require(entries.size() <= static_cast<std::uint64_t>(next_frame), "the VTK index",
          std::to_string(entries.size()) + " files for " + std::to_string(next_frame) + " frames");
  for (const VtkEntry& e : entries) {
    require(e.time >= 0 && e.time <= s.time, "the VTK index",
            "time " + number_text(e.time) + " outside [0, " + number_text(s.time) + "]");
    require(plain_relative_name(e.file), "the VTK index",
            "file name '" + e.file + "' is not a plain relative path");
  }
}

void check_app_records(const RunCheckpoint& c) {
  require(c.next_frame >= 0, "the frame counter", std::to_string(c.next_frame) + " < 0");
  require(c.wall_seconds >= 0, "the wall time", number_text(c.wall_seconds) + " s < 0");
  require(c.sessions >= 1, "the session count", std::to_string(c.sessions) + " < 1");
  check_tracker(c.tracker, c.state);
  check_curves(c.curves, c.state);
  check_vtk_index(c.vtk_files, c.state, c.next_frame);
}

// The header: magic with the format number, payload size, payload crc32. Returns the payload.
std::string_view checked_payload(std::string_view bytes) {
  const std::string_view prefix(kMagicPrefix, sizeof kMagicPrefix - 1);
  if (bytes.substr(0, prefix.size()) != prefix)
    fail_field("the header", "not a rockfrac run checkpoint (bad magic)");
  const std::size_t end_of_line = bytes.find('\n', prefix.size());
  const std::string format(
      bytes.substr(prefix.size(), std::min<std::size_t>(end_of_line - prefix.size(), 16)));
  if (format != std::to_string(kFormat))
    fail_field("the header",
               "checkpoint format '" + format + "', this rockfrac reads format " +
                   std::to_string(kFormat) +
                   " only; resume it with the rockfrac version that wrote it, or start the run "
                   "again");
  if (bytes.size() < kHeaderBytes) fail_field("the header", "truncated");
  std::uint64_t size = 0;
  std::uint32_t stored_crc = 0;
  std::memcpy(&size, bytes.data() + kHeaderBytes - 12, sizeof size);
  std::memcpy(&stored_crc, bytes.data() + kHeaderBytes - 4, sizeof stored_crc);
  const std::string_view payload = bytes.substr(kHeaderBytes);
  if (size != payload.size())
    fail_field("the header", "announces " + std::to_string(size) +
                                 " payload bytes, the file "
                                 "holds " +
                                 std::to_string(payload.size()) +
                                 (size > payload.size() ? " (truncated)" : " (trailing data)"));
  const std::uint32_t crc = crc_of(payload);
  if (crc != stored_crc) {
    char text[96];
    std::snprintf(text, sizeof text, "crc32 %08x of the payload, the header says %08x", crc,
                  stored_crc);
    fail_field("the checksum", std::string(text) + ": the file is corrupt");
  }
  return payload;
}

State get_state(Reader& r) {
  MemoryBuffer buffer(r.rest());
  std::istream in(&buffer);
  State state;
  try {
    state = read_state(in);
  } catch (const std::runtime_error& e) {
    fail_field("the state", e.what());
  }
  if (buffer.unread() != 0)
    fail_field("the state", std::to_string(buffer.unread()) + " bytes after its last field");
  return state;
}

// The whole file, after checking that it is a regular file that fits in memory twice over
// (the bytes and the state decoded from them).
std::string read_checkpoint_bytes(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) fail_field("the file", "not a regular file");
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) fail_field("the file", ec.message());
  const std::optional<double> available = available_memory_bytes();  // app/sys/resources.h
  if (available && static_cast<double>(size) > *available / 2)
    fail_field("the file", std::to_string(size) + " bytes; reading it needs twice that, and " +
                               memory_text(*available) + " of memory are available");
  std::ifstream in(file, std::ios::binary);
  if (!in) fail_field("the file", "cannot open it");
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(size)))
    fail_field("the file", "could not read its " + std::to_string(size) + " bytes");
  return bytes;
}

}  // namespace

std::string encode_checkpoint(const RunCheckpoint& c) {
  std::ostringstream out;
  Writer w(out);
  w.put(c.version);
  w.put(c.scenario_file);
  w.put(c.config_toml);
  w.put(c.specimen_hash);
  w.put(c.next_frame);
  w.put(c.wall_seconds);
  w.put(static_cast<std::int32_t>(c.sessions));
  put_tracker(w, c.tracker);
  w.put(static_cast<std::uint64_t>(c.curves.size()));
  for (const CurveRow& row : c.curves) put_row(w, row);
  w.put(static_cast<std::uint64_t>(c.vtk_files.size()));
  for (const VtkEntry& e : c.vtk_files) {
    w.put(e.time);
    w.put(e.file);
  }
  write_state(out, c.state);
  if (!out) throw std::runtime_error("could not format the checkpoint");
  const std::string payload = std::move(out).str();
  std::string bytes = magic();
  const std::uint64_t size = payload.size();
  const std::uint32_t crc = crc_of(payload);
  bytes.append(reinterpret_cast<const char*>(&size), sizeof size);
  bytes.append(reinterpret_cast<const char*>(&crc), sizeof crc);
  bytes += payload;
  return bytes;
}

RunCheckpoint decode_checkpoint(std::string_view bytes) {
  Reader r(checked_payload(bytes));
  RunCheckpoint c;
  c.version = r.text("the version", kMaxShortText);
  c.scenario_file = r.text("the scenario file", kMaxShortText);
  c.config_toml = r.text("the configuration", kMaxConfigText);
  c.specimen_hash = r.get<std::uint64_t>("the specimen hash");
  c.next_frame = r.get<std::int64_t>("the frame counter");
  c.wall_seconds = r.finite("the wall time");
  c.sessions = r.get<std::int32_t>("the session count");
  c.tracker = get_tracker(r);
  c.curves.resize(r.count("the curve row count", kRowBytes));
  for (CurveRow& row : c.curves) row = get_row(r);
  c.vtk_files.resize(r.count("the VTK index", sizeof(double) + sizeof(std::uint64_t)));
  for (VtkEntry& e : c.vtk_files) {
    e.time = r.finite("the VTK index");
    e.file = r.text("the VTK index", kMaxShortText);
  }
  c.state = get_state(r);
  check_app_records(c);
  return c;
}

void write_checkpoint(const fs::path& file, const RunCheckpoint& c) {
  write_file_atomically(file, encode_checkpoint(c));
}

RunCheckpoint read_checkpoint(const fs::path& file) {
  try {
    return decode_checkpoint(read_checkpoint_bytes(file));
  } catch (const CheckpointError& e) {
    throw CheckpointError("checkpoint " + file.string() + ": " + e.what());
  }
}

}  // namespace rockfrac::app
