// Post-processing of a state: fragments and cracks as connected sets of particles.
//
// Two particles are connected when they are closer than the kernel support 2h (the pairs
// the SPH sums see). A crack is a connected set of cracked particles (D >= threshold, 0.99
// by default: physics.md 4.6 "D >= 0.99 means cracked"). A fragment is a connected set of
// particles joined by pairs in which neither particle is fully damaged (issue 7). Pairs at
// r >= 2h (1 - 1e-6) do not count: their kernel weight is zero.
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

// Fragments of the state: components of particles with D < full_damage, counted from
// min_size particles up.
FragmentSummary find_fragments(const Model& m, const State& s, double full_damage = 1.0,
                               int min_size = 10);

// Particles in the largest connected set with D >= threshold (0 when none is cracked).
int largest_crack(const Model& m, const State& s, double threshold = 0.99);

}  // namespace rockfrac
