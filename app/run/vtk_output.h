// VTK files for ParaView (output.vtk_every): one .vtu per written frame, indexed by a .pvd
// collection that gives each file its simulated time.
//
// Each .vtu is an UnstructuredGrid of the n particles as VTK_VERTEX cells, points (x, y, 0)
// in metres, and as point data every State field of engine/state_fields.h (named as there,
// SI units in docs/usage.md) plus mineral, grain and specimen_index (Int32). ASCII, values
// written with the shortest decimals that read back exactly.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "app/run/checkpoint.h"
#include "engine/model.h"
#include "engine/state.h"

namespace rockfrac::app {

void write_vtu(std::ostream& out, const Model& model, const State& state);

// The .pvd collection of the files (paths relative to the .pvd's folder).
std::string pvd_index(const std::vector<VtkEntry>& files);

}  // namespace rockfrac::app
