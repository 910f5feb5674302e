// The curved loading jaws of the Brazilian disc (docs/engine.md §5.9): rigid circular walls of
// radius R_j (ISRM 1978: R_j = 1.5 R), one above and one below the disc, moving like the flat
// platens. Jaw w is the arc of its circle on the disc's side of the jaw centre: the top jaw the
// part above its centre, the bottom jaw the part below. The disc lies inside both circles.
//
// A real particle at distance d < R_j from the centre c of jaw w, with unit normal
// n = (x - c)/d, has its mirror ghost across the wall along the normal (docs/engine.md §5.9):
//   x_g = c + (2 R_j - d) n,
//   v_g = v_w + u - 2 (u . n) n   (free slip; u = v - v_w, v_w = (0, v_wall)),
//   v_g = v_w - u                 (sticking),
//   sigma_g = Q sigma Q, Q = I - 2 n n^T (free slip; sigma_g = sigma sticking).
// For the flat plane (n = (0, +-1)) these are the ghosts of docs/engine.md §5.4.
//
// Contact: a ghost's mass and volume are those of its particle times the contact weight
//   w(d) = 1 for depth delta = R_j - d <= dx/2 (the particle's dx/2 reaches the wall),
//          falling linearly to 0 at delta = dx/2 + g dx (g = jaw_contact_gap), 0 beyond,
// so that only the particles that touch the jaw are held by it, and the contact grows with the
// load. (A ghost of every particle within h of the wall, as on the flat plane, holds the disc
// wherever the gap to the jaw is below h: 14 mm at dx = 0.4 mm, whatever the load.)
#pragma once

#include <cmath>

#include "engine/model.h"

namespace rockfrac::jaws {

// Centre of jaw w's circle with its apex at apex_y [m].
struct JawCircle {
  double cx = 0.0, cy = 0.0, radius = 0.0;
  int wall = 0;  // 0 top, 1 bottom
};
inline JawCircle jaw_circle(const Model& m, int wall, double apex_y) {
  return {m.platens.jaw_centre_x, m.platens.jaw_centre_y(wall, apex_y), m.platens.jaw_radius, wall};
}

// Whether (x, y) is on the jaw's side of its centre (the half of the circle that is the jaw).
inline bool on_jaw_side(const JawCircle& j, double y) { return j.wall == 0 ? y > j.cy : y < j.cy; }

// Distance of (x, y) inside the jaw's wall, R_j - d [m] (negative: beyond the wall), or
// +infinity on the other side of the centre (no contact with that jaw possible there).
inline double depth_inside(const JawCircle& j, double x, double y) {
  if (!on_jaw_side(j, y)) return INFINITY;
  return j.radius - std::hypot(x - j.cx, y - j.cy);
}

// How much faster than its particle (relative to the jaw) a ghost can move: the mirror map's
// tangential stretch (2 R_j - d)/d, bounded for d >= R_j - 2 reach by
// (R_j + 2 reach)/(R_j - 2 reach) (a particle is at most `reach` inside when it is chosen, and
// moves less than the skin before the next rebuild). 1 for flat planes.
inline double ghost_stretch(const Model& m, double reach) {
  if (!m.platens.curved) return 1.0;
  const double r = m.platens.jaw_radius;
  return (r + 2.0 * reach) / (r - 2.0 * reach);
}

// The contact weight w of a particle at `depth` inside the jaw (see the top of this file).
inline double contact_weight(double depth, double spacing, double gap_fraction) {
  const double excess = depth - 0.5 * spacing;  // gap between the particle's edge and the jaw
  if (excess <= 0.0) return 1.0;
  const double gap = gap_fraction * spacing;
  return excess >= gap ? 0.0 : 1.0 - excess / gap;
}

// A mirrored item: position, velocity and the stress / rho^2 components.
struct Mirror {
  double x, y, vx, vy, sxx, syy, sxy;
  double depth;  // R_j - d of the particle [m]
};

// The ghost of a particle at (x, y), velocity (vx, vy), stress / rho^2 (sxx, syy, sxy) in jaw j
// moving with vertical speed wall_vy (the equations at the top of this file).
inline Mirror mirror_in_jaw(const JawCircle& j, bool sticking, double wall_vy, double x, double y,
                            double vx, double vy, double sxx, double syy, double sxy) {
  const double rx = x - j.cx, ry = y - j.cy, d = std::hypot(rx, ry);
  const double nx = rx / d, ny = ry / d;
  const double out = 2.0 * j.radius - d;  // distance of the ghost from the centre [m]
  Mirror g;
  g.depth = j.radius - d;
  g.x = j.cx + out * nx;
  g.y = j.cy + out * ny;
  const double ux = vx, uy = vy - wall_vy;  // velocity relative to the jaw
  if (sticking) {
    g.vx = -ux;
    g.vy = wall_vy - uy;
    g.sxx = sxx, g.syy = syy, g.sxy = sxy;
    return g;
  }
  const double un = ux * nx + uy * ny;
  g.vx = ux - 2.0 * un * nx;
  g.vy = wall_vy + uy - 2.0 * un * ny;
  // Q sigma Q with Q = I - 2 n n^T (a reflection: Q = Q^T, Q^2 = I)
  const double qxx = 1.0 - 2.0 * nx * nx, qxy = -2.0 * nx * ny, qyy = 1.0 - 2.0 * ny * ny;
  const double axx = qxx * sxx + qxy * sxy, axy = qxx * sxy + qxy * syy;  // rows of Q sigma
  const double ayx = qxy * sxx + qyy * sxy, ayy = qxy * sxy + qyy * syy;
  g.sxx = axx * qxx + axy * qxy;
  g.sxy = axx * qxy + axy * qyy;
  g.syy = ayx * qxy + ayy * qyy;
  return g;
}

// A particle found beyond jaw j after the drift is put back `inset` inside the wall along its
// normal, its velocity relative to the jaw losing its normal component (v_y = v_wall on the flat
// plane) (the flat platen's push-back of docs/engine.md §5.4 on the circle). Returns whether it was
// moved.
inline bool push_back_into_jaw(const JawCircle& j, double wall_vy, double inset, double& x,
                               double& y, double& vx, double& vy) {
  if (!(depth_inside(j, x, y) < 0.0)) return false;
  const double rx = x - j.cx, ry = y - j.cy, d = std::hypot(rx, ry);
  const double nx = rx / d, ny = ry / d;
  x = j.cx + (j.radius - inset) * nx;
  y = j.cy + (j.radius - inset) * ny;
  const double un = vx * nx + (vy - wall_vy) * ny;  // as the flat push-back: v_n = v_wall,n
  vx -= un * nx;
  vy -= un * ny;
  return true;
}

}  // namespace rockfrac::jaws
