#include "engine/specimen/specimen_io.h"

#include <algorithm>
#include <ostream>

#include "engine/format.h"

namespace rockfrac {

namespace {

const std::string& mineral_name(const std::vector<MineralProperties>& minerals, int k) {
  static const std::string unknown = "unknown";
  return k >= 0 && k < static_cast<int>(minerals.size()) ? minerals[k].name : unknown;
}

void write_fraction_row(std::ostream& out, const std::string& label, const std::string& count,
                        const std::vector<double>& fractions) {
  out << "| " << label << " | " << count << " |";
  for (double f : fractions) out << ' ' << format_fixed(f, 4) << " |";
  out << '\n';
}

const char* measure_name(FractionMeasure measure) {
  return measure == FractionMeasure::particle_count ? "N1 particle count" : "clipped cell area";
}

}  // namespace

void write_grains_csv(std::ostream& out, const Polycrystal& polycrystal,
                      const std::vector<MineralProperties>& minerals) {
  out << "grain,mineral,mineral_name,seed_x_m,seed_y_m,area_m2,particle_count,vertex,x_m,y_m\n";
  for (std::size_t g = 0; g < polycrystal.grains.size(); ++g) {
    const Grain& grain = polycrystal.grains[g];
    const std::string prefix = std::to_string(g) + ',' + std::to_string(grain.mineral) + ',' +
                               mineral_name(minerals, grain.mineral) + ',' +
                               format_number(grain.seed[0]) + ',' + format_number(grain.seed[1]) +
                               ',' + format_number(grain.area) + ',' +
                               std::to_string(grain.particle_count) + ',';
    for (std::size_t v = 0; v < grain.polygon.size(); ++v)
      out << prefix << v << ',' << format_number(grain.polygon[v][0]) << ','
          << format_number(grain.polygon[v][1]) << '\n';
  }
}

void write_particles_csv(std::ostream& out, const Specimen& s,
                         const std::vector<MineralProperties>& minerals) {
  out << "particle,lattice_index,x_m,y_m,mineral,mineral_name,grain,strength_scale,modulus_scale\n";
  for (std::size_t i = 0; i < s.size(); ++i)
    out << i << ',' << s.lattice_index[i] << ',' << format_number(s.x[i]) << ','
        << format_number(s.y[i]) << ',' << s.mineral[i] << ',' << mineral_name(minerals, s.mineral[i])
        << ',' << s.grain[i] << ',' << format_number(s.strength_scale[i]) << ','
        << format_number(s.modulus_scale[i]) << '\n';
}

void write_mineral_table_markdown(std::ostream& out, const std::vector<MineralProperties>& minerals,
                                  const std::vector<double>& targets,
                                  const std::vector<LabelledSpecimen>& specimens) {
  const int count = static_cast<int>(minerals.size());
  out << "| sample | particles |";
  for (const MineralProperties& m : minerals) out << ' ' << m.name << " |";
  out << "\n|---|---:|";
  for (int k = 0; k < count; ++k) out << "---:|";
  out << '\n';
  write_fraction_row(out, "target", "", targets);
  if (!specimens.empty() && specimens.front().specimen->polycrystal)
    write_fraction_row(out, specimens.front().label + " (clipped cell area)", "",
                       mineral_area_fractions(*specimens.front().specimen->polycrystal, count));
  for (const LabelledSpecimen& row : specimens)
    write_fraction_row(out, row.label + " (particle count)", std::to_string(row.specimen->size()),
                       mineral_fractions(*row.specimen, count));
}

void write_polycrystal_summary_markdown(std::ostream& out, const Polycrystal& p) {
  const std::vector<double> d = grain_equivalent_diameters(p);
  out << "- generator: " << p.rng_name << ", seed " << p.rng_seed << '\n'
      << "- streams: " << p.rng_streams << '\n'
      << "- grains: " << p.grains.size() << " (RSA trials: " << p.seed_trials << ")\n";
  if (!d.empty())
    out << "- equivalent grain diameter [mm]: median " << format_fixed(1e3 * median(d), 3)
        << ", min " << format_fixed(1e3 * *std::min_element(d.begin(), d.end()), 3) << ", max "
        << format_fixed(1e3 * *std::max_element(d.begin(), d.end()), 3) << '\n';
  out << "- mineral classification: " << p.classification_draws << " draw(s), fractions met by "
      << measure_name(p.fraction_measure) << '\n'
      << "- particle assignment (crossing test): " << p.particles_without_polygon
      << " in no cell and " << p.particles_in_several_polygons
      << " in several (nearest seed used); " << p.nearest_seed_disagreements
      << " differ from the nearest seed\n";
}

std::vector<double> grain_equivalent_diameters(const Polycrystal& polycrystal) {
  std::vector<double> d;
  d.reserve(polycrystal.grains.size());
  for (const Grain& g : polycrystal.grains) d.push_back(equivalent_diameter(g.area));
  return d;
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  if (values.size() % 2) return values[mid];
  const double upper = values[mid];
  return 0.5 * (*std::max_element(values.begin(), values.begin() + mid) + upper);
}

}  // namespace rockfrac
