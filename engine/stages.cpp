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
#include <string>

#include "engine/jaws.h"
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
double travel_since_rebuild(const Model& m, const State& s, const CandidateRows& c) {
  double moved2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : moved2)
  for (int i = 0; i < m.particle_count; ++i) {
    const double dx = s.x[i] - c.x[i], dy = s.y[i] - c.y[i];
    moved2 = std::max(moved2, dx * dx + dy * dy);
  }
  const double travel = std::sqrt(moved2) + std::max(std::abs(s.platen_y[0] - c.platen_y[0]),
                                                      std::abs(s.platen_y[1] - c.platen_y[1]));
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

}  // namespace

void make_wall_ghosts(const Model& m, const State& s, Scratch& w) {
  CandidateRows& c = w.candidates;
  c.rebuild_due = !c.valid || travel_since_rebuild(m, s, c) >= 0.5 * c.skin;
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

// L <- L M^-1 (Randles and Libersky 1996): M = sum_j V_j (x_j - x_i) (x) grad_i W_ij is close
// to the identity for a full kernel (1.013 I on the square lattice at h = dx) and far from it
// at a free edge; for a linear velocity field v = G x, L = G M, so L M^-1 = G everywhere. A nearly singular M (|det M| < 1e-3: a particle with
// almost no neighbours) is left uncorrected.
void normalise_gradient(double mxx, double mxy, double myx, double myy, double& lxx,
                        double& lxy, double& lyx, double& lyy) {
  const double det = mxx * myy - mxy * myx;
  if (!(std::abs(det) > 1e-3)) return;
  const double ixx = myy / det, ixy = -mxy / det, iyx = -myx / det, iyy = mxx / det;
  const double xx = lxx * ixx + lxy * iyx, xy = lxx * ixy + lxy * iyy;
  const double yx = lyx * ixx + lyy * iyx, yy = lyx * ixy + lyy * iyy;
  lxx = xx, lxy = xy, lyx = yx, lyy = yy;
}

// Two doubles, one per lane (GCC/Clang vector extension: SSE2, so any x86-64). Each lane does
// the operations of the scalar expression it stands for, in the same order (no fused
// multiply-add: -ffp-contract=off), so its results are bitwise those of the scalar code. Pairing
// x with y halves the accumulators the pair loop keeps in registers (issue 12).
using Double2 = double __attribute__((vector_size(16)));

double lane_sum(Double2 v) { return v[0] + v[1]; }          // v_x + v_y
Double2 swapped(Double2 v) { return Double2{v[1], v[0]}; }  // (v_y, v_x)

// The pair sums, with (kCorrect) or without the gradient normalisation; without, the
// arithmetic is exactly that of the uncorrected solver. Vectors are (x, y) pairs: gw =
// grad_i W_ij, v_ij, acceleration, the rows (L_xx, L_xy) and (L_yx, L_yy) of L and of M.
// Rows [r) (one thread's share); always inlined into each instruction-set variant below.
template <bool kCorrect>
[[gnu::always_inline]] inline void sum_pair_rows(const Model& m, State& s, Scratch& w, Range r) {
  const int n = m.particle_count;
  const PairInputs& p = w.pair;
  NeighbourList& nb = w.neighbours;
  const double h = m.smoothing_length;
  const double eta2 = m.solver.av_eta2 * h * h;
  const double alpha = m.solver.av_alpha, beta = m.solver.av_beta;
  for (int i = r.begin; i < r.end; ++i) {
    const Double2 v_i = {p.vx[i], p.vy[i]};
    const Double2 s_i = {p.sxx_rho2[i], p.syy_rho2[i]};  // diagonal of sigma_i / rho_i^2
    const double sxyi = p.sxy_rho2[i], rhoi = p.rho[i], ci = p.sound_speed[i];
    double drho = 0, de = 0;
    Double2 accel = {0, 0}, l_x = {0, 0}, l_y = {0, 0};
    Double2 m_x = {0, 0}, m_y = {0, 0};     // rows of M_i (kCorrect only)
    Double2 top = {0, 0}, bottom = {0, 0};  // platen reactions / m_i
    // Neighbours within 2h, selected from the candidate rows as they are summed. The
    // constants are captured by value: the row's stores cannot alias copies, so they stay in
    // registers.
    select_row(
        w.candidates.rows, p.x.data(), p.y.data(), m.kernel, nb, i,
        [&, n, h, eta2, alpha, beta, v_i, s_i, sxyi, rhoi,
         ci ](int j, double dx, double dy, double gradient) __attribute__((always_inline)) {
          const Double2 d = {dx, dy};  // x_i - x_j
          const Double2 gw = gradient * d;
          const Double2 v_ij = v_i - Double2{p.vx[j], p.vy[j]};
          const double mj = p.mass[j], vj = p.volume[j];
          const double v_dot_gw = lane_sum(v_ij * gw);

          drho += mj * v_dot_gw;
          const Double2 vj_v_ij = vj * v_ij;
          l_x -= vj_v_ij[0] * gw;    // L_xb -= vj vx_ij gw_b
          l_y -= vj_v_ij[1] * gw;    // L_yb -= vj vy_ij gw_b
          if constexpr (kCorrect) {  // x_j - x_i = -(dx, dy)
            const Double2 vj_d = vj * d;
            m_x -= vj_d[0] * gw;
            m_y -= vj_d[1] * gw;
          }

          double visc = 0.0;  // Pi_ij [Pa m^6/kg^2 = m^2/s^2 / (kg/m^3)]
          const double v_dot_x = lane_sum(v_ij * d);
          if (v_dot_x < 0.0) {
            const double mu = h * v_dot_x / (dx * dx + dy * dy + eta2);
            visc = (-alpha * 0.5 * (ci + p.sound_speed[j]) * mu + beta * mu * mu) /
                   (0.5 * (rhoi + p.rho[j]));
          }
          const Double2 t_diag = s_i + Double2{p.sxx_rho2[j], p.syy_rho2[j]} - visc;  // txx, tyy
          const double txy = sxyi + p.sxy_rho2[j];
          // (txx gwx + txy gwy, tyy gwy + txy gwx): the momentum pair term
          const Double2 f = mj * (t_diag * gw + txy * swapped(gw));
          accel += f;
          const Double2 s_v_gw = s_i * v_ij * gw;  // (sxx vx_ij gwx, syy vy_ij gwy)
          const double shear = sxyi * lane_sum(v_ij * swapped(gw));  // sxy (vx_ij gwy + vy_ij gwx)
          de += -mj * (s_v_gw[0] + shear + s_v_gw[1]) + 0.5 * mj * visc * v_dot_gw;
          if (j >= n) {  // a wall ghost (ghost_item): wall (j - n) % 2
            if ((j - n) % 2 == 0)
              top += f;
            else
              bottom += f;
          }
        });
    s.rate_rho[i] = drho;
    s.rate_vx[i] = accel[0];
    s.rate_vy[i] = accel[1];
    s.rate_e[i] = de;
    double lxx = l_x[0], lxy = l_x[1], lyx = l_y[0], lyy = l_y[1];
    if constexpr (kCorrect) normalise_gradient(m_x[0], m_x[1], m_y[0], m_y[1], lxx, lxy, lyx, lyy);
    w.lxx[i] = lxx;
    w.lxy[i] = lxy;
    w.lyx[i] = lyx;
    w.lyy[i] = lyy;
    const double mi = m.mass[i];
    w.wall_fx[0][i] = mi * top[0];
    w.wall_fy[0][i] = mi * top[1];
    w.wall_fx[1][i] = mi * bottom[0];
    w.wall_fy[1][i] = mi * bottom[1];
  }
}

// Conservative smoothing of rows [r) from the Jacobi copies; always inlined into each
// instruction-set variant below.
[[gnu::always_inline]] inline void smooth_rows(const Model& m, State& s, const Scratch& w,
                                               Range r) {
  const int n = m.particle_count;
  const double alpha = m.solver.smoothing;
  const NeighbourList& nb = w.neighbours;
  const double *vx = w.smooth_vx.data(), *vy = w.smooth_vy.data();
  const double *rho = w.smooth_rho.data(), *e = w.smooth_e.data();
  for (int i = r.begin; i < r.end; ++i) {
    const Double2 v_i = {vx[i], vy[i]}, q_i = {rho[i], e[i]};
    const double rhoi = rho[i];
    Double2 dv = {0, 0}, dq = {0, 0};  // (dvx, dvy), (drho, de): lane by lane as in scalar code
    const int row = i * nb.stride;
    for (int k = row; k < row + nb.count[i]; ++k) {
      const int j = nb.index[k];
      if (j >= n) break;  // real pairs only: wall ghosts (items >= n) end the ascending row
      const double weight = 2.0 * m.mass[j] / (rhoi + rho[j]) * nb.kernel[k];
      dv += weight * (Double2{vx[j], vy[j]} - v_i);
      dq += weight * (Double2{rho[j], e[j]} - q_i);
    }
    s.vx[i] = v_i[0] + alpha * dv[0];
    s.vy[i] = v_i[1] + alpha * dv[1];
    s.rho[i] = q_i[0] + alpha * dq[0];
    s.e[i] = q_i[1] + alpha * dq[1];
  }
}

// The pair loops compiled twice: for any x86-64 (SSE2) and for AVX2. The AVX2 variant is the
// same source with VEX three-operand instructions (about 10 % fewer instructions per step, no
// register copies); neither uses FMA (the AVX2 target does not enable it, and the build has
// -ffp-contract=off), so both give the same bits (test
// Determinism.PairLoopsGiveTheSameBitsOnEveryInstructionSet).
void pair_rows_baseline(const Model& m, State& s, Scratch& w, Range r) {
  if (m.solver.gradient_correction)
    sum_pair_rows<true>(m, s, w, r);
  else
    sum_pair_rows<false>(m, s, w, r);
}
void smooth_rows_baseline(const Model& m, State& s, const Scratch& w, Range r) {
  smooth_rows(m, s, w, r);
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
constexpr bool kHaveAvx2Variant = true;
__attribute__((target("avx2"))) void pair_rows_avx2(const Model& m, State& s, Scratch& w, Range r) {
  if (m.solver.gradient_correction)
    sum_pair_rows<true>(m, s, w, r);
  else
    sum_pair_rows<false>(m, s, w, r);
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

}  // namespace

PairLoopIsa pair_loop_isa() { return chosen_isa().load(std::memory_order_relaxed); }

PairLoopIsa set_pair_loop_isa(PairLoopIsa isa) {
  if (isa == PairLoopIsa::avx2 && !(kHaveAvx2Variant && cpu_has_avx2()))
    isa = PairLoopIsa::baseline;
  chosen_isa().store(isa, std::memory_order_relaxed);
  return isa;
}

void sum_pair_interactions(const Model& m, State& s, Scratch& w) {
  const bool avx2 = pair_loop_isa() == PairLoopIsa::avx2;
  for_each_chunk(m.particle_count, [&](Range r) {
    if (avx2)
      pair_rows_avx2(m, s, w, r);
    else
      pair_rows_baseline(m, s, w, r);
  });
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
  std::copy(s.vx.begin(), s.vx.end(), w.smooth_vx.begin());
  std::copy(s.vy.begin(), s.vy.end(), w.smooth_vy.begin());
  std::copy(s.rho.begin(), s.rho.end(), w.smooth_rho.begin());
  std::copy(s.e.begin(), s.e.end(), w.smooth_e.begin());
  const bool avx2 = pair_loop_isa() == PairLoopIsa::avx2;
  for_each_chunk(n, [&](Range r) {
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

void check_time_step(const Model& m, const State& s, Scratch& w) {
  const int n = m.particle_count;
  double fastest = 0.0;
#pragma omp parallel for schedule(static) reduction(max : fastest)
  for (int i = 0; i < n; ++i)
    fastest = std::max(fastest, m.sound_speed[i] + std::hypot(s.vx[i], s.vy[i]));
  w.max_signal_speed = fastest;
  const double allowed = m.solver.courant * m.smoothing_length / fastest;
  if (m.dt <= allowed) return;
  int culprit = 0;
  for (int i = 0; i < n; ++i)
    if (m.sound_speed[i] + std::hypot(s.vx[i], s.vy[i]) == fastest) {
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
