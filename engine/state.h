// State: everything that evolves during a run, and exactly what a checkpoint holds.
//
// Scratch (scratch.h) holds only what can be recomputed from State; the determinism hash,
// checkpoints and resume cover State and nothing else.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "engine/state_fields.h"

namespace rockfrac {

struct Model;

struct State {
  double time = 0.0;             // t_n [s]
  std::int64_t step = 0;         // n, steps taken
  double platen_y[2] = {0, 0};   // platen planes at t_n: [0] top, [1] bottom [m]

#define ROCKFRAC_DECLARE_FIELD(name, unit, doc) std::vector<double> name;  // [unit] doc
  ROCKFRAC_STATE_FIELDS(ROCKFRAC_DECLARE_FIELD)
#undef ROCKFRAC_DECLARE_FIELD

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
};

// Description of one per-particle field, generated from ROCKFRAC_STATE_FIELDS.
struct StateFieldInfo {
  const char* name;
  const char* unit;
  const char* description;
  std::vector<double> State::*member;
  // The tensile channel's fields (ROCKFRAC_TENSILE_CHANNEL_FIELDS): 0 under every other
  // material, and then left out of state_hash.
  bool hashed_only_when_nonzero = false;
};
const std::vector<StateFieldInfo>& state_fields();

// The initial state of a model: particles at rest at their lattice positions, reference
// density, zero stress, energy and damage, platens at their start planes.
State initial_state(const Model& model);

// FNV-1a 64-bit hash of every byte of the state (scalars and all fields, in table order),
// except a field marked hashed_only_when_nonzero whose values are all 0: a state of a model
// without the tensile channel hashes as it did before the channel's fields existed.
std::uint64_t state_hash(const State& state);
std::string hash_hex(std::uint64_t hash);

// Binary checkpoint of a State (little-endian doubles, field names checked on read).
void write_state(std::ostream& out, const State& state);
// Throws std::runtime_error naming what is wrong if the stream is not a valid checkpoint:
// a bad magic or field table, a truncated field (the particle count of the header allocates
// only as far as the stream holds data), or a value check_state_values rejects.
State read_state(std::istream& in);

// Throws std::runtime_error naming the field, the particle and the value when a state could
// not have come from a run: time negative or not finite, step < 0, a field not of size(), a
// non-finite value in any field, rho <= 0, damage outside [0, 1], plastic_strain < 0.
void check_state_values(const State& state);

}  // namespace rockfrac
