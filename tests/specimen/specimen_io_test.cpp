// CSV and Markdown output of a specimen (docs/specimen.md formats).
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>

#include "engine/specimen/specimen_io.h"
#include "tests/specimen/specimen_fixture.h"

namespace rockfrac {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

TEST(SpecimenIo, ParticlesCsvHasOneRowPerParticleAndRoundTripsTheValues) {
  const testing::DefaultSamples s;
  std::ostringstream out;
  write_particles_csv(out, s.disc, s.config.minerals);
  const auto lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), s.disc.size() + 1);
  EXPECT_EQ(lines[0],
            "particle,lattice_index,x_m,y_m,mineral,mineral_name,grain,strength_scale,modulus_scale");
  const std::size_t i = 4321;
  const auto f = fields_of(lines[i + 1]);
  ASSERT_EQ(f.size(), 9u);
  EXPECT_EQ(std::stoi(f[1]), s.disc.lattice_index[i]);
  EXPECT_EQ(std::strtod(f[2].c_str(), nullptr), s.disc.x[i]);  // shortest round-trip text
  EXPECT_EQ(f[5], s.config.minerals[s.disc.mineral[i]].name);
  EXPECT_EQ(std::strtod(f[7].c_str(), nullptr), s.disc.strength_scale[i]);
}

TEST(SpecimenIo, GrainsCsvHasOneRowPerVertex) {
  const testing::DefaultSamples s;
  std::ostringstream out;
  write_grains_csv(out, *s.n1.polycrystal, s.config.minerals);
  const auto lines = lines_of(out.str());
  std::size_t vertices = 0;
  for (const Grain& g : s.n1.polycrystal->grains) vertices += g.polygon.size();
  ASSERT_EQ(lines.size(), vertices + 1);
  const auto f = fields_of(lines[1]);
  ASSERT_EQ(f.size(), 10u);
  const Grain& g0 = s.n1.polycrystal->grains[0];
  EXPECT_EQ(f[0], "0");
  EXPECT_EQ(std::stoi(f[1]), g0.mineral);
  EXPECT_EQ(std::strtod(f[5].c_str(), nullptr), g0.area);
  EXPECT_EQ(std::strtod(f[8].c_str(), nullptr), g0.polygon[0][0]);
}

TEST(SpecimenIo, MineralTableListsTargetsAreaAndEverySample) {
  const testing::DefaultSamples s;
  std::ostringstream out;
  write_mineral_table_markdown(out, s.config.minerals, s.config.polycrystal.target_fractions,
                               {{"N1", &s.n1}, {"disc", &s.disc}, {"block", &s.block}});
  std::ostringstream summary;
  write_polycrystal_summary_markdown(summary, *s.n1.polycrystal);
  std::printf("%s\n%s", out.str().c_str(), summary.str().c_str());
  const auto lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 7u);  // header, rule, target, N1 area, N1, disc, block
  EXPECT_EQ(lines[0], "| sample | particles | feldspar | quartz | biotite |");
  EXPECT_EQ(lines[2], "| target |  | 0.6000 | 0.3000 | 0.1000 |");
  EXPECT_EQ(lines[5].rfind("| disc (particle count) | 12281 |", 0), 0u) << lines[5];
  EXPECT_NE(summary.str().find("seed 20140808"), std::string::npos);
}

}  // namespace
}  // namespace rockfrac
