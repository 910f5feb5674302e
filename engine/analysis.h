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

// Particles in the largest 8-connected set with D >= threshold (0 when none is cracked).
int largest_crack(const Model& m, const State& s, double threshold = 0.99);

}  // namespace rockfrac
