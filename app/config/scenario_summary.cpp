#include "app/config/scenario_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "app/config/memory_estimate.h"
#include "app/config/nominal_strain.h"
#include "engine/specimen/lattice.h"

namespace rockfrac::app {

namespace {

std::string mm(double metres) { return format_quantity(metres, "mm"); }

// A derived value rounded to 6 significant digits for display, e.g. 6.1e-4 s rather than
// 0.0006100000000000001 s.
std::string approx(double value, const char* unit) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", value);
  return format_quantity(std::strtod(buf, nullptr), unit);
}
std::string on_off(bool b) { return b ? "on" : "off"; }

std::string sample_text(const SimulationConfig& s) {
  switch (s.sample.shape) {
    case SampleShape::n1:
      return "the whole N1";
    case SampleShape::disc:
      return "disc, D = " + mm(s.sample.disc_diameter) + ", centre (" +
             mm(s.sample.disc_centre[0]) + ", " + mm(s.sample.disc_centre[1]) + ")";
    case SampleShape::block:
      return "block, rows " + mm(s.sample.block_y_min) + " <= y < " + mm(s.sample.block_y_max);
    case SampleShape::rectangle:
      return "centred rectangle " + mm(s.sample.rectangle_width) + " x " +
             mm(s.sample.rectangle_height);
  }
  return "";
}

// "square lattice 125 x 250", "hexagonal lattice (N1 points)", "blue noise ...", with the
// rotation when there is one (docs/discretisation.md).
std::string arrangement_text(const LatticeConfig& config, const Lattice& lattice) {
  std::ostringstream text;
  if (config.arrangement == Arrangement::blue_noise)
    text << "blue noise (seed " << config.arrangement_seed << ")";
  else
    text << arrangement_name(config.arrangement) << " lattice";
  if (lattice.is_square())
    text << " " << lattice.nx << " x " << lattice.ny;
  else
    text << ", " << lattice.size() << " points in N1";
  if (config.rotation_degrees != 0)
    text << ", rotated by " << format_number(config.rotation_degrees) << " degrees";
  return text.str();
}

void describe_specimen(std::ostream& out, const SimulationConfig& s) {
  const Lattice lattice = n1_lattice(s.lattice, relaxation_cuts(s.sample));
  const std::size_t particles = cut_sample(lattice, s.sample).size();
  out << "specimen:  " << sample_text(s)
      << (s.sample.shape == SampleShape::n1 ? ", " : ", cut from N1 ") << mm(s.lattice.width)
      << " x " << mm(s.lattice.height) << "\n"
      << "           " << arrangement_text(s.lattice, lattice) << " at dx = "
      << mm(s.lattice.spacing) << ", h = " << format_number(s.solver.smoothing_length_ratio)
      << " dx = " << approx(s.solver.smoothing_length_ratio * s.lattice.spacing, "mm")
      << ", Courant number " << format_number(s.solver.courant) << "; " << particles
      << " particles in the sample\n";
  const std::vector<std::string> names = mineral_names();
  if (s.polycrystal.enabled) {
    out << "grains:    polycrystal on, seed " << s.polycrystal.seed << ", l_min "
        << mm(s.polycrystal.min_seed_distance) << ", l_max " << mm(s.polycrystal.max_seed_distance)
        << ", target fractions";
    for (std::size_t k = 0; k < names.size(); ++k)
      out << (k ? ", " : " ") << names[k] << " "
          << format_number(s.polycrystal.target_fractions[k]);
    out << "\n";
  } else {
    out << "grains:    polycrystal off: homogeneous "
        << names[static_cast<std::size_t>(s.polycrystal.homogeneous_mineral)]
        << ", no Weibull scatter\n";
  }
  out << "material:  " << s.solver.material << "\n";
}

// The Brazilian contact when it is not the flat platens (docs/engine.md §5.9).
std::string contact_text(const LoadingConfig& l) {
  if (l.test != LoadingTest::brazilian) return "";
  switch (l.brazilian_contact) {
    case BrazilianContact::flat:
      return "";
    case BrazilianContact::curved_jaws:
      return ", curved jaws R_j = " + format_number(l.jaw_radius_ratio) + " R";
    case BrazilianContact::flattened:
      return ", flattened disc 2 alpha = " + format_number(l.flat_loading_angle_degrees) + " deg";
  }
  return "";
}

void describe_loading(std::ostream& out, const ScenarioConfig& c) {
  const LoadingConfig& l = c.simulation.loading;
  const StopConfig& stop = c.stop;
  if (l.test == LoadingTest::none) {
    out << "loading:   none (free body)\n";
  } else {
    const double length = nominal_length(c.simulation.sample, c.simulation.lattice);
    double c_max = 0.0;  // fastest mineral, unscattered moduli (the Model uses each particle's)
    for (const MineralProperties& m : c.simulation.minerals)
      c_max = std::max(c_max, longitudinal_wave_speed(m));
    const double t0 = effective_ramp_time(l, length, c_max);
    // eps_dot = 2 v0 / L with both platens moving, v0 / L with one (docs/engine.md §5.2).
    const double speed =
        l.one_platen_moving ? l.strain_rate * length : 0.5 * l.strain_rate * length;
    out << "loading:   "
        << (l.test == LoadingTest::brazilian ? "brazilian"
            : l.test == LoadingTest::ucs     ? "ucs"
                                             : "tension")
        << ", strain rate " << format_quantity(l.strain_rate, "/s")
        << " after the ramp, L = " << mm(length) << "\n"
        << "           platen speed v0 = " << (l.one_platen_moving ? "rate L = " : "rate L / 2 = ")
        << approx(speed, "m/s")
        << (l.one_platen_moving ? " (one platen moves)" : " each (both platens move)") << ", "
        << (l.sticking_platens ? "sticking" : "free slip") << contact_text(l) << "\n"
        << "           ramp t0 = "
        << (l.ramp_time > 0 ? "loading.ramp_time = "
                            : "max(0.1 eps_ref / rate, ramp_transit_times L / c_max) = ")
        << approx(t0, "s")
        << "\n";
    out << "stop:      ";
    if (l.stop_nominal_strain > 0)
      out << "nominal strain " << format_number(l.stop_nominal_strain) << " (t = eps / rate + "
          << "t0 / 2 = "
          << approx(time_at_nominal_strain(l.stop_nominal_strain, l.strain_rate, t0), "s") << "); ";
    if (l.stop_post_peak_fraction > 0)
      out << "force below " << format_number(l.stop_post_peak_fraction)
          << " x peak after the peak; ";
    if (l.stop_post_peak_strain_ratio > 0)
      out << "nominal strain " << format_number(l.stop_post_peak_strain_ratio)
          << " x that of the peak; ";
  }
  if (l.test == LoadingTest::none) out << "stop:      ";
  out << "end time " << (stop.end_time > 0 ? format_quantity(stop.end_time, "s") : "off")
      << "; max steps " << (stop.max_steps > 0 ? std::to_string(stop.max_steps) : "off") << "\n";
}

void describe_output(std::ostream& out, const ScenarioConfig& c) {
  const OutputConfig& o = c.output;
  out << "frames:    every ";
  if (o.frame_every == FrameSchedule::strain) {
    out << format_number(o.frame_strain_interval) << " nominal strain";
    if (c.simulation.loading.stop_nominal_strain > 0)
      out << " ("
          << std::floor(c.simulation.loading.stop_nominal_strain / o.frame_strain_interval + 1e-9)
          << " frames to the stop strain)";
  } else {
    out << format_quantity(o.frame_time_interval, "s") << " of simulated time";
  }
  out << "\n           fields";
  for (std::size_t i = 0; i < o.fields.size(); ++i)
    out << (i ? ", " : " ") << render_field_name(o.fields[i]);
  out << "; " << o.image_width << " x " << o.image_height << " px; overlay " << on_off(o.overlay)
      << "; VTK " << (o.vtk_every > 0 ? "every " + std::to_string(o.vtk_every) + " frames" : "off")
      << "; animation " << on_off(o.animation) << "\n";
  out << "threads:   "
      << (c.run.threads > 0 ? std::to_string(c.run.threads) : std::string("OpenMP default"))
      << "\n";
}

}  // namespace

std::string scenario_summary(const LoadedScenario& scenario) {
  const ScenarioConfig& c = scenario.config;
  std::ostringstream out;
  out << "scenario '" << c.scenario.name << "'";
  if (!c.scenario.description.empty()) out << ": " << c.scenario.description;
  out << "\nfiles:     ";
  for (std::size_t i = 0; i < scenario.files.size(); ++i)
    out << (i ? ", " : "") << scenario.files[i].string();
  out << "\n";
  describe_specimen(out, c.simulation);
  out << "memory:    " << describe_estimate(estimate_memory(c), c)
      << " (estimated peak; docs/usage.md, \"Limits\")\n";
  describe_loading(out, c);
  describe_output(out, c);
  std::size_t from_set = 0;
  for (const auto& [key, origin] : scenario.origins)
    if (origin.file.rfind("--set", 0) == 0) ++from_set;
  out << "keys:      " << scenario.origins.size() - from_set << " set by files, " << from_set
      << " by --set, " << schema().size() - scenario.origins.size()
      << " at their defaults (`rockfrac run --dump-config` prints them all)\n";
  return out.str();
}

}  // namespace rockfrac::app
