// Shared helpers of the specimen tests: the default configuration and its samples.
#pragma once

#include "engine/config.h"
#include "engine/specimen/specimen.h"

namespace rockfrac::testing {

inline SampleConfig sample_of(SampleShape shape) {
  SampleConfig sample;
  sample.shape = shape;
  return sample;
}

// N1 of the default configuration and the disc and block cut from it (docs/specimen.md §7).
struct DefaultSamples {
  SimulationConfig config;
  Specimen n1 = build_n1_specimen(config);
  Specimen disc = cut_specimen(n1, config.lattice, sample_of(SampleShape::disc));
  Specimen block = cut_specimen(n1, config.lattice, sample_of(SampleShape::block));
};

}  // namespace rockfrac::testing
