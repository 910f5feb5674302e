#include "render/colormap.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rockfrac::render {
namespace {

struct NamedMap {
  ColorMap map;
  const char* name;
  const ColorTable* table;
};

constexpr std::array<NamedMap, 4> kMaps = {{
    {ColorMap::viridis, "viridis", &detail::kViridis},
    {ColorMap::cividis, "cividis", &detail::kCividis},
    {ColorMap::inferno, "inferno", &detail::kInferno},
    {ColorMap::coolwarm, "coolwarm", &detail::kCoolwarm},
}};

const NamedMap& lookup(ColorMap map) {
  for (const NamedMap& entry : kMaps) {
    if (entry.map == map) return entry;
  }
  throw std::invalid_argument("unknown colour map enumerator");
}

// Okabe-Ito qualitative colours without black (Okabe and Ito 2008, "Color Universal Design").
constexpr std::array<Rgb8, 7> kOkabeIto = {{
    {230, 159, 0}, {86, 180, 233}, {0, 158, 115}, {240, 228, 66},
    {0, 114, 178}, {213, 94, 0}, {204, 121, 167},
}};

}  // namespace

const ColorTable& colormap_table(ColorMap map) { return *lookup(map).table; }
const char* colormap_name(ColorMap map) { return lookup(map).name; }

ColorMap colormap_from_name(std::string_view name) {
  std::string known;
  for (const NamedMap& entry : kMaps) {
    if (name == entry.name) return entry.map;
    known += known.empty() ? "" : ", ";
    known += entry.name;
  }
  throw std::invalid_argument("unknown colour map '" + std::string(name) + "' (known: " + known +
                              ")");
}

int colormap_index(double value, double lo, double hi) {
  const double t = hi > lo ? std::clamp((value - lo) / (hi - lo), 0.0, 1.0) : 0.0;
  return static_cast<int>(std::floor(t * (kColorTableSize - 1) + 0.5));
}

Rgb8 colormap_color(const ColorTable& table, double value, double lo, double hi) {
  return table[static_cast<std::size_t>(colormap_index(value, lo, hi))];
}

Rgb8 mineral_color(std::string_view mineral_name) {
  if (mineral_name == "feldspar") return {150, 150, 150};
  if (mineral_name == "quartz") return {222, 222, 214};
  if (mineral_name == "biotite") return {38, 36, 34};
  throw std::invalid_argument("no paper colour for mineral '" + std::string(mineral_name) + "'");
}

std::vector<PaletteEntry> mineral_palette(const std::vector<std::string>& mineral_names) {
  std::vector<PaletteEntry> palette;
  std::size_t extra = 0;
  for (const std::string& name : mineral_names) {
    const bool paper = name == "feldspar" || name == "quartz" || name == "biotite";
    palette.push_back({name, paper ? mineral_color(name) : kOkabeIto[extra++ % kOkabeIto.size()]});
  }
  return palette;
}

}  // namespace rockfrac::render
