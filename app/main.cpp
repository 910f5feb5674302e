// rockfrac: interim entry point of the foundation milestone. Runs the elastic Brazilian disc
// (homogeneous feldspar, D = 50 mm, 10 /s) and prints its platen force curve.
#include <cstdio>
#include <exception>

#include "engine/model.h"
#include "engine/probes.h"
#include "engine/step.h"

int main() {
  using namespace rockfrac;
  try {
    SimulationConfig c;
    c.polycrystal.enabled = false;
    c.sample.shape = SampleShape::disc;
    c.loading.test = LoadingTest::brazilian;
    c.loading.strain_rate = 10.0;
    const Model m = build_model(c, build_specimen(c));
    State s = initial_state(m);
    Scratch w = make_scratch(m);
    std::printf("# elastic Brazilian disc: %d particles, dt = %.4g s, v0 = %.4g m/s per platen\n",
                m.particle_count, m.dt, m.platens.speed);
    std::printf("# time_s platen_displacement_m force_top_N_per_m force_bottom_N_per_m "
                "stress_2P_over_piD_Pa\n");
    for (int k = 0; k <= 5000; ++k) {
      step(m, s, w);
      if (k % 250 == 0) {
        const PlatenReading r = read_platens(m, w);
        std::printf("%.6e %.6e %.6e %.6e %.6e\n", r.time, r.displacement, r.force_top,
                    r.force_bottom, r.stress);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rockfrac: %s\n", e.what());
    return 1;
  }
  return 0;
}
