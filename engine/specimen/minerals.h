// Mineral classification of the grains (docs/specimen.md §5).
//
// [P] Each grain g gets one pseudorandom u_g ~ U[0,1) (RandomStream::minerals, grains in seed
// order). With the cumulative targets c_k = t_0 + ... + t_k, grain g is mineral
// k = min{k : u_g < c_k} (feldspar u < 0.6, quartz u < 0.9, else biotite at 6:3:1).
// [P] "The process is repeated until the generated ratio meets the prescribed one":
// [DEFAULT] all u_g are redrawn until max_k |f_k - t_k| <= fraction_tolerance, where
//   f_k = sum_{g of mineral k} w_g / sum_g w_g
// and the weight w_g of a grain is its N1 particle count or its clipped polygon area
// (PolycrystalConfig::fraction_measure). At most max_classification_draws draws.
#pragma once

#include <vector>

#include "engine/config.h"

namespace rockfrac {

struct MineralClassification {
  std::vector<int> grain_mineral;  // mineral index per grain
  std::vector<double> fractions;   // f_k of the accepted draw, by the weights given [-]
  int draws = 0;                   // draws made, the accepted one included
};

// Throws std::invalid_argument naming the parameter for bad targets, a negative tolerance,
// max_classification_draws < 1 or weights summing to zero; std::runtime_error naming
// polycrystal.fraction_tolerance if no draw meets it within max_classification_draws.
MineralClassification classify_grains(const std::vector<double>& grain_weights,
                                      const PolycrystalConfig& config, int mineral_count);

// Checks polycrystal.target_fractions (one per mineral, each >= 0, summing to 1 within 1e-9),
// fraction_tolerance >= 0 and max_classification_draws >= 1; throws std::invalid_argument.
void validate_classification_parameters(const PolycrystalConfig& config, int mineral_count);

}  // namespace rockfrac
