#include "lib/hull/polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace orc::hull {
namespace {

// 3-point Gauss-Legendre on [0, 1].
constexpr double kGaussT[3] = {0.1127016653792583, 0.5, 0.8872983346207417};
constexpr double kGaussW[3] = {0.2777777777777778, 0.4444444444444444, 0.2777777777777778};

struct Uv {
  double u, v;  // (eta, zeta) or (y, z)
};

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

namespace {

// The immersed moments by a walk over every edge of the immersed polygon,
// in the section frame: without contour sums, and for the attenuated
// integrals, which depend on the depth along every wet edge.
SectionMoments WalkMoments(std::span<const Point2> contour, const SectionFrame& frame,
                           bool attenuated, double k) {
  SectionMoments m;
  const size_t n = contour.size();
  if (n < 3) {
    for (const Point2& p : contour) m.max_depth = std::max(m.max_depth, frame.Zeta(p));
    return m;
  }
  // The immersed polygon (the contour clipped to zeta >= 0, its crossings
  // snapped to zeta = 0) is walked as it is made, each of its edges added to
  // Green's sums when its end is known.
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

// Where the contour crosses the waterline, between points i - 1 and i.
struct Crossing {
  size_t i;
  bool enter;  // point i is wet
  Point2 p;    // the crossing, in the station plane
  double eta;
};

void AddEdge(const Point2& p, const Point2& q, ContourSums::Sum* s) {
  const double cross = p.y * q.z - q.y * p.z;
  s->a2 += cross;
  s->sy += (p.y + q.y) * cross;
  s->sz += (p.z + q.z) * cross;
}

}  // namespace

ContourSums SumContour(std::span<const Point2> contour) {
  ContourSums out;
  const size_t n = contour.size();
  out.prefix.resize(n + 1);
  for (size_t i = 0; i < n; ++i) {
    out.prefix[i + 1] = out.prefix[i];
    AddEdge(contour[i], contour[(i + 1) % n], &out.prefix[i + 1]);
  }
  for (size_t first = 0; first < n; first += ContourSums::kBlock) {
    ContourSums::Box box{contour[first].y, contour[first].y, contour[first].z, contour[first].z};
    for (size_t i = first; i < std::min(n, first + ContourSums::kBlock); ++i) {
      box.y_low = std::min(box.y_low, contour[i].y);
      box.y_high = std::max(box.y_high, contour[i].y);
      box.z_low = std::min(box.z_low, contour[i].z);
      box.z_high = std::max(box.z_high, contour[i].z);
    }
    out.blocks.push_back(box);
  }
  return out;
}

SectionMoments ImmersedMoments(std::span<const Point2> contour, const SectionFrame& frame,
                               bool attenuated, double k) {
  return WalkMoments(contour, frame, attenuated, k);  // sums made for one call cost more
}

SectionMoments ImmersedMoments(std::span<const Point2> contour, const ContourSums& sums,
                               const SectionFrame& frame, bool attenuated, double k) {
  // The attenuated integrals depend on the depth along every wet edge: the
  // walk computes them, with the rest, in one pass.
  const size_t n = contour.size();
  if (attenuated || n < 3 || sums.prefix.size() != n + 1)
    return WalkMoments(contour, frame, attenuated, k);
  SectionMoments m;
  // One pass finds the depths, the crossings and the edges lying on the
  // waterline; the immersed polygon (the contour clipped to zeta >= 0, its
  // crossings on the waterline) is then its wet runs, summed by the prefix
  // sums, joined through the crossings and along the waterline.
  thread_local std::vector<Crossing> crossings;
  crossings.clear();
  double chord = 0, chord_u = 0;  // along the polygon's edges on the waterline
  auto on_waterline = [&](double pu, double qu) {
    chord += qu - pu;
    chord_u += 0.5 * (qu * qu - pu * pu);
  };
  // hp is the depth of the point before i, NaN where a block was skipped
  // (its points are then all wet or all dry, none on the waterline); pw
  // whether that point is wet.
  auto cross = [&](size_t i, double hp, double h) {
    const Point2& p = contour[i > 0 ? i - 1 : n - 1];
    const Point2& q = contour[i];
    if (std::isnan(hp)) hp = frame.Zeta(p);
    const double t = hp / (hp - h);
    const double pu = frame.Eta(p);
    crossings.push_back(
        {i, h >= 0, {p.y + t * (q.y - p.y), p.z + t * (q.z - p.z)}, pu + t * (frame.Eta(q) - pu)});
  };
  // The highest bound of each block's depths; -inf once its points are in
  // max_depth.
  thread_local std::vector<double> highs;
  highs.assign(sums.blocks.size(), -std::numeric_limits<double>::infinity());
  size_t wet = 0;
  double hp = frame.Zeta(contour[n - 1]);
  bool pw = hp >= 0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (size_t b = 0; b < sums.blocks.size(); ++b) {
    const size_t first = b * ContourSums::kBlock;
    const size_t last = std::min(n, first + ContourSums::kBlock);
    // The block's extreme depths bound its points' (the same rounded
    // operations, each monotonic in y and z).
    const ContourSums::Box& box = sums.blocks[b];
    const double low =
        frame.Zeta({frame.s >= 0 ? box.y_low : box.y_high, frame.c >= 0 ? box.z_high : box.z_low});
    const double high =
        frame.Zeta({frame.s >= 0 ? box.y_high : box.y_low, frame.c >= 0 ? box.z_low : box.z_high});
    if (low > 0 || high < 0) {
      highs[b] = high;
      const bool w = low > 0;
      if (w != pw) cross(first, hp, frame.Zeta(contour[first]));
      if (w) wet += last - first;
      pw = w;
      hp = nan;
      continue;
    }
    for (size_t i = first; i < last; ++i) {
      const double h = frame.Zeta(contour[i]);
      m.max_depth = std::max(m.max_depth, h);
      if ((h >= 0) != pw) {
        cross(i, hp, h);
      } else if (h == 0 && hp == 0) {
        on_waterline(frame.Eta(contour[i > 0 ? i - 1 : n - 1]), frame.Eta(contour[i]));
      }
      pw = h >= 0;
      wet += pw;
      hp = h;
    }
  }
  // The deepest point, exactly: the skipped blocks whose bound passes the
  // deepest so far, the highest bound first.
  auto deepest = [&](size_t b) {
    const size_t first = b * ContourSums::kBlock;
    for (size_t i = first; i < std::min(n, first + ContourSums::kBlock); ++i)
      m.max_depth = std::max(m.max_depth, frame.Zeta(contour[i]));
    highs[b] = -std::numeric_limits<double>::infinity();
  };
  const size_t top = size_t(std::max_element(highs.begin(), highs.end()) - highs.begin());
  if (highs[top] > m.max_depth) deepest(top);
  for (size_t b = 0; b < highs.size(); ++b) {
    if (highs[b] > m.max_depth) deepest(b);
  }
  if (m.max_depth <= 0 || wet + crossings.size() < 3) {
    SectionMoments dry;  // or touching: no area
    dry.max_depth = m.max_depth;
    return dry;
  }
  ContourSums::Sum g;
  auto run = [&](size_t a, size_t b) {  // the edges from point a to point b
    const ContourSums::Sum &pa = sums.prefix[a], &pb = sums.prefix[b], &pn = sums.prefix[n];
    if (a <= b) {
      g.a2 += pb.a2 - pa.a2;
      g.sy += pb.sy - pa.sy;
      g.sz += pb.sz - pa.sz;
    } else {
      g.a2 += (pn.a2 - pa.a2) + pb.a2;
      g.sy += (pn.sy - pa.sy) + pb.sy;
      g.sz += (pn.sz - pa.sz) + pb.sz;
    }
  };
  const size_t nc = crossings.size();
  if (nc == 0) {
    g = sums.prefix[n];
  } else {
    // Entries and exits alternate round the contour.
    for (size_t j = 0; j < nc; ++j) {
      const Crossing& in = crossings[j];
      if (!in.enter) continue;
      const Crossing& out = crossings[(j + 1) % nc];
      const Crossing& next = crossings[(j + 2) % nc];
      const size_t a = in.i, b = (out.i + n - 1) % n;
      AddEdge(in.p, contour[a], &g);
      if (frame.Zeta(contour[a]) == 0) on_waterline(in.eta, frame.Eta(contour[a]));
      run(a, b);
      AddEdge(contour[b], out.p, &g);
      if (frame.Zeta(contour[b]) == 0) on_waterline(frame.Eta(contour[b]), out.eta);
      AddEdge(out.p, next.p, &g);
      on_waterline(out.eta, next.eta);
    }
  }
  // The region's integrals in the station plane, then in the section frame
  // (eta = c y + s z, zeta = offset + s y - c z, a reflection: the polygon's
  // orientation there is the opposite one). Along the cut zeta = 0 the
  // orientation positive in (eta, zeta) runs towards +eta, and bridges of a
  // non-convex cut cancel.
  const double sign = g.a2 >= 0 ? 1.0 : -1.0;
  const double area = 0.5 * g.a2 * sign, iy = g.sy / 6.0 * sign, iz = g.sz / 6.0 * sign;
  const double s = frame.s, c = frame.c;
  m.area = area;
  m.eta = c * iy + s * iz;
  m.zeta = frame.offset * area + s * iy - c * iz;
  const double chord_sign = g.a2 <= 0 ? 1.0 : -1.0;
  m.chord = chord * chord_sign;
  m.chord_eta = chord_u * chord_sign;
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

void ClipContour(std::span<const Point2> contour, double a, double b, double c,
                 std::vector<Point2>* out) {
  // Sutherland-Hodgman.
  out->clear();
  const size_t n = contour.size();
  if (n == 0) return;
  auto value = [&](const Point2& p) { return c - (a * p.y + b * p.z); };
  Point2 prev = contour[n - 1];
  double fp = value(prev);
  for (size_t i = 0; i < n; ++i) {
    const Point2 cur = contour[i];
    const double fc = value(cur);
    if ((fc >= 0) != (fp >= 0)) {
      const double t = fp / (fp - fc);
      out->push_back({prev.y + t * (cur.y - prev.y), prev.z + t * (cur.z - prev.z)});
    }
    if (fc >= 0) out->push_back(cur);
    prev = cur;
    fp = fc;
  }
}

std::vector<Point2> ClipContour(std::span<const Point2> contour, double a, double b, double c) {
  std::vector<Point2> out;
  ClipContour(contour, a, b, c, &out);
  return out;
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
