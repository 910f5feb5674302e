#include "engine/specimen/minerals.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "engine/format.h"
#include "engine/limits.h"
#include "engine/specimen/random.h"

namespace rockfrac {

namespace {

int mineral_of(double u, const std::vector<double>& cumulative) {
  for (std::size_t k = 0; k < cumulative.size(); ++k)
    if (u < cumulative[k]) return static_cast<int>(k);
  // u >= c_last only when rounding leaves the sum just below 1: the last mineral with a share.
  for (std::size_t k = cumulative.size(); k-- > 0;)
    if (k == 0 || cumulative[k] > cumulative[k - 1]) return static_cast<int>(k);
  return 0;
}

void validate_target_fractions(const std::vector<double>& targets, int mineral_count) {
  if (static_cast<int>(targets.size()) != mineral_count)
    throw std::invalid_argument("polycrystal.target_fractions has " +
                                std::to_string(targets.size()) + " entries but there are " +
                                std::to_string(mineral_count) + " minerals");
  for (double t : targets)
    if (!(t >= 0.0))
      throw std::invalid_argument("polycrystal.target_fractions: entry " + format_number(t) +
                                  " must be >= 0");
  const double sum = std::accumulate(targets.begin(), targets.end(), 0.0);
  if (!(std::abs(sum - 1.0) <= limits::fraction_sum_tolerance))
    throw std::invalid_argument("polycrystal.target_fractions sum to " + format_significant(sum, 12) +
                                ", they must sum to 1");
}

}  // namespace

void validate_classification_parameters(const PolycrystalConfig& config, int mineral_count) {
  validate_target_fractions(config.target_fractions, mineral_count);
  if (!(config.fraction_tolerance >= 0.0))
    throw std::invalid_argument("polycrystal.fraction_tolerance = " +
                                format_number(config.fraction_tolerance) + " must be >= 0");
  if (config.max_classification_draws < 1)
    throw std::invalid_argument("polycrystal.max_classification_draws = " +
                                std::to_string(config.max_classification_draws) + " must be >= 1");
}

MineralClassification classify_grains(const std::vector<double>& grain_weights,
                                      const PolycrystalConfig& config, int mineral_count) {
  validate_classification_parameters(config, mineral_count);
  const double total = std::accumulate(grain_weights.begin(), grain_weights.end(), 0.0);
  if (!(total > 0.0)) throw std::invalid_argument("classify_grains: the grain weights sum to 0");
  std::vector<double> cumulative(config.target_fractions);
  std::partial_sum(cumulative.begin(), cumulative.end(), cumulative.begin());

  UniformStream random(config.seed, RandomStream::minerals);
  MineralClassification result;
  result.grain_mineral.resize(grain_weights.size());
  double best_deviation = std::numeric_limits<double>::infinity();
  while (result.draws < config.max_classification_draws) {
    ++result.draws;
    std::vector<double> weight_of(mineral_count, 0.0);
    for (std::size_t g = 0; g < grain_weights.size(); ++g) {
      result.grain_mineral[g] = mineral_of(random.half_open(), cumulative);
      weight_of[result.grain_mineral[g]] += grain_weights[g];
    }
    double deviation = 0.0;
    result.fractions.resize(mineral_count);
    for (int k = 0; k < mineral_count; ++k) {
      result.fractions[k] = weight_of[k] / total;
      deviation = std::max(deviation, std::abs(result.fractions[k] - config.target_fractions[k]));
    }
    if (deviation <= config.fraction_tolerance) return result;
    best_deviation = std::min(best_deviation, deviation);
  }
  throw std::runtime_error(
      "polycrystal.fraction_tolerance = " + format_number(config.fraction_tolerance) +
      " was not met in polycrystal.max_classification_draws = " +
      std::to_string(config.max_classification_draws) + " draws of " +
      std::to_string(grain_weights.size()) + " grains (best max |f_k - target_k| = " +
      format_number(best_deviation) + "): raise the tolerance or the number of draws");
}

}  // namespace rockfrac
