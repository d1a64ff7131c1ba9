#include "lib/hull/surface.h"

#include <algorithm>
#include <cmath>

namespace orc::hull {
namespace {

// Triangles under one bounding box (see SurfaceMesh::Group).
constexpr size_t kGroupSize = 16;

double Distance(const Point2& a, const Point2& b) { return std::hypot(a.y - b.y, a.z - b.z); }

// Cumulative length fractions of a polyline's vertices, 0 to 1.
std::vector<double> Fractions(const std::vector<Point2>& curve) {
  std::vector<double> s(curve.size(), 0.0);
  for (size_t i = 1; i < curve.size(); ++i) s[i] = s[i - 1] + Distance(curve[i - 1], curve[i]);
  const double total = s.empty() ? 0 : s.back();
  for (double& v : s) v = total > 0 ? v / total : 0;
  return s;
}

// The point at length fraction t of a polyline.
Point2 At(const std::vector<Point2>& curve, const std::vector<double>& frac, double t) {
  if (curve.size() == 1) return curve[0];
  size_t j = size_t(std::upper_bound(frac.begin(), frac.end(), t) - frac.begin());
  j = std::clamp<size_t>(j, 1, curve.size() - 1) - 1;
  const double len = frac[j + 1] - frac[j];
  const double u = len > 0 ? std::clamp((t - frac[j]) / len, 0.0, 1.0) : 0.0;
  return {curve[j].y + u * (curve[j + 1].y - curve[j].y),
          curve[j].z + u * (curve[j + 1].z - curve[j].z)};
}

// The length fractions at which two neighbouring curves are joined: n equal
// steps and every vertex of either curve, so that corners (bilge, keel
// root) are kept exactly.
std::vector<double> JoinFractions(const std::vector<double>& a, const std::vector<double>& b,
                                  int n) {
  std::vector<double> t(a);
  t.insert(t.end(), b.begin(), b.end());
  for (int k = 0; k < n; ++k) t.push_back(double(k) / (n - 1));
  std::sort(t.begin(), t.end());
  std::vector<double> out;
  for (double v : t) {
    if (out.empty() || v - out.back() > 1e-9) out.push_back(v);
  }
  return out;
}

double TriangleArea(const Point3& a, const Point3& b, const Point3& c) {
  const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
  const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
  const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
  return 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
}

double PolygonArea(const Point3* p, int n) {
  double area = 0;
  for (int i = 1; i + 1 < n; ++i) area += TriangleArea(p[0], p[i], p[i + 1]);
  return area;
}

// Clips a convex polygon to value >= 0 of a linear function (in place).
template <class Value>
int ClipConvex(Point3* p, int n, Point3* scratch, Value value) {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const Point3& a = p[i];
    const Point3& b = p[(i + 1) % n];
    const double fa = value(a), fb = value(b);
    if (fa >= 0) scratch[m++] = a;
    if ((fa >= 0) != (fb >= 0)) {
      const double t = fa / (fa - fb);
      scratch[m++] = {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)};
    }
  }
  for (int i = 0; i < m; ++i) p[i] = scratch[i];
  return m;
}

}  // namespace

SurfaceMesh::SurfaceMesh(const HullGeometry& geometry, int body, int samples) {
  const std::vector<int> stations = geometry.StationsOf(body);
  for (size_t k = 0; k + 1 < stations.size(); ++k) {
    const int i = stations[k], j = stations[k + 1];
    if (j != i + 1) continue;
    const SectionStation& a = geometry.stations[size_t(i)];
    const SectionStation& b = geometry.stations[size_t(j)];
    if (b.x <= a.x) continue;  // a step: its face is not meshed
    std::vector<const Piece*> pa, pb;
    for (const Piece& p : a.pieces) {
      if (p.body == body) pa.push_back(&p);
    }
    for (const Piece& p : b.pieces) {
      if (p.body == body) pb.push_back(&p);
    }
    for (size_t q = 0; q < std::min(pa.size(), pb.size()); ++q) {
      const std::vector<Point2>& sa = pa[q]->surface;
      const std::vector<Point2>& sb = pb[q]->surface;
      if (sa.empty() || sb.empty()) continue;
      const int n = pa[q]->closed_surface ? samples : std::max(2, samples / 2);
      const std::vector<double> fa = Fractions(sa), fb = Fractions(sb);
      const std::vector<double> t = JoinFractions(fa, fb, n);
      for (size_t m = 0; m + 1 < t.size(); ++m) {
        const Point2 p0 = At(sa, fa, t[m]), p1 = At(sa, fa, t[m + 1]);
        const Point2 q0 = At(sb, fb, t[m]), q1 = At(sb, fb, t[m + 1]);
        const Point3 a0{a.x, p0.y, p0.z}, a1{a.x, p1.y, p1.z};
        const Point3 b0{b.x, q0.y, q0.z}, b1{b.x, q1.y, q1.z};
        triangles_.push_back({a0, a1, b1});
        triangles_.push_back({a0, b1, b0});
      }
    }
  }
  areas_.reserve(triangles_.size());
  for (const auto& t : triangles_) areas_.push_back(TriangleArea(t[0], t[1], t[2]));
  for (size_t begin = 0; begin < triangles_.size(); begin += kGroupSize) {
    Group g;
    g.begin = begin;
    g.end = std::min(begin + kGroupSize, triangles_.size());
    g.low = g.high = triangles_[begin][0];
    for (size_t i = g.begin; i < g.end; ++i) {
      for (const Point3& p : triangles_[i]) {
        g.low = {std::min(g.low.x, p.x), std::min(g.low.y, p.y), std::min(g.low.z, p.z)};
        g.high = {std::max(g.high.x, p.x), std::max(g.high.y, p.y), std::max(g.high.z, p.z)};
      }
    }
    groups_.push_back(g);
  }
}

double SurfaceMesh::WettedArea(const Waterplane& plane) const {
  return WettedAreaBetween(plane, -1e300, 1e300);
}

double SurfaceMesh::WettedAreaBetween(const Waterplane& plane, double z_low, double z_high) const {
  const double s = plane.Sin(), c = plane.Cos();
  auto depth = [&](const Point3& p) {
    return plane.height_m + plane.slope * p.x + s * p.y - c * p.z;
  };
  // The greatest (sign 1) or least (sign -1) depth over a group's box, at
  // one of its corners; summed in the order of depth(), so that no vertex's
  // rounded depth lies outside.
  auto extreme = [&](const Group& g, double sign) {
    auto pick = [sign](double k, double lo, double hi) {
      return sign > 0 ? std::max(k * lo, k * hi) : std::min(k * lo, k * hi);
    };
    return plane.height_m + pick(plane.slope, g.low.x, g.high.x) + pick(s, g.low.y, g.high.y) +
           pick(-c, g.low.z, g.high.z);
  };
  double total = 0;
  Point3 poly[8], scratch[8];
  for (const Group& g : groups_) {
    if (extreme(g, 1) <= 0 || g.high.z < z_low || g.low.z > z_high) continue;  // dry, or out
    const bool wet = extreme(g, -1) >= 0 && g.low.z >= z_low && g.high.z <= z_high;
    for (size_t i = g.begin; i < g.end; ++i) {
      if (wet) {
        total += areas_[i];
        continue;
      }
      const auto& t = triangles_[i];
      const double d0 = depth(t[0]), d1 = depth(t[1]), d2 = depth(t[2]);
      if (d0 <= 0 && d1 <= 0 && d2 <= 0) continue;
      const double lo = std::min({t[0].z, t[1].z, t[2].z}), hi = std::max({t[0].z, t[1].z, t[2].z});
      if (hi < z_low || lo > z_high) continue;
      if (d0 >= 0 && d1 >= 0 && d2 >= 0 && lo >= z_low && hi <= z_high) {
        total += areas_[i];
        continue;
      }
      poly[0] = t[0];
      poly[1] = t[1];
      poly[2] = t[2];
      int n = ClipConvex(poly, 3, scratch, depth);
      if (lo < z_low)
        n = ClipConvex(poly, n, scratch, [&](const Point3& p) { return p.z - z_low; });
      if (hi > z_high)
        n = ClipConvex(poly, n, scratch, [&](const Point3& p) { return z_high - p.z; });
      if (n >= 3) total += PolygonArea(poly, n);
    }
  }
  return total;
}

}  // namespace orc::hull
