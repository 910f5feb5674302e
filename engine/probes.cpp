#include "engine/probes.h"

#include <numbers>

namespace rockfrac {

double stress_from_force(const Model& m, double force) {
  switch (m.test) {
    case LoadingTest::brazilian:
      return m.strength_factor * 2.0 * force / (std::numbers::pi * m.loaded_width);
    case LoadingTest::ucs:
    case LoadingTest::tension: return force / m.loaded_width;
    case LoadingTest::none: return 0.0;
  }
  return 0.0;
}

PlatenReading read_platens(const Model& m, const Scratch& w) {
  const PlatenForces& f = w.platen_forces;
  PlatenReading r;
  r.time = f.time;
  r.displacement = f.closure;
  r.nominal_strain = m.nominal_length > 0.0 ? f.closure / m.nominal_length : 0.0;
  // compression tests: the compressive load; tension: the tensile load, both positive
  const double sign = m.test == LoadingTest::tension ? -1.0 : 1.0;
  r.force_top = -sign * f.force_y[0];
  r.force_bottom = sign * f.force_y[1];
  r.force_average = 0.5 * (r.force_top + r.force_bottom);
  r.stress = stress_from_force(m, r.force_average);
  return r;
}

double kinetic_energy(const Model& m, const State& s) {
  double sum = 0.0;
  for (int i = 0; i < m.particle_count; ++i)
    sum += 0.5 * m.mass[i] * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i]);
  return sum;
}

double internal_energy(const Model& m, const State& s) {
  double sum = 0.0;
  for (int i = 0; i < m.particle_count; ++i) sum += m.mass[i] * s.e[i];
  return sum;
}

std::array<double, 2> linear_momentum(const Model& m, const State& s) {
  std::array<double, 2> p = {0.0, 0.0};
  for (int i = 0; i < m.particle_count; ++i) {
    p[0] += m.mass[i] * s.vx[i];
    p[1] += m.mass[i] * s.vy[i];
  }
  return p;
}

double angular_momentum(const Model& m, const State& s) {
  double l = 0.0;
  for (int i = 0; i < m.particle_count; ++i)
    l += m.mass[i] * (s.x[i] * s.vy[i] - s.y[i] * s.vx[i]);
  return l;
}

double mean_pressure(const Model& m, const State& s) {
  double weighted = 0.0, volume = 0.0;
  for (int i = 0; i < m.particle_count; ++i) {
    const double v = m.mass[i] / s.rho[i];
    weighted += v * (-(s.sxx[i] + s.syy[i]) / 3.0);
    volume += v;
  }
  return volume > 0.0 ? weighted / volume : 0.0;
}

double damaged_fraction(const State& s, double threshold) {
  if (s.size() == 0) return 0.0;
  std::size_t count = 0;
  for (double d : s.damage) count += d >= threshold;
  return static_cast<double>(count) / static_cast<double>(s.size());
}

}  // namespace rockfrac
