#include "support/ref_raster.hpp"

#include <cmath>

namespace clr::test {
namespace {

// Twice the signed area of (a, b, p) in y-down sample space.
std::int64_t orient(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by, std::int64_t px,
                    std::int64_t py) {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

// Is edge (a, b) of the triangle with third vertex c a top or a left edge?
bool top_or_left(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by, std::int64_t cx, std::int64_t cy) {
  if (ay == by)
    return cy > ay; // horizontal: top when the triangle lies below it (y grows downwards)
  // Not horizontal: left when the third vertex is to the right of the edge's
  // line at the third vertex's height, i.e. the interior is on the +x side.
  // x_line(cy) = ax + (bx - ax) * (cy - ay) / (by - ay); compare without division.
  std::int64_t lhs = (cx - ax) * (by - ay);
  std::int64_t rhs = (bx - ax) * (cy - ay);
  return by > ay ? lhs > rhs : lhs < rhs;
}

} // namespace

SnappedTri snap(const std::array<double, 3>& x, const std::array<double, 3>& y) {
  SnappedTri t;
  for (int i = 0; i < 3; ++i) {
    t.x[i] = std::int64_t(std::nearbyint(double(float(x[i])) * 256.0));
    t.y[i] = std::int64_t(std::nearbyint(double(float(y[i])) * 256.0));
  }
  return t;
}

bool ref_covers(const SnappedTri& t, int sx, int sy) {
  std::int64_t px = std::int64_t(sx) * 256 + 128, py = std::int64_t(sy) * 256 + 128;
  std::int64_t area = orient(t.x[0], t.y[0], t.x[1], t.y[1], t.x[2], t.y[2]);
  if (area == 0)
    return false;
  for (int i = 0; i < 3; ++i) {
    int a = i, b = (i + 1) % 3, c = (i + 2) % 3;
    std::int64_t e = orient(t.x[a], t.y[a], t.x[b], t.y[b], px, py);
    if (area < 0)
      e = -e; // inside means the same side as the third vertex
    if (e < 0)
      return false;
    if (e == 0 && !top_or_left(t.x[a], t.y[a], t.x[b], t.y[b], t.x[c], t.y[c]))
      return false;
  }
  return true;
}

} // namespace clr::test
