#include "lib/hull/smoothing.h"

#include <cmath>

#include "lib/hull/polygon.h"

namespace orc::hull {
namespace {

constexpr double kCornerRad = 0.5235987755982988;  // 30 degrees

Point2 Lerp(const Point2& a, const Point2& b, double ta, double tb, double t) {
  const double u = tb > ta ? (t - ta) / (tb - ta) : 0.0;
  return {a.y + u * (b.y - a.y), a.z + u * (b.z - a.z)};
}

// Point at fraction f of the segment p1-p2 of the centripetal Catmull-Rom
// spline through p0..p3 (Barry-Goldman pyramid).
Point2 CatmullRom(const Point2& p0, const Point2& p1, const Point2& p2, const Point2& p3,
                  double f) {
  auto knot = [](const Point2& a, const Point2& b) {
    return std::sqrt(std::hypot(b.y - a.y, b.z - a.z));
  };
  const double t0 = 0, t1 = t0 + knot(p0, p1), t2 = t1 + knot(p1, p2), t3 = t2 + knot(p2, p3);
  const double t = t1 + f * (t2 - t1);
  const Point2 a1 = Lerp(p0, p1, t0, t1, t), a2 = Lerp(p1, p2, t1, t2, t),
               a3 = Lerp(p2, p3, t2, t3, t);
  const Point2 b1 = Lerp(a1, a2, t0, t2, t), b2 = Lerp(a2, a3, t1, t3, t);
  return Lerp(b1, b2, t1, t2, t);
}

Point2 Reflect(const Point2& end, const Point2& next) {
  return {2 * end.y - next.y, 2 * end.z - next.z};
}

}  // namespace

std::vector<Point2> SmoothHalfSection(const std::vector<Point2>& p) {
  const size_t n = p.size();
  if (n < 3) return p;
  // The neighbour beyond each end: the mirror image across the centreline,
  // or a straight continuation.
  auto before = [&](size_t i) -> Point2 {
    if (i > 0) return p[i - 1];
    return p[0].y == 0 ? Point2{-p[1].y, p[1].z} : Reflect(p[0], p[1]);
  };
  auto after = [&](size_t i) -> Point2 {
    if (i + 1 < n) return p[i + 1];
    return p[n - 1].y == 0 ? Point2{-p[n - 2].y, p[n - 2].z} : Reflect(p[n - 1], p[n - 2]);
  };
  std::vector<bool> corner(n, false);
  for (size_t i = 0; i < n; ++i)
    corner[i] = std::fabs(SignedTurn(before(i), p[i], after(i))) > kCornerRad;
  std::vector<Point2> out;
  out.reserve(n * kSmoothingFactor);
  for (size_t i = 0; i + 1 < n; ++i) {
    out.push_back(p[i]);
    const Point2 p0 = corner[i] ? Reflect(p[i], p[i + 1]) : before(i);
    const Point2 p3 = corner[i + 1] ? Reflect(p[i + 1], p[i]) : after(i + 1);
    for (int k = 1; k < kSmoothingFactor; ++k) {
      out.push_back(CatmullRom(p0, p[i], p[i + 1], p3, double(k) / kSmoothingFactor));
    }
  }
  out.push_back(p[n - 1]);
  return out;
}

}  // namespace orc::hull
