// The figures of `rockfrac report` (app/study/report.h): gnuplot scripts (pngcairo) over data
// files the report writes, and frame tiles cut from the runs' damage frames. Each figure is
// kept as its script and data, so a user can restyle it (`gnuplot figures/fig06_*.gp`).
//
//   fig06_brazilian_force_displacement.png  P_top, P_bot, P_avg against platen displacement per
//                                           rate, markers at the frames of fig07 (paper Fig. 6)
//   fig07_brazilian_fracture_process.png    damage frames from the first crack on (Fig. 7)
//   fig09_brazilian_failure_patterns.png    final damage at the reference, low, middle, high rate (Fig. 9)
//   fig10_ucs_stress_strain.png             as fig06 for the block, stress against strain (Fig. 10)
//   fig11_ucs_fracture_process.png          (Fig. 11)
//   fig12_ucs_all_curves.png                every average stress-strain curve together (Fig. 12)
//   fig13_ucs_failure_patterns.png          (Fig. 13)
//   fig14_dif.png                           DIF of strengths and mean pressure, normalised by the
//                                           lowest default rate and by the reference (Fig. 14)
//   fragments.png                           fragment sizes by rank per run
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "app/study/report_runs.h"

namespace rockfrac::app {

// Frames per fracture-process row (fig07, fig11).
inline constexpr int sequence_length = 5;

// One experimental point of data/experiments/ (DIF against strain rate).
struct ExperimentPoint {
  double strain_rate = 0.0;  // [1/s]
  double dif = 0.0;          // dynamic / static strength, as the source gives it
  std::string source;
};
// The rows of a CSV of data/experiments/ with strain_rate_per_s and dif columns. Throws
// std::runtime_error naming the file when it cannot be read or lacks a column.
std::vector<ExperimentPoint> read_experiment_points(const std::filesystem::path& csv);

struct FigureInputs {
  const std::vector<TestSeries>* series = nullptr;
  std::vector<ExperimentPoint> tensile_experiments;
};

// Writes data/, tiles/ and figures/*.gp under out_dir and runs gnuplot on every script.
// Returns the PNGs made; a figure gnuplot could not make is reported in `problems` (the
// report goes on without it).
std::vector<std::string> write_figures(const FigureInputs& in, const std::filesystem::path& out_dir,
                                       std::vector<std::string>& problems);

// ---- the pieces of a figure, shared with the ensemble figures (app/study/ensemble_figures.h)

// A number as gnuplot reads it (8 significant digits; "NaN", the missing value, when unknown).
std::string gp_number(double v);
// A path in single quotes.
std::string gp_quoted(const std::filesystem::path& p);
// The pngcairo terminal, the output file and the common settings of every figure.
std::string gp_terminal(const std::filesystem::path& png, int width, int height);
// Writes `script` to `gp` and runs gnuplot on it (its output appended to `log`); "" or what
// went wrong.
std::string gp_plot(const std::string& script, const std::filesystem::path& gp,
                    const std::filesystem::path& log);
// Writes each (name, script) to out_dir/figures/<name>.gp and runs gnuplot on it; the PNG
// names made (out_dir/<name>.png), what failed in `problems`.
std::vector<std::string> plot_figures(const std::vector<std::pair<std::string, std::string>>& figures,
                                      const std::filesystem::path& out_dir,
                                      std::vector<std::string>& problems);
// Strength per unit force: 2 / (pi D) for the disc (Eq. 8), 1 / W for the block [1/m].
double stress_per_force(const RunResult& r);
// data/experiments_tensile.dat: rate_per_s dif.
std::filesystem::path write_experiment_data(const std::vector<ExperimentPoint>& points,
                                            const std::filesystem::path& data);

}  // namespace rockfrac::app
