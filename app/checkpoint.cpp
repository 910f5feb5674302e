#include "app/checkpoint.h"

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "app/atomic_file.h"

namespace rockfrac::app {

namespace {

constexpr char kMagic[] = "rockfrac run checkpoint 2\n";  // 2: PeakRecord::strain_rate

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

class Reader {
 public:
  explicit Reader(std::istream& in) : in_(in) {}
  template <class T>
  T get(const char* what) {
    T v{};
    if (!in_.read(reinterpret_cast<char*>(&v), sizeof v)) fail(what);
    return v;
  }
  std::string text(const char* what) {
    const auto n = get<std::uint64_t>(what);
    if (n > (1u << 30)) fail(what);
    std::string s(n, '\0');
    if (!in_.read(s.data(), static_cast<std::streamsize>(n))) fail(what);
    return s;
  }
  std::uint64_t count(const char* what, std::uint64_t limit) {
    const auto n = get<std::uint64_t>(what);
    if (n > limit) fail(what);
    return n;
  }

 private:
  [[noreturn]] void fail(const char* what) {
    throw std::runtime_error(std::string("truncated or corrupt at ") + what);
  }
  std::istream& in_;
};

void put_tracker(Writer& w, const TrackerState& t) {
  const PeakRecord& p = t.peak;
  for (const double v :
       {p.force, p.stress, p.time, p.nominal_strain, p.mean_pressure, p.strain_rate})
    w.put(v);
  w.put(p.step);
  const CrackRecord& c = t.first_crack;
  w.put(static_cast<std::uint8_t>(c.found));
  for (const double v : {c.time, c.nominal_strain, c.force}) w.put(v);
  w.put(c.step);
  w.put(static_cast<std::int32_t>(c.particles));
  w.put(std::string(stop_reason_name(t.stop)));
}

TrackerState get_tracker(Reader& r) {
  TrackerState t;
  PeakRecord& p = t.peak;
  for (double* v :
       {&p.force, &p.stress, &p.time, &p.nominal_strain, &p.mean_pressure, &p.strain_rate})
    *v = r.get<double>("the peak record");
  p.step = r.get<std::int64_t>("the peak record");
  CrackRecord& c = t.first_crack;
  c.found = r.get<std::uint8_t>("the crack record") != 0;
  for (double* v : {&c.time, &c.nominal_strain, &c.force}) *v = r.get<double>("the crack record");
  c.step = r.get<std::int64_t>("the crack record");
  c.particles = r.get<std::int32_t>("the crack record");
  t.stop = stop_reason_from_name(r.text("the stop reason"));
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

CurveRow get_row(Reader& r) {
  CurveRow row;
  for (double* v :
       {&row.time, &row.platen_displacement, &row.nominal_strain, &row.force_top, &row.force_bottom,
        &row.force_average, &row.stress_average, &row.mean_pressure, &row.damaged_fraction,
        &row.kinetic_energy, &row.internal_energy, &row.any_damage_fraction})
    *v = r.get<double>("a curve row");
  row.step = r.get<std::int64_t>("a curve row");
  return row;
}

}  // namespace

void write_checkpoint(const std::filesystem::path& file, const RunCheckpoint& c) {
  write_file_atomically(file, [&](std::ostream& out) {
    out.write(kMagic, sizeof kMagic - 1);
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
  });
}

RunCheckpoint read_checkpoint(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open the checkpoint " + file.string());
  try {
    char magic[sizeof kMagic - 1];
    if (!in.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof magic) != 0)
      throw std::runtime_error("not a rockfrac run checkpoint (bad magic)");
    Reader r(in);
    RunCheckpoint c;
    c.version = r.text("the version");
    c.scenario_file = r.text("the scenario file");
    c.config_toml = r.text("the configuration");
    c.specimen_hash = r.get<std::uint64_t>("the specimen hash");
    c.next_frame = r.get<std::int64_t>("the frame counter");
    c.wall_seconds = r.get<double>("the wall time");
    c.sessions = r.get<std::int32_t>("the session count");
    c.tracker = get_tracker(r);
    c.curves.resize(r.count("the curve row count", 1u << 28));
    for (CurveRow& row : c.curves) row = get_row(r);
    c.vtk_files.resize(r.count("the VTK index", 1u << 24));
    for (VtkEntry& e : c.vtk_files) {
      e.time = r.get<double>("the VTK index");
      e.file = r.text("the VTK index");
    }
    c.state = read_state(in);
    return c;
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("checkpoint " + file.string() + ": " + e.what());
  }
}

}  // namespace rockfrac::app
