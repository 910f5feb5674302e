#include "app/cli/commands.h"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <ostream>
#include <sstream>

#include "app/config/memory_estimate.h"
#include "app/live/live_server.h"
#include "app/live/live_view.h"
#include "app/run/run_loop.h"
#include "app/study/report.h"
#include "app/study/calibration.h"
#include "app/study/sweep_runner.h"
#include "app/sys/atomic_file.h"
#include "app/sys/process.h"
#include "app/sys/resources.h"
#include "engine/format.h"
#include "engine/specimen/lattice.h"
#include "engine/specimen/specimen_io.h"
#include "engine/step.h"
#include "render/figures.h"

namespace rockfrac::app {

namespace fs = std::filesystem;

void report_interrupt_after_end(std::ostream& err, std::string_view command) {
  err << "rockfrac " << command << ": interrupt after the " << command
      << " had ended complete: its files are complete, there is nothing to resume\n";
}

int run_command(const RunRequest& request, std::ostream& out, std::ostream& err) {
  InterruptSignals signals;  // before the loop starts any thread (OpenMP, PNG writer)
  std::optional<FileWatcher> watcher;
  if (request.watch)
    watcher.emplace(request.scenario_file, request.overrides, request.scenario.files);
  LoopIo io;
  io.out = &out;
  io.err = &err;
  io.terminal = ::isatty(STDERR_FILENO) == 1 && &err == &std::cerr;
  io.take_interrupts = [&signals] { return signals.take(); };
  io.watcher = watcher ? &*watcher : nullptr;
  std::unique_ptr<LiveServer> server;
  std::shared_ptr<LiveChannel> channel;
  if (request.serve) {
    channel = std::make_shared<LiveChannel>();
    try {
      server = LiveServer::for_run(*request.serve, channel);
    } catch (const std::exception& e) {
      err << "rockfrac run: " << e.what() << "\n";
      return exit_usage;
    }
    err << "rockfrac run: live view on " << server->url()
        << " (read-only; docs/usage.md \"Watching a run live\")\n";
  }
  LiveView live(channel, server ? server->url() : "");
  io.on_frame = [&live](const RunLoop& loop) { live.on_frame(loop); };
  int code = exit_ok;
  {
    RunLoop loop(request, io);
    code = loop.run();
    live.finish(loop, code);
  }  // the loop's threads (PNG writer) and renderer are gone: nothing is written after this
  // A signal after the loop's last poll (its summary written, its threads being stopped)
  // still ends the command as interrupted; the run's files are complete. Later than this
  // line, the restored mask lets the signal's default action end the process.
  if (signals.take() > 0 && code == exit_ok) {
    report_interrupt_after_end(err, "run");
    code = exit_interrupted;
  }
  return code;
}

namespace {

std::vector<std::string> names_of(const std::vector<MineralProperties>& minerals) {
  std::vector<std::string> names;
  for (const MineralProperties& m : minerals) names.push_back(m.name);
  return names;
}

// Progress lines of the seed generation on `err`; SIGINT/SIGTERM keep their default action
// here (these commands install no InterruptSignals), so nothing needs polling.
WorkMonitor progress_monitor(std::ostream& err, const std::string& command) {
  WorkMonitor monitor;
  monitor.progress = [&err, command](const std::string& line) {
    err << command << ": " << line << "\n";
  };
  return monitor;
}

render::Particles particles_of(const Specimen& s, const LatticeConfig& lattice) {
  return {s.x, s.y, s.spacing, splat_half_width(lattice)};
}

// A figure frame with the specimen's aspect ratio: its plot area about 1024 px on the larger
// side, plus the legend column; sizes even.
render::FigureFrame figure_frame(const Specimen& s) {
  const auto [x0, x1] = std::minmax_element(s.x.begin(), s.x.end());
  const auto [y0, y1] = std::minmax_element(s.y.begin(), s.y.end());
  const double w = *x1 - *x0 + s.spacing, h = *y1 - *y0 + s.spacing;
  const int plot = 1024;
  render::FigureFrame f;
  f.width = (w >= h ? plot : static_cast<int>(plot * w / h)) + 176;  // legend + gaps
  f.height = (w >= h ? static_cast<int>(plot * h / w) : plot) + 16;
  f.width += f.width % 2;
  f.height += f.height % 2;
  return f;
}

void write_map(const Specimen& s, const LatticeConfig& lattice,
               const std::vector<std::string>& names, const std::string& title,
               const fs::path& file) {
  const render::FigureFrame frame = figure_frame(s);
  render::write_figure(render::mineral_map_view(particles_of(s, lattice), s.mineral, names, frame, title),
                       frame.width, frame.height, file.string());
}

}  // namespace

int specimen_command(const SpecimenRequest& request, std::ostream& out, std::ostream& err) {
  const SimulationConfig& c = request.scenario.config.simulation;
  try {
    prepare_output_folder(request.out_dir);
    const Specimen n1 = build_n1_specimen(c, progress_monitor(err, "rockfrac specimen"));
    const Specimen sample = cut_specimen(n1, c.lattice, c.sample, disc_flat_angle_degrees(c));
    const std::vector<std::string> names = names_of(c.minerals);
    std::vector<LabelledSpecimen> table = {{"N1", &n1}};
    std::vector<Specimen> cuts;  // the paper's two samples, whatever the scenario's shape
    cuts.reserve(2);
    for (const SampleShape shape : {SampleShape::disc, SampleShape::block}) {
      SampleConfig cut = c.sample;
      cut.shape = shape;
      try {
        cuts.push_back(cut_specimen(n1, c.lattice, cut));
        table.push_back({shape_name(shape), &cuts.back()});
      } catch (const std::exception& e) {
        err << "rockfrac specimen: no " << shape_name(shape) << " in the table: " << e.what()
            << "\n";
      }
    }
    const fs::path dir = request.out_dir;
    write_file_atomically(dir / "particles.csv",
                          [&](std::ostream& o) { write_particles_csv(o, sample, c.minerals); });
    std::vector<std::string> written = {"particles.csv"};
    if (n1.polycrystal) {
      write_file_atomically(dir / "grains.csv", [&](std::ostream& o) {
        write_grains_csv(o, *n1.polycrystal, c.minerals);
      });
      written.push_back("grains.csv");
    }
    write_file_atomically(dir / "mineral_fractions.md", [&](std::ostream& o) {
      o << "# Specimen of " << request.scenario.config.scenario.name << "\n\n";
      write_mineral_table_markdown(o, c.minerals, c.polycrystal.target_fractions, table);
      if (n1.polycrystal) {
        o << "\n";
        write_polycrystal_summary_markdown(o, *n1.polycrystal);
      }
    });
    written.push_back("mineral_fractions.md");
    write_map(n1, c.lattice, names, "N1: " + std::to_string(n1.size()) + " particles",
              dir / "minerals_n1.png");
    written.push_back("minerals_n1.png");
    if (c.sample.shape != SampleShape::n1) {
      const std::string file = std::string("minerals_") + shape_name(c.sample.shape) + ".png";
      write_map(sample, c.lattice, names,
                std::string(shape_name(c.sample.shape)) + ": " + std::to_string(sample.size()) +
                    " particles",
                dir / file);
      written.push_back(file);
    }
    out << request.scenario.config.scenario.name << ": N1 " << n1.size() << " particles, "
        << shape_name(c.sample.shape) << " " << sample.size() << " particles";
    if (n1.polycrystal) out << ", " << n1.polycrystal->grains.size() << " grains";
    out << "; specimen hash " << hash_hex(specimen_hash(sample)) << "\n  wrote in " << dir.string()
        << ":";
    for (const std::string& w : written) out << " " << w;
    out << "\n";
    return exit_ok;
  } catch (const std::bad_alloc&) {
    err << "rockfrac specimen: " << out_of_memory_message(request.scenario.config) << "\n";
    return exit_run_failed;
  } catch (const std::exception& e) {
    err << "rockfrac specimen: " << e.what() << "\n";
    return exit_run_failed;
  }
}

namespace {

// Mean row length of the neighbour list [-].
double mean_neighbours(const NeighbourList& list) {
  double total = 0.0;
  for (const int n : list.count) total += n;
  return list.count.empty() ? 0.0 : total / static_cast<double>(list.count.size());
}

}  // namespace

int bench_command(const BenchRequest& request, std::ostream& out, std::ostream& err) {
  const ScenarioConfig& c = request.scenario.config;
  try {
    if (c.run.threads > 0) omp_set_num_threads(c.run.threads);
    const Model m = build_model(
        c.simulation, build_specimen(c.simulation, progress_monitor(err, "rockfrac bench")));
    State s = initial_state(m);
    Scratch w = make_scratch(m);
    step(m, s, w);  // warm-up: thread pool, first touch; not timed
    Scratch timed = make_scratch(m);
    const auto t0 = std::chrono::steady_clock::now();
    for (std::int64_t k = 0; k < request.steps; ++k) step(m, s, timed);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double rate = m.particle_count * static_cast<double>(request.steps) / seconds;
    out << c.scenario.name << ": " << m.particle_count << " particles, " << request.steps
        << " steps (dt = " << format_significant(m.dt, 4) << " s), " << omp_get_max_threads()
        << " OpenMP threads, material " << m.material->name() << "\n"
        << "  " << format_significant(seconds, 4) << " s: " << format_significant(rate, 4)
        << " particle-steps/s, "
        << format_significant(1e3 * seconds / static_cast<double>(request.steps), 4)
        << " ms per step\n"
        << "  h = " << format_significant(m.smoothing_length / m.spacing, 3) << " dx: "
        << format_significant(mean_neighbours(timed.neighbours), 4)
        << " neighbours per particle (within 2h, wall ghosts included, last step)\n"
        << "  stage            share   us/step\n";
    double total = 0;
    for (const double t : timed.stage_seconds) total += t;
    for (int st = 0; st < static_cast<int>(Stage::count); ++st) {
      char line[96];
      std::snprintf(line, sizeof line, "  %-15s %5.1f%%  %9.1f\n",
                    stage_name(static_cast<Stage>(st)),
                    total > 0 ? 100.0 * timed.stage_seconds[st] / total : 0.0,
                    1e6 * timed.stage_seconds[st] / static_cast<double>(request.steps));
      out << line;
    }
    return exit_ok;
  } catch (const std::bad_alloc&) {
    err << "rockfrac bench: " << out_of_memory_message(request.scenario.config) << "\n";
    return exit_run_failed;
  } catch (const std::exception& e) {
    err << "rockfrac bench: " << e.what() << "\n";
    return exit_run_failed;
  }
}

namespace {

// --serve on a sweep: a page with a row per run, read from the runs' folders (live.json,
// live.png, summary.json) as the sweep runner's children write them. Null when it cannot
// listen (the reason is on err).
std::unique_ptr<LiveServer> serve_sweep(const SweepRequest& request, std::ostream& err) {
  std::vector<SweepEntry> runs;
  for (const SweepRun& run : request.plan.runs) {
    std::string varied;
    for (const auto& [key, value] : run.varied)
      varied += (varied.empty() ? "" : ", ") + key + " = " + value;
    runs.push_back({run.name, request.out_dir / run.name,
                    run.scenario.config.simulation.loading.strain_rate, varied});
  }
  try {
    auto server = LiveServer::for_sweep(*request.serve, request.plan.name, std::move(runs));
    err << "rockfrac sweep: live view on " << server->url()
        << " (read-only; docs/usage.md \"Watching a run live\")\n";
    return server;
  } catch (const std::exception& e) {
    err << "rockfrac sweep: " << e.what() << "\n";
    return nullptr;
  }
}

}  // namespace

CommandHooks standard_hooks(std::ostream& out, std::ostream& err, const fs::path& executable) {
  CommandHooks hooks;
  hooks.run = [&out, &err](const RunRequest& r) { return run_command(r, out, err); };
  hooks.specimen = [&out, &err](const SpecimenRequest& r) { return specimen_command(r, out, err); };
  hooks.bench = [&out, &err](const BenchRequest& r) { return bench_command(r, out, err); };
  hooks.sweep = [&out, &err, executable](const SweepRequest& r) {
    std::unique_ptr<LiveServer> server;
    if (r.serve && !(server = serve_sweep(r, err))) return exit_usage;
    return run_sweep(r, {executable, &out, &err});
  };
  hooks.calibrate = [&out, &err, executable](const CalibrateRequest& r) {
    return run_calibration(r, {executable, &out, &err});
  };
  hooks.report = [&out, &err](const ReportRequest& r) {
    return write_report({r.runs_dir, r.out_dir, r.experiments_csv}, out, err);
  };
  hooks.material_point = [&out, &err](int argc, char** argv) {
    return material_point_command(argc, argv, out, err);
  };
  return hooks;
}

}  // namespace rockfrac::app
