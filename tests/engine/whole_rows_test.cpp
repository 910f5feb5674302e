// The pair sums keep a neighbour row whole, without selecting it, where its reach at the
// rebuild plus twice the travel since is below 2h (CandidateRows::reach, keep_all_below; issue
// 12). These tests move every particle by a random displacement of a set length, as far as the
// rebuild test allows, and check that every row the pair sums stored is the row that
// select_neighbours chooses from the same candidates and positions.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "engine/stages.h"
#include "tests/engine/engine_fixtures.h"

namespace rockfrac {
namespace {

struct RowCheck {
  int kept_whole = 0;      // rows kept whole by the pair sums
  int lost_candidate = 0;  // rows whose selection dropped a candidate (pairs beyond 2h)
  int wrong = 0;           // rows that differ from select_neighbours'
};

// One step to build the candidates, then every particle moved by `fraction` of skin/2 in a random
// direction, and the stages up to the pair sums.
RowCheck check_rows(const SimulationConfig& c, double fraction, std::uint64_t seed) {
  testing::Simulation sim(c);
  sim.run(1);
  State s = sim.state;
  Scratch w = sim.scratch;
  const Model& m = sim.model;
  const double length = fraction * 0.5 * w.candidates.skin;
  std::mt19937_64 rng(seed);
  for (int i = 0; i < m.particle_count; ++i) {
    const double angle = 2.0 * M_PI * static_cast<double>(rng() >> 11) * 0x1.0p-53;
    s.x[i] = w.candidates.x[i] + length * std::cos(angle);
    s.y[i] = w.candidates.y[i] + length * std::sin(angle);
  }
  stages::predict_to_full_step(m, s, w);
  stages::make_wall_ghosts(m, s, w);
  EXPECT_FALSE(w.candidates.rebuild_due) << "the displacement must not trigger a rebuild";
  stages::find_pair_neighbours(m, w);
  const double keep_all_below = w.candidates.keep_all_below;  // spent by the pair sums
  stages::sum_pair_interactions(m, s, w);

  NeighbourList selected;
  selected.reserve(m.particle_count, w.candidates.rows.stride);
  select_neighbours(w.candidates.rows, w.pair.x.data(), w.pair.y.data(), m.kernel, selected,
                    Range{0, m.particle_count});
  RowCheck r;
  const NeighbourList& stored = w.neighbours;
  for (int i = 0; i < m.particle_count; ++i) {
    r.kept_whole += w.candidates.reach[i] < keep_all_below;
    r.lost_candidate += selected.count[i] < w.candidates.rows.count[i];
    bool same = stored.count[i] == selected.count[i];
    for (int k = 0; same && k < selected.count[i]; ++k)
      same = stored.index[i * stored.stride + k] == selected.index[i * selected.stride + k];
    r.wrong += !same;
  }
  return r;
}

SimulationConfig coarse(SampleShape shape, LoadingTest test, const testing::PairOptions& o) {
  SimulationConfig c = testing::homogeneous_config(shape, test);
  o.apply(c);
  c.lattice.spacing = 1e-3;
  return c;
}

// The default discretisation (h = 1.21 dx: the candidates within 2h + skin are the 20 of the
// shells up to 2.24 dx, 0.18 dx inside 2h): rows are kept whole up to about 0.76 of the travel
// that triggers a rebuild, and beyond it pairs leave 2h, so that keeping a row whole by a
// looser bound (2h - travel, say) would store wrong rows. Flat platens mirror their ghosts in
// planes. bonet_lok's pre-pass selects its rows the same way.
TEST(WholeRows, AreTheRowsTheSelectionChoosesAtTheDefaultDiscretisation) {
  testing::PairOptions bonet_lok = testing::kDefaultDiscretisation;
  bonet_lok.correction = KernelCorrection::bonet_lok;
  for (const SampleShape shape : {SampleShape::block, SampleShape::disc})
    for (const testing::PairOptions& o : {testing::kDefaultDiscretisation, bonet_lok}) {
      const LoadingTest test =
          shape == SampleShape::block ? LoadingTest::ucs : LoadingTest::brazilian;
      const SimulationConfig c = coarse(shape, test, o);
      const std::string label = std::string(shape == SampleShape::block ? "block" : "disc") +
                                (o.correction == KernelCorrection::bonet_lok ? ", bonet_lok" : "");
      int kept_whole_near_the_bound = 0, lost_beyond_it = 0;
      for (const double fraction : {0.2, 0.5, 0.7, 0.74, 0.8, 0.9, 0.99}) {
        const RowCheck r = check_rows(c, fraction, 17);
        EXPECT_EQ(r.wrong, 0) << label << ", " << fraction << " of skin/2";
        if (fraction <= 0.5) {
          EXPECT_GT(r.kept_whole, 0) << label << ", " << fraction;
        }
        if (fraction >= 0.7 && fraction <= 0.74) kept_whole_near_the_bound += r.kept_whole;
        if (fraction >= 0.9) lost_beyond_it += r.lost_candidate;
      }
      // not vacuous: rows kept whole close to the bound, and pairs that did leave 2h beyond it
      EXPECT_GT(kept_whole_near_the_bound, 0) << label;
      EXPECT_GT(lost_beyond_it, 0) << label;
    }
}

// Curved jaws mirror their ghosts in arcs, which stretch them: the travel bound is larger by
// (1 + k)/2 (jaws.h ghost_stretch), and so keeps fewer rows whole.
TEST(WholeRows, AreTheRowsTheSelectionChoosesInCurvedJaws) {
  SimulationConfig c =
      coarse(SampleShape::disc, LoadingTest::brazilian, testing::kDefaultDiscretisation);
  c.loading.brazilian_contact = BrazilianContact::curved_jaws;
  for (const double fraction : {0.2, 0.5, 0.8}) {
    const RowCheck r = check_rows(c, fraction, 23);
    EXPECT_EQ(r.wrong, 0) << fraction << " of skin/2";
    if (fraction <= 0.5) {
      EXPECT_GT(r.kept_whole, 0) << fraction;
    }
  }
}

// The paper's h = dx: the shell at 2 dx is among the candidates and exactly at 2h, so no row
// is kept whole and the selection decides every row, as before.
TEST(WholeRows, TheSelectionDecidesEveryRowAtThePapersDiscretisation) {
  const SimulationConfig c =
      coarse(SampleShape::disc, LoadingTest::brazilian, testing::PairOptions{});
  for (const double fraction : {0.0, 0.5, 0.99}) {
    const RowCheck r = check_rows(c, fraction, 5);
    EXPECT_EQ(r.wrong, 0) << fraction;
    EXPECT_EQ(r.kept_whole, 0) << fraction;
  }
}

}  // namespace
}  // namespace rockfrac
