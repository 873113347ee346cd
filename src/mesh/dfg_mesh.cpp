#include "vtank/mesh/dfg_mesh.hpp"

#include "vtank/core/error.hpp"
#include "vtank/mesh/block_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vtank::mesh {

namespace {

using G = DfgGeometry;

constexpr int max_level = 7;
constexpr double ring_grading = 3.0; // outer / inner radial cell of the O-grid ring
constexpr double box_lo = 0.1;       // the square around the cylinder: [0.1, 0.3]²
constexpr double box_hi = 0.3;

// blockMesh grading (last/first cell) of n cells over `length` whose first cell is `first`.
double grading_for_first_cell(Index n, double length, double first) {
  const double target = first / length;
  if (n < 2 || target >= 1.0 / static_cast<double>(n)) {
    return 1.0;
  }
  double lo = 1.0;
  double hi = 2.0;
  auto first_fraction = [n](double q) { return (q - 1.0) / (std::pow(q, n) - 1.0); };
  while (first_fraction(hi) > target) {
    hi *= 2.0;
  }
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (first_fraction(mid) > target ? lo : hi) = mid;
  }
  return std::pow(0.5 * (lo + hi), static_cast<double>(n - 1));
}

Block box_block(double x0, double x1, double y0, double y1, double depth) {
  Block b;
  b.vertices = {Vec3(x0, y0, 0),     Vec3(x1, y0, 0),     Vec3(x1, y1, 0),     Vec3(x0, y1, 0),
                Vec3(x0, y0, depth), Vec3(x1, y0, depth), Vec3(x1, y1, depth), Vec3(x0, y1, depth)};
  b.patches[4] = "frontAndBack";
  b.patches[5] = "frontAndBack";
  return b;
}

// Point of the square's boundary for quarter q (0: x = 0.3, 1: y = 0.3, 2: x = 0.1,
// 3: y = 0.1) at t ∈ [0, 1] counter-clockwise, uniformly along the side.
Vec3 square_point(int q, double t) {
  const double w = box_hi - box_lo;
  switch (q) {
  case 0:
    return {box_hi, box_lo + w * t, 0.0};
  case 1:
    return {box_hi - w * t, box_hi, 0.0};
  case 2:
    return {box_lo, box_hi - w * t, 0.0};
  default:
    return {box_lo + w * t, box_lo, 0.0};
  }
}

// Cell counts of a level and refinement: b (inlet column, wall rows), a (around a quarter of
// the cylinder and along each side of the square), r (ring, radial), w (downstream).
struct Counts {
  Index b, a, r, w, n; // b: inlet column and each wall row (n/2)
};

// Ring grading (outer/inner radial cell) for `cells` radial cells whose outer cell is the
// outer cell of the level's ring (n cells, grading ring_grading): a radial factor > 1 refines
// towards the cylinder and leaves the cells the ring shares with its neighbours unchanged.
double ring_grading_for(Index cells, Index n) {
  const auto level_ring = graded_positions(n, ring_grading);
  const double outer = 1.0 - level_ring[level_ring.size() - 2];
  auto last_fraction = [cells](double q) {
    return std::pow(q, static_cast<double>(cells - 1)) * (q - 1.0) /
           (std::pow(q, static_cast<double>(cells)) - 1.0);
  };
  if (cells == n || outer <= 1.0 / static_cast<double>(cells)) {
    return cells == n ? ring_grading : 1.0;
  }
  double lo = 1.0 + 1e-12, hi = 2.0;
  while (last_fraction(hi) < outer) {
    hi *= 2.0;
  }
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (last_fraction(mid) < outer ? lo : hi) = mid;
  }
  return std::pow(0.5 * (lo + hi), static_cast<double>(cells - 1));
}

Counts counts(int level, const DfgRefinement &refinement) {
  if (level < 0 || level > max_level) {
    throw InputError("dfg_cylinder_2d: level must be in [0, " + std::to_string(max_level) +
                     "] (got " + std::to_string(level) + ")");
  }
  const Index n = Index{8} << level;
  const auto count = [](double factor, Index base, const char *name) {
    if (!(factor > 0.0 && factor <= 16.0)) {
      throw InputError(std::string("dfg_cylinder_2d: refinement ") + name +
                       " must be in (0, 16] (got " + std::to_string(factor) + ")");
    }
    const auto c = static_cast<Index>(std::lround(factor * static_cast<double>(base)));
    if (c < 2) {
      throw InputError(std::string("dfg_cylinder_2d: refinement ") + name + " gives " +
                       std::to_string(c) + " cells (at least 2)");
    }
    return c;
  };
  return {n / 2, count(refinement.around, n, "around"), count(refinement.radial, n, "radial"),
          count(refinement.wake, 4 * n, "wake"), n};
}

} // namespace

Index dfg_cylinder_2d_cells(int level) {
  const Index n = Index{8} << level;
  return 14 * n * n;
}

Index dfg_cylinder_2d_cells(int level, const DfgRefinement &refinement) {
  const auto [b, a, r, w, n] = counts(level, refinement);
  return 4 * a * r + (b + w) * (2 * b + a) + 2 * a * b;
}

PolyMesh dfg_cylinder_2d(int level, double depth) {
  return dfg_cylinder_2d(level, DfgRefinement{}, depth);
}

PolyMesh dfg_cylinder_2d(int level, const DfgRefinement &refinement, double depth) {
  const auto [nb, na, nr, nw, n] = counts(level, refinement);
  const double grading = ring_grading_for(nr, n);
  if (!(depth > 0.0)) {
    throw InputError("dfg_cylinder_2d: depth must be positive (got " + std::to_string(depth) + ")");
  }
  const double r = 0.5 * G::diameter;
  BlockMeshSpec spec;
  spec.patch_types = {{"inlet", "patch"},
                      {"outlet", "patch"},
                      {"walls", "wall"},
                      {"cylinder", "wall"},
                      {"frontAndBack", "empty"}};
  // O-grid ring: s radial (out), t counter-clockwise, u along z (right-handed). The cylinder
  // node angle is computed from q + t so that seams between quarters coincide exactly.
  for (int q = 0; q < 4; ++q) {
    Block b;
    b.map = [q, r, depth](double s, double t, double u) {
      const double theta = std::numbers::pi * (0.5 * (q + t) - 0.25);
      const Vec3 inner(G::centre_x + r * std::cos(theta), G::centre_y + r * std::sin(theta), 0);
      const Vec3 x = (1.0 - s) * inner + s * square_point(q, t);
      return Vec3(x.x(), x.y(), depth * u);
    };
    b.cells = {nr, na, 1};
    b.grading = {grading, 1.0, 1.0};
    b.patches = {"cylinder", "", "", "", "frontAndBack", "frontAndBack"};
    spec.blocks.push_back(b);
  }
  // Size of the ring's outer radial cell, averaged between mid-side and corner: the first cell
  // of the downstream blocks.
  const auto ring = graded_positions(nr, grading);
  const double outer_fraction = 1.0 - ring[ring.size() - 2];
  const double half_side = 0.5 * (box_hi - box_lo);
  const double h_match =
      0.5 * ((half_side - r) + (std::sqrt(2.0) * half_side - r)) * outer_fraction;
  const double xs[4] = {0.0, box_lo, box_hi, G::length};
  const double ys[4] = {0.0, box_lo, box_hi, G::height};
  const Index nx[3] = {nb, na, nw};
  const Index ny[3] = {nb, na, nb};
  // Gradings along x (per column) and y (per row): the cells next to the square match h_match,
  // growing towards the inlet, the walls and the outlet.
  const double gx[3] = {1.0 / grading_for_first_cell(nx[0], box_lo, h_match), 1.0,
                        grading_for_first_cell(nx[2], G::length - box_hi, h_match)};
  const double gy[3] = {1.0 / grading_for_first_cell(ny[0], box_lo, h_match), 1.0,
                        grading_for_first_cell(ny[2], G::height - box_hi, h_match)};
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      if (i == 1 && j == 1) {
        continue; // the ring
      }
      Block b = box_block(xs[i], xs[i + 1], ys[j], ys[j + 1], depth);
      b.cells = {nx[i], ny[j], 1};
      b.grading = {gx[i], gy[j], 1.0};
      b.patches[0] = i == 0 ? "inlet" : "";
      b.patches[1] = i == 2 ? "outlet" : "";
      b.patches[2] = j == 0 ? "walls" : "";
      b.patches[3] = j == 2 ? "walls" : "";
      spec.blocks.push_back(b);
    }
  }
  return generate_block_mesh(spec);
}

} // namespace vtank::mesh
