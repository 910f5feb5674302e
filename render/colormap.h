// Colour maps (256-entry RGB8 look-up tables) and categorical palettes.
//
// The tables are the published ones (sources in docs/rendering.md); the GPU samples them with
// the same index rule as colormap_color(), so a CPU reference colour is exact.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace rockfrac::render {

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb8&, const Rgb8&) = default;
};

inline constexpr int kColorTableSize = 256;
using ColorTable = std::array<Rgb8, kColorTableSize>;

// Sequential maps (viridis, cividis, inferno) for quantities with one sign (damage, velocity
// magnitude, plastic strain); the diverging map (coolwarm) for signed quantities (stress
// components, mean pressure) with a range symmetric about zero.
enum class ColorMap { viridis, cividis, inferno, coolwarm };

const ColorTable& colormap_table(ColorMap map);
const char* colormap_name(ColorMap map);
// Throws std::invalid_argument listing the known names.
ColorMap colormap_from_name(std::string_view name);

// Table index of a value in [lo, hi]: t = clamp((value - lo) / (hi - lo), 0, 1),
// index = floor(255 t + 0.5). The field shader applies the same rule (shaders/field.frag).
int colormap_index(double value, double lo, double hi);
Rgb8 colormap_color(const ColorTable& table, double value, double lo, double hi);

// One category of a categorical view: a name for the legend and its colour.
struct PaletteEntry {
  std::string name;
  Rgb8 color;
};

// The paper's look for the granite minerals (docs/specimen.md §5: feldspar, quartz, biotite):
// feldspar mid grey, quartz grey-white, biotite near-black [DEFAULT].
Rgb8 mineral_color(std::string_view mineral_name);
// A palette for mineral names in index order. A name other than the three above gets the next
// colour of the Okabe-Ito colour-blind-safe set (Okabe and Ito 2008) [DEFAULT].
std::vector<PaletteEntry> mineral_palette(const std::vector<std::string>& mineral_names);

namespace detail {
extern const ColorTable kViridis, kCividis, kInferno, kCoolwarm;
}

}  // namespace rockfrac::render
