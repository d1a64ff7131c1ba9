#include "lib/hull/polygon.h"

#include <algorithm>
#include <cmath>

namespace orc::hull {
namespace {

// 3-point Gauss-Legendre on [0, 1].
constexpr double kGaussT[3] = {0.1127016653792583, 0.5, 0.8872983346207417};
constexpr double kGaussW[3] = {0.2777777777777778, 0.4444444444444444, 0.2777777777777778};

struct Uv {
  double u, v;  // (eta, zeta) or (y, z)
};

// Sutherland-Hodgman: keeps the part where the linear function value >= 0.
// With snap_v the function is v itself and crossings get exactly v = 0, so
// that the cut edges can be recognised.
template <class Value>
void ClipPositive(const std::vector<Uv>& in, std::vector<Uv>* out, Value value, bool snap_v) {
  out->clear();
  const size_t n = in.size();
  if (n == 0) return;
  Uv prev = in[n - 1];
  double fp = value(prev);
  for (size_t i = 0; i < n; ++i) {
    const Uv cur = in[i];
    const double fc = value(cur);
    if ((fc >= 0) != (fp >= 0)) {
      const double t = fp / (fp - fc);
      out->push_back({prev.u + t * (cur.u - prev.u), snap_v ? 0.0 : prev.v + t * (cur.v - prev.v)});
    }
    if (fc >= 0) out->push_back(cur);
    prev = cur;
    fp = fc;
  }
}

}  // namespace

SectionMoments& SectionMoments::operator+=(const SectionMoments& o) {
  area += o.area;
  eta += o.eta;
  zeta += o.zeta;
  chord += o.chord;
  chord_eta += o.chord_eta;
  max_depth = std::max(max_depth, o.max_depth);
  area_w += o.area_w;
  eta_w += o.eta_w;
  eta2_w += o.eta2_w;
  return *this;
}

SectionMoments ImmersedMoments(std::span<const Point2> contour, const SectionFrame& frame,
                               bool attenuated, double k) {
  SectionMoments m;
  const size_t n = contour.size();
  if (n < 3) {
    for (const Point2& p : contour) m.max_depth = std::max(m.max_depth, frame.Zeta(p));
    return m;
  }
  // The immersed polygon (the contour clipped to zeta >= 0, as ClipPositive
  // would with crossings snapped to zeta = 0) is walked as it is made, each
  // of its edges added to Green's sums when its end is known: no copy of
  // the contour, and the sums the same, term by term, as over the clipped
  // polygon.
  double a2 = 0, su = 0, sv = 0, chord = 0, chord_u = 0, aw = 0, uw = 0, u2w = 0;
  size_t emitted = 0;
  Uv first{0, 0}, last{0, 0};
  auto edge = [&](const Uv& p, const Uv& q) {
    const double cross = p.u * q.v - q.u * p.v;
    a2 += cross;
    su += (p.u + q.u) * cross;
    sv += (p.v + q.v) * cross;
    if (p.v == 0 && q.v == 0) {
      chord += q.u - p.u;
      chord_u += 0.5 * (q.u * q.u - p.u * p.u);
    }
    if (attenuated && q.v != p.v) {
      const double dv = q.v - p.v, du = q.u - p.u;
      for (int g = 0; g < 3; ++g) {
        const double u = p.u + kGaussT[g] * du;
        const double w = kGaussW[g] * std::exp(-k * (p.v + kGaussT[g] * dv)) * dv;
        aw += u * w;
        uw += 0.5 * u * u * w;
        u2w += u * u * u * w / 3.0;
      }
    }
  };
  auto emit = [&](const Uv& q) {
    if (emitted == 0) {
      first = q;
    } else {
      edge(last, q);
    }
    last = q;
    ++emitted;
  };
  Uv prev{frame.Eta(contour[n - 1]), frame.Zeta(contour[n - 1])};
  for (size_t i = 0; i < n; ++i) {
    const Uv cur{frame.Eta(contour[i]), frame.Zeta(contour[i])};
    m.max_depth = std::max(m.max_depth, cur.v);
    if ((cur.v >= 0) != (prev.v >= 0)) {
      const double t = prev.v / (prev.v - cur.v);
      emit({prev.u + t * (cur.u - prev.u), 0.0});
    }
    if (cur.v >= 0) emit(cur);
    prev = cur;
  }
  if (m.max_depth <= 0 || emitted < 3) {
    SectionMoments dry;  // or touching: no area
    dry.max_depth = m.max_depth;
    return dry;
  }
  edge(last, first);
  // Green's theorem gives positive values for the counter-clockwise
  // orientation in (eta, zeta); along the cut zeta = 0 that orientation runs
  // towards +eta, and bridges of a non-convex cut cancel.
  const double sign = a2 >= 0 ? 1.0 : -1.0;
  m.area = 0.5 * a2 * sign;
  m.eta = su / 6.0 * sign;
  m.zeta = sv / 6.0 * sign;
  m.chord = chord * sign;
  m.chord_eta = chord_u * sign;
  if (attenuated) {
    m.area_w = aw * sign;
    m.eta_w = uw * sign;
    m.eta2_w = u2w * sign;
  }
  return m;
}

double ContourArea(std::span<const Point2> contour) {
  double a2 = 0;
  for (size_t i = 0, n = contour.size(); i < n; ++i) {
    const Point2& p = contour[i];
    const Point2& q = contour[(i + 1) % n];
    a2 += p.y * q.z - q.y * p.z;
  }
  return 0.5 * std::fabs(a2);
}

Point2 ContourCentroid(std::span<const Point2> contour) {
  double a2 = 0, sy = 0, sz = 0;
  for (size_t i = 0, n = contour.size(); i < n; ++i) {
    const Point2& p = contour[i];
    const Point2& q = contour[(i + 1) % n];
    const double cross = p.y * q.z - q.y * p.z;
    a2 += cross;
    sy += (p.y + q.y) * cross;
    sz += (p.z + q.z) * cross;
  }
  if (a2 == 0) return contour.empty() ? Point2{} : contour[0];
  return {sy / (3.0 * a2), sz / (3.0 * a2)};
}

std::vector<Point2> ClipContour(std::span<const Point2> contour, double a, double b, double c) {
  std::vector<Uv> in(contour.size()), out;
  for (size_t i = 0; i < contour.size(); ++i) in[i] = {contour[i].y, contour[i].z};
  ClipPositive(
      in, &out, [&](const Uv& p) { return c - (a * p.u + b * p.v); }, false);
  std::vector<Point2> result(out.size());
  for (size_t i = 0; i < out.size(); ++i) result[i] = {out[i].u, out[i].v};
  return result;
}

bool InsideContour(std::span<const Point2> contour, const Point2& p) {
  bool inside = false;
  for (size_t i = 0, n = contour.size(), j = n - 1; i < n; j = i++) {
    const Point2& a = contour[i];
    const Point2& b = contour[j];
    if ((a.z > p.z) != (b.z > p.z)) {
      const double y = a.y + (p.z - a.z) * (b.y - a.y) / (b.z - a.z);
      if (p.y < y) inside = !inside;
    }
  }
  return inside;
}

double SignedTurn(const Point2& a, const Point2& b, const Point2& c) {
  const double uy = b.y - a.y, uz = b.z - a.z, vy = c.y - b.y, vz = c.z - b.z;
  return std::atan2(uy * vz - uz * vy, uy * vy + uz * vz);
}

}  // namespace orc::hull
