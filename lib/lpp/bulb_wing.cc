#include "lib/lpp/bulb_wing.h"

#include <algorithm>
#include <cmath>

#include "lib/core/interpolation.h"
#include "lib/hull/polygon.h"

namespace orc::lpp {
namespace {

using hull::Point2;

constexpr int kLineTargets = 41;  // centreplane points tried per test

// Whether the segment from p (on the section's boundary) to q crosses the
// boundary again or ends outside: it does not lie within the section.
bool SegmentLeaves(const std::vector<Point2>& section, const Point2& p, const Point2& q) {
  const double dy = q.y - p.y, dz = q.z - p.z;
  const double len = std::hypot(dy, dz);
  if (!(len > 0)) return false;
  for (size_t i = 0, n = section.size(); i < n; ++i) {
    const Point2& a = section[i];
    const Point2& b = section[(i + 1) % n];
    const double ey = b.y - a.y, ez = b.z - a.z;
    const double den = dy * ez - dz * ey;
    if (den == 0) continue;                                        // parallel
    const double u = ((a.y - p.y) * ez - (a.z - p.z) * ey) / den;  // along p-q
    const double v = ((a.y - p.y) * dz - (a.z - p.z) * dy) / den;  // along the edge
    if (u * len > 1e-9 && u <= 1 && v >= 0 && v <= 1) return true;
  }
  return !hull::InsideContour(section, q);
}

// Whether some line from p to the centreplane within reach above or below
// (and within the section's height) leaves the section.
bool LineLeaves(const std::vector<Point2>& section, const Point2& p, double reach) {
  double bottom = 1e300, top = -1e300;
  for (const Point2& q : section) {
    bottom = std::min(bottom, q.z);
    top = std::max(top, q.z);
  }
  for (int k = 1; k < kLineTargets; ++k) {
    const Point2 q{0, p.z - reach + 2.0 * reach * k / kLineTargets};
    if (q.z <= bottom || q.z >= top) continue;
    if (SegmentLeaves(section, p, q)) return true;
  }
  return false;
}

// The 10 degree line test: from the widest point down, the lowest measured
// point still outside the line inclined inboard by angle (a point on the
// centreplane, the tip's closing point, is no width).
size_t LineTest(const std::vector<Point2>& pts, size_t widest, double angle) {
  const double slope = std::tan(angle);
  size_t best = widest;
  for (size_t i = widest; i-- > 0;) {
    const double line_y = pts[widest].y - (pts[widest].z - pts[i].z) * slope;
    if (pts[i].z >= pts[widest].z || pts[i].y <= line_y || pts[i].y <= 0) break;
    best = i;
  }
  return best;
}

}  // namespace

double BulbF1(double x, const orc::v1::BulbWingRules& r) { return 1.0 + r.k1() * std::min(x, 1.0); }

double BulbF2(double x, const orc::v1::BulbWingRules& r) {
  return x > r.wbu_t0() ? r.k2_0() + r.k2_1() * (x - r.wbu_t0()) : r.k2_0() * x / r.wbu_t0();
}

double BulbF3(double x, const orc::v1::BulbWingRules& r) {
  return x < r.wwi_t0() ? r.k3_0() * x / r.wwi_t0() : r.k3_0() + r.k3_1() * (x - r.wwi_t0());
}

double BulbF4(double x, const orc::v1::BulbWingRules& r) {
  return InterpolateLinear(std::span<const double>(r.f4_x().data(), size_t(r.f4_x().size())),
                           std::span<const double>(r.f4_y().data(), size_t(r.f4_y().size())), x,
                           Extrapolation::kClamp);
}

void ApplyBulbWing(const hull::HullGeometry& geometry, int keel_body,
                   const hull::Waterplane& sailing, const orc::v1::BulbWingRules& r,
                   orc::v1::EffectiveDraft* d) {
  const double mhsd = std::max(d->mhsd_hull_keel_m(), d->mhsd_centreboard_m());
  d->set_mhsd_m(mhsd);
  if (keel_body < 0) return;
  // The keel station with the widest measured point, and the keel's tip.
  const hull::Piece* piece = nullptr;
  double piece_x = 0, widest = -1, tip_depth = 0;
  size_t widest_index = 0;
  for (const hull::SectionStation& st : geometry.stations) {
    for (const hull::Piece& p : st.pieces) {
      if (p.body != keel_body) continue;
      tip_depth = std::max(tip_depth, sailing.Offset(st.x) - p.bottom_z);
      // Going down the section, the first point of the greatest width.
      for (size_t i = p.offsets.size(); i-- > 0;) {
        if (p.offsets[i].y > widest) {
          widest = p.offsets[i].y;
          piece = &p;
          piece_x = st.x;
          widest_index = i;
        }
      }
    }
  }
  if (piece == nullptr || !(widest > 0) || !(tip_depth > 0)) return;
  const double dhk0 = tip_depth;
  const std::vector<Point2>& pts = piece->offsets;
  const size_t w = LineTest(pts, widest_index, r.line_test_angle_rad());
  const Point2 pw = pts[w];
  const double maxw = 2.0 * pw.y;
  const double tmaxw = sailing.Offset(piece_x) - pw.z;
  d->set_dhk0_m(dhk0);
  d->set_maxw_m(maxw);
  d->set_tmaxw_m(tmaxw);
  d->set_x_maxw_m(piece_x);

  const bool wing = LineLeaves(piece->contour, pw, r.winglet_reach_maxw() * maxw);
  bool bulb = false;
  Point2 pb = pw;
  if (!wing) {
    bulb = LineLeaves(piece->contour, pw, r.bulb_reach_maxw() * maxw);
  } else {
    // A bulb under the winglets: the widest measured point of the thick
    // body, where the winglet test fails.
    double best = 0;
    for (const Point2& p : pts) {
      if (p.y > best && p.y < pw.y &&
          !LineLeaves(piece->contour, p, r.winglet_reach_maxw() * 2.0 * p.y)) {
        best = p.y;
        pb = p;
      }
    }
    bulb = best > 0 && LineLeaves(piece->contour, pb, r.bulb_reach_maxw() * 2.0 * pb.y);
  }
  const double wbulb = bulb ? (wing ? 2.0 * pb.y : maxw) : 0.0;
  const double wwing = wing ? maxw - wbulb : 0.0;
  d->set_flag_bulb(bulb);
  d->set_flag_wing(wing);
  d->set_wbulb_m(wbulb);
  d->set_wwing_m(wwing);

  // UPBULBF: the rectangle from the widest bulb point to the bulb's top at
  // 0.05 DHK0 off the centreline.
  double upbulbf = 1.0;
  if (bulb) {
    const double yq = r.upbulbf_offset_dhk0() * dhk0;
    double zq = pb.z;
    bool found = false;
    size_t start = 0;
    for (size_t i = 0; i < pts.size(); ++i) {
      if (pts[i].y == pb.y && pts[i].z == pb.z) start = i;
    }
    for (size_t i = start; i + 1 < pts.size(); ++i) {
      if (pts[i].y >= yq && pts[i + 1].y < yq) {
        const double t = (pts[i].y - yq) / (pts[i].y - pts[i + 1].y);
        zq = pts[i].z + t * (pts[i + 1].z - pts[i].z);
        found = true;
        break;
      }
    }
    if (found && pb.y > yq && zq > pb.z) {
      std::vector<Point2> rect = piece->contour;
      rect = hull::ClipContour(rect, -1, 0, -yq);    // y >= yq
      rect = hull::ClipContour(rect, 1, 0, pb.y);    // y <= y_widest
      rect = hull::ClipContour(rect, 0, -1, -pb.z);  // z >= z_widest
      rect = hull::ClipContour(rect, 0, 1, zq);      // z <= z_top
      const double ar = (pb.y - yq) * (zq - pb.z);
      const double abu = hull::ContourArea(rect);
      d->set_abu_ar(abu / ar);
      upbulbf = BulbF4(abu / ar, r);
    }
  }
  d->set_upbulbf(bulb ? upbulbf : 0.0);

  if (!bulb && !wing) {
    d->set_delta_d_m(0);
    return;
  }
  const double f1 = BulbF1((dhk0 - tmaxw) / (0.5 * maxw), r);
  const double bulb_term = bulb ? upbulbf * r.bulb_credit_factor() * BulbF2(wbulb / dhk0, r) *
                                      wbulb / ((wing ? wwing : 0.0) + wbulb)
                                : 0.0;
  const double wing_term = wing ? BulbF3(maxw / dhk0, r) : 0.0;
  const double raw = mhsd * f1 * (bulb_term + wing_term);  // eq 4.27
  d->set_delta_d_raw_m(raw);
  double delta = std::max(raw, r.min_delta_d_dhk0() * dhk0);
  // No effect when TMAXW + 1.5 MAXW < DHK0; full when TMAXW + 0.5 MAXW > DHK0.
  const double lo = tmaxw + r.no_effect_maxw() * maxw, hi = tmaxw + r.full_effect_maxw() * maxw;
  double factor = 1.0;
  if (lo < dhk0) {
    factor = 0.0;
  } else if (hi < dhk0) {
    factor = (lo - dhk0) / (lo - hi);
  }
  delta *= factor;
  d->set_delta_d_m(delta);
  d->set_mhsd_m(mhsd + delta);
}

}  // namespace orc::lpp
