// Measured quantities of a run (docs/engine.md §5.5, §5.7, §5.8).
//   P_top = -F_top,y, P_bot = +F_bot,y, P_avg = (P_top + P_bot)/2   [N/m] compressive load
//   (tension: P_top = +F_top,y, P_bot = -F_bot,y, the tensile load; stress P / W)
//   Brazilian strength   sigma_t = 2 P / (pi D)  (Eq. 8, per unit thickness)
//   UCS stress           sigma_c = P / W
//   mean pressure        pbar = sum_i V_i p_c,i / sum_i V_i, p_c = -(sxx + syy)/3, V = m/rho
#pragma once

#include <array>

#include "engine/model.h"
#include "engine/scratch.h"
#include "engine/state.h"

namespace rockfrac {

struct PlatenReading {
  double time = 0.0;             // t_n of the forces [s]
  double displacement = 0.0;     // platen closure (tension: opening), both platens' travel [m]
  double nominal_strain = 0.0;   // closure / L [-]
  double force_top = 0.0;        // P_top, compressive positive [N/m]
  double force_bottom = 0.0;     // P_bot [N/m]
  double force_average = 0.0;    // P_avg [N/m]
  double stress = 0.0;           // 2 P_avg/(pi D) (Brazilian) or P_avg / W (UCS) [Pa]
};

// The platen reading of the last step (forces at its start time t_n).
PlatenReading read_platens(const Model& m, const Scratch& w);

// Strength measure of a load P for the model's test: 2P/(pi D) or P/W [Pa].
double stress_from_force(const Model& m, double force_per_thickness);

double kinetic_energy(const Model& m, const State& s);   // sum m v^2/2 [J/m]
double internal_energy(const Model& m, const State& s);  // sum m e [J/m]
std::array<double, 2> linear_momentum(const Model& m, const State& s);  // sum m v [kg/s]
// sum m (x vy - y vx) about the origin [kg m/s]
double angular_momentum(const Model& m, const State& s);
// Volume-weighted mean of p_c = -(sxx + syy)/3 (sigma_zz = 0) [Pa] (docs/engine.md §5.7)
double mean_pressure(const Model& m, const State& s);
// Fraction of particles with D >= threshold [-]
double damaged_fraction(const State& s, double threshold);

}  // namespace rockfrac
