// Stages of the SPH step (docs/engine.md §6). Equations by section:
//   3.2 continuity      drho_i/dt = sum_j m_j v_ij . grad_i W_ij
//   3.3 momentum        dv_i/dt   = sum_j m_j (sig_i/rho_i^2 + sig_j/rho_j^2 - Pi_ij I) . grad_i
//   W_ij 3.4 vel. gradient   L_i       = -sum_j (m_j/rho_j) v_ij (x) grad_i W_ij 3.5 stress rate
//   plane-stress Hooke on sym(L) + Jaumann terms with omega = skew(L) 3.6 art. viscosity  Pi_ij =
//   (-alpha cbar mu + beta mu^2)/rhobar, mu = h v.x/(r^2 + eta^2 h^2) 3.7 energy          de_i/dt =
//   -(sig_i/rho_i^2) : sum_j m_j v_ij (x) grad_i W_ij
//                                  + 1/2 sum_j m_j Pi_ij v_ij . grad_i W_ij
//   3.8 cons. smoothing f_i += alpha_cs sum_j 2 m_j/(rho_i + rho_j) (f_j - f_i) W_ij
//   5.4 mirror ghosts, 5.5 platen reaction
// The energy equation uses sig_i/rho_i^2 (not sig_i:L_i/rho_i): it is the exact counterpart of
// the momentum equation, so sum m (v^2/2 + e) is conserved by the semi-discrete equations
// even where neighbouring densities differ (heterogeneous minerals).
#include "engine/stages.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "engine/jaws.h"
#include "engine/kernel_correction.h"
#include "engine/step.h"

namespace rockfrac::stages {

namespace {

// Call f(Range) once per OpenMP thread on a static contiguous partition of [0, n).
template <class F>
void for_each_chunk(int n, F&& f) {
#pragma omp parallel
  {
    const long t = omp_get_thread_num(), threads = omp_get_num_threads();
    f(Range{static_cast<int>(n * t / threads), static_cast<int>(n * (t + 1) / threads)});
  }
}

bool finite(double v) { return std::isfinite(v); }

}  // namespace

void predict_to_full_step(const Model& m, const State& s, Scratch& w) {
  const int n = m.particle_count;
  const double half_dt = s.step > 0 ? 0.5 * m.dt : 0.0;  // Q* = Q^0 at n = 0
  PairInputs& p = w.pair;
  // one parallel region for the three passes (each particle's own entries only)
  for_each_chunk(n, [&](Range r) {
    for (int i = r.begin; i < r.end; ++i) {
      p.x[i] = s.x[i];
      p.y[i] = s.y[i];
      p.vx[i] = s.vx[i] + half_dt * s.rate_vx[i];
      p.vy[i] = s.vy[i] + half_dt * s.rate_vy[i];
      p.rho[i] = s.rho[i] + half_dt * s.rate_rho[i];
      p.sxx[i] = s.sxx[i] + half_dt * s.rate_sxx[i];
      p.syy[i] = s.syy[i] + half_dt * s.rate_syy[i];
      p.sxy[i] = s.sxy[i] + half_dt * s.rate_sxy[i];
    }
    m.material->project(s, StressSpan{p.sxx.data(), p.syy.data(), p.sxy.data()}, r);
    for (int i = r.begin; i < r.end; ++i) {
      const double inv_rho2 = 1.0 / (p.rho[i] * p.rho[i]);
      p.sxx_rho2[i] = p.sxx[i] * inv_rho2;
      p.syy_rho2[i] = p.syy[i] * inv_rho2;
      p.sxy_rho2[i] = p.sxy[i] * inv_rho2;
      p.volume[i] = p.mass[i] / p.rho[i];
    }
  });
}

namespace {

// Largest particle displacement plus platen travel since the candidate rows were built [m];
// for curved jaws scaled by (1 + k)/2, k the ghosts' stretch (jaws.h ghost_stretch), so that
// the rebuild test "travel >= skin/2" still bounds every pair's change of distance by the skin.
// The lattice-continuing ghosts extrapolated at a row's end (1.5 f_i - 0.5 f_back) move up to
// twice the largest displacement: k = 2.
double travel_since_rebuild(const Model& m, const State& s, const CandidateRows& c) {
  double moved2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : moved2)
  for (int i = 0; i < m.particle_count; ++i) {
    const double dx = s.x[i] - c.x[i], dy = s.y[i] - c.y[i];
    moved2 = std::max(moved2, dx * dx + dy * dy);
  }
  const double travel = std::sqrt(moved2) + std::max(std::abs(s.platen_y[0] - c.platen_y[0]),
                                                      std::abs(s.platen_y[1] - c.platen_y[1]));
  if (!m.platens.ghost_back.empty()) return 1.5 * travel;
  if (!m.platens.curved) return travel;
  return 0.5 * (1.0 + jaws::ghost_stretch(m, m.kernel.support() + c.skin)) * travel;
}

// Ghost items of the particles within `reach` of a platen plane, ascending (serial: the list
// must not depend on the thread count; O(n) compares at a rebuild only).
void choose_ghosts(const Model& m, const State& s, double reach, WallGhosts& g) {
  g.active.clear();  // keeps its capacity (2n): no allocation
  if (!m.platens.enabled) return;
  const int n = m.particle_count;
  if (m.platens.curved) {  // within reach of the jaw's arc (jaws.h)
    const jaws::JawCircle top = jaws::jaw_circle(m, 0, s.platen_y[0]);
    const jaws::JawCircle bottom = jaws::jaw_circle(m, 1, s.platen_y[1]);
    for (int i = 0; i < n; ++i) {
      if (jaws::depth_inside(top, s.x[i], s.y[i]) < reach) g.active.push_back(ghost_item(n, i, 0));
      if (jaws::depth_inside(bottom, s.x[i], s.y[i]) < reach)
        g.active.push_back(ghost_item(n, i, 1));
    }
    return;
  }
  for (int i = 0; i < n; ++i) {
    if (s.platen_y[0] - s.y[i] < reach) g.active.push_back(ghost_item(n, i, 0));
    if (s.y[i] - s.platen_y[1] < reach) g.active.push_back(ghost_item(n, i, 1));
  }
}

// The ghosts of the curved jaws (jaws.h mirror_in_jaw, contact_weight); the flat planes' are in
// make_wall_ghosts.
void mirror_in_jaws(const Model& m, const State& s, Scratch& w) {
  const int n = m.particle_count;
  const std::vector<int>& active = w.ghosts.active;
  PairInputs& p = w.pair;
  const jaws::JawCircle jaw[2] = {jaws::jaw_circle(m, 0, s.platen_y[0]),
                                  jaws::jaw_circle(m, 1, s.platen_y[1])};
  const double wall_vy[2] = {m.platens.velocity(0, s.time), m.platens.velocity(1, s.time)};
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < active.size(); ++k) {
    const int g = active[k], i = (g - n) / 2, wall = (g - n) % 2;
    const jaws::Mirror image =
        jaws::mirror_in_jaw(jaw[wall], m.platens.sticking, wall_vy[wall], p.x[i], p.y[i], p.vx[i],
                            p.vy[i], p.sxx_rho2[i], p.syy_rho2[i], p.sxy_rho2[i]);
    p.x[g] = image.x;
    p.y[g] = image.y;
    p.vx[g] = image.vx;
    p.vy[g] = image.vy;
    p.rho[g] = p.rho[i];
    p.sxx_rho2[g] = image.sxx;
    p.syy_rho2[g] = image.syy;
    p.sxy_rho2[g] = image.sxy;
    // only the particles touching the jaw are held by it (jaws.h contact_weight)
    const double weight = jaws::contact_weight(image.depth, m.spacing, m.platens.jaw_contact_gap);
    p.volume[g] = weight * p.volume[i];
    p.mass[g] = weight * p.mass[i];
    p.sound_speed[g] = p.sound_speed[i];
  }
}

// The flat planes' ghosts that continue the hexagonal lattice (Platens::ghost_partner,
// docs/engine.md §5.4): ghost g of particle i is the mirror image of the midpoint of i and its
// row partner q, with the pair's mean fields (mass, volume, density, sound speed, velocity and
// sigma / rho^2), mirrored as the plain ghost's are. At a row's end the midpoint and the
// kinematics (position, velocity) are extrapolated linearly from i and its neighbour on the other
// side, 1.5 f_i - 0.5 f_back, and the other fields are i's. Both are exact for the linear fields
// of a uniform strain, so the ghosts carry the lateral expansion of the lattice they continue.
void continue_lattice_in_planes(const Model& m, const State& s, PairInputs& p,
                                const std::vector<int>& active, const double (&wall_vy)[2],
                                double shear_sign) {
  const int n = m.particle_count;
  const Platens& platens = m.platens;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < active.size(); ++k) {
    const int g = active[k], i = (g - n) / 2, wall = (g - n) % 2;
    const int partner = platens.ghost_partner[i], back = platens.ghost_back[i];
    const int q = partner >= 0 ? partner : i;  // the fields other than the kinematics
    // f at the ghost's site from the two particles either side (or from i and back)
    auto site_value = [&](const std::vector<double>& f) {
      if (partner >= 0) return 0.5 * (f[i] + f[partner]);
      if (back >= 0) return 1.5 * f[i] - 0.5 * f[back];
      return f[i];
    };
    auto mean = [&](const std::vector<double>& f) { return 0.5 * (f[i] + f[q]); };
    p.x[g] = partner < 0 && back < 0 ? p.x[i] + platens.ghost_glide[i] : site_value(p.x);
    p.y[g] = 2.0 * s.platen_y[wall] - site_value(p.y);
    p.vx[g] = platens.sticking ? -site_value(p.vx) : site_value(p.vx);
    p.vy[g] = 2.0 * wall_vy[wall] - site_value(p.vy);
    p.rho[g] = mean(p.rho);
    p.sxx_rho2[g] = mean(p.sxx_rho2);
    p.syy_rho2[g] = mean(p.syy_rho2);
    p.sxy_rho2[g] = shear_sign * mean(p.sxy_rho2);
    p.volume[g] = mean(p.volume);
    p.mass[g] = mean(p.mass);
    p.sound_speed[g] = mean(p.sound_speed);
  }
}

}  // namespace

void make_wall_ghosts(const Model& m, const State& s, Scratch& w) {
  CandidateRows& c = w.candidates;
  const double travel = c.valid ? travel_since_rebuild(m, s, c) : 0.0;
  c.rebuild_due = !c.valid || travel >= 0.5 * c.skin;
  // a rebuild in this step's neighbour stage starts the travel again from 0 (a NaN travel
  // keeps no row whole)
  c.keep_all_below = (1.0 - 1e-9) * m.kernel.support() - 2.0 * (c.rebuild_due ? 0.0 : travel);
  if (c.rebuild_due) {
    choose_ghosts(m, s, m.kernel.support() + c.skin, w.ghosts);
    c.platen_y[0] = s.platen_y[0];
    c.platen_y[1] = s.platen_y[1];
  }
  if (m.platens.curved) return mirror_in_jaws(m, s, w);
  const int n = m.particle_count;
  const std::vector<int>& active = w.ghosts.active;
  PairInputs& p = w.pair;
  const double wall_vy[2] = {m.platens.velocity(0, s.time), m.platens.velocity(1, s.time)};
  const double shear_sign = m.platens.sticking ? 1.0 : -1.0;
  if (!m.platens.ghost_partner.empty())
    return continue_lattice_in_planes(m, s, p, active, wall_vy, shear_sign);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < active.size(); ++k) {
    const int g = active[k], i = (g - n) / 2, wall = (g - n) % 2;
    p.x[g] = p.x[i];
    p.y[g] = 2.0 * s.platen_y[wall] - p.y[i];
    // free slip: tangential velocity copied; sticking: mirrored about the (still) platen
    p.vx[g] = m.platens.sticking ? -p.vx[i] : p.vx[i];
    p.vy[g] = 2.0 * wall_vy[wall] - p.vy[i];
    p.rho[g] = p.rho[i];
    p.sxx_rho2[g] = p.sxx_rho2[i];
    p.syy_rho2[g] = p.syy_rho2[i];
    p.sxy_rho2[g] = shear_sign * p.sxy_rho2[i];
    p.volume[g] = p.volume[i];
    p.mass[g] = p.mass[i];
    p.sound_speed[g] = p.sound_speed[i];
  }
}

namespace {

// CandidateRows::reach of rows [0, n): sqrt of each row's largest r^2 at the rebuild, +inf where
// one is NaN (std::max would drop it).
void measure_reach(const double* x, const double* y, const IndexRows& rows,
                   std::vector<double>& reach, int n) {
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const int* cand = rows.index.data() + static_cast<std::size_t>(i) * rows.stride;
    double farthest2 = 0.0;
    bool nan = false;
    for (int k = 0; k < rows.count[i]; ++k) {
      const double dx = x[i] - x[cand[k]], dy = y[i] - y[cand[k]];
      const double r2 = dx * dx + dy * dy;
      nan |= std::isnan(r2);
      farthest2 = std::max(farthest2, r2);
    }
    reach[i] = nan ? std::numeric_limits<double>::infinity() : std::sqrt(farthest2);
  }
}

// Bin reals and active ghosts and build the candidate rows (2h + skin), growing them if
// particles compacted beyond their capacity (rare; counted).
void rebuild_candidates(const Model& m, Scratch& w) {
  const int n = m.particle_count;
  CandidateRows& c = w.candidates;
  c.binned.resize(n);  // capacity 3n reserved: no allocation
  for (int i = 0; i < n; ++i) c.binned[i] = i;
  c.binned.insert(c.binned.end(), w.ghosts.active.begin(), w.ghosts.active.end());
  w.grid.bin(w.pair.x.data(), w.pair.y.data(), c.binned.data(), static_cast<int>(c.binned.size()));
  const double radius = m.kernel.support() + c.skin;
  for (;;) {
    const int longest =
        find_candidates(w.grid, w.pair.x.data(), w.pair.y.data(), radius, c.rows, Range{0, n});
    if (longest <= c.rows.stride) break;
    c.rows.reserve(n, std::max(2 * c.rows.stride, longest));
    w.neighbours.reserve(n, c.rows.stride);  // neighbour rows are subsets of candidate rows
    ++w.neighbours.regrowths;
  }
  measure_reach(w.pair.x.data(), w.pair.y.data(), c.rows, c.reach, n);
  std::copy(w.pair.x.begin(), w.pair.x.begin() + n, c.x.begin());
  std::copy(w.pair.y.begin(), w.pair.y.begin() + n, c.y.begin());
  c.valid = true;
  ++c.rebuilds;
}

}  // namespace

void find_pair_neighbours(const Model& m, Scratch& w) {
  if (w.candidates.rebuild_due) rebuild_candidates(m, w);
}

namespace {

// Two doubles, one per lane (GCC/Clang vector extension: SSE2, so any x86-64). Each lane does
// the operations of the scalar expression it stands for, in the same order (no fused
// multiply-add: -ffp-contract=off), so its results are bitwise those of the scalar code. Pairing
// x with y halves the accumulators the pair loop keeps in registers (issue 12).
using Double2 = double __attribute__((vector_size(16)));

double lane_sum(Double2 v) { return v[0] + v[1]; }          // v_x + v_y
Double2 swapped(Double2 v) { return Double2{v[1], v[0]}; }  // (v_y, v_x)

// --- Per-item terms of the options, computed before the pair sums (they are read for the
// neighbour j, so every item, real or ghost, needs them first; prepare_pair_terms below). These
// are compiled once, outside the instruction-set variants; bonet_lok's pre-pass over the
// neighbours (correct_rows) is compiled into both, which give the same bits.

// B_k = sigma_k C_k [Pa] of item k, the stress times the gradient correction (bonet_lok).
void store_corrected_stress(PairInputs& p, int k, double sxx, double syy, double sxy,
                            const Matrix2& c) {
  p.bxx[k] = sxx * c.xx + sxy * c.yx;
  p.bxy[k] = sxx * c.xy + sxy * c.yy;
  p.byx[k] = sxy * c.xx + syy * c.yx;
  p.byy[k] = sxy * c.xy + syy * c.yy;
}

// R_k of item k from its sigma / rho^2 (reals and ghosts alike: the ghost stage has set the
// ghosts' sigma / rho^2, whatever kind of mirror they are).
void store_artificial_stress(const Model& m, PairInputs& p, int k) {
  artificial_stress(m.solver.artificial_stress, p.sxx_rho2[k], p.syy_rho2[k], p.sxy_rho2[k],
                    p.rxx[k], p.ryy[k], p.rxy[k]);
}

// The platen ghosts' correction: item g = n + 2 i + wall (scratch.h ghost_item) is particle i
// mirrored in a horizontal plane, so its M is Q M_i Q with Q = diag(1, -1), and C_g = Q C_i Q;
// its B from its own stress sigma_g = (sigma / rho^2)_g rho_g^2 (free slip or sticking).
void correct_ghost(const Model& m, const Scratch& sc, PairInputs& p, int g) {
  const int i = (g - m.particle_count) / 2;
  const Matrix2 c{sc.cxx[i], -sc.cxy[i], -sc.cyx[i], sc.cyy[i]};
  const double rho2 = p.rho[g] * p.rho[g];
  store_corrected_stress(p, g, p.sxx_rho2[g] * rho2, p.syy_rho2[g] * rho2,
                         p.sxy_rho2[g] * rho2, c);
}

// --- The pair sums.

// Neighbour row i as stored by the pre-pass (bonet_lok), handed to on_pair like select_row.
template <class OnPair>
[[gnu::always_inline]] inline void for_each_listed_neighbour(const NeighbourList& nb,
                                                             const double* x, const double* y,
                                                             const CubicSplineKernel kernel,
                                                             int i, OnPair&& on_pair) {
  const int row = i * nb.stride;
  for (int k = row; k < row + nb.count[i]; ++k) {
    const int j = nb.index[k];
    const double dx = x[i] - x[j], dy = y[i] - y[j];
    double w, gradient;
    kernel.evaluate(std::sqrt(dx * dx + dy * dy), w, gradient);
    on_pair(j, dx, dy, w, gradient);
  }
}

// What row i sums over its neighbours. Vectors are (x, y) pairs: the acceleration, the rows
// (L_xx, L_xy) and (L_yx, L_yy) of L and of M, the platen reactions / m_i.
struct RowSums {
  double drho = 0, de = 0;
  Double2 accel = {0, 0}, l_x = {0, 0}, l_y = {0, 0};
  Double2 m_x = {0, 0}, m_y = {0, 0};     // rows of M_i (randles_libersky only)
  Double2 top = {0, 0}, bottom = {0, 0};
};

// Particle i's own values the pair terms read. s_i: the diagonal of sigma_i / rho_i^2; b_i,
// b_off_i: (B_xx, B_yy) and (B_xy, B_yx) of bonet_lok; r_i: (R_xx, R_yy) of the artificial
// stress.
struct RowOwn {
  Double2 v_i, s_i, b_i, b_off_i, r_i;
  double sxyi, rhoi, inv_rhoi, ci, rxyi;
};

// Per-row constants: h, eta^2 h^2, the viscosity coefficients, 1 / W(dx) and n of the
// artificial stress.
struct PairConstants {
  int n;
  double h, eta2, alpha, beta, inv_w_dx;
  int as_exponent;
};

// One pair (i, j): continuity, velocity gradient, momentum with viscosity and the options,
// energy, platen reaction. Without options, the arithmetic is exactly that of the
// uncorrected solver.
template <KernelCorrection kCorrection, bool kArtificialStress>
[[gnu::always_inline]] inline void add_pair(RowSums& a, const RowOwn& o, const PairConstants& k,
                                            const PairInputs& p, int j, double dx, double dy,
                                            double w_ij, double gradient) {
  constexpr bool kBonetLok = kCorrection == KernelCorrection::bonet_lok;
  const Double2 d = {dx, dy};  // x_i - x_j
  const Double2 gw = gradient * d;
  const Double2 v_ij = o.v_i - Double2{p.vx[j], p.vy[j]};
  const double mj = p.mass[j], vj = p.volume[j];
  const double v_dot_gw = lane_sum(v_ij * gw);

  if constexpr (kCorrection == KernelCorrection::none) a.drho += mj * v_dot_gw;
  const Double2 vj_v_ij = vj * v_ij;
  a.l_x -= vj_v_ij[0] * gw;  // L_xb -= vj vx_ij gw_b
  a.l_y -= vj_v_ij[1] * gw;  // L_yb -= vj vy_ij gw_b
  if constexpr (kCorrection == KernelCorrection::randles_libersky) {  // x_j - x_i = -(dx, dy)
    const Double2 vj_d = vj * d;
    a.m_x -= vj_d[0] * gw;
    a.m_y -= vj_d[1] * gw;
  }

  double visc = 0.0;  // Pi_ij [Pa m^6/kg^2 = m^2/s^2 / (kg/m^3)]
  const double v_dot_x = lane_sum(v_ij * d);
  if (v_dot_x < 0.0) {
    const double mu = k.h * v_dot_x / (dx * dx + dy * dy + k.eta2);
    visc = (-k.alpha * 0.5 * (o.ci + p.sound_speed[j]) * mu + k.beta * mu * mu) /
           (0.5 * (o.rhoi + p.rho[j]));
  }
  Double2 f;
  if constexpr (kBonetLok) {  // (V_j / rho_i) (B_i + B_j) grad W - m_j Pi grad W
    const Double2 b_diag = o.b_i + Double2{p.bxx[j], p.byy[j]};
    const Double2 b_off = o.b_off_i + Double2{p.bxy[j], p.byx[j]};
    f = (vj * o.inv_rhoi) * (b_diag * gw + b_off * swapped(gw)) - (mj * visc) * gw;
    a.de += 0.5 * mj * visc * v_dot_gw;  // the stress power sigma_i : L_i / rho_i after the row
  } else {
    const Double2 t_diag = o.s_i + Double2{p.sxx_rho2[j], p.syy_rho2[j]} - visc;  // txx, tyy
    const double txy = o.sxyi + p.sxy_rho2[j];
    // (txx gwx + txy gwy, tyy gwy + txy gwx): the momentum pair term
    f = mj * (t_diag * gw + txy * swapped(gw));
    const Double2 s_v_gw = o.s_i * v_ij * gw;  // (sxx vx_ij gwx, syy vy_ij gwy)
    const double shear = o.sxyi * lane_sum(v_ij * swapped(gw));  // sxy (vx_ij gwy + vy_ij gwx)
    a.de += -mj * (s_v_gw[0] + shear + s_v_gw[1]) + 0.5 * mj * visc * v_dot_gw;
  }
  if constexpr (kArtificialStress) {  // m_j f_ij^n (R_i + R_j) grad W, its work shared half-half
    const double fn = integer_power(w_ij * k.inv_w_dx, k.as_exponent);
    const Double2 r_diag = o.r_i + Double2{p.rxx[j], p.ryy[j]};
    const double rxy = o.rxyi + p.rxy[j];
    const Double2 f_as = (mj * fn) * (r_diag * gw + rxy * swapped(gw));
    f += f_as;
    a.de -= 0.5 * lane_sum(v_ij * f_as);
  }
  a.accel += f;
  if (j >= k.n) {  // a wall ghost (ghost_item): wall (j - n) % 2
    if ((j - k.n) % 2 == 0)
      a.top += f;
    else
      a.bottom += f;
  }
}

// --- Four pairs at a time (issue 12): the default pair sums (no kernel correction, no
// artificial stress) and those of bonet_lok without artificial stress, bitwise those of
// add_pair<none, false> and add_pair<bonet_lok, false>.
// - Double4 holds one pair (i, j) per lane. Each lane does add_pair's operations in the same
//   order. Both pieces of the kernel and the viscosity are computed, and each lane takes its own.
// - A neighbour's fields come from its packed record (Scratch::pair_records): three 4-lane loads
//   and a transpose, not eleven scattered loads and inserts.
// - The lanes' terms are transposed back and added to the row's sums one lane at a time, in
//   ascending j, four sums per vector add: each sum gets add_pair's terms in add_pair's order.
// So the rates are bitwise the pair-by-pair loop's (the golden hashes and the Determinism tests
// check it), with no branch on q or on the sign of v.x to mispredict.
// The 4-lane helpers (down to smooth_rows) are always inlined into the two variants below, so no
// Double4 crosses a call and GCC's note on the AVX calling convention (-Wpsabi) does not apply.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
using Double4 = double __attribute__((vector_size(32)));
using Lanes4 = long long __attribute__((vector_size(32)));  // shuffle masks

// The 4 x 4 transpose of the rows a, b, c, d (afterwards a holds their first elements, ...).
[[gnu::always_inline]] inline void transpose(Double4& a, Double4& b, Double4& c, Double4& d) {
  const Double4 t0 = __builtin_shuffle(a, b, Lanes4{0, 4, 2, 6});  // a0 b0 a2 b2
  const Double4 t1 = __builtin_shuffle(a, b, Lanes4{1, 5, 3, 7});  // a1 b1 a3 b3
  const Double4 t2 = __builtin_shuffle(c, d, Lanes4{0, 4, 2, 6});
  const Double4 t3 = __builtin_shuffle(c, d, Lanes4{1, 5, 3, 7});
  a = __builtin_shuffle(t0, t2, Lanes4{0, 1, 4, 5});
  b = __builtin_shuffle(t1, t3, Lanes4{0, 1, 4, 5});
  c = __builtin_shuffle(t0, t2, Lanes4{2, 3, 6, 7});
  d = __builtin_shuffle(t1, t3, Lanes4{2, 3, 6, 7});
}

[[gnu::always_inline]] inline Double4 load4(const double* from) {
  Double4 v;
  std::memcpy(&v, from, sizeof v);
  return v;
}

bool uses_pair_records(const Model& m) {
  return m.solver.kernel_correction != KernelCorrection::randles_libersky &&
         !(m.solver.artificial_stress > 0.0);
}

// Item k's record (scratch.h kPairRecordDoubles); its stress terms are B_k with bonet_lok
// (`corrected`), else sigma_k / rho_k^2.
void store_pair_record(const PairInputs& p, double* records, int k, bool corrected) {
  double* r = records + static_cast<std::size_t>(k) * kPairRecordDoubles;
  r[0] = p.x[k], r[1] = p.y[k], r[2] = p.vx[k], r[3] = p.vy[k];
  r[4] = p.mass[k], r[5] = p.volume[k], r[6] = p.rho[k], r[7] = p.sound_speed[k];
  if (corrected)
    r[8] = p.bxx[k], r[9] = p.byy[k], r[10] = p.bxy[k], r[11] = p.byx[k];
  else
    r[8] = p.sxx_rho2[k], r[9] = p.syy_rho2[k], r[10] = p.sxy_rho2[k], r[11] = 0.0;
}

// The records of the reals [r) and of this thread's share of the active ghosts; called by
// every thread of the pair sums' parallel region, which waits for all of them before any row.
void store_pair_records(Scratch& w, Range r, bool corrected) {
  double* records = w.pair_records.data();
  for (int i = r.begin; i < r.end; ++i) store_pair_record(w.pair, records, i, corrected);
  const std::vector<int>& active = w.ghosts.active;
#pragma omp for schedule(static) nowait
  for (std::size_t k = 0; k < active.size(); ++k)
    store_pair_record(w.pair, records, active[k], corrected);
#pragma omp barrier
}

// Four neighbours' fields, one neighbour per lane. The stress terms t are the record's last
// four: (sxx, syy, sxy) / rho^2 and 0, or (B_xx, B_yy, B_xy, B_yx) with bonet_lok.
struct FourNeighbours {
  Double4 x, y, vx, vy, m, vol, rho, c, t_xx, t_yy, t_xy, t_yx;
};

[[gnu::always_inline]] inline FourNeighbours load_neighbours(const double* records,
                                                             const int (&j)[4]) {
  Double4 a[4], b[4], c[4];
  for (int l = 0; l < 4; ++l) {
    const double* r = records + static_cast<std::size_t>(j[l]) * kPairRecordDoubles;
    a[l] = load4(r), b[l] = load4(r + 4), c[l] = load4(r + 8);
  }
  transpose(a[0], a[1], a[2], a[3]);
  transpose(b[0], b[1], b[2], b[3]);
  transpose(c[0], c[1], c[2], c[3]);
  return {a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], c[0], c[1], c[2], c[3]};
}

// Neighbour row i's items, select_row's choice (candidates with r^2 < (2h)^2, ascending), stored
// in `row` with their number in `count`. Where the row's reach says that every candidate is still
// within 2h (CandidateRows) they are all copied, and the candidate row is returned to be read
// (the copy's stores are not read back at once); else they are selected without a branch, every
// candidate written and the count moved on only for the chosen ones, and `row` is returned.
[[gnu::always_inline]] inline const int* select_row_items(const CandidateRows& c, const double* x,
                                                          const double* y, double support2,
                                                          int i, int* row, int& count) {
  const IndexRows& candidates = c.rows;
  const int* cand = candidates.index.data() + static_cast<std::size_t>(i) * candidates.stride;
  const int cand_count = candidates.count[i];
  if (c.reach[i] < c.keep_all_below) {
    std::copy(cand, cand + cand_count, row);
    count = cand_count;
    return cand;
  }
  const double xi = x[i], yi = y[i];
  int found = 0;
  for (int k = 0; k < cand_count; ++k) {
    const int j = cand[k];
    const double dx = xi - x[j], dy = yi - y[j];
    row[found] = j;
    found += !(dx * dx + dy * dy >= support2);  // as select_row: a NaN distance is kept
  }
  count = found;
  return row;
}

// The items of the row's group of four from entry `first` on, `lanes` (1-4) of them real: a full
// group's entries as they lie; a tail's unused lanes repeat its last item (and are never added).
[[gnu::always_inline]] inline void group_items(const int* row, int first, int lanes, int (&j)[4]) {
  if (lanes == 4)
    std::memcpy(j, row + first, sizeof j);
  else
    for (int l = 0; l < 4; ++l) j[l] = row[first + std::min(l, lanes - 1)];
}

// W_ij and (dW/dr)/r of four pairs at squared distances r2, each lane evaluate()'s bits.
[[gnu::always_inline]] inline void kernel_lanes_at(const CubicSplineKernel& kernel,
                                                   const Double4& r2, Double4& w_ij,
                                                   Double4& gradient) {
  const Double4 r = {std::sqrt(r2[0]), std::sqrt(r2[1]), std::sqrt(r2[2]), std::sqrt(r2[3])};
  kernel.evaluate_lanes(r, w_ij, gradient);
}

// The terms of four pairs, one per lane, as add_pair<kCorrection, false> computes them.
struct FourPairTerms {
  Double4 drho, de, fx, fy, lxx, lxy, lyx, lyy;
};

// Pairs (i, j[l]): W_ij into w_ij, and their terms (add_pair<kCorrection, false>, line by
// line), kCorrection none or bonet_lok.
template <KernelCorrection kCorrection>
[[gnu::always_inline]] inline FourPairTerms four_pair_terms(const RowOwn& o,
                                                            const PairConstants& k,
                                                            const CubicSplineKernel& kernel,
                                                            const FourNeighbours& nj, double xi,
                                                            double yi, Double4& w_ij) {
  const Double4 dx = xi - nj.x, dy = yi - nj.y;  // x_i - x_j
  const Double4 r2 = dx * dx + dy * dy;
  Double4 gradient;
  kernel_lanes_at(kernel, r2, w_ij, gradient);
  const Double4 gwx = gradient * dx, gwy = gradient * dy;
  const Double4 vx = o.v_i[0] - nj.vx, vy = o.v_i[1] - nj.vy;  // v_ij
  const Double4 v_dot_gw = vx * gwx + vy * gwy;

  FourPairTerms t;
  if constexpr (kCorrection == KernelCorrection::none) t.drho = nj.m * v_dot_gw;
  const Double4 vj_vx = nj.vol * vx, vj_vy = nj.vol * vy;
  t.lxx = vj_vx * gwx;
  t.lxy = vj_vx * gwy;
  t.lyx = vj_vy * gwx;
  t.lyy = vj_vy * gwy;

  const Double4 v_dot_x = vx * dx + vy * dy;
  const Double4 mu = k.h * v_dot_x / (r2 + k.eta2);
  const Double4 approaching =
      (-k.alpha * 0.5 * (o.ci + nj.c) * mu + k.beta * mu * mu) / (0.5 * (o.rhoi + nj.rho));
  const Double4 zero = {};
  const Double4 visc = v_dot_x < 0.0 ? approaching : zero;  // Pi_ij

  if constexpr (kCorrection == KernelCorrection::bonet_lok) {
    // (V_j / rho_i) (B_i + B_j) grad W - m_j Pi grad W; the density rate and the stress power
    // come after the row (store_row), so drho is not summed
    const Double4 scale = nj.vol * o.inv_rhoi;
    const Double4 bxx = o.b_i[0] + nj.t_xx, byy = o.b_i[1] + nj.t_yy;
    const Double4 bxy = o.b_off_i[0] + nj.t_xy, byx = o.b_off_i[1] + nj.t_yx;
    const Double4 m_visc = nj.m * visc;
    t.fx = scale * (bxx * gwx + bxy * gwy) - m_visc * gwx;
    t.fy = scale * (byy * gwy + byx * gwx) - m_visc * gwy;
    t.de = 0.5 * nj.m * visc * v_dot_gw;
    t.drho = zero;
  } else {
    const Double4 txx = o.s_i[0] + nj.t_xx - visc, tyy = o.s_i[1] + nj.t_yy - visc;
    const Double4 txy = o.sxyi + nj.t_xy;
    t.fx = nj.m * (txx * gwx + txy * gwy);
    t.fy = nj.m * (tyy * gwy + txy * gwx);
    const Double4 s_v_gw_x = o.s_i[0] * vx * gwx, s_v_gw_y = o.s_i[1] * vy * gwy;
    const Double4 shear = o.sxyi * (vx * gwy + vy * gwx);
    t.de = -nj.m * (s_v_gw_x + shear + s_v_gw_y) + 0.5 * nj.m * visc * v_dot_gw;
  }
  return t;
}

// Row i's pair sums four neighbours at a time. Without a correction the row is selected from
// the candidates here and stored (j, W_ij) as select_row stores it; bonet_lok reads the row its
// pre-pass stored (correct_rows). The last group's unused lanes repeat the row's last
// neighbour and are never added.
template <KernelCorrection kCorrection>
[[gnu::always_inline]] inline void sum_row_four_pairs_at_a_time(
    RowSums& a, const RowOwn& o, const PairConstants& k, const CubicSplineKernel kernel,
    const PairInputs& p, const double* records, const CandidateRows& candidates,
    NeighbourList& list, int i) {
  int* row = list.index.data() + static_cast<std::size_t>(i) * list.stride;
  double* row_kernel = list.kernel.data() + static_cast<std::size_t>(i) * list.stride;
  constexpr bool kSelects = kCorrection == KernelCorrection::none;
  int count = list.count[i];
  const int* items = row;
  if constexpr (kSelects) {
    const double support2 = kernel.support() * kernel.support();
    items = select_row_items(candidates, p.x.data(), p.y.data(), support2, i, row, count);
    list.count[i] = count;
  }
  const double xi = p.x[i], yi = p.y[i];
  Double4 rates = {};     // (drho, de, accel_x, accel_y)
  Double4 l_rows = {};    // (L_xx, L_xy, L_yx, L_yy)
  for (int first = 0; first < count; first += 4) {
    const int lanes = std::min(4, count - first);
    int j[4];
    group_items(items, first, lanes, j);
    Double4 w_ij;
    const FourNeighbours nj = load_neighbours(records, j);
    const FourPairTerms t = four_pair_terms<kCorrection>(o, k, kernel, nj, xi, yi, w_ij);
    Double4 r[4] = {t.drho, t.de, t.fx, t.fy}, g[4] = {t.lxx, t.lxy, t.lyx, t.lyy};
    transpose(r[0], r[1], r[2], r[3]);  // r[l]: lane l's terms
    transpose(g[0], g[1], g[2], g[3]);
    if (lanes == 4) {  // add_pair's sums, in ascending j (straight code: r and g in registers)
      if constexpr (kSelects) std::memcpy(row_kernel + first, &w_ij, sizeof w_ij);
      rates += r[0], rates += r[1], rates += r[2], rates += r[3];
      l_rows -= g[0], l_rows -= g[1], l_rows -= g[2], l_rows -= g[3];
    } else {
      for (int l = 0; l < lanes; ++l) {
        if constexpr (kSelects) row_kernel[first + l] = w_ij[l];
        rates += r[l];
        l_rows -= g[l];
      }
    }
    if (j[3] >= k.n)  // a wall ghost among them (ghost_item): wall (j - n) % 2
      for (int l = 0; l < lanes; ++l) {
        if (j[l] < k.n) continue;
        const Double2 f = {t.fx[l], t.fy[l]};
        if ((j[l] - k.n) % 2 == 0)
          a.top += f;
        else
          a.bottom += f;
      }
  }
  a.drho = rates[0], a.de = rates[1];
  a.accel = Double2{rates[2], rates[3]};
  a.l_x = Double2{l_rows[0], l_rows[1]};
  a.l_y = Double2{l_rows[2], l_rows[3]};
}

// bonet_lok's pre-pass for rows [r), four neighbours at a time: select the neighbours within 2h
// and store them with W_ij (the pair sums then read the stored rows), sum
// M_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij, keep C_i and B_i = sigma_i C_i. Each lane does
// the pair-by-pair sum's operations in its order and the lanes are added in ascending j, so M_i
// is bitwise that sum (select_row with m_x -= (V_j dx) grad W, m_y -= (V_j dy) grad W).
[[gnu::always_inline]] inline void correct_rows(const Model& m, Scratch& w, Range r) {
  PairInputs& p = w.pair;
  const CubicSplineKernel kernel = m.kernel;
  NeighbourList& list = w.neighbours;
  const double support2 = kernel.support() * kernel.support();
  const double *x = p.x.data(), *y = p.y.data(), *volume = p.volume.data();
  for (int i = r.begin; i < r.end; ++i) {
    int* row = list.index.data() + static_cast<std::size_t>(i) * list.stride;
    double* row_kernel = list.kernel.data() + static_cast<std::size_t>(i) * list.stride;
    int count = 0;
    const int* items = select_row_items(w.candidates, x, y, support2, i, row, count);
    list.count[i] = count;
    const double xi = x[i], yi = y[i];
    Double4 m_rows = {};  // (M_xx, M_xy, M_yx, M_yy)
    for (int first = 0; first < count; first += 4) {
      const int lanes = std::min(4, count - first);
      int j[4];
      group_items(items, first, lanes, j);
      const Double4 dx = xi - Double4{x[j[0]], x[j[1]], x[j[2]], x[j[3]]};  // x_i - x_j
      const Double4 dy = yi - Double4{y[j[0]], y[j[1]], y[j[2]], y[j[3]]};
      Double4 w_ij, gradient;
      kernel_lanes_at(kernel, dx * dx + dy * dy, w_ij, gradient);
      const Double4 gwx = gradient * dx, gwy = gradient * dy;
      const Double4 v = {volume[j[0]], volume[j[1]], volume[j[2]], volume[j[3]]};
      const Double4 v_dx = v * dx, v_dy = v * dy;
      Double4 g[4] = {v_dx * gwx, v_dx * gwy, v_dy * gwx, v_dy * gwy};
      transpose(g[0], g[1], g[2], g[3]);  // g[l]: lane l's terms
      if (lanes == 4) {  // in ascending j, straight code
        std::memcpy(row_kernel + first, &w_ij, sizeof w_ij);
        m_rows -= g[0], m_rows -= g[1], m_rows -= g[2], m_rows -= g[3];
      } else {
        for (int l = 0; l < lanes; ++l) {
          row_kernel[first + l] = w_ij[l];
          m_rows -= g[l];
        }
      }
    }
    const Matrix2 c = gradient_correction(m_rows[0], m_rows[1], m_rows[2], m_rows[3]);
    w.cxx[i] = c.xx, w.cxy[i] = c.xy, w.cyx[i] = c.yx, w.cyy[i] = c.yy;
    store_corrected_stress(p, i, p.sxx[i], p.syy[i], p.sxy[i], c);
  }
}

[[gnu::always_inline]] inline RowOwn row_own(const PairInputs& p, int i) {
  RowOwn o;
  o.v_i = Double2{p.vx[i], p.vy[i]};
  o.s_i = Double2{p.sxx_rho2[i], p.syy_rho2[i]};
  o.b_i = Double2{p.bxx[i], p.byy[i]};
  o.b_off_i = Double2{p.bxy[i], p.byx[i]};
  o.r_i = Double2{p.rxx[i], p.ryy[i]};
  o.sxyi = p.sxy_rho2[i];
  o.rhoi = p.rho[i];
  o.inv_rhoi = 1.0 / p.rho[i];
  o.ci = p.sound_speed[i];
  o.rxyi = p.rxy[i];
  return o;
}

// Row i's results: the rates, L (corrected: L C_i^T, and the density rate -rho_i tr L), the
// stress power of bonet_lok, the platen reactions.
template <KernelCorrection kCorrection>
[[gnu::always_inline]] inline void store_row(const Model& m, State& s, Scratch& w, int i,
                                             const RowSums& a, const RowOwn& o) {
  double lxx = a.l_x[0], lxy = a.l_x[1], lyx = a.l_y[0], lyy = a.l_y[1];
  double drho = a.drho, de = a.de;
  if constexpr (kCorrection != KernelCorrection::none) {
    const Matrix2 c = kCorrection == KernelCorrection::bonet_lok
                          ? Matrix2{w.cxx[i], w.cxy[i], w.cyx[i], w.cyy[i]}
                          : gradient_correction(a.m_x[0], a.m_x[1], a.m_y[0], a.m_y[1]);
    const double xx = lxx * c.xx + lxy * c.xy, xy = lxx * c.yx + lxy * c.yy;
    const double yx = lyx * c.xx + lyy * c.xy, yy = lyx * c.yx + lyy * c.yy;
    lxx = xx, lxy = xy, lyx = yx, lyy = yy;
    drho = -o.rhoi * (lxx + lyy);
  }
  if constexpr (kCorrection == KernelCorrection::bonet_lok) {
    const PairInputs& p = w.pair;
    de += o.inv_rhoi * (p.sxx[i] * lxx + p.syy[i] * lyy + p.sxy[i] * (lxy + lyx));
  }
  s.rate_rho[i] = drho;
  s.rate_vx[i] = a.accel[0];
  s.rate_vy[i] = a.accel[1];
  s.rate_e[i] = de;
  w.lxx[i] = lxx;
  w.lxy[i] = lxy;
  w.lyx[i] = lyx;
  w.lyy[i] = lyy;
  const double mi = m.mass[i];
  w.wall_fx[0][i] = mi * a.top[0];
  w.wall_fy[0][i] = mi * a.top[1];
  w.wall_fx[1][i] = mi * a.bottom[0];
  w.wall_fy[1][i] = mi * a.bottom[1];
}

// The pair sums of rows [r) (one thread's share); always inlined into each instruction-set
// variant below. bonet_lok reads the neighbour rows its pre-pass selected; the others select
// them from the candidates as they sum (issue 12). Without artificial stress, no correction and
// bonet_lok sum four pairs at a time.
template <KernelCorrection kCorrection, bool kArtificialStress>
[[gnu::always_inline]] inline void sum_pair_rows(const Model& m, State& s, Scratch& w, Range r) {
  const PairInputs& p = w.pair;
  const double h = m.smoothing_length;
  const PairConstants k{m.particle_count,
                        h,
                        m.solver.av_eta2 * h * h,
                        m.solver.av_alpha,
                        m.solver.av_beta,
                        kArtificialStress ? 1.0 / m.kernel.value(m.spacing) : 0.0,
                        m.solver.artificial_stress_exponent};
  for (int i = r.begin; i < r.end; ++i) {
    const RowOwn o = row_own(p, i);
    RowSums a;
    // The constants are captured by value: the row's stores cannot alias copies, so they stay
    // in registers.
    auto on_pair = [&a, &p, o, k](int j, double dx, double dy, double w_ij, double gradient)
                       __attribute__((always_inline)) {
                         add_pair<kCorrection, kArtificialStress>(a, o, k, p, j, dx, dy, w_ij,
                                                                  gradient);
                       };
    if constexpr (kCorrection != KernelCorrection::randles_libersky && !kArtificialStress)
      sum_row_four_pairs_at_a_time<kCorrection>(a, o, k, m.kernel, p, w.pair_records.data(),
                                                w.candidates, w.neighbours, i);
    else if constexpr (kCorrection == KernelCorrection::bonet_lok)
      for_each_listed_neighbour(w.neighbours, p.x.data(), p.y.data(), m.kernel, i, on_pair);
    else
      select_row(w.candidates.rows, p.x.data(), p.y.data(), m.kernel, w.neighbours, i, on_pair);
    store_row<kCorrection>(m, s, w, i, a, o);
  }
}

// The six option combinations, chosen per call; always inlined into each variant below.
template <KernelCorrection kCorrection>
[[gnu::always_inline]] inline void pair_rows_with(const Model& m, State& s, Scratch& w,
                                                  Range r) {
  if (m.solver.artificial_stress > 0.0)
    sum_pair_rows<kCorrection, true>(m, s, w, r);
  else
    sum_pair_rows<kCorrection, false>(m, s, w, r);
}
[[gnu::always_inline]] inline void pair_rows(const Model& m, State& s, Scratch& w, Range r) {
  switch (m.solver.kernel_correction) {
    case KernelCorrection::none:
      return pair_rows_with<KernelCorrection::none>(m, s, w, r);
    case KernelCorrection::randles_libersky:
      return pair_rows_with<KernelCorrection::randles_libersky>(m, s, w, r);
    case KernelCorrection::bonet_lok:
      return pair_rows_with<KernelCorrection::bonet_lok>(m, s, w, r);
  }
}

// Conservative smoothing of rows [r) from the Jacobi copies (Scratch::smooth_records); always
// inlined into each instruction-set variant below. Four neighbours at a time: one division
// gives their four weights, each lane's as the scalar expression
// 2 m_j / (rho_i + rho_j) W_ij, and then each neighbour's (vx, vy, rho, e) difference is added,
// in ascending j, to the four sums at once: each sum gets the terms of the pair-by-pair loop in
// its order, so the bits are the same.
[[gnu::always_inline]] inline void smooth_rows(const Model& m, State& s, const Scratch& w,
                                               Range r) {
  const int n = m.particle_count;
  const double alpha = m.solver.smoothing;
  const NeighbourList& nb = w.neighbours;
  const double* copies = w.smooth_records.data();  // (vx, vy, rho, e) of each particle
  const double* mass = m.mass.data();
  for (int i = r.begin; i < r.end; ++i) {
    const Double4 q_i = load4(copies + 4 * static_cast<std::size_t>(i));
    const double rhoi = q_i[2];
    Double4 dq = {};  // (dvx, dvy, drho, de)
    const int* row = nb.index.data() + static_cast<std::size_t>(i) * nb.stride;
    const double* row_kernel = nb.kernel.data() + static_cast<std::size_t>(i) * nb.stride;
    int reals = nb.count[i];  // real pairs only: wall ghosts (items >= n) end the ascending row
    while (reals > 0 && row[reals - 1] >= n) --reals;
    // Four neighbours j[0..3] with their W_ij: one division gives the four weights, and each
    // lane < lanes adds its (vx, vy, rho, e) difference in ascending j.
    auto add_group = [&](const int (&j)[4], Double4 w_ij, int lanes)
                         __attribute__((always_inline)) {
      Double4 q_j[4];
      for (int l = 0; l < 4; ++l) q_j[l] = load4(copies + 4 * static_cast<std::size_t>(j[l]));
      const Double4 m_j = {mass[j[0]], mass[j[1]], mass[j[2]], mass[j[3]]};
      const Double4 rho_j = {q_j[0][2], q_j[1][2], q_j[2][2], q_j[3][2]};
      const Double4 weight = 2.0 * m_j / (rhoi + rho_j) * w_ij;
      for (int l = 0; l < lanes; ++l) dq += weight[l] * (q_j[l] - q_i);
    };
    int first = 0;
    for (; first + 4 <= reals; first += 4) {  // full groups: the row's entries as they lie
      const int j[4] = {row[first], row[first + 1], row[first + 2], row[first + 3]};
      add_group(j, load4(row_kernel + first), 4);
    }
    if (first < reals) {  // the tail: its unused lanes repeat its last neighbour, never added
      const int lanes = reals - first;
      int j[4];
      Double4 w_ij = {};
      for (int l = 0; l < 4; ++l) {
        const int k = first + std::min(l, lanes - 1);
        j[l] = row[k];
        w_ij[l] = row_kernel[k];
      }
      add_group(j, w_ij, lanes);
    }
    s.vx[i] = q_i[0] + alpha * dq[0];
    s.vy[i] = q_i[1] + alpha * dq[1];
    s.rho[i] = q_i[2] + alpha * dq[2];
    s.e[i] = q_i[3] + alpha * dq[3];
  }
}
#pragma GCC diagnostic pop  // -Wpsabi, above

// The pair loops compiled twice: for any x86-64 (SSE2) and for AVX2. The AVX2 variant is the
// same source with VEX three-operand instructions (about 10 % fewer instructions per step, no
// register copies); neither uses FMA (the AVX2 target does not enable it, and the build has
// -ffp-contract=off), so both give the same bits (test
// Determinism.PairLoopsGiveTheSameBitsOnEveryInstructionSet).
void pair_rows_baseline(const Model& m, State& s, Scratch& w, Range r) { pair_rows(m, s, w, r); }
void correct_rows_baseline(const Model& m, Scratch& w, Range r) { correct_rows(m, w, r); }
void smooth_rows_baseline(const Model& m, State& s, const Scratch& w, Range r) {
  smooth_rows(m, s, w, r);
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
constexpr bool kHaveAvx2Variant = true;
__attribute__((target("avx2"))) void pair_rows_avx2(const Model& m, State& s, Scratch& w, Range r) {
  pair_rows(m, s, w, r);
}
__attribute__((target("avx2"))) void correct_rows_avx2(const Model& m, Scratch& w, Range r) {
  correct_rows(m, w, r);
}
__attribute__((target("avx2"))) void smooth_rows_avx2(const Model& m, State& s, const Scratch& w,
                                                      Range r) {
  smooth_rows(m, s, w, r);
}
bool cpu_has_avx2() { return __builtin_cpu_supports("avx2"); }
#else
constexpr bool kHaveAvx2Variant = false;
void pair_rows_avx2(const Model& m, State& s, Scratch& w, Range r) {
  pair_rows_baseline(m, s, w, r);
}
void correct_rows_avx2(const Model& m, Scratch& w, Range r) { correct_rows_baseline(m, w, r); }
void smooth_rows_avx2(const Model& m, State& s, const Scratch& w, Range r) {
  smooth_rows_baseline(m, s, w, r);
}
bool cpu_has_avx2() { return false; }
#endif

std::atomic<PairLoopIsa>& chosen_isa() {
  static std::atomic<PairLoopIsa> isa{kHaveAvx2Variant && cpu_has_avx2() ? PairLoopIsa::avx2
                                                                         : PairLoopIsa::baseline};
  return isa;
}

// The per-item terms of the options before the pair sums: bonet_lok's pre-pass over the reals,
// then the ghosts' corrections (which read their particle's C) and the artificial stress.
void prepare_pair_terms(const Model& m, Scratch& w) {
  const bool bonet_lok = m.solver.kernel_correction == KernelCorrection::bonet_lok;
  const bool stress = m.solver.artificial_stress > 0.0;
  if (!bonet_lok && !stress) return;
  const bool avx2 = chosen_isa().load(std::memory_order_relaxed) == PairLoopIsa::avx2;
  for_each_chunk(m.particle_count, [&](Range r) {
    if (bonet_lok) {
      if (avx2)
        correct_rows_avx2(m, w, r);
      else
        correct_rows_baseline(m, w, r);
    }
    if (stress)
      for (int i = r.begin; i < r.end; ++i) store_artificial_stress(m, w.pair, i);
  });
  const std::vector<int>& active = w.ghosts.active;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < active.size(); ++k) {
    if (bonet_lok) correct_ghost(m, w, w.pair, active[k]);
    if (stress) store_artificial_stress(m, w.pair, active[k]);
  }
}

}  // namespace

PairLoopIsa pair_loop_isa() { return chosen_isa().load(std::memory_order_relaxed); }

PairLoopIsa set_pair_loop_isa(PairLoopIsa isa) {
  if (isa == PairLoopIsa::avx2 && !(kHaveAvx2Variant && cpu_has_avx2()))
    isa = PairLoopIsa::baseline;
  chosen_isa().store(isa, std::memory_order_relaxed);
  return isa;
}

void sum_pair_interactions(const Model& m, State& s, Scratch& w) {
  prepare_pair_terms(m, w);
  const bool avx2 = pair_loop_isa() == PairLoopIsa::avx2;
  const bool records = uses_pair_records(m);
  const bool corrected = m.solver.kernel_correction == KernelCorrection::bonet_lok;
  for_each_chunk(m.particle_count, [&](Range r) {
    if (records) store_pair_records(w, r, corrected);
    if (avx2)
      pair_rows_avx2(m, s, w, r);
    else
      pair_rows_baseline(m, s, w, r);
  });
  // spent: only the next ghosts stage knows the next travel (a caller that skips it selects)
  w.candidates.keep_all_below = -std::numeric_limits<double>::infinity();
}

void sum_platen_forces(const Model& m, const State& s, Scratch& w) {
  PlatenForces& f = w.platen_forces;
  f.time = s.time;
  f.closure = (m.platens.start_y[0] - s.platen_y[0]) + (s.platen_y[1] - m.platens.start_y[1]);
  if (m.test == LoadingTest::tension) f.closure = -f.closure;  // the opening of the grips
  for (int wall = 0; wall < 2; ++wall) {
    double fx = 0, fy = 0;
    if (m.platens.enabled)
      for (int i = 0; i < m.particle_count; ++i) {  // fixed order: thread-independent sum
        fx += w.wall_fx[wall][i];
        fy += w.wall_fy[wall][i];
      }
    f.force_x[wall] = fx;
    f.force_y[wall] = fy;
  }
}

void compute_stress_rate(const Model& m, State& s, const Scratch& w) {
  const int n = m.particle_count;
  const PairInputs& p = w.pair;
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const double exx = w.lxx[i], eyy = w.lyy[i];
    const double exy = 0.5 * (w.lxy[i] + w.lyx[i]);    // strain rate
    const double wxy = 0.5 * (w.lxy[i] - w.lyx[i]);    // rotation rate omega_xy
    const double c11 = m.stiffness_11[i], c12 = m.stiffness_12[i];
    s.rate_sxx[i] = c11 * exx + c12 * eyy + 2.0 * wxy * p.sxy[i];
    s.rate_syy[i] = c12 * exx + c11 * eyy - 2.0 * wxy * p.sxy[i];
    s.rate_sxy[i] = m.stiffness_shear[i] * exy + wxy * (p.syy[i] - p.sxx[i]);
  }
}

void correct_to_half_step(const Model& m, State& s) {
  const int n = m.particle_count;
  const double dt = s.step > 0 ? m.dt : 0.5 * m.dt;  // Q^{1/2} = Q^0 + dt/2 R^0
  int bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad)
  for (int i = 0; i < n; ++i) {
    s.vx[i] += dt * s.rate_vx[i];
    s.vy[i] += dt * s.rate_vy[i];
    s.rho[i] += dt * s.rate_rho[i];
    s.sxx[i] += dt * s.rate_sxx[i];
    s.syy[i] += dt * s.rate_syy[i];
    s.sxy[i] += dt * s.rate_sxy[i];
    s.e[i] += dt * s.rate_e[i];
    const bool ok = finite(s.vx[i]) && finite(s.vy[i]) && finite(s.rho[i]) &&
                    finite(s.sxx[i]) && finite(s.syy[i]) && finite(s.sxy[i]) &&
                    finite(s.e[i]) && s.rho[i] > 0.0;
    if (!ok) bad = std::min(bad, i);
  }
  if (bad < n)
    throw StepError(
        stage_name(Stage::correct), bad, s.step, s.time,
        "non-finite or non-positive value (vx=" + std::to_string(s.vx[bad]) +
            ", vy=" + std::to_string(s.vy[bad]) + ", rho=" + std::to_string(s.rho[bad]) +
            ", sxx=" + std::to_string(s.sxx[bad]) + ", syy=" + std::to_string(s.syy[bad]) + ")");
}

void update_strength_and_damage(const Model& m, State& s, Scratch& w) {
  for_each_chunk(m.particle_count, [&](Range r) {
    for (int i = r.begin; i < r.end; ++i) {
      w.trial_sxx[i] = s.sxx[i];
      w.trial_syy[i] = s.syy[i];
      w.trial_sxy[i] = s.sxy[i];
    }
    m.material->update(s, r);
    for (int i = r.begin; i < r.end; ++i) {
      // plastic strain increment C^-1 (sigma_trial - sigma_new), plane stress
      const double dxx = w.trial_sxx[i] - s.sxx[i], dyy = w.trial_syy[i] - s.syy[i];
      const double dxy = w.trial_sxy[i] - s.sxy[i];
      if (dxx == 0.0 && dyy == 0.0 && dxy == 0.0) continue;
      const double E = m.youngs_modulus[i], nu = m.poisson_ratio[i];
      const double exx = (dxx - nu * dyy) / E, eyy = (dyy - nu * dxx) / E;
      const double exy = (1.0 + nu) / E * dxy;
      s.dissipation[i] += (s.sxx[i] * exx + s.syy[i] * eyy + 2.0 * s.sxy[i] * exy) / s.rho[i];
    }
  });
}

void smooth_conservatively(const Model& m, State& s, Scratch& w) {
  const double alpha = m.solver.smoothing;
  if (alpha == 0.0) return;
  const int n = m.particle_count;
  const bool avx2 = pair_loop_isa() == PairLoopIsa::avx2;
  for_each_chunk(n, [&](Range r) {
    for (int i = r.begin; i < r.end; ++i) {  // the Jacobi copies, read by every row
      double* copy = w.smooth_records.data() + 4 * static_cast<std::size_t>(i);
      copy[0] = s.vx[i], copy[1] = s.vy[i], copy[2] = s.rho[i], copy[3] = s.e[i];
    }
#pragma omp barrier
    if (avx2)
      smooth_rows_avx2(m, s, w, r);
    else
      smooth_rows_baseline(m, s, w, r);
  });
}

namespace {

// The drift between curved jaws (jaws.h), with the jaws at t_{n+1} already moved.
void drift_in_jaws(const Model& m, State& s, const double (&wall_vy)[2], double inset) {
  const jaws::JawCircle jaw[2] = {jaws::jaw_circle(m, 0, s.platen_y[0]),
                                  jaws::jaw_circle(m, 1, s.platen_y[1])};
  const double dt = m.dt;
#pragma omp parallel for schedule(static)
  for (int i = 0; i < m.particle_count; ++i) {
    s.x[i] += dt * s.vx[i];
    s.y[i] += dt * s.vy[i];
    for (int wall = 0; wall < 2; ++wall)
      if (jaws::push_back_into_jaw(jaw[wall], wall_vy[wall], inset, s.x[i], s.y[i], s.vx[i],
                                   s.vy[i]))
        break;
  }
}

}  // namespace

void drift_and_move_platens(const Model& m, State& s) {
  const int n = m.particle_count;
  const double dt = m.dt;
  const bool platens = m.platens.enabled;
  double wall_vy[2] = {0, 0};
  if (platens) {
    const double t_mid = s.time + 0.5 * dt;
    for (int wall = 0; wall < 2; ++wall) {
      wall_vy[wall] = m.platens.velocity(wall, t_mid);
      s.platen_y[wall] += dt * wall_vy[wall];
    }
  }
  const double inset = 0.05 * m.spacing;  // docs/engine.md §5.4 safety
  if (platens && m.platens.curved) return drift_in_jaws(m, s, wall_vy, inset);
  const double top = s.platen_y[0], bottom = s.platen_y[1];  // the planes at t_{n+1} [m]
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {  // one pass: drift, then the push-back against the moved planes
    s.x[i] += dt * s.vx[i];
    s.y[i] += dt * s.vy[i];
    if (!platens) continue;
    if (s.y[i] > top) {
      s.y[i] = top - inset;
      s.vy[i] = wall_vy[0];
    } else if (s.y[i] < bottom) {
      s.y[i] = bottom + inset;
      s.vy[i] = wall_vy[1];
    }
  }
}

namespace {
// c_i + |v_i| [m/s]. |v| as sqrt(vx^2 + vy^2), not std::hypot: hypot's guard against overflow
// cost about 2 % of a step, and a speed whose square overflows (over 1e154 m/s) fails the check
// either way. Only the CFL check reads it, so the state does not depend on the choice.
double signal_speed(const Model& m, const State& s, int i) {
  return m.sound_speed[i] + std::sqrt(s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i]);
}
}  // namespace

void check_time_step(const Model& m, const State& s, Scratch& w) {
  const int n = m.particle_count;
  double fastest = 0.0;
#pragma omp parallel for schedule(static) reduction(max : fastest)
  for (int i = 0; i < n; ++i) fastest = std::max(fastest, signal_speed(m, s, i));
  w.max_signal_speed = fastest;
  const double allowed = m.solver.courant * m.smoothing_length / fastest;
  if (m.dt <= allowed) return;
  int culprit = 0;
  for (int i = 0; i < n; ++i)
    if (signal_speed(m, s, i) == fastest) {
      culprit = i;
      break;
    }
  throw StepError(
      stage_name(Stage::time_step), culprit, s.step, s.time,
      "CFL condition violated: dt = " + std::to_string(m.dt) +
          " s > C h / (c + |v|) = " + std::to_string(allowed) +
          " s; particle speed |v| = " + std::to_string(fastest - m.sound_speed[culprit]) +
          " m/s exceeds the solver.speed_allowance budgeted into dt (raise it)");
}

}  // namespace rockfrac::stages
