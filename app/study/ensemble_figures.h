// The figures of an ensemble report (app/study/ensemble_report.h), gnuplot scripts over data
// files as the single-specimen figures (app/study/report_figures.h):
//
//   fig14_dif_ensemble.png              the DIFs of strength and mean pressure against the strain
//                                       rate: mean over the seeds with its 95 % interval as
//                                       error bars, by the lowest rate and (when the runs have
//                                       one) by the quasi-static reference (paper Fig. 14)
//   fig06_brazilian_curves_ensemble.png tensile stress 2 P_avg / (pi D) against nominal strain
//   fig10_ucs_curves_ensemble.png       stress P_avg / W against nominal strain (paper Fig. 10):
//                                       per rate the mean over the seeds as a line and the mean
//                                       -+ one standard deviation as a band, on a common strain
//                                       grid up to the shortest member's last strain
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/study/ensemble.h"
#include "app/study/report_figures.h"

namespace rockfrac::app {

// Points of the strain grid of the band figures.
inline constexpr int band_points = 300;

// One rate's band: the strain grid [-] and the mean and standard deviation of the stress [Pa]
// of the members at each strain (linear interpolation of each member's curve rows).
struct CurveBand {
  std::vector<double> strain, mean, sd;
};
CurveBand curve_band(const std::vector<const ReportRun*>& members, int points = band_points);

// Writes data/ and figures/*.gp under out_dir and runs gnuplot; the PNGs made (problems as
// write_figures).
std::vector<std::string> write_ensemble_figures(const std::vector<EnsembleMember>& members,
                                                const std::vector<EnsembleRow>& rows,
                                                const std::vector<ExperimentPoint>& experiments,
                                                const std::filesystem::path& out_dir,
                                                std::vector<std::string>& problems);

}  // namespace rockfrac::app
