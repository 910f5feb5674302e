// Small deterministic scenes shared by the render tests, the golden images and the
// snapshot tool. The first four are analytic or built from fixed lists (no engine); the last
// two come from the engine (specimen_scenes.cpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/overlay.h"
#include "render/view.h"

namespace rockfrac::render::test {

inline constexpr double kSpacing = 0.4e-3;  // lattice spacing dx of the scenes [m] (the paper's N1)

// Particle centres of an nx x ny block of the square lattice, lower-left centre at (x0, y0).
void add_lattice_block(std::vector<double>& x, std::vector<double>& y, int nx, int ny, double x0,
                       double y0, double spacing = kSpacing);

struct Scene {
  std::string name;
  int width = 256, height = 256;
  View view;
  std::optional<Overlay> overlay;
};

// Two lattice blocks with a horizontal gap of two lattice spacings between them, a smooth
// scalar in [0, 1] (viridis, colour bar), platens above and below, one annotation.
Scene gap_scene(int width = 256, int height = 256);
// A 10 x 20 mm lattice whose particles take the mineral of the nearest of 14 fixed grain
// seeds (a synthetic polycrystal: feldspar, quartz, biotite), cut by an inclined crack whose
// upper side is moved 0.6 mm up, with the legend.
Scene mineral_scene(int width = 256, int height = 256);
// A disc of radius 8 mm with the signed field 50 MPa (r/R) cos(2 theta) on the diverging map,
// range symmetric about 0, colour bar in MPa.
Scene stress_scene(int width = 256, int height = 256);
// The gap scene in a 640 x 360 frame with the full overlay: run panel, a stress-strain
// curve with its marker, parameters and an error message.
Scene overlay_scene(int width = 640, int height = 360);

// The mineral map of the default polycrystal N1 on the coarse 1 mm lattice.
Scene specimen_mineral_scene(int width = 256, int height = 256);
// The damage of the coarse (1 mm) default-granite disc at 50 /s just past its peak load.
Scene damage_frame_scene(int width = 256, int height = 256);

// Every scene with a golden image, in a fixed order.
std::vector<Scene> golden_scenes();
// The scene of that name, in its default frame when width or height is 0; throws
// std::invalid_argument listing the names otherwise.
Scene scene_by_name(const std::string& name, int width = 0, int height = 0);

}  // namespace rockfrac::render::test
