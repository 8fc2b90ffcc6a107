#include "mesh/ray_winding.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace snookie::mesh {
namespace {

using math::Vec3;

constexpr double kEps = std::numeric_limits<double>::epsilon() / 2;  // unit roundoff, 2^-53
// Bound on the error of l - r with l = (b_u - a_u)(p_v - a_v), r = (b_v - a_v)(p_u - a_u),
// relative to |l| + |r|: Shewchuk's orient2d bound is (3 + 16 eps) eps; twice that.
constexpr double kOrientError = 8 * kEps;

// The signed area p makes with the directed edge i -> j across the ray, and a bound on its
// rounding. It is computed from the lower-numbered vertex whichever way the edge runs, so that
// the two triangles sharing an edge see exactly opposite values and a ray between them crosses
// exactly one.
struct Side {
  double det, err;
  int sign() const { return det > err ? 1 : det < -err ? -1 : 0; }  // 0: not certain
};
Side side(const std::vector<Vec3>& vertices, int i, int j, int u, int v, double pu, double pv) {
  const bool flip = i > j;
  if (flip) std::swap(i, j);
  const Vec3& a = vertices[static_cast<std::size_t>(i)];
  const Vec3& b = vertices[static_cast<std::size_t>(j)];
  const double l = (b[u] - a[u]) * (pv - a[v]);
  const double r = (b[v] - a[v]) * (pu - a[u]);
  const double det = l - r;
  return {flip ? -det : det, kOrientError * (std::abs(l) + std::abs(r))};
}

}  // namespace

// The part's triangles binned by the cells of a grid across the ray that their projected boxes
// overlap (positions in tris_, compressed by cell).
struct RayWinding::Grid {
  int u = 0, v = 0;  // the coordinates across the ray
  double lo_u = 0, lo_v = 0, hi_u = 0, hi_v = 0;
  double inv_u = 0, inv_v = 0;  // cells per unit length
  int side = 1;                 // cells along each of u and v
  std::vector<int> start, entries;

  // Monotone in x, so a box [lo, hi] that holds x has cell(lo) <= cell(x) <= cell(hi).
  static int cell(double x, double lo, double inv, int side) {
    return static_cast<int>(std::min((x - lo) * inv, side - 1.0));
  }
  int cell_u(double x) const { return cell(x, lo_u, inv_u, side); }
  int cell_v(double x) const { return cell(x, lo_v, inv_v, side); }
};

RayWinding::RayWinding(const TriangleMesh& mesh, std::vector<int> tris)
    : mesh_(mesh), tris_(std::move(tris)) {}
RayWinding::~RayWinding() = default;

const RayWinding::Grid& RayWinding::grid(int axis) const {
  std::unique_ptr<Grid>& g = grids_[static_cast<std::size_t>(axis)];
  if (g) return *g;
  g = std::make_unique<Grid>();
  g->u = (axis + 1) % 3, g->v = (axis + 2) % 3;
  const auto& V = mesh_.vertices;
  const auto corner = [&](int k, int c) -> const Vec3& {
    return V[static_cast<std::size_t>(mesh_.triangles[static_cast<std::size_t>(
        tris_[static_cast<std::size_t>(k)])][static_cast<std::size_t>(c)])];
  };
  const int n = static_cast<int>(tris_.size());
  g->lo_u = g->lo_v = std::numeric_limits<double>::infinity();
  g->hi_u = g->hi_v = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    for (int c = 0; c < 3; ++c) {
      const Vec3& p = corner(k, c);
      g->lo_u = std::min(g->lo_u, p[g->u]), g->hi_u = std::max(g->hi_u, p[g->u]);
      g->lo_v = std::min(g->lo_v, p[g->v]), g->hi_v = std::max(g->hi_v, p[g->v]);
    }
  }
  // About a cell per triangle, coarser while the triangles' boxes would fill more than 16
  // entries per triangle (long triangles over many cells).
  auto cells_of = [&](int k, int& u0, int& u1, int& v0, int& v1) {
    const Vec3 &a = corner(k, 0), &b = corner(k, 1), &c = corner(k, 2);
    u0 = g->cell_u(std::min({a[g->u], b[g->u], c[g->u]})),
    u1 = g->cell_u(std::max({a[g->u], b[g->u], c[g->u]}));
    v0 = g->cell_v(std::min({a[g->v], b[g->v], c[g->v]})),
    v1 = g->cell_v(std::max({a[g->v], b[g->v], c[g->v]}));
  };
  for (g->side = std::clamp(static_cast<int>(std::ceil(std::sqrt(n))), 1, 2048);; g->side /= 2) {
    g->inv_u = g->hi_u > g->lo_u ? g->side / (g->hi_u - g->lo_u) : 0;
    g->inv_v = g->hi_v > g->lo_v ? g->side / (g->hi_v - g->lo_v) : 0;
    if (g->side == 1) break;
    std::size_t total = 0;
    for (int k = 0; k < n; ++k) {
      int u0, u1, v0, v1;
      cells_of(k, u0, u1, v0, v1);
      total += static_cast<std::size_t>(u1 - u0 + 1) * static_cast<std::size_t>(v1 - v0 + 1);
    }
    if (total <= 16 * static_cast<std::size_t>(n) + 4096) break;
  }
  const auto cells = static_cast<std::size_t>(g->side) * static_cast<std::size_t>(g->side);
  g->start.assign(cells + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<int> fill;
    if (pass == 1) {
      for (std::size_t c = 0; c < cells; ++c) g->start[c + 1] += g->start[c];
      g->entries.resize(static_cast<std::size_t>(g->start[cells]));
      fill.assign(g->start.begin(), g->start.end() - 1);
    }
    for (int k = 0; k < n; ++k) {
      int u0, u1, v0, v1;
      cells_of(k, u0, u1, v0, v1);
      for (int cu = u0; cu <= u1; ++cu) {
        for (int cv = v0; cv <= v1; ++cv) {
          const auto c = static_cast<std::size_t>(cu) * static_cast<std::size_t>(g->side) +
                         static_cast<std::size_t>(cv);
          if (pass == 0)
            ++g->start[c + 1];
          else
            g->entries[static_cast<std::size_t>(fill[c]++)] = k;
        }
      }
    }
  }
  return *g;
}

std::optional<int> RayWinding::along(int axis, const Vec3& p) const {
  const Grid& g = grid(axis);
  const int u = g.u, v = g.v;
  const double pu = p[u], pv = p[v];
  // Outside the part's box across the ray: no triangle's projection holds it.
  if (!(pu >= g.lo_u && pu <= g.hi_u && pv >= g.lo_v && pv <= g.hi_v)) return 0;
  const auto cell = static_cast<std::size_t>(g.cell_u(pu)) * static_cast<std::size_t>(g.side) +
                    static_cast<std::size_t>(g.cell_v(pv));
  const auto& V = mesh_.vertices;
  int winding = 0;
  for (int e = g.start[cell]; e < g.start[cell + 1]; ++e) {
    const auto& t = mesh_.triangles[static_cast<std::size_t>(
        tris_[static_cast<std::size_t>(g.entries[static_cast<std::size_t>(e)])])];
    const Vec3 &a = V[static_cast<std::size_t>(t[0])], &b = V[static_cast<std::size_t>(t[1])],
               &c = V[static_cast<std::size_t>(t[2])];
    if (pu < std::min({a[u], b[u], c[u]}) || pu > std::max({a[u], b[u], c[u]}) ||
        pv < std::min({a[v], b[v], c[v]}) || pv > std::max({a[v], b[v], c[v]})) {
      continue;
    }
    // w_a is the area p makes with the edge opposite a, and so on: barycentric weights.
    const Side wa = side(V, t[1], t[2], u, v, pu, pv), wb = side(V, t[2], t[0], u, v, pu, pv),
               wc = side(V, t[0], t[1], u, v, pu, pv);
    const int sa = wa.sign(), sb = wb.sign(), sc = wc.sign();
    if ((sa != 0 && sb != 0 && sa != sb) || (sb != 0 && sc != 0 && sb != sc) ||
        (sa != 0 && sc != 0 && sa != sc)) {
      continue;  // certainly outside the triangle's projection
    }
    if (sa == 0 || sb == 0 || sc == 0) return std::nullopt;  // on or within rounding of an edge
    // Where the ray meets the triangle's plane, less p's coordinate along it, times the sum of
    // the weights (whose sign is sa).
    const double da = a[axis] - p[axis], db = b[axis] - p[axis], dc = c[axis] - p[axis];
    const double h = wa.det * da + wb.det * db + wc.det * dc;
    const double err = (8 * kEps * std::abs(wa.det) + 2 * wa.err) * std::abs(da) +
                       (8 * kEps * std::abs(wb.det) + 2 * wb.err) * std::abs(db) +
                       (8 * kEps * std::abs(wc.det) + 2 * wc.err) * std::abs(dc);
    if (!(std::abs(h) > err)) return std::nullopt;  // p on or within rounding of the triangle
    if ((h > 0) == (sa > 0)) winding += sa;
  }
  return winding;
}

std::optional<int> RayWinding::operator()(const Vec3& p) const {
  for (int axis = 0; axis < 3; ++axis) {
    if (const std::optional<int> w = along(axis, p)) return w;
  }
  return std::nullopt;
}

}  // namespace snookie::mesh
