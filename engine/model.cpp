// Model construction: per-particle constants, particle order, time step, platens.
//   plane-stress stiffness: sxx = E/(1-nu^2)(exx + nu eyy), sxy = E/(1+nu) exy (docs/engine.md
//   §3.5) sound speed c = sqrt((K + 4G/3)/rho), K = E/(3(1-2nu)), G = E/(2(1+nu))  (3.9, DEFAULT)
//   dt = C h / (max_i c_i + v_allow)                                          (3.9)
//   platen planes at the outermost particle centres +- dx/2                  (5.4)
#include "engine/model.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

#include "engine/format.h"
#include "engine/limits.h"
#include "engine/scratch.h"
#include "engine/specimen/arrangement.h"
#include "engine/state.h"

namespace rockfrac {

namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

void validate(const SimulationConfig& c, const Specimen& specimen) {
  require(specimen.size() > 0, "the specimen has no particles");
  require(specimen.spacing > 0.0, "specimen lattice spacing must be > 0");
  require(c.solver.smoothing_length_ratio >= limits::min_smoothing_length_ratio &&
              c.solver.smoothing_length_ratio <= limits::max_smoothing_length_ratio,
          "solver.smoothing_length_ratio (h/dx) must lie in [" +
              format_number(limits::min_smoothing_length_ratio) + ", " +
              format_number(limits::max_smoothing_length_ratio) + "]");
  require(c.solver.courant > 0.0 && c.solver.courant <= limits::max_courant,
          "solver.courant must lie in (0, " + format_number(limits::max_courant) + "]");
  require(c.solver.speed_allowance >= 0.0, "solver.speed_allowance must be >= 0");
  require(c.solver.smoothing >= 0.0 && c.solver.smoothing <= limits::max_smoothing,
          "solver.smoothing (alpha_cs) must lie in [0, " + format_number(limits::max_smoothing) +
              "]");
  require(c.solver.av_alpha >= 0.0 && c.solver.av_beta >= 0.0,
          "solver.av_alpha and solver.av_beta must be >= 0");
  for (const auto& mineral : c.minerals) {
    require(mineral.density > 0.0, "minerals." + mineral.name + ".density must be > 0");
    require(mineral.youngs_modulus > 0.0,
            "minerals." + mineral.name + ".youngs_modulus must be > 0");
    require(mineral.poisson_ratio > limits::min_poisson_ratio &&
                mineral.poisson_ratio < limits::max_poisson_ratio,
            "minerals." + mineral.name + ".poisson_ratio must lie in (" +
                format_number(limits::min_poisson_ratio) + ", " +
                format_number(limits::max_poisson_ratio) + ")");
  }
  for (int k : specimen.mineral)
    require(k >= 0 && k < static_cast<int>(c.minerals.size()),
            "specimen particle has mineral index " + std::to_string(k) + " outside the table");
  if (c.loading.test != LoadingTest::none)
    require(c.loading.strain_rate > 0.0, "loading.strain_rate must be > 0");
}

Extent extent_of(const std::vector<double>& x, const std::vector<double>& y) {
  Extent e;
  e.x_min = *std::min_element(x.begin(), x.end());
  e.x_max = *std::max_element(x.begin(), x.end());
  e.y_min = *std::min_element(y.begin(), y.end());
  e.y_max = *std::max_element(y.begin(), y.end());
  return e;
}

// The neighbour grid: the reference extent plus a margin for platen ghosts (2h beyond the
// planes) and moderate particle motion; anything further is clamped (neighbours.h).
CellGrid make_grid(const Extent& e, double h, double cell_size, int capacity) {
  const double margin = 4.0 * h + 0.1 * std::max(e.width(), e.height());
  return CellGrid(e.x_min - margin, e.x_max + margin, e.y_min - margin, e.y_max + margin,
                  cell_size, capacity);
}

// Row capacity for items within `radius`: twice the lattice count, plus slack for compaction.
int row_capacity(double radius, double spacing) {
  const double r = radius / spacing;
  return 2 * static_cast<int>(std::ceil(std::numbers::pi * r * r)) + 8;
}

// Engine order: particles sorted by cell (row-major over the grid), ties by specimen order,
// so a particle's neighbours sit close to it in memory.
std::vector<int> cell_order(const Specimen& sp, const CellGrid& grid) {
  std::vector<int> order(sp.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return grid.cell_of(sp.x[a], sp.y[a]) < grid.cell_of(sp.x[b], sp.y[b]);
  });
  return order;
}

void fill_particles(Model& m, const SimulationConfig& c, const Specimen& sp,
                    const std::vector<int>& order) {
  const int n = m.particle_count;
#define ROCKFRAC_RESIZE_MODEL_FIELD(type, name, unit, doc) m.name.resize(n);
  ROCKFRAC_MODEL_PARTICLE_FIELDS(ROCKFRAC_RESIZE_MODEL_FIELD)
#undef ROCKFRAC_RESIZE_MODEL_FIELD
  for (int i = 0; i < n; ++i) {
    const int k = order[i];
    const MineralProperties& mp = c.minerals[sp.mineral[k]];
    const double E = mp.youngs_modulus * sp.modulus_scale[k], nu = mp.poisson_ratio;
    m.x0[i] = sp.x[k];
    m.y0[i] = sp.y[k];
    m.density0[i] = mp.density;
    m.mass[i] = sp.area.empty() ? mp.density * m.spacing * m.spacing : mp.density * sp.area[k];
    m.youngs_modulus[i] = E;
    m.poisson_ratio[i] = nu;
    m.sound_speed[i] = longitudinal_wave_speed(mp, sp.modulus_scale[k]);
    m.stiffness_11[i] = E / (1.0 - nu * nu);
    m.stiffness_12[i] = nu * E / (1.0 - nu * nu);
    m.stiffness_shear[i] = E / (1.0 + nu);
    m.mineral[i] = sp.mineral[k];
    m.grain[i] = sp.grain[k];
    m.strength_scale[i] = sp.strength_scale[k];
    m.specimen_index[i] = k;
  }
  m.max_sound_speed = *std::max_element(m.sound_speed.begin(), m.sound_speed.end());
}

// Wang et al. (2004) flattened-disc factor k(alpha) in sigma_t = k 2 P / (pi D), alpha the half
// loading angle [rad] (docs/engine.md §5.9):
//   k = (2 cos^3 a + cos a + sin a / a)^2 / (8 (cos a + sin a / a)) * a / sin a
// (k -> 1 as a -> 0; 0.960 at 2 alpha = 20 degrees).
double flattened_disc_factor(double alpha) {
  const double c = std::cos(alpha), sinc = std::sin(alpha) / alpha;
  const double numerator = 2.0 * c * c * c + c + sinc;
  return numerator * numerator / (8.0 * (c + sinc)) / sinc;
}

// The curved jaws or the flattened disc's strength factor (docs/engine.md §5.9); nothing for
// the flat platens on the round disc.
void set_up_brazilian_contact(Model& m, const SimulationConfig& c) {
  const BrazilianContact contact = c.loading.brazilian_contact;
  if (contact == BrazilianContact::flat) return;
  require(c.loading.test == LoadingTest::brazilian && c.sample.shape == SampleShape::disc,
          "loading.brazilian_contact = curved_jaws or flattened needs loading.test = brazilian "
          "and sample.shape = disc");
  const double radius = 0.5 * c.sample.disc_diameter;
  if (contact == BrazilianContact::flattened) {
    const double angle = c.loading.flat_loading_angle_degrees;
    require(angle > 0.0 && angle <= limits::max_flat_loading_angle_degrees,
            "loading.flat_loading_angle must lie in (0, " +
                format_number(limits::max_flat_loading_angle_degrees) + "] degrees");
    m.strength_factor = flattened_disc_factor(0.5 * angle * std::numbers::pi / 180.0);
    return;
  }
  const double ratio = c.loading.jaw_radius_ratio;
  require(ratio >= limits::min_jaw_radius_ratio && ratio <= limits::max_jaw_radius_ratio,
          "loading.jaw_radius_ratio must lie in [" + format_number(limits::min_jaw_radius_ratio) +
              ", " + format_number(limits::max_jaw_radius_ratio) + "]");
  Platens& p = m.platens;
  p.curved = true;
  p.jaw_radius = ratio * radius;
  p.jaw_centre_x = 0.5 * (m.sample_extent.x_min + m.sample_extent.x_max);
  require(c.loading.jaw_contact_gap > 0.0 && c.loading.jaw_contact_gap <= 1.0,
          "loading.jaw_contact_gap must lie in (0, 1] (a fraction of dx)");
  p.jaw_contact_gap = c.loading.jaw_contact_gap;
}

// Whether the flat platens' ghosts continue the unrotated hexagonal lattice (docs/engine.md §5.4).
bool ghosts_continue_hexagonal_lattice(const SimulationConfig& c) {
  const bool curved = c.loading.test == LoadingTest::brazilian &&
                      c.loading.brazilian_contact == BrazilianContact::curved_jaws;
  return c.loading.platen_ghosts == PlatenGhosts::lattice && !curved &&
         c.lattice.arrangement == Arrangement::hexagonal && c.lattice.rotation_degrees == 0.0;
}

// Each particle's row partner for the lattice-continuing ghosts (Platens::ghost_partner). The
// hexagonal lattice's sites are at x = x_ref + k a/2, y = y_ref + r b with k + r of one parity
// (arrangement.h): a row's sites have every other half-spacing k. The mirror image of a row in a
// plane half a row pitch beyond it must land on the half-spacings the row does not have, so the
// ghost of site k is built from the midpoint of k and k + 2s: s = +1 for the rows whose sites
// have the parity of the leftmost particle's, s = -1 for the others (so the ghosts stay over the
// sample). A site without that partner (a row's end) extrapolates from k - 2s.
void set_up_hexagonal_ghosts(Model& m) {
  const int n = m.particle_count;
  const double a = hexagonal_spacing(m.spacing), b = hexagonal_row_pitch(m.spacing);
  const double x_ref = *std::min_element(m.x0.begin(), m.x0.end());
  const double y_ref = *std::min_element(m.y0.begin(), m.y0.end());
  auto site = [&](int i) {
    return std::pair<long, long>{std::lround(2.0 * (m.x0[i] - x_ref) / a),
                                 std::lround((m.y0[i] - y_ref) / b)};
  };
  std::map<std::pair<long, long>, int> index_of_site;
  for (int i = 0; i < n; ++i) index_of_site[site(i)] = i;
  Platens& p = m.platens;
  auto index = [&](long k, long r) {
    const auto found = index_of_site.find({k, r});
    return found == index_of_site.end() ? -1 : found->second;
  };
  p.ghost_partner.assign(n, -1);
  p.ghost_back.assign(n, -1);
  p.ghost_glide.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    const auto [k, r] = site(i);
    const long s = (k % 2 == 0) ? 1 : -1;  // x_ref is a site of the leftmost particle's kind
    p.ghost_glide[i] = 0.5 * a * static_cast<double>(s);
    p.ghost_partner[i] = index(k + 2 * s, r);
    p.ghost_back[i] = index(k - 2 * s, r);
  }
}

void set_up_platens(Model& m, const SimulationConfig& c) {
  m.test = c.loading.test;
  // docs/engine.md §5.4: the planes lie half a row pitch beyond the outermost particle centres:
  // dx/2 on the square lattice [P], b/2 = (sqrt 3 / 4) a on the hexagonal lattice when the
  // ghosts continue it.
  const bool continue_hexagonal = ghosts_continue_hexagonal_lattice(c);
  const double row_pitch = continue_hexagonal ? hexagonal_row_pitch(m.spacing) : m.spacing;
  m.nominal_length = m.sample_extent.height() + row_pitch;  // plane to plane at t = 0
  m.loaded_width = m.sample_extent.width() + m.spacing;
  Platens& p = m.platens;
  p.enabled = c.loading.test != LoadingTest::none;
  if (!p.enabled) return;
  p.start_y[0] = m.sample_extent.y_max + 0.5 * row_pitch;
  p.start_y[1] = m.sample_extent.y_min - 0.5 * row_pitch;
  if (continue_hexagonal) set_up_hexagonal_ghosts(m);
  if (c.loading.test == LoadingTest::tension) {  // the grips move outwards
    p.direction[0] = 1.0;
    p.direction[1] = -1.0;
  }
  p.moving[0] = true;
  p.moving[1] = !c.loading.one_platen_moving;
  p.speed = platen_speed_for_rate(c.loading, m.nominal_length);
  p.ramp_time = effective_ramp_time(c.loading, m.nominal_length, m.max_sound_speed);
  p.sticking = c.loading.sticking_platens;
  set_up_brazilian_contact(m, c);
}

// n zeros into a buffer of Scratch, or into each of a per-platen pair of buffers.
void assign_zeros(std::vector<double>& v, int n) { v.assign(n, 0.0); }
void assign_zeros(std::vector<double> (&per_platen)[2], int n) {
  for (std::vector<double>& v : per_platen) v.assign(n, 0.0);
}

}  // namespace

double platen_speed_for_rate(const LoadingConfig& loading, double length) {
  return loading.strain_rate * length / (loading.one_platen_moving ? 1.0 : 2.0);
}

Model build_model(const SimulationConfig& config, const Specimen& specimen) {
  validate(config, specimen);
  Model m;
  m.particle_count = static_cast<int>(specimen.size());
  m.spacing = specimen.spacing;
  m.smoothing_length = config.solver.smoothing_length_ratio * specimen.spacing;
  m.kernel = CubicSplineKernel(m.smoothing_length);
  m.solver = config.solver;
  m.minerals = config.minerals;
  m.sample_extent = extent_of(specimen.x, specimen.y);

  const CellGrid grid =
      make_grid(m.sample_extent, m.smoothing_length, 2.0 * m.smoothing_length, 1);
  fill_particles(m, config, specimen, cell_order(specimen, grid));
  set_up_platens(m, config);
  m.dt = config.solver.courant * m.smoothing_length /
         (m.max_sound_speed + config.solver.speed_allowance);

  MaterialInputs inputs;
  inputs.minerals = &m.minerals;
  inputs.mineral = &m.mineral;
  inputs.strength_scale = &m.strength_scale;
  inputs.youngs_modulus = &m.youngs_modulus;
  inputs.poisson_ratio = &m.poisson_ratio;
  inputs.smoothing_length = m.smoothing_length;
  inputs.crack = config.solver.crack;
  m.material = make_material(config.solver.material, inputs);
  m.specimen = std::make_shared<const Specimen>(specimen);
  return m;
}

State initial_state(const Model& m) {
  State s;
  s.resize(m.particle_count);
  s.x = m.x0;
  s.y = m.y0;
  s.rho = m.density0;
  s.platen_y[0] = m.platens.start_y[0];
  s.platen_y[1] = m.platens.start_y[1];
  return s;
}

Scratch make_scratch(const Model& m, double skin_fraction) {
  const int n = m.particle_count;
  const int items = 3 * n;  // real particles + a ghost slot per particle and platen
  const double support = m.kernel.support();
  Scratch w;
  CandidateRows& c = w.candidates;
  c.skin = skin_fraction * m.smoothing_length;
  w.grid = make_grid(m.sample_extent, m.smoothing_length, support + c.skin, items);
  c.rows.reserve(n, row_capacity(support + c.skin, m.spacing));
  c.x.assign(n, 0.0);
  c.y.assign(n, 0.0);
  c.reach.assign(n, 0.0);
  c.binned.reserve(items);
  w.neighbours.reserve(n, c.rows.stride);  // a neighbour row is a subset of its candidate row
  w.ghosts.active.reserve(2 * n);
  PairInputs& p = w.pair;
#define ROCKFRAC_SIZE_PAIR_FIELD(name, unit, doc) p.name.assign(items, 0.0);
  ROCKFRAC_PAIR_INPUT_FIELDS(ROCKFRAC_SIZE_PAIR_FIELD)
#undef ROCKFRAC_SIZE_PAIR_FIELD
  w.pair_records.assign(static_cast<std::size_t>(items) * kPairRecordDoubles, 0.0);
  w.smooth_records.assign(4 * static_cast<std::size_t>(n), 0.0);
  std::copy(m.mass.begin(), m.mass.end(), p.mass.begin());
  std::copy(m.sound_speed.begin(), m.sound_speed.end(), p.sound_speed.begin());
#define ROCKFRAC_SIZE_SCRATCH_FIELD(name, extent, unit, doc) assign_zeros(w.name, n);
  ROCKFRAC_SCRATCH_PARTICLE_FIELDS(ROCKFRAC_SIZE_SCRATCH_FIELD)
#undef ROCKFRAC_SIZE_SCRATCH_FIELD
  return w;
}

}  // namespace rockfrac
