#include "app/study/report_figures.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "app/run/frame_files.h"
#include "app/sys/atomic_file.h"
#include "app/sys/process.h"
#include "render/png_io.h"

namespace rockfrac::app {
namespace fs = std::filesystem;

// ---- shared with the ensemble figures (report_figures.h) -----------------------------------

std::string gp_number(double v) {
  if (!std::isfinite(v)) return "NaN";
  std::ostringstream s;
  s << std::setprecision(8) << v;
  return s.str();
}

std::string gp_quoted(const fs::path& p) {
  std::string q(1, '\'');  // built by appending: GCC 12 warns falsely on "'" + string
  q += p.string();
  q += '\'';
  return q;
}

// Strength per unit force: 2 / (pi D) for the disc, 1 / W for the block [1/m].
double stress_per_force(const RunResult& r) {
  return r.test == "brazilian" ? 2.0 / (M_PI * r.loaded_width) : 1.0 / r.loaded_width;
}

std::string gp_terminal(const fs::path& png, int width, int height) {
  std::ostringstream s;
  s << "set terminal pngcairo size " << width << "," << height
    << " font 'DejaVu Sans,11' enhanced\nset output " << gp_quoted(png) << "\n"
    << "set datafile missing 'NaN'\nset grid lc rgb '#dddddd'\n"
    << "set key outside bottom center horizontal maxrows 1\n";
  return s.str();
}

// Writes the script and runs gnuplot on it; "" or what went wrong.
std::string gp_plot(const std::string& script, const fs::path& gp, const fs::path& log) {
  write_file_atomically(gp, script);
  std::string error;
  const int code = run_process({"gnuplot", gp.string()}, log, error);
  if (code == -1) return "gnuplot could not be started (" + error + "); install gnuplot-nox";
  if (code != 0)
    return "gnuplot exited with " + std::to_string(code) + " on " + gp.string() + " (see " +
           log.string() + ")";
  return "";
}

fs::path write_experiment_data(const std::vector<ExperimentPoint>& points, const fs::path& data) {
  std::ostringstream s;
  s << "# rate_per_s dif (dynamic / static strength as published)\n";
  for (const ExperimentPoint& p : points) s << gp_number(p.strain_rate) << ' ' << gp_number(p.dif) << '\n';
  const fs::path file = data / "experiments_tensile.dat";
  write_file_atomically(file, s.str());
  return file;
}

namespace {

constexpr int tile_width = 360;  // [px] frame tiles of the sequence figures [DEFAULT]

// ---- small text helpers -------------------------------------------------------------------

// ---- data files -----------------------------------------------------------------------------

// Columns: time [us], displacement [mm], nominal strain [1e-3], P_top, P_bot, P_avg [kN/m],
// stress of P_top, P_bot, P_avg [MPa].
fs::path curve_file(const ReportRun& run, const fs::path& data) {
  return data / (run.summary.scenario + "_curve.dat");
}

void write_curve_data(const ReportRun& run, const fs::path& data) {
  const double k = stress_per_force(run.summary);
  std::ostringstream s;
  s << "# " << run.summary.scenario
    << ": time_us displacement_mm strain_1e-3 Ptop_kN_per_m Pbot Pavg stress_top_MPa "
       "stress_bot stress_avg\n";
  for (const CurveRow& c : run.curves)
    s << gp_number(c.time * 1e6) << ' ' << gp_number(c.platen_displacement * 1e3) << ' '
      << gp_number(c.nominal_strain * 1e3) << ' ' << gp_number(c.force_top * 1e-3) << ' '
      << gp_number(c.force_bottom * 1e-3) << ' ' << gp_number(c.force_average * 1e-3) << ' '
      << gp_number(c.force_top * k * 1e-6) << ' ' << gp_number(c.force_bottom * k * 1e-6) << ' '
      << gp_number(c.force_average * k * 1e-6) << '\n';
  write_file_atomically(curve_file(run, data), s.str());
}

// The frames of the fracture sequence on the curve: displacement [mm], strain [1e-3],
// P_avg [kN/m], stress [MPa], frame number.
fs::path write_marker_data(const ReportRun& run, const fs::path& data) {
  const double k = stress_per_force(run.summary);
  std::ostringstream s;
  s << "# frames of the fracture sequence: displacement_mm strain_1e-3 Pavg_kN_per_m "
       "stress_MPa frame\n";
  for (const RunFrame& f : sequence_frames(run, sequence_length)) {
    auto row = std::lower_bound(run.curves.begin(), run.curves.end(), f.time,
                                [](const CurveRow& c, double t) { return c.time < t; });
    if (row == run.curves.end()) row = run.curves.end() - 1;
    const double p = force_at(run.curves, f.time);
    s << gp_number(row->platen_displacement * 1e3) << ' ' << gp_number(row->nominal_strain * 1e3) << ' '
      << gp_number(p * 1e-3) << ' ' << gp_number(p * k * 1e-6) << ' ' << f.index << '\n';
  }
  const fs::path file = data / (run.summary.scenario + "_markers.dat");
  write_file_atomically(file, s.str());
  return file;
}

// Columns: rate [1/s], strength [MPa], DIF by lowest, DIF by reference, pressure DIF by
// lowest, pressure DIF by reference. The reference row is included (its DIF by reference is 1).
fs::path write_dif_data(const TestSeries& series, const fs::path& data) {
  std::ostringstream s;
  s << "# " << series.test
    << ": rate_per_s strength_MPa dif_by_lowest dif_by_reference pressure_dif_by_lowest "
       "pressure_dif_by_reference\n";
  for (const ReportRun* run : series.all_runs()) {
    const DifValues d = dif_of(series, *run);
    s << gp_number(run->summary.strain_rate) << ' ' << gp_number(run->summary.strength * 1e-6) << ' '
      << gp_number(d.strength_by_lowest) << ' ' << gp_number(d.strength_by_reference) << ' '
      << gp_number(d.pressure_by_lowest) << ' ' << gp_number(d.pressure_by_reference) << '\n';
  }
  const fs::path file = data / ("dif_" + series.test + ".dat");
  write_file_atomically(file, s.str());
  return file;
}

fs::path write_fragment_data(const ReportRun& run, const fs::path& data) {
  std::ostringstream s;
  s << "# " << run.summary.scenario << ": rank size_particles\n";
  const std::vector<int>& sizes = run.summary.fragment_sizes;
  for (std::size_t k = 0; k < sizes.size(); ++k) s << k + 1 << ' ' << sizes[k] << '\n';
  const fs::path file = data / (run.summary.scenario + "_fragments.dat");
  write_file_atomically(file, s.str());
  return file;
}

// ---- frame tiles ----------------------------------------------------------------------------

// The plot area of a damage frame (without the overlay panels and the colour bar), box-
// filtered down to about tile_width pixels across.
fs::path write_tile(const ReportRun& run, const RunFrame& frame, const fs::path& tiles) {
  const render::Image image = render::read_png(frame.png.string());
  render::PixelRect area = run.tile_area;
  area.width = std::min(area.width, image.width - area.x);
  area.height = std::min(area.height, image.height - area.y);
  const int factor = std::max(1, area.width / tile_width);
  render::Image tile(area.width / factor, area.height / factor);
  for (int row = 0; row < tile.height; ++row)
    for (int col = 0; col < tile.width; ++col) {
      int sum[3] = {0, 0, 0};
      for (int dy = 0; dy < factor; ++dy)
        for (int dx = 0; dx < factor; ++dx) {
          const render::Rgb8 p = image.pixel(area.x + col * factor + dx, area.y + row * factor + dy);
          sum[0] += p.r;
          sum[1] += p.g;
          sum[2] += p.b;
        }
      const int n = factor * factor;
      tile.set_pixel(col, row,
                     {static_cast<std::uint8_t>(sum[0] / n), static_cast<std::uint8_t>(sum[1] / n),
                      static_cast<std::uint8_t>(sum[2] / n)});
    }
  const fs::path file =
      tiles / numbered_file_name(run.summary.scenario + "_damage", frame.index, ".png");
  render::write_png(file.string(), tile);
  return file;
}

// ---- gnuplot scripts ------------------------------------------------------------------------

// Text for a single-quoted string of an enhanced-text terminal: '_' and '^' literal.
std::string literal(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '_' || ch == '^') out += '\\';
    if (ch == '\'') out += '\'';  // '' is a quote inside single quotes
    out += ch;
  }
  return out;
}

std::string run_title(const ReportRun& run) {
  return literal(run.summary.scenario) + " (" + rate_text(run.summary.strain_rate) + ")";
}

// fig06 / fig10: one panel per run with the top, bottom and average curves and the markers.
std::string curves_script(const TestSeries& series, const fs::path& png, const fs::path& data) {
  const bool disc = series.test == "brazilian";
  const std::vector<const ReportRun*> runs = series.all_runs();
  const int cols = std::min<int>(3, static_cast<int>(runs.size()));
  const int rows = (static_cast<int>(runs.size()) + cols - 1) / cols;
  std::ostringstream s;
  s << gp_terminal(png, 520 * cols, 360 * rows + 40);
  s << "set multiplot layout " << rows << "," << cols << " title \""
    << (disc ? "Brazilian disc: platen force against platen displacement (paper Fig. 6)"
             : "Compression block: platen stress against nominal strain (paper Fig. 10)")
    << "\\n{/=11 red: upper platen, blue: lower platen, black: average; green dots: the frames of Fig. "
    << (disc ? "7" : "11") << "}\" font ',14'\nunset key\n";
  s << (disc ? "set xlabel 'platen displacement [mm]'\nset ylabel 'force per unit thickness [kN/m]'\n"
             : "set xlabel 'nominal strain [10^{-3}]'\nset ylabel 'stress [MPa]'\n");
  const int x = disc ? 2 : 3;
  const int top = disc ? 4 : 7;
  const int marker_y = disc ? 3 : 4;
  for (const ReportRun* run : runs) {
    const fs::path curve = curve_file(*run, data);
    const fs::path markers = write_marker_data(*run, data);
    s << "set title '" << run_title(*run) << "'\n"
      << "plot " << gp_quoted(curve) << " u " << x << ":" << top
      << " w l lw 1.5 lc rgb '#d62728', '' u " << x << ":" << top + 1
      << " w l lw 1.5 lc rgb '#1f77b4', '' u " << x << ":" << top + 2
      << " w l lw 2 lc rgb 'black', " << gp_quoted(markers) << " u " << (disc ? 1 : 2) << ":"
      << marker_y << " w p pt 7 ps 1.3 lc rgb '#2ca02c'\n";
  }
  s << "unset multiplot\n";
  return s.str();
}

// fig12: every average stress-strain curve of the block in one plot.
std::string all_curves_script(const TestSeries& series, const fs::path& png, const fs::path& data) {
  std::ostringstream s;
  s << gp_terminal(png, 900, 600)
    << "set title 'Compression block: average stress against nominal strain, all rates (paper "
       "Fig. 12)'\nset xlabel 'nominal strain [10^{-3}]'\nset ylabel 'stress [MPa]'\n"
       "set key inside top right\nplot ";
  bool first = true;
  for (const ReportRun* run : series.all_runs()) {
    s << (first ? "" : ", ") << gp_quoted(curve_file(*run, data))
      << " u 3:9 w l lw 2 t '" << rate_text(run->summary.strain_rate) << "'";
    first = false;
  }
  s << "\n";
  return s.str();
}

// A grid of tiles: one row per entry, each with its label and its frames' titles.
struct TileRow {
  std::string label;
  std::vector<std::pair<fs::path, std::string>> tiles;  // file, title
};

std::string tiles_script(const std::vector<TileRow>& rows, const std::string& title,
                         double aspect, const fs::path& png) {
  std::size_t cols = 1;
  for (const TileRow& r : rows) cols = std::max(cols, r.tiles.size());
  const int cell_w = 300;
  const int cell_h = static_cast<int>(cell_w * aspect) + 40;
  std::ostringstream s;
  s << "set terminal pngcairo size " << cell_w * cols + 120 << ","
    << cell_h * rows.size() + 50 << " font 'DejaVu Sans,10' enhanced\n"
    << "set output " << gp_quoted(png) << "\nunset border\nunset tics\nunset key\n"
    << "set size ratio -1\nset lmargin 0\nset rmargin 0\nset tmargin 1.5\nset bmargin 0\n";
  s << "set multiplot title '" << title << "' font ',13'\n";
  const double width = 1.0 / (static_cast<double>(cols) + 0.4);
  const double height = (1.0 - 50.0 / (cell_h * rows.size() + 50)) / rows.size();
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double y = 1.0 - 50.0 / (cell_h * rows.size() + 50) - (r + 1) * height;
    s << "set label 1 '" << rows[r].label << "' at screen 0.005, screen "
      << gp_number(y + 0.5 * height) << " font ',11'\n";
    for (std::size_t c = 0; c < rows[r].tiles.size(); ++c) {
      s << "set origin " << gp_number(0.4 * width + c * width) << "," << gp_number(y) << "\n"
        << "set size " << gp_number(0.96 * width) << "," << gp_number(height) << "\n"
        << "set title '" << rows[r].tiles[c].second << "'\n"
        << "plot " << gp_quoted(rows[r].tiles[c].first) << " binary filetype=png with rgbimage\n";
      s << "unset label 1\n";
    }
  }
  s << "unset multiplot\n";
  return s.str();
}

std::string frame_title(const ReportRun& run, const RunFrame& f) {
  std::ostringstream s;
  const double p = force_at(run.curves, f.time) / run.summary.peak_force;
  s << "t = " << std::setprecision(3);
  if (f.time >= 1e-3) s << f.time * 1e3 << " ms";
  else s << f.time * 1e6 << " {/Symbol m}s";
  s << ", P = " << std::fixed << std::setprecision(2) << p << " P_{max}";
  return s.str();
}

double tile_aspect(const TestSeries& series) { return series.test == "brazilian" ? 1.0 : 0.62; }

std::string sequence_script(const TestSeries& series, const fs::path& png, const fs::path& tiles) {
  std::vector<TileRow> rows;
  for (const ReportRun& run : series.dynamic) {
    TileRow row{rate_text(run.summary.strain_rate), {}};
    for (const RunFrame& f : sequence_frames(run, sequence_length))
      row.tiles.emplace_back(write_tile(run, f, tiles), frame_title(run, f));
    if (!row.tiles.empty()) rows.push_back(std::move(row));
  }
  const std::string what = series.test == "brazilian" ? "Brazilian disc" : "Compression block";
  const std::string paper = series.test == "brazilian" ? "7" : "11";
  return tiles_script(rows, what + ": damage D (viridis, 0 dark to 1 yellow) from the first visible crack on (paper Fig. " + paper + ")",
                      tile_aspect(series), png);
}

// The reference and the lowest, middle and highest dynamic rates, final frames.
std::string patterns_script(const TestSeries& series, const fs::path& png, const fs::path& tiles) {
  std::vector<const ReportRun*> chosen;
  if (series.reference) chosen.push_back(&*series.reference);
  const std::size_t n = series.dynamic.size();
  if (n > 0) chosen.push_back(&series.dynamic.front());
  if (n > 2) chosen.push_back(&series.dynamic[n / 2]);
  if (n > 1) chosen.push_back(&series.dynamic.back());
  TileRow row{"", {}};
  for (const ReportRun* run : chosen) {
    if (run->damage_frames.empty()) continue;
    const RunFrame& last = run->damage_frames.back();
    row.tiles.emplace_back(write_tile(*run, last, tiles),
                           rate_text(run->summary.strain_rate) + ", " + frame_title(*run, last));
  }
  const std::string what = series.test == "brazilian" ? "Brazilian disc" : "Compression block";
  const std::string paper = series.test == "brazilian" ? "9" : "13";
  return tiles_script({row}, what + ": final failure patterns, damage D (paper Fig. " + paper + ")",
                      tile_aspect(series), png);
}

// fig14: the DIFs against strain rate in two panels, the paper's normalisation and ours.
std::string dif_script(const FigureInputs& in, const fs::path& png, const fs::path& data) {
  const TestSeries* disc = find_series(*in.series, "brazilian");
  const TestSeries* block = find_series(*in.series, "ucs");
  const fs::path disc_file = disc ? write_dif_data(*disc, data) : fs::path();
  const fs::path block_file = block ? write_dif_data(*block, data) : fs::path();
  const fs::path exp_file = write_experiment_data(in.tensile_experiments, data);
  // CEB-FIP tension and compression DIFs against the static strength (data/experiments/
  // README.md), with f_cs the block's reference strength in MPa (the lowest rate without one).
  double fcs = 0.0;
  if (block) {
    const ReportRun* base = block->reference ? &*block->reference : block->lowest();
    if (base) fcs = base->summary.strength * 1e-6;
  }
  std::ostringstream s;
  s << gp_terminal(png, 1400, 620) << "set key inside top left font ',10' box opaque\n"
       // headroom above the largest DIF for the key, which sits over the top of the panel
       "set yrange [0:*]\nset offsets 0, 0, graph 0.3, 0\n"
       "set multiplot layout 1,2 title 'Dynamic increase factors "
       "(paper Fig. 14)' font ',14'\nset logscale x\nset xrange [0.05:400]\n"
       "set xlabel 'strain rate [1/s]'\nset ylabel 'DIF'\n";
  if (fcs > 0)
    s << "fcs = " << gp_number(fcs)
      << "\nda = 1.0/(5 + 9*fcs/10.0); g = 10**(6.156*da - 2)\n"
         "dt = 1.0/(10 + 6*fcs/10.0); b = 10**(7.11*dt - 2.33)\n"
         "cebc(e) = e <= 30 ? (e/30e-6)**(1.026*da) : g*(e/30e-6)**(1.0/3)\n"
         "cebt(e) = e <= 30 ? (e/3e-6)**(1.016*dt) : b*(e/3e-6)**(1.0/3)\n";
  for (int panel = 0; panel < 2; ++panel) {
    const int strength_col = panel == 0 ? 3 : 4;
    const TestSeries* any = disc ? disc : block;
    const ReportRun* base = any ? (panel == 0 ? any->lowest()
                                              : (any->reference ? &*any->reference : nullptr))
                                : nullptr;
    const std::string rate = base ? " (" + rate_text(base->summary.strain_rate) + ")" : "";
    s << "set title '" << (panel == 0 ? "normalised by the lowest dynamic rate" + rate + ", as the paper"
                                      : "normalised by the quasi-static reference" + rate)
      << "'\nplot ";
    std::vector<std::string> items;
    if (disc) {
      items.push_back(gp_quoted(disc_file) + " u 1:" + std::to_string(strength_col) +
                      " w lp pt 7 lw 2 lc rgb '#d62728' t 'tensile strength (Brazilian)'");
      items.push_back(gp_quoted(disc_file) + " u 1:" + std::to_string(strength_col + 2) +
                      " w lp pt 6 dt 2 lc rgb '#d62728' t 'mean pressure at peak (Brazilian)'");
    }
    if (block) {
      items.push_back(gp_quoted(block_file) + " u 1:" + std::to_string(strength_col) +
                      " w lp pt 5 lw 2 lc rgb '#1f77b4' t 'compressive strength (UCS)'");
      items.push_back(gp_quoted(block_file) + " u 1:" + std::to_string(strength_col + 2) +
                      " w lp pt 4 dt 2 lc rgb '#1f77b4' t 'mean pressure at peak (UCS)'");
    }
    if (!in.tensile_experiments.empty())
      items.push_back(gp_quoted(exp_file) +
                      " u 1:2 w p pt 9 ps 1.5 lc rgb '#2ca02c' t 'granite tension, experiments "
                      "(DIF vs static)'");
    if (fcs > 0) {
      items.push_back("cebt(x) w l dt 3 lc rgb '#2ca02c' t 'CEB-FIP tension (vs static)'");
      items.push_back("cebc(x) w l dt 3 lc rgb '#9467bd' t 'CEB-FIP compression (vs static)'");
    }
    for (std::size_t k = 0; k < items.size(); ++k) s << (k ? ", " : "") << items[k];
    s << "\n";
  }
  s << "unset multiplot\n";
  return s.str();
}

std::string fragments_script(const std::vector<TestSeries>& all, const fs::path& png,
                             const fs::path& data) {
  std::ostringstream s;
  s << gp_terminal(png, 1200, 500) << "set multiplot layout 1," << all.size()
    << " title 'Fragment sizes of the final state (particles, fragments of at least the minimum "
       "size)' font ',13'\nset logscale y\nset xlabel 'fragment rank'\nset ylabel 'particles'\n"
       "set key top right\n";
  for (const TestSeries& series : all) {
    s << "set title '" << series.test << "'\n";
    const std::vector<const ReportRun*> runs = series.all_runs();
    const bool any = std::any_of(runs.begin(), runs.end(), [](const ReportRun* run) {
      return !run->summary.fragment_sizes.empty();
    });
    if (!any) {  // gnuplot refuses a plot with no point at all ("x range is invalid")
      s << "set label 1 'no run ended in fragments' at graph 0.5, 0.5 center\n"
           "plot [0:1] [1:10] NaN notitle\nunset label 1\n";
      continue;
    }
    s << "plot ";
    bool first = true;
    for (const ReportRun* run : runs) {
      s << (first ? "" : ", ") << gp_quoted(write_fragment_data(*run, data)) << " u 1:2 w lp pt 7 t '"
        << rate_text(run->summary.strain_rate) << "'";
      first = false;
    }
    s << "\n";
  }
  s << "unset multiplot\n";
  return s.str();
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells(1);
  bool in_quotes = false;
  for (char ch : line) {
    if (ch == '"') in_quotes = !in_quotes;
    else if (ch == ',' && !in_quotes) cells.emplace_back();
    else if (ch != '\r') cells.back() += ch;
  }
  return cells;
}

}  // namespace

std::vector<ExperimentPoint> read_experiment_points(const fs::path& csv) {
  std::ifstream in(csv);
  if (!in) throw std::runtime_error("cannot read " + csv.string());
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split_csv_line(line);
  auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error(csv.string() + ": no column '" + name + "'");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t rate = column("strain_rate_per_s"), dif = column("dif"), source = column("source");
  std::vector<ExperimentPoint> points;
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    const std::vector<std::string> cells = split_csv_line(line);
    try {
      points.push_back({std::stod(cells.at(rate)), std::stod(cells.at(dif)), cells.at(source)});
    } catch (const std::exception&) {
      throw std::runtime_error(csv.string() + ":" + std::to_string(line_number) +
                               ": strain_rate_per_s and dif must be numbers");
    }
  }
  return points;
}

std::vector<std::string> write_figures(const FigureInputs& in, const fs::path& out_dir,
                                       std::vector<std::string>& problems) {
  const fs::path data = out_dir / "data", tiles = out_dir / "tiles";
  for (const fs::path& p : {data, tiles}) fs::create_directories(p);
  std::vector<std::pair<std::string, std::string>> figures;  // name, script
  auto png = [&](const std::string& name) { return out_dir / (name + ".png"); };
  auto add = [&](const std::string& name, const std::function<std::string(const fs::path&)>& make) {
    figures.emplace_back(name, make(png(name)));
  };
  const std::vector<TestSeries>& all = *in.series;
  for (const TestSeries& series : all)  // fig06, fig10 and fig12 plot these
    for (const ReportRun* run : series.all_runs()) write_curve_data(*run, data);
  if (const TestSeries* disc = find_series(all, "brazilian")) {
    add("fig06_brazilian_force_displacement", [&](const fs::path& p) { return curves_script(*disc, p, data); });
    add("fig07_brazilian_fracture_process", [&](const fs::path& p) { return sequence_script(*disc, p, tiles); });
    add("fig09_brazilian_failure_patterns", [&](const fs::path& p) { return patterns_script(*disc, p, tiles); });
  }
  if (const TestSeries* block = find_series(all, "ucs")) {
    add("fig10_ucs_stress_strain", [&](const fs::path& p) { return curves_script(*block, p, data); });
    add("fig11_ucs_fracture_process", [&](const fs::path& p) { return sequence_script(*block, p, tiles); });
    add("fig12_ucs_all_curves", [&](const fs::path& p) { return all_curves_script(*block, p, data); });
    add("fig13_ucs_failure_patterns", [&](const fs::path& p) { return patterns_script(*block, p, tiles); });
  }
  add("fig14_dif", [&](const fs::path& p) { return dif_script(in, p, data); });
  add("fragments", [&](const fs::path& p) { return fragments_script(all, p, data); });

  return plot_figures(figures, out_dir, problems);
}

std::vector<std::string> plot_figures(const std::vector<std::pair<std::string, std::string>>& figures,
                                      const fs::path& out_dir, std::vector<std::string>& problems) {
  const fs::path scripts = out_dir / "figures";
  fs::create_directories(scripts);
  std::vector<std::string> made;
  for (const auto& [name, script] : figures) {
    const std::string problem = gp_plot(script, scripts / (name + ".gp"), scripts / "gnuplot.log");
    if (problem.empty()) made.push_back(name + ".png");
    else problems.push_back(name + ": " + problem);
  }
  return made;
}

}  // namespace rockfrac::app
