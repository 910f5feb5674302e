#include "engine/analysis.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <numeric>

#include "engine/neighbours.h"

namespace rockfrac {

namespace {

// Union-find with path halving; the root of a set is its lowest index (deterministic).
class DisjointSets {
 public:
  explicit DisjointSets(int n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int a) {
    while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
    return a;
  }
  void join(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<int> parent_;
};

// Bond length of fragments (orthogonal lattice neighbours at dx; diagonals at 1.41 dx are
// out) and reach of cracks (the 8 neighbours; the next shell at 2 dx is out).
double bond_length(double spacing) { return 1.2 * spacing; }
double crack_reach(const Model& m) { return 1.5 * m.spacing; }

}  // namespace

int Components::largest() const {
  return size.empty() ? 0 : *std::max_element(size.begin(), size.end());
}

Components connected_components(const std::vector<double>& x, const std::vector<double>& y,
                                const std::vector<char>& selected, double radius) {
  const int n = static_cast<int>(x.size());
  std::vector<int> members;  // the selected particles, ascending
  for (int i = 0; i < n; ++i)
    if (selected[i]) members.push_back(i);
  Components result;
  result.label.assign(n, -1);
  if (members.empty()) return result;

  std::vector<double> mx(members.size()), my(members.size());
  for (std::size_t k = 0; k < members.size(); ++k) {
    mx[k] = x[members[k]];
    my[k] = y[members[k]];
  }
  const int count = static_cast<int>(members.size());
  DisjointSets sets(count);
  for (const auto& [a, b] : close_pairs(mx, my, radius)) sets.join(a, b);
  std::vector<int> component_of_root(count, -1);
  for (int a = 0; a < count; ++a) {
    const int root = sets.find(a);
    if (component_of_root[root] < 0) {
      component_of_root[root] = result.count();
      result.size.push_back(0);
    }
    result.label[members[a]] = component_of_root[root];
    ++result.size[component_of_root[root]];
  }
  return result;
}

Components fragment_components(const State& s, double spacing, double full_damage) {
  std::vector<char> intact(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) intact[i] = s.damage[i] < full_damage;
  return connected_components(s.x, s.y, intact, bond_length(spacing));
}

FragmentSummary find_fragments(const Model& m, const State& s, double full_damage,
                               int min_size) {
  const Components c = fragment_components(s, m.spacing, full_damage);
  FragmentSummary f;
  for (int size : c.size)
    if (size >= min_size) f.sizes.push_back(size);
  std::sort(f.sizes.begin(), f.sizes.end(), std::greater<>());
  f.fragments = static_cast<int>(f.sizes.size());
  f.largest = f.sizes.empty() ? 0 : f.sizes.front();
  f.particles_in_fragments = std::accumulate(f.sizes.begin(), f.sizes.end(), 0);
  return f;
}

namespace {

// Angle of the principal axis of the points `members` to the y axis, in [0, 90] degrees.
double principal_axis_angle_to_y(const std::vector<double>& x, const std::vector<double>& y,
                                 const std::vector<int>& members) {
  double mx = 0.0, my = 0.0;
  for (int i : members) mx += x[i], my += y[i];
  mx /= static_cast<double>(members.size());
  my /= static_cast<double>(members.size());
  double cxx = 0.0, cyy = 0.0, cxy = 0.0;  // covariance times the count [m^2]
  for (int i : members) {
    const double dx = x[i] - mx, dy = y[i] - my;
    cxx += dx * dx, cyy += dy * dy, cxy += dx * dy;
  }
  const double phi = 0.5 * std::atan2(2.0 * cxy, cxx - cyy) * 180.0 / std::numbers::pi;
  return 90.0 - std::abs(phi);
}

}  // namespace

CrackOrientation crack_orientation(const std::vector<double>& x, const std::vector<double>& y,
                                   const std::vector<double>& damage, double spacing,
                                   double threshold, int min_size) {
  std::vector<char> cracked(damage.size());
  for (std::size_t i = 0; i < damage.size(); ++i) cracked[i] = damage[i] >= threshold;
  const Components c = connected_components(x, y, cracked, 1.5 * spacing);
  std::vector<std::vector<int>> members(c.count());
  for (std::size_t i = 0; i < c.label.size(); ++i)
    if (c.label[i] >= 0) members[c.label[i]].push_back(static_cast<int>(i));
  CrackOrientation o;
  double weighted = 0.0;
  for (const std::vector<int>& cluster : members) {
    if (static_cast<int>(cluster.size()) < min_size) continue;
    const double angle = principal_axis_angle_to_y(x, y, cluster);
    o.sizes.push_back(static_cast<int>(cluster.size()));
    o.angles_to_load_degrees.push_back(angle);
    o.particles += static_cast<int>(cluster.size());
    weighted += angle * static_cast<double>(cluster.size());
  }
  o.mean_angle_to_load_degrees = o.particles > 0 ? weighted / o.particles : std::nan("");
  return o;
}

CrackOrientation crack_orientation(const Model& m, const State& s, double threshold,
                                   int min_size) {
  return crack_orientation(m.x0, m.y0, s.damage, m.spacing, threshold, min_size);
}

CrackPlanes crack_planes(const Model& m, const State& s, double threshold) {
  std::vector<char> cracked(s.size());
  CrackPlanes planes;
  double angle_sum = 0.0;
  int within_20 = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double nx = s.crack_normal_x[i], ny = s.crack_normal_y[i];
    cracked[i] = s.tensile_damage[i] >= threshold && (nx != 0.0 || ny != 0.0);
    if (!cracked[i]) continue;
    const double length = std::hypot(nx, ny);
    const double angle = std::acos(std::min(1.0, std::abs(nx) / length)) * 180.0 / std::numbers::pi;
    angle_sum += angle;
    within_20 += angle <= 20.0;
    ++planes.histogram[std::min(crack_plane_bins - 1, static_cast<int>(angle / 5.0))];
    ++planes.particles;
  }
  if (planes.particles == 0) {
    planes.mean_angle_to_load_degrees = std::nan("");
    return planes;
  }
  planes.mean_angle_to_load_degrees = angle_sum / planes.particles;
  planes.fraction_within_20_degrees = static_cast<double>(within_20) / planes.particles;
  const Components c = connected_components(m.x0, m.y0, cracked, 1.5 * m.spacing);
  const auto largest = std::max_element(c.size.begin(), c.size.end()) - c.size.begin();
  double low = HUGE_VAL, high = -HUGE_VAL;
  for (std::size_t i = 0; i < c.label.size(); ++i)
    if (c.label[i] == largest) low = std::min(low, m.y0[i]), high = std::max(high, m.y0[i]);
  // The particle centres span the height less dx: the extents of both get dx back.
  planes.largest_span_over_height =
      (high - low + m.spacing) / (m.sample_extent.height() + m.spacing);
  return planes;
}

int largest_crack(const Model& m, const State& s, double threshold) {
  std::vector<char> cracked(s.size());
  bool any = false;
  for (std::size_t i = 0; i < s.size(); ++i) any |= (cracked[i] = s.damage[i] >= threshold);
  if (!any) return 0;
  return connected_components(s.x, s.y, cracked, crack_reach(m)).largest();
}

std::vector<std::pair<int, int>> close_pairs(const std::vector<double>& x,
                                             const std::vector<double>& y, double radius) {
  const int n = static_cast<int>(x.size());
  std::vector<std::pair<int, int>> pairs;
  if (n == 0) return pairs;
  const auto [x_lo, x_hi] = std::minmax_element(x.begin(), x.end());
  const auto [y_lo, y_hi] = std::minmax_element(y.begin(), y.end());
  CellGrid grid(*x_lo, *x_hi + radius, *y_lo, *y_hi + radius, radius, n);
  grid.bin(x.data(), y.data(), n);
  const double r2 = radius * radius;
  for (int a = 0; a < n; ++a) {
    const int cx = grid.cell_x(x[a]), cy = grid.cell_y(y[a]);
    for (int gy = std::max(cy - 1, 0); gy <= std::min(cy + 1, grid.ny - 1); ++gy)
      for (int gx = std::max(cx - 1, 0); gx <= std::min(cx + 1, grid.nx - 1); ++gx) {
        const int c = gy * grid.nx + gx;
        for (int k = grid.cell_start[c]; k < grid.cell_start[c + 1]; ++k) {
          const int b = grid.cell_items[k];
          const double dx = x[a] - x[b], dy = y[a] - y[b];
          if (b > a && dx * dx + dy * dy < r2) pairs.emplace_back(a, b);
        }
      }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

GapSummary find_gaps(const std::vector<double>& x0, const std::vector<double>& y0,
                     const std::vector<double>& x, const std::vector<double>& y, double spacing,
                     double opening) {
  std::vector<double> mx, my;  // reference midpoints of the opened pairs [m]
  for (const auto& [i, j] : close_pairs(x0, y0, 1.5 * spacing)) {
    const double now = std::hypot(x[i] - x[j], y[i] - y[j]);
    const double then = std::hypot(x0[i] - x0[j], y0[i] - y0[j]);
    if (now - then > opening * spacing) {
      mx.push_back(0.5 * (x0[i] + x0[j]));
      my.push_back(0.5 * (y0[i] + y0[j]));
    }
  }
  GapSummary g;
  g.opened_pairs = static_cast<int>(mx.size());
  if (mx.empty()) return g;
  const Components c =
      connected_components(mx, my, std::vector<char>(mx.size(), 1), bond_length(spacing));
  g.largest = c.largest();
  g.sets = c.count();
  return g;
}

GapSummary find_gaps(const Model& m, const State& s, double opening) {
  return find_gaps(m.x0, m.y0, s.x, s.y, m.spacing, opening);
}

DamageOnset damage_onset(const std::vector<double>& x0, const std::vector<double>& y0,
                         const std::vector<double>& damage, int count) {
  DamageOnset o;
  for (std::size_t i = 0; i < damage.size(); ++i)
    if (damage[i] > 0.0) {
      ++o.particles;
      o.x += x0[i];
      o.y += y0[i];
    }
  o.found = o.particles >= count && o.particles > 0;
  if (o.particles > 0) {
    o.x /= o.particles;
    o.y /= o.particles;
  }
  return o;
}

DamageOnset damage_onset(const Model& m, const State& s, int count) {
  return damage_onset(m.x0, m.y0, s.damage, count);
}

double distance_from_centre_over_width(const Model& m, double x, double y) {
  const Extent& e = m.sample_extent;
  const double cx = 0.5 * (e.x_min + e.x_max), cy = 0.5 * (e.y_min + e.y_max);
  return std::hypot(x - cx, y - cy) / m.loaded_width;
}

double loading_modulus(const std::vector<double>& strain, const std::vector<double>& stress,
                       double low, double high) {
  const std::size_t n = std::min(strain.size(), stress.size());
  if (n == 0) return NAN;
  const std::size_t top = static_cast<std::size_t>(
      std::max_element(stress.begin(), stress.begin() + static_cast<std::ptrdiff_t>(n)) -
      stress.begin());
  const double peak = stress[top];  // [Pa]
  if (!(peak > 0.0)) return NAN;
  // Least squares of sigma = a + E eps over the window: E = cov(eps, sigma) / var(eps).
  double count = 0.0, se = 0.0, ss = 0.0;
  for (std::size_t i = 0; i <= top; ++i)
    if (stress[i] >= low * peak && stress[i] <= high * peak) {
      count += 1.0;
      se += strain[i];
      ss += stress[i];
    }
  if (count < 3.0) return NAN;
  const double mean_e = se / count, mean_s = ss / count;
  double cov = 0.0, var = 0.0;
  for (std::size_t i = 0; i <= top; ++i)
    if (stress[i] >= low * peak && stress[i] <= high * peak) {
      cov += (strain[i] - mean_e) * (stress[i] - mean_s);
      var += (strain[i] - mean_e) * (strain[i] - mean_e);
    }
  return var > 0.0 ? cov / var : NAN;
}

}  // namespace rockfrac
