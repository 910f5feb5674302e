// User-facing output of a specimen: CSV of grains and particles, and Markdown tables for the
// run summary (the paper's Table 2 and how the polycrystal was generated). Writers take a
// std::ostream; the app owns files and atomic writing. Formats are in docs/specimen.md.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "engine/config.h"
#include "engine/specimen/specimen.h"

namespace rockfrac {

// One row per polygon vertex (long format, vertices counter-clockwise):
//   grain,mineral,mineral_name,seed_x_m,seed_y_m,area_m2,particle_count,vertex,x_m,y_m
void write_grains_csv(std::ostream& out, const Polycrystal& polycrystal,
                      const std::vector<MineralProperties>& minerals);

// One row per particle, in specimen order:
//   particle,lattice_index,x_m,y_m,mineral,mineral_name,grain,strength_scale,modulus_scale
void write_particles_csv(std::ostream& out, const Specimen& specimen,
                         const std::vector<MineralProperties>& minerals);

struct LabelledSpecimen {
  std::string label;  // e.g. "N1", "disc", "block"
  const Specimen* specimen;
};

// Markdown table of mineral fractions: the targets, N1 by clipped cell area (when the first
// specimen has a polycrystal), then every specimen by particle count (the paper's Table 2).
void write_mineral_table_markdown(std::ostream& out, const std::vector<MineralProperties>& minerals,
                                  const std::vector<double>& targets,
                                  const std::vector<LabelledSpecimen>& specimens);

// Markdown list of how the polycrystal was generated: generator, seed, streams, grain count,
// equivalent diameters, RSA trials, classification draws, assignment fallbacks.
void write_polycrystal_summary_markdown(std::ostream& out, const Polycrystal& polycrystal);

// Equivalent diameters sqrt(4 A / pi) of the grains [m], and their median [m].
std::vector<double> grain_equivalent_diameters(const Polycrystal& polycrystal);
double median(std::vector<double> values);

}  // namespace rockfrac
