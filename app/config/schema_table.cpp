// The parameter table of scenario files: every key with its type, unit, range, reload rule,
// provenance and documentation (app/config/config_schema.h). Defaults are not written here:
// they are read from the default-constructed structs of engine/config.h and
// app/config/scenario_config.h, so the table and the structs cannot disagree. The checks and
// texts over the table are in config_schema.cpp.
#include "app/config/schema_table.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <utility>

#include "app/config/render_fields.h"
#include "app/config/schema_builders.h"
#include "app/config/toml_document.h"
#include "engine/limits.h"

namespace rockfrac::app {

namespace {

using namespace schema_builders;


std::vector<std::pair<std::string, int>> mineral_choices() {
  std::vector<std::pair<std::string, int>> out;
  const std::vector<std::string> names = mineral_names();
  for (std::size_t k = 0; k < names.size(); ++k) out.emplace_back(names[k], static_cast<int>(k));
  return out;
}

std::string check_run_name(const std::string& name) {
  if (name.empty()) return "must not be empty";
  if (name.front() == '.') return "must not start with '.'";
  if (name.size() > 200)  // a folder name: file systems allow 255 bytes
    return "is " + std::to_string(name.size()) + " characters long; at most 200 (it names the output folder)";
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      return "may only hold letters, digits, '_', '-' and '.' (it names the output folder)";
  return "";
}

void add_scenario_keys(std::vector<Param>& t) {
  t.push_back(text("scenario.name", FIELD(scenario.name), Reload::restart, "[DEFAULT]",
                   "Run name; names the output folder. Default: the scenario file name "
                   "without .toml.",
                   check_run_name));
  t.push_back(text("scenario.description", FIELD(scenario.description), Reload::live, "[DEFAULT]",
                   "Free text shown by `rockfrac check` and in the overlay."));
}

void add_lattice_keys(std::vector<Param>& t) {
  t.push_back(quantity("lattice.spacing", FIELD(simulation.lattice.spacing), "mm",
                       left_open(0, 10e-3), Reload::restart, "[D]",
                       "Square lattice spacing dx: 50 mm / 125 particles (docs/specimen.md §1)."));
  t.push_back(quantity("lattice.width", FIELD(simulation.lattice.width), "mm", left_open(0, 1.0),
                       Reload::restart, "[P]",
                       "Width of the parent specimen N1; a whole number of spacings."));
  t.push_back(quantity("lattice.height", FIELD(simulation.lattice.height), "mm", left_open(0, 1.0),
                       Reload::restart, "[P]",
                       "Height of N1 (the loading direction); a whole number of spacings."));
  t.push_back(choice<Arrangement>(
      "lattice.arrangement", FIELD(simulation.lattice.arrangement),
      {{arrangement_name(Arrangement::square), Arrangement::square},
       {arrangement_name(Arrangement::hexagonal), Arrangement::hexagonal},
       {arrangement_name(Arrangement::blue_noise), Arrangement::blue_noise}},
      Reload::restart, "[P: square]",
      "Particle arrangement filling N1: the paper's square lattice, a hexagonal (triangular) "
      "lattice (both of area dx^2 per particle), or blue noise (a jittered square lattice "
      "relaxed by Lloyd iterations, Lloyd 1982; each particle has its Voronoi cell's area, "
      "mean dx^2). The shipped scenarios use square at h = 1.21 dx "
      "(scenarios/base/discretisation.toml); docs/discretisation.md."));
  t.push_back(integer("lattice.arrangement_seed", FIELD(simulation.lattice.arrangement_seed),
                      closed(0, 9.2e18), Reload::restart, "[DEFAULT]",
                      "Seed of std::mt19937_64 for the blue-noise jitter (blue_noise only)."));
  t.push_back(integer("lattice.relaxation_iterations",
                      FIELD(simulation.lattice.relaxation_iterations), closed(0, 1000),
                      Reload::restart, "[DEFAULT; L: Lloyd 1982]",
                      "Lloyd iterations of the blue-noise arrangement; 30 even the Voronoi "
                      "areas from 25 % to 5.6 % rms of dx^2, and each particle carries its own "
                      "cell area (docs/discretisation.md)."));
  t.push_back(quantity(
      "lattice.rotation_degrees", FIELD(simulation.lattice.rotation_degrees), "",
      closed(-90, 90), Reload::restart, "[P: 0, the paper's lattice]",
      "Counter-clockwise rotation of the particle arrangement, in degrees, about the centre of "
      "N1, inside the fixed N1, sample and platens: relative to the lattice the same as rotating "
      "grains, sample and platens together by minus this angle. Not 0: the arrangement is "
      "generated over a square covering N1, rotated, and each block face gets one straight row "
      "of particles dx/2 inside it (flat platen contact); particles carry their Voronoi "
      "cells' areas (docs/discretisation.md)."));
}

void add_sample_keys(std::vector<Param>& t) {
  t.push_back(choice<SampleShape>(
      "sample.shape", FIELD(simulation.sample.shape),
      {{"n1", SampleShape::n1},
       {"disc", SampleShape::disc},
       {"block", SampleShape::block},
       {"rectangle", SampleShape::rectangle}},
      Reload::restart, "[P]",
      "Sample cut from the centre of N1: n1 (all of it), disc (Brazilian test), block "
      "(compression test), rectangle (centred, for verification tests)."));
  t.push_back(quantity("sample.disc_diameter", FIELD(simulation.sample.disc_diameter), "mm",
                       left_open(0, 1.0), Reload::restart, "[P]", "Brazilian disc diameter D."));
  t.push_back(quantity("sample.disc_centre_x", FIELD(simulation.sample.disc_centre[0]), "mm",
                       closed(0, 1.0), Reload::restart, "[D]",
                       "Disc centre x: the N1 lattice point i = 62 (docs/specimen.md §7)."));
  t.push_back(quantity("sample.disc_centre_y", FIELD(simulation.sample.disc_centre[1]), "mm",
                       closed(0, 1.0), Reload::restart, "[D]",
                       "Disc centre y: the lattice point j = 125, which gives the paper's 12281 "
                       "particles."));
  t.push_back(
      quantity("sample.block_y_min", FIELD(simulation.sample.block_y_min), "mm", closed(0, 1.0),
               Reload::restart, "[D]",
               "Lowest particle row kept in the block (rows j = 87..161, docs/specimen.md §7)."));
  t.push_back(quantity("sample.block_y_max", FIELD(simulation.sample.block_y_max), "mm",
                       closed(0, 1.0), Reload::restart, "[D]",
                       "Top of the block, exclusive: 30 mm high with block_y_min [P]."));
  t.push_back(quantity("sample.weak_particle_strength_factor",
                       FIELD(simulation.sample.weak_particle_strength_factor), "", left_open(0, 1),
                       Reload::restart, "[DEFAULT: 1 = none]",
                       "The particle nearest sample.weak_particle_x/y has its strengths "
                       "(sigma_c, sigma_t) multiplied by this: the weak spot where a tension "
                       "plate's crack starts (docs/discretisation.md)."));
  t.push_back(quantity("sample.weak_particle_x", FIELD(simulation.sample.weak_particle_position[0]),
                       "mm", closed(0, 1.0), Reload::restart, "[DEFAULT: N1 centre]",
                       "Where the weak particle is (the nearest particle of the sample)."));
  t.push_back(quantity("sample.weak_particle_y", FIELD(simulation.sample.weak_particle_position[1]),
                       "mm", closed(0, 1.0), Reload::restart, "[DEFAULT: N1 centre]",
                       "Height of the weak particle (the nearest particle of the sample) and of "
                       "the edge notch."));
  t.push_back(quantity("sample.notch_length", FIELD(simulation.sample.notch_length), "mm",
                       closed(0, 1.0), Reload::restart, "[DEFAULT: 0 = none]",
                       "Edge notch: the particles within dx/2 of the height "
                       "sample.weak_particle_y and closer than this to the sample's left edge "
                       "are removed (a one-row slit where a tension crack starts)."));
  t.push_back(quantity("sample.rectangle_width", FIELD(simulation.sample.rectangle_width), "mm",
                       left_open(0, 1.0), Reload::restart, "[DEFAULT]",
                       "Width of the centred rectangle (shape = rectangle)."));
  t.push_back(quantity("sample.rectangle_height", FIELD(simulation.sample.rectangle_height), "mm",
                       left_open(0, 1.0), Reload::restart, "[DEFAULT]",
                       "Height of the centred rectangle (shape = rectangle)."));
}

void add_polycrystal_keys(std::vector<Param>& t) {
  t.push_back(flag("polycrystal.enabled", FIELD(simulation.polycrystal.enabled), Reload::restart,
                   "[P]",
                   "Voronoi grains, 6:3:1 minerals and Weibull scatter (docs/specimen.md §2-§6); "
                   "false: one homogeneous mineral without scatter."));
  t.push_back(choice<int>("polycrystal.homogeneous_mineral",
                          FIELD(simulation.polycrystal.homogeneous_mineral), mineral_choices(),
                          Reload::restart, "[DEFAULT]",
                          "Mineral of the whole sample when enabled = false."));
  t.push_back(integer("polycrystal.seed", FIELD(simulation.polycrystal.seed), closed(0, 9.2e18),
                      Reload::restart, "[DEFAULT]",
                      "Seed of std::mt19937_64 for the grain seeds, minerals and Weibull draws."));
  t.push_back(quantity("polycrystal.min_seed_distance",
                       FIELD(simulation.polycrystal.min_seed_distance), "mm", left_open(0, 0.1),
                       Reload::restart, "[DEFAULT]",
                       "l_min of inequality (6); the paper's text says 0.3 mm, read as 3 mm "
                       "(docs/specimen.md §2)."));
  t.push_back(quantity("polycrystal.max_seed_distance",
                       FIELD(simulation.polycrystal.max_seed_distance), "mm", left_open(0, 0.1),
                       Reload::restart, "[DEFAULT]",
                       "l_max of (6): a trial point farther than this from every seed is "
                       "rejected."));
  t.push_back(integer("polycrystal.max_consecutive_rejections",
                      FIELD(simulation.polycrystal.max_consecutive_rejections),
                      closed(1, limits::max_consecutive_rejections),
                      Reload::restart, "[DEFAULT]",
                      "Seeding stops after this many consecutive rejected trial points."));
  t.push_back(quantity("polycrystal.fraction_tolerance",
                       FIELD(simulation.polycrystal.fraction_tolerance), "", left_open(0, 1),
                       Reload::restart, "[DEFAULT]",
                       "Minerals are redrawn until every |f_k - target_k| <= this "
                       "(docs/specimen.md §5)."));
  t.push_back(integer("polycrystal.max_classification_draws",
                      FIELD(simulation.polycrystal.max_classification_draws), closed(1, 1e9),
                      Reload::restart, "[DEFAULT]",
                      "Mineral classification gives up after this many draws."));
  t.push_back(choice<WeibullConvention>(
      "polycrystal.weibull", FIELD(simulation.polycrystal.weibull),
      {{"mean_preserving", WeibullConvention::mean_preserving},
       {"scale_equals_mean", WeibullConvention::scale_equals_mean}},
      Reload::restart, "[DEFAULT]",
      "Weibull sampling: mean_preserving w = (-ln(1-xi))^(1/m) / Gamma(1+1/m), mean 1; "
      "scale_equals_mean: RFPA's u0 = tabulated mean (docs/specimen.md §6)."));
  t.push_back(flag("polycrystal.scatter_strength", FIELD(simulation.polycrystal.scatter_strength),
                   Reload::restart, "[P]",
                   "Scale sigma_c and sigma_t of each particle by its Weibull w."));
  t.push_back(flag("polycrystal.scatter_modulus", FIELD(simulation.polycrystal.scatter_modulus),
                   Reload::restart, "[DEFAULT]",
                   "Also scale E by an independent Weibull draw with the same m."));
}

auto mineral_member(std::size_t k, double MineralProperties::*member) {
  auto access = [ k, member ](auto& c) -> auto& { return c.simulation.minerals[k].*member; };
  return access;
}

void add_mineral_keys(std::vector<Param>& t) {
  const std::vector<std::string> names = mineral_names();
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::string prefix = "minerals." + names[k] + ".";
    // Elastic constants: S8 (Carmichael 1989) for feldspar and quartz, S9 for biotite.
    const std::string source = names[k] == "biotite" ? "S9" : "S8";
    auto add = [&](const std::string& leaf, double MineralProperties::*member,
                   const std::string& unit, Interval range, const std::string& provenance,
                   const std::string& doc) {
      t.push_back(quantity(prefix + leaf, mineral_member(k, member), unit, range, Reload::restart,
                           provenance, doc));
    };
    t.push_back(quantity(
        prefix + "volume_fraction",
        [k](auto& c) -> auto& { return c.simulation.polycrystal.target_fractions[k]; }, "",
        closed(0, 1), Reload::restart, "[P]",
        "Target area fraction of the mineral (6:3:1); the three sum to 1."));
    add("density", &MineralProperties::density, "kg/m^3", left_open(0, 20000), "[L:" + source + "]",
        "Density rho.");
    add("youngs_modulus", &MineralProperties::youngs_modulus, "GPa", left_open(0, 1e12),
        "[L:" + source + " -> D]",
        "Young's modulus E from the aggregate K, G (docs/materials.md §3.1).");
    add("poisson_ratio", &MineralProperties::poisson_ratio, "",
        open(limits::min_poisson_ratio, limits::max_poisson_ratio), "[L:" + source + " -> D]",
        "Poisson's ratio nu from the aggregate K, G.");
    add("compressive_strength", &MineralProperties::compressive_strength, "MPa", left_open(0, 1e10),
        "[DEFAULT]", "Mean uniaxial compressive strength sigma_c.");
    add("tensile_strength", &MineralProperties::tensile_strength, "MPa", left_open(0, 1e10),
        "[DEFAULT]", "Mean tensile strength sigma_t (< sigma_c; alpha = sigma_t/sigma_c).");
    add("utss_b", &MineralProperties::utss_b, "", closed(0, limits::max_utss_b),
        "[DEFAULT; P: 0.5..1 for rock]",
        "UTSS intermediate principal stress parameter b (docs/materials.md §1.2).");
    add("weibull_m", &MineralProperties::weibull_m, "", closed(limits::min_weibull_m, 1e6), "[P]",
        "Weibull homogeneity index m of the particle strengths.");
    add("fractured_B", &MineralProperties::fractured_B, "", left_open(0, 100), "[DEFAULT]",
        "B_f, scale of the fractured strength surface (docs/materials.md §1.3).");
    add("fractured_M", &MineralProperties::fractured_M, "", open(0, limits::max_fractured_M),
        "[DEFAULT]", "M_f, pressure exponent of the fractured surface.");
    add("damage_D1", &MineralProperties::damage_D1, "", left_open(0, 100), "[DEFAULT]",
        "D1, failure strain scale of the damage law (docs/materials.md §1.4).");
    add("damage_D2", &MineralProperties::damage_D2, "", left_open(0, 100), "[DEFAULT]",
        "D2, failure strain exponent.");
    add("fracture_energy", &MineralProperties::fracture_energy, "N/m", left_open(0, 1e6),
        "[DEFAULT]",
        "G_f: the UTSS crack-band floor (docs/materials.md §1.4) and the tensile channel's "
        "energy per crack area (§7).");
  }
}

void add_solver_keys(std::vector<Param>& t) {
  t.push_back(choice<std::string>(
      "solver.material", FIELD(simulation.solver.material),
      {{"elastic", "elastic"},
       {"utss_damage", "utss_damage"},
       {"utss_tensile_damage", "utss_tensile_damage"}},
      Reload::restart, "[DEFAULT]",
      "Constitutive model by name: elastic, utss_damage (UTSS strength, damage; "
      "docs/materials.md §1), or utss_tensile_damage (utss_damage with a tensile crack "
      "channel; docs/materials.md §7)."));
  t.push_back(quantity("solver.smoothing_length_ratio",
                       FIELD(simulation.solver.smoothing_length_ratio), "",
                       closed(limits::min_smoothing_length_ratio,
                              limits::max_smoothing_length_ratio),
                       Reload::restart, "[P]",
                       "h/dx (the paper: h = dx = 0.4 mm). The shipped scenarios set 1.21 "
                       "(scenarios/base/discretisation.toml, docs/discretisation.md)."));
  t.push_back(quantity("solver.courant", FIELD(simulation.solver.courant), "",
                       left_open(0, limits::max_courant), Reload::restart, "[P]",
                       "C in dt = C h / (c + |v|) (docs/engine.md §3.9). The shipped scenarios "
                       "set 0.248 with h = 1.21 dx: C h = 0.300 dx, the paper's time step."));
  t.push_back(quantity("solver.speed_allowance", FIELD(simulation.solver.speed_allowance), "m/s",
                       closed(0, 1e4), Reload::restart, "[DEFAULT]",
                       "Particle speed |v| budgeted into the fixed time step."));
  t.push_back(quantity("solver.av_alpha", FIELD(simulation.solver.av_alpha), "", closed(0, 10),
                       Reload::live, "[DEFAULT; L:S5]",
                       "Monaghan linear artificial viscosity alpha_Pi (docs/engine.md §3.6)."));
  t.push_back(quantity("solver.av_beta", FIELD(simulation.solver.av_beta), "", closed(0, 20),
                       Reload::live, "[DEFAULT; L:S5]",
                       "Monaghan quadratic artificial viscosity beta_Pi."));
  t.push_back(quantity("solver.av_eta2", FIELD(simulation.solver.av_eta2), "", left_open(0, 1),
                       Reload::restart, "[L]", "eta^2 / h^2 in mu_ij of the viscosity."));
  t.push_back(quantity("solver.smoothing", FIELD(simulation.solver.smoothing), "",
                       closed(0, limits::max_smoothing), Reload::live, "[DEFAULT]",
                       "Conservative smoothing alpha_cs, 0 = off; sensible 0.01-0.1 "
                       "(docs/engine.md §3.8)."));
  t.push_back(choice<KernelCorrection>(
      "solver.kernel_correction", FIELD(simulation.solver.kernel_correction),
      {{"none", KernelCorrection::none},
       {"randles_libersky", KernelCorrection::randles_libersky},
       {"bonet_lok", KernelCorrection::bonet_lok}},
      Reload::restart,
      "[P: none, the paper's uncorrected SPH; L: Randles and Libersky 1996, Bonet and Lok 1999]",
      "Kernel-gradient correction C_i grad W, C_i = M_i^-T, M_i = sum_j V_j (x_j - x_i) (x) "
      "grad W (exact for linear fields at free edges): randles_libersky in the velocity "
      "gradient and density rate only, bonet_lok also in momentum and energy (variational form: "
      "momentum, angular momentum and energy conserved). A particle whose M_i is nearly singular "
      "keeps grad W (docs/discretisation.md)."));
  t.push_back(quantity("solver.artificial_stress", FIELD(simulation.solver.artificial_stress), "",
                       closed(0, 2), Reload::restart,
                       "[P: 0, off; L: Monaghan 2000, Gray, Monaghan and Swift 2001: 0.3]",
                       "epsilon of the artificial stress against the tensile instability, "
                       "R_i = -epsilon (tensile principal part of sigma_i / rho_i^2), pair term "
                       "(W(r)/W(dx))^n (R_i + R_j); 0 = off (docs/discretisation.md)."));
  t.push_back(integer("solver.artificial_stress_exponent",
                      FIELD(simulation.solver.artificial_stress_exponent), closed(1, 12),
                      Reload::restart, "[L: Monaghan 2000, n = 4]",
                      "n of the artificial stress's pair factor (W(r_ij)/W(dx))^n."));
  t.push_back(choice<CrackModel>(
      "solver.crack.model", FIELD(simulation.solver.crack.model),
      {{"directional", CrackModel::directional}, {"isotropic", CrackModel::isotropic}},
      Reload::restart, "[DEFAULT]",
      "utss_tensile_damage: a fixed crack degrades the stress normal to itself (directional) "
      "or the whole tensor (isotropic; docs/materials.md §7)."));
  t.push_back(choice<CrackDriver>(
      "solver.crack.driver", FIELD(simulation.solver.crack.driver),
      {{"stress", CrackDriver::stress}, {"strain", CrackDriver::strain}}, Reload::restart,
      "[DEFAULT; L: Bazant & Oh 1983; strain: Grady & Kipp 1980, Benz & Asphaug 1995]",
      "utss_tensile_damage: crack onset and softening on sigma_1 (stress, Rankine) or on the "
      "largest principal extension E eps_1 = sigma_1 - nu sigma_2 (strain)."));
  t.push_back(quantity("solver.crack.friction", FIELD(simulation.solver.crack.friction), "",
                       closed(0, 10), Reload::restart, "[DEFAULT; L: Byerlee 1978]",
                       "Friction mu of a closed crack: |sigma_nt| <= (1 - d_t) sigma_t + "
                       "mu <-sigma_nn> (docs/materials.md §7)."));
  t.push_back(quantity("solver.crack.shear_tension_factor",
                       FIELD(simulation.solver.crack.shear_tension_factor), "", closed(1, 100),
                       Reload::restart, "[DEFAULT]",
                       "utss_tensile_damage: its UTSS shear channel uses sigma_t,s = factor "
                       "sigma_t, so the crack, not the shear surface, takes tension (§7.4)."));
}

void add_loading_keys(std::vector<Param>& t) {
  t.push_back(choice<LoadingTest>(
      "loading.test", FIELD(simulation.loading.test),
      {{"none", LoadingTest::none},
       {"brazilian", LoadingTest::brazilian},
       {"ucs", LoadingTest::ucs},
       {"tension", LoadingTest::tension}},
      Reload::restart, "[P]",
      "none (free body), brazilian (disc, sigma_t = 2 P / (pi D)), ucs (block, sigma_c = P / "
      "W), tension (block pulled by its end faces, glued grips with free lateral slip, "
      "sigma_t = P / W with the tensile load positive; not in the paper, "
      "docs/discretisation.md)."));
  t.push_back(quantity("loading.strain_rate", FIELD(simulation.loading.strain_rate), "/s",
                       left_open(0, 1e6), Reload::live, "[DEFAULT]",
                       "Nominal strain rate after the ramp; platen speed v0 = rate L / 2 with "
                       "both platens moving (docs/engine.md §5.2-§5.3). Live: v0 changes at once, t0 "
                       "stays."));
  t.push_back(quantity("loading.ramp_time", FIELD(simulation.loading.ramp_time), "s", closed(0, 10),
                       Reload::restart, "[DEFAULT]",
                       "t0 of the linear velocity ramp; 0 = max(0.1 reference_strain / "
                       "strain_rate, ramp_transit_times L / c_max)."));
  t.push_back(quantity("loading.ramp_transit_times",
                       FIELD(simulation.loading.ramp_transit_times), "", closed(0, 100),
                       Reload::restart, "[DEFAULT]",
                       "Lower bound of the derived t0 in longitudinal wave transits L / c_max: a "
                       "shorter ramp is an impact (rho c v into the sample); 0 = off."));
  t.push_back(quantity("loading.reference_strain", FIELD(simulation.loading.reference_strain), "",
                       left_open(0, 1), Reload::restart, "[DEFAULT]",
                       "eps_ref ~ sigma_c,mix / E_mix, sets the derived ramp time."));
  t.push_back(flag("loading.one_platen_moving", FIELD(simulation.loading.one_platen_moving),
                   Reload::restart, "[DEFAULT]",
                   "false: both platens move, rate = 2 v0 / L; true: one moves, rate = v0 / L."));
  t.push_back(flag("loading.sticking_platens", FIELD(simulation.loading.sticking_platens),
                   Reload::restart, "[DEFAULT]", "false: free-slip platens; true: sticking."));
  t.push_back(choice<PlatenGhosts>(
      "loading.platen_ghosts", FIELD(simulation.loading.platen_ghosts),
      {{"lattice", PlatenGhosts::lattice}, {"mirror", PlatenGhosts::mirror}},
      Reload::restart, "[P: mirror; DEFAULT: mirror]",
      "The flat platens' ghosts: lattice continues the particle arrangement beyond the plane "
      "(on the unrotated hexagonal lattice: the plane half a row pitch beyond the outermost "
      "row, each ghost the mirror image of the midpoint of its particle and the particle's "
      "neighbour in the row); mirror is the plain mirror image at dx/2 on every arrangement. "
      "They differ only on the unrotated hexagonal lattice, where the mirror seeds an "
      "alternating sigma_xx of +-2-6 % of the load; lattice is a candidate, not yet shipped "
      "(docs/discretisation.md)."));
  t.push_back(choice<BrazilianContact>(
      "loading.brazilian_contact", FIELD(simulation.loading.brazilian_contact),
      {{"flat", BrazilianContact::flat},
       {"curved_jaws", BrazilianContact::curved_jaws},
       {"flattened", BrazilianContact::flattened}},
      Reload::restart, "[P: flat]",
      "How the Brazilian disc meets the platens: flat (round disc, flat platens), curved_jaws "
      "(rigid jaws of radius jaw_radius_ratio R, ISRM 1978) or flattened (two flats of loading "
      "angle flat_loading_angle, flat platens, Wang et al. 2004) (docs/engine.md §5.9)."));
  t.push_back(quantity("loading.jaw_radius_ratio", FIELD(simulation.loading.jaw_radius_ratio), "",
                       closed(limits::min_jaw_radius_ratio, limits::max_jaw_radius_ratio),
                       Reload::restart, "[L: ISRM 1978]",
                       "Radius of the curved jaws over the disc radius (curved_jaws)."));
  t.push_back(quantity("loading.jaw_contact_gap", FIELD(simulation.loading.jaw_contact_gap), "",
                       left_open(0, 1), Reload::restart, "[DEFAULT]",
                       "Curved jaws: a particle is held fully when its dx/2 reaches the jaw, not "
                       "at all from a gap of this fraction of dx (docs/engine.md §5.9)."));
  t.push_back(quantity("loading.flat_loading_angle",
                       FIELD(simulation.loading.flat_loading_angle_degrees), "",
                       left_open(0, limits::max_flat_loading_angle_degrees), Reload::restart,
                       "[DEFAULT; L: Wang et al. 2004]",
                       "Loading angle 2 alpha of the flattened disc, in degrees: each flat is "
                       "2 R sin(alpha) wide (flattened)."));
}

void add_stop_keys(std::vector<Param>& t) {
  t.push_back(quantity("stop.nominal_strain", FIELD(simulation.loading.stop_nominal_strain), "",
                       closed(0, 1), Reload::live, "[DEFAULT: 3 eps_ref]",
                       "Stop at this nominal strain 2 u / L; 0 = off."));
  t.push_back(quantity("stop.post_peak_fraction", FIELD(simulation.loading.stop_post_peak_fraction),
                       "", right_open(0, 1), Reload::live, "[DEFAULT]",
                       "After the peak, stop when the average platen force falls below this "
                       "fraction of the peak; 0 = off."));
  t.push_back(quantity("stop.post_peak_strain_ratio",
                       FIELD(simulation.loading.stop_post_peak_strain_ratio), "", closed(0, 1000),
                       Reload::live, "[DEFAULT]",
                       "Stop when the nominal strain reaches this multiple of the strain at the "
                       "peak force (the 1 /s disc splits fully between 2 and 3 x); 0 = off."));
  t.push_back(quantity("stop.end_time", FIELD(stop.end_time), "s", closed(0, 100), Reload::live,
                       "[DEFAULT]", "Stop at this simulated time; 0 = off."));
  t.push_back(integer("stop.max_steps", FIELD(stop.max_steps), closed(0, 1e12), Reload::live,
                      "[DEFAULT]", "Stop after this many leap-frog steps; 0 = off."));
}

void add_output_keys(std::vector<Param>& t) {
  Param fields = base("output.fields", ParamType::choice_list, Reload::live, "[DEFAULT]",
                      "Fields drawn into frames/<field>_NNNNN.png (one image sequence each).");
  for (const RenderFieldInfo& f : render_fields()) fields.choices.emplace_back(f.name);
  fields.get = [](const ScenarioConfig& c) -> ParamValue {
    std::vector<std::string> names;
    for (const RenderField f : c.output.fields) names.emplace_back(render_field_name(f));
    return names;
  };
  fields.set = [](ScenarioConfig& c, const ParamValue& v) {
    c.output.fields.clear();
    for (const std::string& n : std::get<std::vector<std::string>>(v))
      c.output.fields.push_back(*render_field_from_name(n));
  };
  t.push_back(std::move(fields));
  t.push_back(choice<FrameSchedule>(
      "output.frame_every", FIELD(output.frame_every),
      {{"strain", FrameSchedule::strain}, {"time", FrameSchedule::time}}, Reload::live, "[DEFAULT]",
      "Space frames by nominal strain (comparable across rates) or by simulated time."));
  t.push_back(quantity("output.frame_strain_interval", FIELD(output.frame_strain_interval), "",
                       left_open(0, 1), Reload::live, "[DEFAULT]",
                       "Nominal strain between frames (frame_every = strain)."));
  t.push_back(quantity("output.frame_time_interval", FIELD(output.frame_time_interval), "s",
                       left_open(0, 10), Reload::live, "[DEFAULT]",
                       "Simulated time between frames (frame_every = time)."));
  t.push_back(integer("output.image_width", FIELD(output.image_width), closed(16, 8192),
                      Reload::restart, "[DEFAULT]", "Frame width in pixels, even (ffmpeg yuv420p).",
                      2));
  t.push_back(integer("output.image_height", FIELD(output.image_height), closed(16, 8192),
                      Reload::restart, "[DEFAULT]", "Frame height in pixels, even.", 2));
  t.push_back(flag("output.overlay", FIELD(output.overlay), Reload::live, "[DEFAULT]",
                   "Draw the overlay (time, strain, force curve, colour bar) on every frame."));
  t.push_back(integer("output.vtk_every", FIELD(output.vtk_every), closed(0, 1e6), Reload::live,
                      "[DEFAULT]", "Write a VTK file every N frames for ParaView; 0 = off."));
  t.push_back(flag("output.animation", FIELD(output.animation), Reload::live, "[DEFAULT]",
                   "Encode each field's frames into a video while the run goes, finished at "
                   "its end (needs ffmpeg): animation.mp4 and .gif of the first field, "
                   "animation_<field>.mp4 of the others."));
  t.push_back(quantity("output.animation_fps", FIELD(output.animation_fps), "", closed(1, 120),
                       Reload::live, "[DEFAULT]", "Frames per second of the animations."));
  t.push_back(integer("output.curve_rows_per_frame", FIELD(output.curve_rows_per_frame),
                      closed(1, 10000), Reload::live, "[DEFAULT]",
                      "Rows of curves.csv per frame, evenly spaced in steps; the last is at the "
                      "frame's end."));
  t.push_back(integer("output.checkpoint_every", FIELD(output.checkpoint_every), closed(0, 1e6),
                      Reload::live, "[DEFAULT]",
                      "Write checkpoint.bin every N frames; 0 = only at the end, on Ctrl-C and "
                      "on errors."));
  t.push_back(quantity("output.checkpoint_minutes", FIELD(output.checkpoint_minutes), "",
                       closed(0, 1e6), Reload::live, "[DEFAULT]",
                       "Also write a checkpoint when this many minutes of wall time passed "
                       "since the last one; 0 = off."));
}

void add_probe_keys(std::vector<Param>& t) {
  t.push_back(integer("probes.crack_particles", FIELD(probes.crack_particles), closed(1, 1e9),
                      Reload::live, "[DEFAULT]",
                      "The first crack is visible when a connected set of this many particles "
                      "with D >= crack_damage exists."));
  t.push_back(integer("probes.crack_check_every", FIELD(probes.crack_check_every), closed(1, 1e9),
                      Reload::live, "[DEFAULT]",
                      "Steps between crack checks (at steps divisible by it)."));
  t.push_back(quantity("probes.crack_damage", FIELD(probes.crack_damage), "", left_open(0, 1),
                       Reload::live, "[P: docs/materials.md §1.5]",
                       "Damage from which a particle counts as cracked."));
  t.push_back(quantity("probes.gap_opening", FIELD(probes.gap_opening), "", left_open(0, 10),
                       Reload::live, "[DEFAULT: about w_c = 2 G_f / f_t at dx = 0.4 mm]",
                       "A neighbour pair has opened when its separation grew by this fraction "
                       "of dx (the first gap, docs/usage.md \"Probes\"); 0.02 dx = 8 um at the "
                       "paper's dx, about the critical opening of a traction-free crack band "
                       "(feldspar 7.1 um, docs/tensile_rates.md); 0.1 before issue 11's choice."));
  t.push_back(integer("probes.gap_pairs", FIELD(probes.gap_pairs), closed(1, 1e9), Reload::live,
                      "[P: 5]", "The first gap: a connected set of this many opened pairs."));
  t.push_back(integer("probes.onset_particles", FIELD(probes.onset_particles), closed(1, 1e9),
                      Reload::live, "[DEFAULT: issue 11]",
                      "The damage onset: the first this many particles with D > 0 (their "
                      "centroid in summary.json)."));
  t.push_back(integer("probes.fragment_min_particles", FIELD(probes.fragment_min_particles),
                      closed(1, 1e9), Reload::live, "[DEFAULT]",
                      "Fragments in summary.json count from this many particles up."));
}

void add_colour_keys(std::vector<Param>& t) {
  for (int i = 0; i < render_field_count; ++i) {
    const auto field = static_cast<RenderField>(i);
    if (!is_scalar_field(field)) continue;
    const std::string name(render_field_name(field));
    const std::string prefix = "colour." + name + ".";
    t.push_back(flag(
        prefix + "auto", [i](auto& c) -> auto& { return c.output.colour[i].automatic; },
        Reload::live, "[DEFAULT]",
        "Fit the colour range of " + name + " to each frame; false: use min, max."));
    t.push_back(quantity(
        prefix + "min", [i](auto& c) -> auto& { return c.output.colour[i].min; },
        std::string(render_field_info(field).key_unit), unbounded(), Reload::live, "[DEFAULT]",
        "Value at the bottom of the colour map of " + name + " (auto = false)."));
    t.push_back(quantity(
        prefix + "max", [i](auto& c) -> auto& { return c.output.colour[i].max; },
        std::string(render_field_info(field).key_unit), unbounded(), Reload::live, "[DEFAULT]",
        "Value at the top of the colour map of " + name + " (auto = false)."));
  }
}

void add_run_keys(std::vector<Param>& t) {
  t.push_back(integer("run.threads", FIELD(run.threads), closed(0, 1024), Reload::live, "[DEFAULT]",
                      "OpenMP threads; 0 = the OpenMP default. Results do not depend on it."));
}

#undef FIELD

}  // namespace

std::vector<Param> build_schema() {
  std::vector<Param> t;
  add_scenario_keys(t);
  add_lattice_keys(t);
  add_sample_keys(t);
  add_polycrystal_keys(t);
  add_mineral_keys(t);
  add_solver_keys(t);
  add_loading_keys(t);
  add_stop_keys(t);
  add_output_keys(t);
  add_colour_keys(t);
  add_probe_keys(t);
  add_run_keys(t);
  return t;
}

}  // namespace rockfrac::app
