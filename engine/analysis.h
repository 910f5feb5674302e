// Post-processing of a state: fragments and cracks as connected sets of particles.
//
// Connectivity is that of the particle lattice, so that it does not depend on h:
// - a fragment is a set of particles that are not fully damaged, joined by bonds between
//   nearest lattice neighbours (current distance < 1.2 dx: the 4 orthogonal neighbours);
// - a crack is a set of cracked particles (D >= threshold, 0.99 by default: docs/materials.md §1.5
//   "D >= 0.99 means cracked") joined within 1.5 dx (the 8 surrounding lattice neighbours).
// On a square lattice a 4-connected path of intact particles cannot cross an 8-connected
// chain of cracked ones, so a crack one particle wide, even a diagonal staircase, separates
// two fragments. (SPH pairs within 2h would not: with h = dx the diagonal particles either side
// of a staircase crack still interact.) A bond stretched beyond 1.2 dx by particles moving
// apart is broken as well.
#pragma once

#include <array>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/model.h"
#include "engine/state.h"

namespace rockfrac {

// Connected components of the particles with selected[i] != 0, joined by pairs closer than
// `radius`. Returns a label per particle (-1 for unselected ones); labels are 0..count-1 in
// order of the lowest particle index in each component, so they are deterministic.
struct Components {
  std::vector<int> label;  // per particle
  std::vector<int> size;   // per component
  int count() const { return static_cast<int>(size.size()); }
  int largest() const;
};
Components connected_components(const std::vector<double>& x, const std::vector<double>& y,
                                const std::vector<char>& selected, double radius);

struct FragmentSummary {
  int fragments = 0;              // components with at least min_size particles
  int largest = 0;                // particles in the largest fragment
  std::vector<int> sizes;         // sizes of those fragments, descending
  int particles_in_fragments = 0; // sum of sizes
};

// The components behind find_fragments, every size, for a lattice of spacing dx [m] (labels
// per particle, e.g. for fragment centroids).
Components fragment_components(const State& s, double spacing, double full_damage = 0.99);

// Fragments of the state: components of particles with D < full_damage (default: cracked,
// D < 0.99) joined by nearest-neighbour bonds, counted from min_size particles up.
FragmentSummary find_fragments(const Model& m, const State& s, double full_damage = 0.99,
                               int min_size = 10);

// Orientation of the cracks (issue 10): every cluster of cracked particles (D >= threshold,
// joined within 1.5 dx like the cracks above) of at least min_size particles, and the
// principal axis of its particle centres (the eigenvector of the larger eigenvalue of their
// covariance C: phi = atan2(2 C_xy, C_xx - C_yy) / 2 from the x axis). Its angle to the load
// axis (y) is 90 - |phi| in [0, 90] degrees: 90 for a crack normal to the load (tension),
// 0 for one along it (axial splitting), 45 for a diagonal shear band.
struct CrackOrientation {
  std::vector<int> sizes;                     // particles per cluster, in label order
  std::vector<double> angles_to_load_degrees; // per cluster [deg]
  int particles = 0;                          // in those clusters
  // sum_k n_k a_k / sum_k n_k over the clusters, weighted by size [deg]; NaN without clusters
  double mean_angle_to_load_degrees = 0.0;
};
CrackOrientation crack_orientation(const std::vector<double>& x, const std::vector<double>& y,
                                   const std::vector<double>& damage, double spacing,
                                   double threshold = 0.99, int min_size = 3);
// The same on the model's reference positions (the crack where it formed in the specimen,
// not where its fragments moved to).
CrackOrientation crack_orientation(const Model& m, const State& s, double threshold = 0.99,
                                   int min_size = 3);

// The tensile cracks of "utss_tensile_damage" by their own planes (issue 11 acceptance 2): every
// particle with tensile damage d_t >= threshold carries a crack normal n fixed at onset
// (docs/materials.md §7), so its crack plane runs along t = (-n_y, n_x) and makes the angle
// acos(|n_x|) with the load axis y: 0 for an axial (splitting) crack, 90 for one normal to the
// load. Each such particle stands for about dx of crack length, so the mean over them is the
// length-weighted mean orientation. `largest_span_over_height` is the y extent (plus dx) of the
// largest 8-connected set of those particles at their reference positions, over the sample's
// height. `histogram` counts the particles per 5-degree bin of the angle, [5k, 5k + 5) for
// k = 0..17 (90 in the last): the distribution a two-sample test of issue 10 compares. All zero
// (mean NaN) when no particle has a tensile crack, as under "utss_damage".
inline constexpr int crack_plane_bins = 18;  // 5-degree bins over [0, 90]
struct CrackPlanes {
  int particles = 0;                           // with d_t >= threshold and a crack normal
  double mean_angle_to_load_degrees = 0.0;     // [deg]; NaN without particles
  double fraction_within_20_degrees = 0.0;     // of those particles, angle <= 20 deg [-]
  double largest_span_over_height = 0.0;       // [-]
  std::array<int, crack_plane_bins> histogram{};  // particles per 5-degree bin
};
CrackPlanes crack_planes(const Model& m, const State& s, double threshold = 0.99);

// The UTSS (shear/crushing) damage of a state under the material named `material`: the field
// shear_damage of "utss_tensile_damage", whose tensile cracks are the other channel, and D of
// the one-mechanism models ("utss_damage": every crack is UTSS damage; "elastic": 0).
inline const std::vector<double>& crushing_damage(const State& s, std::string_view material) {
  return material == "utss_tensile_damage" ? s.shear_damage : s.damage;
}

// Particles in the largest 8-connected set with D >= threshold (0 when none is cracked).
int largest_crack(const Model& m, const State& s, double threshold = 0.99);

// The first gap (issue 11, the paper's "blank areas formed by particle separations"): the
// neighbour pairs of the reference configuration (reference distance < 1.5 dx: the 8 lattice
// neighbours) whose separation grew, |x_i - x_j| - |x0_i - x0_j| > opening dx, are "opened";
// opened pairs whose reference midpoints lie within 1.2 dx of each other are joined (the
// parallel pairs across one crack, a row apart). `largest` is the largest such set in pairs.
struct GapSummary {
  int opened_pairs = 0;  // all opened pairs
  int largest = 0;       // opened pairs in the largest connected set
  int sets = 0;          // connected sets of opened pairs
};
GapSummary find_gaps(const std::vector<double>& x0, const std::vector<double>& y0,
                     const std::vector<double>& x, const std::vector<double>& y, double spacing,
                     double opening);
GapSummary find_gaps(const Model& m, const State& s, double opening);

// Reference neighbour pairs (i < j, ascending) closer than `radius` [m].
std::vector<std::pair<int, int>> close_pairs(const std::vector<double>& x,
                                             const std::vector<double>& y, double radius);

// The damage onset (issue 11 acceptance 3): once at least `count` particles have D > 0, the
// centroid of their reference positions. Called every step, the first state where it is
// found holds the first `count` damaged particles (more when several start in the same step).
struct DamageOnset {
  bool found = false;
  int particles = 0;        // particles with D > 0
  double x = 0.0, y = 0.0;  // centroid of their reference positions [m]
};
DamageOnset damage_onset(const std::vector<double>& x0, const std::vector<double>& y0,
                         const std::vector<double>& damage, int count);
DamageOnset damage_onset(const Model& m, const State& s, int count);

// The loading modulus of a stress-strain curve (docs/materials.md §7.6, issue 11's "E from the
// stress-strain slope"): the least-squares slope d sigma / d eps [Pa] through the samples up to
// the largest stress whose stress lies within [low, high] of that largest stress (20 and 50 %:
// past the start-up of the ramp, before the cracks soften the curve). NaN with fewer than 3
// such samples, no positive stress or no spread of strain.
double loading_modulus(const std::vector<double>& strain, const std::vector<double>& stress,
                       double low = 0.2, double high = 0.5);

// Distance of (x, y) from the centre of the sample's reference extent over the loaded width
// (the disc: the distance from its centre in units of D).
double distance_from_centre_over_width(const Model& m, double x, double y);

}  // namespace rockfrac
