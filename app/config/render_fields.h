// The per-particle fields frames can be coloured by, written once.
//
// X(id, label, unit, key_unit, kind, automatic, min, max, value, description):
//   id           the enumerator RenderField::id and the field's name in scenarios
//                (output.fields, [colour.<id>]) and in frame file names
//   label        the colour bar's and the frame's caption
//   unit         the SI unit of the values and of the colour bar ("" dimensionless)
//   key_unit     the unit colour.<id>.min/max are written in
//   kind         category (a palette, no colour range), sequential (viridis) or diverging
//                (coolwarm, automatic ranges symmetric about 0)
//   automatic, min, max   the default colour range (ColourRange; SI)
//   value        the value of particle i of State s (expanded in app/frame_views.cpp)
//   description  what the field is, for docs/scenarios.md
// The enum, the names, the schema's output.fields choices and [colour.*] keys, the frames'
// colour maps, labels and units and the table of docs/scenarios.md are generated from it.
// It is not State's list (engine/state_fields.h): pressure and speed are derived, mineral is
// the Model's, and the leap-frog rates are not drawn.
#pragma once

#define ROCKFRAC_RENDER_FIELDS(X)                                                               \
  X(damage, "damage D", "", "", sequential, false, 0.0, 1.0, s.damage[i],                       \
    "scalar damage D in [0, 1] (docs/materials.md §1.4)")                                       \
  X(mineral, "Mineral", "", "", category, true, 0.0, 1.0, 0.0,                                  \
    "mineral of each particle (feldspar, quartz, biotite), one colour each")                    \
  /* stresses: +-200 MPa ~ sigma_c of feldspar */                                               \
  X(sxx, "sigma_xx", "Pa", "MPa", diverging, true, -200.0e6, 200.0e6, s.sxx[i],                 \
    "Cauchy stress sigma_xx, tension positive")                                                 \
  X(syy, "sigma_yy", "Pa", "MPa", diverging, true, -200.0e6, 200.0e6, s.syy[i],                 \
    "Cauchy stress sigma_yy, tension positive")                                                 \
  X(sxy, "sigma_xy", "Pa", "MPa", diverging, true, -200.0e6, 200.0e6, s.sxy[i],                 \
    "Cauchy shear stress sigma_xy")                                                             \
  X(pressure, "mean pressure p_c", "Pa", "MPa", diverging, true, -50.0e6, 200.0e6,              \
    -(s.sxx[i] + s.syy[i]) / 3.0,                                                               \
    "mean pressure p_c = -(sxx + syy)/3, compression positive (docs/materials.md §1.1)")        \
  /* speed: 5 m/s ~ the fastest platen */                                                       \
  X(velocity, "speed |v|", "m/s", "m/s", sequential, true, 0.0, 5.0,                            \
    (std::hypot(s.vx[i], s.vy[i])), "particle speed |v|")                                       \
  /* plastic strain: 0.01 ~ eps_f_min */                                                        \
  X(plastic_strain, "plastic strain", "", "", sequential, true, 0.0, 0.01, s.plastic_strain[i], \
    "accumulated equivalent plastic strain (docs/materials.md §1.4)")
