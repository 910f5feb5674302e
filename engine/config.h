// Plain configuration structs of a rockfrac run, with their defaults.
//
// Every default carries its provenance tag of docs/engine.md §0:
//   [P]       stated in the paper (Ma et al. 2014)
//   [D]       derived by arithmetic from [P] numbers
//   [L:...]   a standard value from the literature, not a statement about the paper
//   [DEFAULT] not recoverable from the paper: our choice, a calibration knob
// All quantities are SI (m, kg, s, Pa) unless a comment says otherwise.
//
// These structs hold no parsing logic: app/ fills them from TOML scenario files and owns
// the key names, units, ranges and live/restart flags (app/config_schema.*).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace rockfrac {

// One mineral's material constants (docs/materials.md §3.1 and §1).
struct MineralProperties {
  std::string name = "feldspar";
  double density = 2630.0;                // rho [kg/m^3]      [L:S8 Carmichael 1989]
  double youngs_modulus = 69.0e9;         // E [Pa]            [L:S8 -> D]
  double poisson_ratio = 0.348;           // nu [-]            [L:S8 -> D]
  double compressive_strength = 160.0e6;  // sigma_c [Pa]      [DEFAULT]
  double tensile_strength = 10.0e6;       // sigma_t [Pa]      [DEFAULT]
  double utss_b = 0.75;                   // UTSS b in [0,1]   [DEFAULT; P: 0.5..1 for rock]
  double weibull_m = 50.0;                // homogeneity index [P]
  double fractured_B = 0.8;               // B_f, fractured surface scale [DEFAULT]
  double fractured_M = 0.6;               // M_f, fractured surface exponent [DEFAULT]
  double damage_D1 = 0.02;                // D1, failure strain scale [DEFAULT]
  double damage_D2 = 1.0;                 // D2, failure strain exponent [DEFAULT]
  double fracture_energy = 30.0;          // G_f [N/m], crack-band regularisation [DEFAULT]
  bool operator==(const MineralProperties&) const = default;
};

// The three minerals of Bukit Timah granite with the defaults of docs/materials.md §3.1,
// in the order feldspar (0), quartz (1), biotite (2).
std::vector<MineralProperties> default_granite_minerals();

// How the particle centres fill the N1 rectangle (docs/discretisation.md). Every arrangement
// gives each particle the volume dx^2 (mass rho dx^2).
enum class Arrangement {
  square,      // the paper's square lattice of spacing dx [P]
  hexagonal,   // triangular lattice of spacing a = dx sqrt(2/sqrt 3), area dx^2 per site
  blue_noise,  // jittered square lattice relaxed by Lloyd iterations (centroidal Voronoi)
};

// The scenario name of an arrangement ("square", "hexagonal", "blue_noise": lattice.arrangement).
const char* arrangement_name(Arrangement arrangement);

// The SPH particle lattice of the parent specimen N1 (docs/specimen.md §1).
struct LatticeConfig {
  double spacing = 0.4e-3;  // dx [m]          [D: 50 mm / 125]
  double width = 50.0e-3;   // N1 width [m]    [P]
  double height = 100.0e-3; // N1 height [m]   [P]
  Arrangement arrangement = Arrangement::square;  // [P: square lattice]
  std::uint64_t arrangement_seed = 1;  // std::mt19937_64 seed of the blue-noise jitter [DEFAULT]
  int relaxation_iterations = 30;      // Lloyd iterations of blue_noise [DEFAULT; L: Lloyd 1982]
  // Counter-clockwise rotation of the arrangement about N1's centre [degrees], inside the fixed
  // N1, sample and platens (arrangement.h rotated_points_in_bands). 0 = unrotated [P].
  // Rotating the arrangement by +theta is, relative to the lattice, rotating grains, sample
  // and platens by -theta together (docs/discretisation.md).
  double rotation_degrees = 0.0;
  bool operator==(const LatticeConfig&) const = default;
};

// Which sample is cut from the N1 lattice (docs/specimen.md §7).
enum class SampleShape {
  n1,         // the whole parent specimen
  disc,       // Brazilian disc
  block,      // uniaxial compression block (rows y0 <= y < y1)
  rectangle,  // a centred rectangle of given size (verification tests)
};

struct SampleConfig {
  SampleShape shape = SampleShape::disc;
  double disc_diameter = 50.0e-3;                        // D [m] [P]
  std::array<double, 2> disc_centre = {25.0e-3, 50.2e-3};  // [m] [D: lattice point i=62, j=125]
  double block_y_min = 35.0e-3;                          // [m] [D: rows j = 87..161]
  double block_y_max = 65.0e-3;                          // [m] (exclusive)
  double rectangle_width = 10.0e-3;                      // [m] (shape = rectangle)
  double rectangle_height = 10.0e-3;                     // [m] (shape = rectangle)
  // One weak particle: the particle of the cut sample nearest weak_particle_position has its
  // strength scale (sigma_c, sigma_t) multiplied by this factor; 1 = none. [DEFAULT]
  double weak_particle_strength_factor = 1.0;             // [-]
  std::array<double, 2> weak_particle_position = {25.0e-3, 50.0e-3};  // [m] [DEFAULT: N1 centre]
  // An edge notch: the particles with centres within dx/2 of the height weak_particle_position[1]
  // and less than this from the sample's left edge (its leftmost centre - dx/2) are removed;
  // 0 = none. [DEFAULT]
  double notch_length = 0.0;  // [m]
  bool operator==(const SampleConfig&) const = default;
};

enum class WeibullConvention {
  mean_preserving,    // w = (-ln(1-xi))^(1/m) / Gamma(1+1/m): mean(w) = 1   [DEFAULT]
  scale_equals_mean,  // w = (-ln(1-xi))^(1/m): the RFPA convention, u0 = tabulated mean
};

// How the mineral fractions that the classification must meet are measured (docs/specimen.md §5).
enum class FractionMeasure {
  particle_count,  // fraction of N1 particles in grains of the mineral: what the SPH model sees [DEFAULT]
  polygon_area,    // fraction of the N1 rectangle covered by the clipped cells of the mineral
};

// The polycrystal: Voronoi grains, mineral classification, Weibull scatter (docs/specimen.md
// §2-§6).
struct PolycrystalConfig {
  bool enabled = true;                 // false: one homogeneous mineral, no scatter
  int homogeneous_mineral = 0;         // mineral index used when enabled = false
  std::uint64_t seed = 20140808;       // seed of std::mt19937_64 [DEFAULT]
  double min_seed_distance = 3.0e-3;   // l_min [m] [DEFAULT; P text says 0.3 mm, see docs]
  double max_seed_distance = 5.0e-3;   // l_max [m] [DEFAULT]
  int max_consecutive_rejections = 20000;  // RSA stop [DEFAULT]
  std::vector<double> target_fractions = {0.6, 0.3, 0.1};  // area fractions [P: 6:3:1]
  double fraction_tolerance = 0.01;    // |f_k - target_k| allowed [DEFAULT]
  FractionMeasure fraction_measure =
      FractionMeasure::particle_count;   // [DEFAULT: docs/specimen.md §5]
  int max_classification_draws = 10000;  // redraws before giving up
  WeibullConvention weibull = WeibullConvention::mean_preserving;
  bool scatter_strength = true;        // scale sigma_c, sigma_t by w [P]
  bool scatter_modulus = false;        // also scale E by an independent draw [DEFAULT off]
  bool operator==(const PolycrystalConfig&) const = default;
};

// The tensile (mode I) crack channel of the material "utss_tensile_damage" (docs/materials.md §7).
// The per-mineral tensile strength sigma_t and fracture energy G_f set its onset and softening.
enum class CrackModel {
  directional,  // a fixed crack normal n (set at onset): only sigma_nn (and the shear on the
                // crack plane) is degraded [DEFAULT]
  isotropic,    // rotating crack: the whole stress tensor is scaled down (Benz-Asphaug-like)
};
enum class CrackDriver {
  stress,  // the largest in-plane principal stress sigma_1: a Rankine crack band
           // [DEFAULT; L: Bazant & Oh 1983; docs/materials.md §7.5 has the evidence]
  strain,  // the largest in-plane principal elastic extension, E eps_1 = sigma_1 - nu sigma_2
           // (the extension criterion; L: Grady & Kipp 1980, Benz & Asphaug 1995, Stacey 1981)
};
struct CrackConfig {
  CrackModel model = CrackModel::directional;
  CrackDriver driver = CrackDriver::stress;
  // Friction coefficient of a closed crack: |sigma_nt| <= (1 - d_t) sigma_t + mu <-sigma_nn>
  // [DEFAULT; L: Byerlee 1978, mu = 0.6 for most rocks].
  double friction = 0.6;
  // The UTSS shear/crushing channel of utss_tensile_damage is built with sigma_t,s = this *
  // sigma_t (alpha_s = sigma_t,s / sigma_c), sigma_c unchanged: a composite Rankine + shear
  // surface whose shear part does not cut the tension side before the crack does. 1 = the
  // UTSS of utss_damage. [DEFAULT; docs/materials.md §7.4]
  double shear_tension_factor = 1.0;
  bool operator==(const CrackConfig&) const = default;
};

// Which kernel gradient the pair sums use (docs/discretisation.md, "Kernel-gradient correction").
enum class KernelCorrection {
  none,              // grad_i W_ij everywhere [P]
  randles_libersky,  // C_i grad_i W_ij in the velocity gradient and the density rate only;
                     // momentum and energy keep grad_i W_ij (Randles and Libersky 1996)
  bonet_lok,         // C_i grad_i W_ij everywhere, in the variational momentum and energy
                     // form of Bonet and Lok 1999 (momentum, angular momentum, energy exact)
};

// Numerical parameters of the SPH solver (docs/engine.md §3).
struct SolverConfig {
  double smoothing_length_ratio = 1.0;  // h/dx [P: h = dx = 0.4 mm]
  double courant = 0.3;                 // C in dt = C h / (c + |v|) [P]
  double speed_allowance = 100.0;       // [m/s] particle speed budgeted into the fixed dt [DEFAULT]
  double av_alpha = 1.0;                // Monaghan linear AV coefficient [DEFAULT; L:S5]
  double av_beta = 2.0;                 // Monaghan quadratic AV coefficient [DEFAULT; L:S5]
  double av_eta2 = 0.01;                // eta^2 / h^2 in mu_ij [L]
  double smoothing = 0.05;              // conservative smoothing alpha_cs, 0 = off [DEFAULT]
  std::string material = "elastic";     // by name: elastic | utss_damage | utss_tensile_damage
  CrackConfig crack;                    // the tensile channel of utss_tensile_damage
  // Kernel-gradient correction (docs/discretisation.md, "Kernel-gradient correction"): the
  // corrected gradient C_i grad_i W_ij with C_i = M_i^-T, M_i = sum_j V_j (x_j - x_i) (x)
  // grad_i W_ij, exact for linear fields at free edges. none: the paper's uncorrected SPH [P].
  KernelCorrection kernel_correction = KernelCorrection::none;
  // Artificial stress of Monaghan (2000) / Gray, Monaghan and Swift (2001) against the tensile
  // instability: epsilon, 0 = off [P: off]; 0.3 is their typical value. The momentum pair term
  // gains f_ij^n (R_i + R_j) with R_i = -epsilon (positive principal part of sigma_i / rho_i^2)
  // and f_ij = W(r_ij) / W(dx).
  double artificial_stress = 0.0;
  int artificial_stress_exponent = 4;  // n in f_ij^n [L: Monaghan 2000]
  bool operator==(const SolverConfig&) const = default;
};

enum class LoadingTest {
  none,       // no platens (free body)
  brazilian,  // disc between flat platens, strength 2 P / (pi D)
  ucs,        // block between platens, strength P / W
  // block pulled apart by its end faces, strength P / W with the tensile load P positive. The
  // platens move outwards; their mirror ghosts (docs/engine.md §5.4) copy the face particles'
  // stress, so a tensile stress is carried across the plane as across a symmetry plane: the
  // ends are glued grips with free lateral slip (docs/discretisation.md).
  tension,
};

// How the Brazilian disc meets its loading platens (docs/engine.md §5.9).
enum class BrazilianContact {
  flat,         // the round disc between flat rigid platens (the paper's set-up) [P]
  curved_jaws,  // the round disc in rigid curved jaws of radius jaw_radius_ratio R (ISRM 1978) [L]
  flattened,    // the disc with two parallel flats of loading angle 2 alpha, flat platens
                // (Wang, Jia, Kou et al. 2004) [L]
};

// How the flat platens' ghosts continue the particle arrangement beyond the plane (docs/engine.md
// §5.4). The two differ only on the unrotated hexagonal lattice; on every other arrangement both
// are the plain mirror at dx/2 beyond the outermost centres.
enum class PlatenGhosts {
  // The ghosts continue the lattice (a candidate, not yet shipped): on the hexagonal lattice the
  // plane lies half a row pitch b/2 beyond the outermost row, and the ghost of particle i is the
  // mirror image of the midpoint of i and its neighbour in the row (fields averaged), which is a
  // site of the lattice's next row. The plain mirror stacks two rows over each other at the
  // plane instead (a twin boundary), which seeds a row-by-row alternating sigma_xx of +-2-6 % of
  // the axial stress (docs/discretisation.md, "The platen ghosts of the hexagonal lattice").
  lattice,
  mirror,  // the mirror image (x, 2 y_w - y) at dx/2 beyond the outermost centres [P; DEFAULT]
};

// Rigid platens and their velocity ramp (docs/engine.md §5.1-§5.4).
struct LoadingConfig {
  LoadingTest test = LoadingTest::brazilian;
  double strain_rate = 10.0;           // nominal strain rate after the ramp [1/s]
  double ramp_time = 0.0;              // t0 [s]; 0 = derive 0.1 * reference_strain / strain_rate
  double reference_strain = 2.0e-3;    // eps_ref ~ sigma_c,mix / E_mix [DEFAULT]
  // Lower bound of the derived t0 in longitudinal wave transits L / c_max of the sample. A ramp
  // shorter than a transit is an impact (a 3 m/s platen sends rho c v ~ 48 MPa into the block
  // at 200 /s), which defeats the ramp's purpose [P]: equilibrium and no premature failure.
  // 0 = off. Applies only when ramp_time = 0. [DEFAULT]
  double ramp_transit_times = 2.0;
  bool one_platen_moving = false;      // false: both move, eps_dot = 2 v0 / L [DEFAULT]
  bool sticking_platens = false;       // false: free slip [DEFAULT]
  PlatenGhosts platen_ghosts = PlatenGhosts::mirror;  // [P; DEFAULT]
  // The Brazilian contact (docs/engine.md §5.9); only for test = brazilian on a disc.
  BrazilianContact brazilian_contact = BrazilianContact::flat;  // [P: flat platens]
  // Radius of the curved jaws over the disc radius R [L: ISRM 1978 suggested methods, 1.5 R].
  double jaw_radius_ratio = 1.5;
  // Curved jaws hold a particle fully when its dx/2 reaches the jaw, and not at all from a gap
  // of this fraction of dx on (engine/jaws.h contact_weight) [DEFAULT: 0.05, about the elastic
  // closure of one side of the disc at its peak at dx = 0.4 mm].
  double jaw_contact_gap = 0.05;
  // Loading angle 2 alpha of the flattened disc: each flat's width is 2 R sin(alpha)
  // [DEFAULT; L: Wang et al. 2004 recommend 2 alpha >= 20 degrees] [degrees].
  double flat_loading_angle_degrees = 20.0;
  // Stop when P_avg < this * peak after the peak [DEFAULT; docs/engine.md §5.3 says 0.2]. 0.2 ends
  // the disc at 1 /s at 1.4 x its peak strain, while the grains under the platens still bridge
  // the crack (one fragment); below 0.1 it never falls (the split halves keep ~15 % on the
  // wedges), so the strain ratio below ends it, in two pieces.
  double stop_post_peak_fraction = 0.1;
  // Stop when the nominal strain reaches this multiple of the strain at the peak (0 = off):
  // the disc at 1 /s is in two pieces between 2 and 3 x, and a damaged compression block
  // keeps 20-40 % of its peak load, so without it runs would go on to stop_nominal_strain
  // (40 min for the block at 1 /s, hours at 0.1 /s). [DEFAULT]
  double stop_post_peak_strain_ratio = 3.0;
  double stop_nominal_strain = 6.0e-3;   // stop at this nominal strain [DEFAULT: 3 eps_ref]
  bool operator==(const LoadingConfig&) const = default;
};

// Everything the engine needs to build a Model.
struct SimulationConfig {
  std::vector<MineralProperties> minerals = default_granite_minerals();
  LatticeConfig lattice;
  SampleConfig sample;
  PolycrystalConfig polycrystal;
  SolverConfig solver;
  LoadingConfig loading;
  bool operator==(const SimulationConfig&) const = default;
};

// Longitudinal wave speed c = sqrt((K + 4G/3)/rho) of a mineral [m/s] (docs/engine.md §3.9,
// DEFAULT), for Young's modulus scaled by modulus_scale.
double longitudinal_wave_speed(const MineralProperties& mineral, double modulus_scale = 1.0);

// Nominal length L of the sample along the loading (y) direction [m].
double nominal_length(const SampleConfig& sample, const LatticeConfig& lattice);

// Ramp time t0 actually used [s]: loading.ramp_time when set, else
// max(0.1 eps_ref / eps_dot, ramp_transit_times L / c_max) for a sample of nominal length L [m]
// whose fastest longitudinal wave speed is c_max [m/s].
double effective_ramp_time(const LoadingConfig& loading, double nominal_length,
                           double max_sound_speed);

}  // namespace rockfrac
