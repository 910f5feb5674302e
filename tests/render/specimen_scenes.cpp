// Golden scenes drawn from the engine's own data: the mineral map of a small polycrystal and a
// damage frame of a short deterministic solver run. They pin the whole chain (specimen
// generator, solver, render/figures.h) to an image; an intended change in any of them is an
// explicit `cmake --build build --target update_goldens`, never silent.
#include "engine/model.h"
#include "engine/probes.h"
#include "engine/step.h"
#include "render/figures.h"
#include "tests/render/render_scenes.h"

namespace rockfrac::render::test {

namespace {

// The default granite polycrystal (seed 20140808, 3-5 mm grains) on the coarse lattice
// dx = 1 mm: N1 is 50 x 100 particles.
SimulationConfig coarse_granite(SampleShape shape) {
  SimulationConfig c;
  c.lattice.spacing = 1e-3;
  c.sample.shape = shape;
  c.solver.material = "utss_damage";
  return c;
}

std::vector<std::string> mineral_names(const SimulationConfig& c) {
  std::vector<std::string> names;
  for (const auto& m : c.minerals) names.push_back(m.name);
  return names;
}

}  // namespace

Scene specimen_mineral_scene(int width, int height) {
  const SimulationConfig c = coarse_granite(SampleShape::n1);
  const Specimen n1 = build_specimen(c);
  Scene scene{"specimen_minerals", width, height, {}, std::nullopt};
  scene.view = mineral_map_view(Particles{n1.x, n1.y, n1.spacing}, n1.mineral, mineral_names(c),
                                FigureFrame{width, height, false}, "N1, dx = 1 mm");
  return scene;
}

Scene damage_frame_scene(int width, int height) {
  SimulationConfig c = coarse_granite(SampleShape::disc);  // 1976 particles
  c.loading.strain_rate = 50.0;
  const Model m = build_model(c, build_specimen(c));
  State s = initial_state(m);
  Scratch w = make_scratch(m);
  while (read_platens(m, w).nominal_strain < 1.2e-3) step(m, s, w);  // just past the peak
  Scene scene{"damage_frame", width, height, {}, std::nullopt};
  scene.view = damage_view(Particles{s.x, s.y, m.spacing}, s.damage,
                           FigureFrame{width, height, false}, "disc, 50 /s");
  return scene;
}

}  // namespace rockfrac::render::test
