// One leap-frog step of the SPH solid solver (docs/engine.md §3.10 and §6).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "engine/model.h"
#include "engine/scratch.h"
#include "engine/state.h"

namespace rockfrac {

// A step could not be completed: a non-finite value or a violated time-step condition.
// Names the stage, the particle (engine index, -1 if none), the step and the time.
class StepError : public std::runtime_error {
 public:
  StepError(std::string stage, int particle, std::int64_t step, double time,
            const std::string& what);
  const std::string stage;
  const int particle;
  const std::int64_t step;
  const double time;
};

// Advance `state` from t_n to t_{n+1} = t_n + model.dt. Throws StepError (the state is then
// partly updated and must not be stepped further).
void step(const Model& model, State& state, Scratch& scratch);

}  // namespace rockfrac
