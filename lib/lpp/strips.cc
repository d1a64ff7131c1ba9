#include "lib/lpp/strips.h"

#include <algorithm>
#include <cmath>

#include "lib/hull/polygon.h"
#include "lib/hull/quadrature.h"

namespace orc::lpp {
namespace {

using hull::Point2;

// One body's sections cut to z_low <= z <= z_high and below the waterline,
// integrated along its stations.
struct Slab {
  double volume = 0;
  hull::Point3 moment;                   // integral of (x, y, z) dV
  double lateral = 0;                    // lateral (profile) area
  double thickness = 0;                  // widest section
  double x_min = 1e300, x_max = -1e300;  // measured points in the slab

  hull::Point3 Centre() const {
    return volume > 0 ? hull::Point3{moment.x / volume, moment.y / volume, moment.z / volume}
                      : hull::Point3{};
  }
};

Slab CutSlab(const hull::HullGeometry& g, int body, const hull::Waterplane& plane, double z_low,
             double z_high) {
  Slab slab;
  std::vector<double> xs, area, ym, zm, height;
  std::vector<char> starts;
  int last = -2;
  std::vector<Point2> band, cut;
  for (size_t i = 0; i < g.stations.size(); ++i) {
    const hull::SectionStation& st = g.stations[i];
    double a = 0, y = 0, z = 0, h = 0;
    bool present = false;
    for (const hull::Piece& piece : st.pieces) {
      if (piece.body != body) continue;
      present = true;
      // A piece wholly inside the band or outside it clips to itself or to
      // nothing.
      std::span<const Point2> in = piece.contour;
      if (piece.bottom_z > z_high || piece.top_z < z_low) {
        in = {};
      } else if (piece.top_z > z_high || piece.bottom_z < z_low) {
        hull::ClipContour(piece.contour, 0, 1, z_high, &cut);
        hull::ClipContour(cut, 0, -1, -z_low, &band);
        in = band;
      }
      // Below the waterline (upright: z below its offset at this x).
      hull::ClipContour(in, -plane.Sin(), plane.Cos(), plane.Offset(st.x), &cut);
      const double ca = hull::ContourArea(cut);
      a += ca;
      if (ca > 0) {
        const Point2 c = hull::ContourCentroid(cut);
        y += ca * c.y;
        z += ca * c.z;
      }
      // The profile's height here: the piece's own extent within the strip
      // (an edge station drawn as a line has height but no area).
      double lo = 1e300, hi = -1e300, ymin = 1e300, ymax = -1e300;
      for (const Point2& p : cut) {
        lo = std::min(lo, p.z);
        hi = std::max(hi, p.z);
        ymin = std::min(ymin, p.y);
        ymax = std::max(ymax, p.y);
      }
      if (cut.empty()) {
        const double water = plane.Offset(st.x);
        lo = std::max(piece.bottom_z, z_low);
        hi = std::min({piece.top_z, z_high, water});
        ymin = ymax = 0;
      }
      if (hi > lo) h += hi - lo;
      slab.thickness = std::max(slab.thickness, ymax - ymin);
      for (const Point2& p : piece.offsets) {
        if (p.z >= z_low && p.z <= z_high) {
          slab.x_min = std::min(slab.x_min, st.x);
          slab.x_max = std::max(slab.x_max, st.x);
        }
      }
    }
    if (!present) continue;
    xs.push_back(st.x);
    area.push_back(a);
    ym.push_back(y);
    zm.push_back(z);
    height.push_back(h);
    starts.push_back(int(i) != last + 1);
    last = int(i);
  }
  const std::vector<double> w = hull::QuadratureWeights(xs, starts);
  for (size_t i = 0; i < xs.size(); ++i) {
    slab.volume += w[i] * area[i];
    slab.moment.x += w[i] * area[i] * xs[i];
    slab.moment.y += w[i] * ym[i];
    slab.moment.z += w[i] * zm[i];
    slab.lateral += w[i] * height[i];
  }
  return slab;
}

orc::v1::AppendageKind KindOf(hull::BodyKind kind) {
  switch (kind) {
    case hull::BodyKind::kKeel: return orc::v1::APPENDAGE_KIND_KEEL;
    case hull::BodyKind::kRudder: return orc::v1::APPENDAGE_KIND_RUDDER;
    default: return orc::v1::APPENDAGE_KIND_SKEG;
  }
}

}  // namespace

std::vector<orc::v1::Appendage> DescribeAppendages(const HullModel& model,
                                                   const hull::Waterplane& sailing, double lsm1_m,
                                                   const orc::v1::StripRules& rules) {
  const hull::HullGeometry& g = model.geometry();
  std::vector<orc::v1::Appendage> out;
  for (int b = 1; b < model.bodies(); ++b) {
    const hull::Body& body = g.bodies[size_t(b)];
    orc::v1::Appendage a;
    a.set_kind(KindOf(body.kind));
    a.set_name(body.name);
    a.set_body(b);
    double root = -1e300, tip = 1e300, x0 = 1e300, x1 = -1e300, tip_offset = 0;
    for (const hull::SectionStation& st : g.stations) {
      for (const hull::Piece& piece : st.pieces) {
        if (piece.body != b) continue;
        root = std::max(root, piece.root_z);
        if (piece.bottom_z < tip) {
          tip = piece.bottom_z;
          tip_offset = sailing.Offset(st.x);
        }
        x0 = std::min(x0, st.x);
        x1 = std::max(x1, st.x);
      }
    }
    if (!(root > tip)) continue;
    a.set_x_forward_m(x0);
    a.set_x_aft_m(x1);
    a.set_z_root_m(root);
    a.set_z_tip_m(tip);
    a.set_span_m(root - tip);
    a.set_depth_tip_m(tip_offset - tip);
    const hull::Immersion im = hull::ImmerseBody(g, b, sailing, {}, model.sums());
    a.set_volume_m3(im.volume);
    a.set_lcb_m(im.Centroid().x);
    a.set_vcb_m(im.Centroid().z);
    a.set_wetted_area_m2(model.mesh(b).WettedArea(sailing));
    const Slab whole = CutSlab(g, b, sailing, tip, root);
    a.set_lateral_area_m2(whole.lateral);
    a.set_mean_chord_m(whole.lateral / (root - tip));
    a.set_max_thickness_m(whole.thickness);
    if (body.kind != hull::BodyKind::kKeel && body.kind != hull::BodyKind::kRudder) {
      out.push_back(a);
      continue;
    }
    const int n = rules.strip_count();
    const double h = (root - tip) / n;
    for (int k = 0; k < n; ++k) {
      const double lo = tip + k * h, hi = tip + (k + 1) * h;
      const Slab s = CutSlab(g, b, sailing, lo, hi);
      auto* strip = a.add_strips();
      strip->set_z_bottom_m(lo);
      strip->set_z_top_m(hi);
      strip->set_volume_m3(s.volume);
      if (s.volume > 0) strip->set_mean_depth_m(sailing.Depth(s.Centre()));
      strip->set_wetted_area_m2(model.mesh(b).WettedAreaBetween(sailing, lo, hi));
      strip->set_lateral_area_m2(s.lateral);
      strip->set_mean_chord_m(s.lateral / h);
      strip->set_max_thickness_m(s.thickness);
      if (strip->mean_chord_m() > 0) strip->set_tc(s.thickness / strip->mean_chord_m());
    }
    const double c1 = a.strips(0).mean_chord_m(), c2 = n > 1 ? a.strips(1).mean_chord_m() : 0;
    if (c2 > 0) a.set_bulb_chord_ratio(c1 / c2);
    if (n >= 5) {
      const double mid =
          (a.strips(1).mean_chord_m() + a.strips(2).mean_chord_m() + a.strips(3).mean_chord_m()) /
          3;
      if (mid > 0) a.set_top_chord_ratio(a.strips(n - 1).mean_chord_m() / mid);
    }
    if (lsm1_m > 0) a.set_chord_lsm1_fraction(a.strips(n - 1).mean_chord_m() / lsm1_m);
    auto* first = a.mutable_strips(0);
    if (c2 > 0 && c1 > rules.bulb_chord_ratio() * c2) {
      // The bulb rule of 6.1.2.
      const Slab s = CutSlab(g, b, sailing, tip, tip + h);
      first->set_bulb(true);
      first->set_mean_chord_m(s.x_max > s.x_min ? s.x_max - s.x_min : c1);
      if (first->wetted_area_m2() > 0) {
        first->set_max_thickness_m(rules.bulb_thickness_volume() * first->volume_m3() /
                                   first->wetted_area_m2() / rules.bulb_thickness_divisor());
      }
      if (first->mean_chord_m() > 0)
        first->set_tc(first->max_thickness_m() / first->mean_chord_m());
    }
    out.push_back(a);
  }
  return out;
}

orc::v1::AppendageState AppendageAt(const HullModel& model, const orc::v1::Appendage& upright,
                                    const hull::Waterplane& plane) {
  const hull::HullGeometry& g = model.geometry();
  const int b = upright.body();
  orc::v1::AppendageState out;
  out.set_wetted_area_m2(model.mesh(b).WettedArea(plane));
  const Slab whole = CutSlab(g, b, plane, upright.z_tip_m(), upright.z_root_m());
  out.set_lateral_area_m2(whole.lateral);
  out.set_volume_m3(whole.volume);
  for (const auto& band : upright.strips()) {
    const Slab s = CutSlab(g, b, plane, band.z_bottom_m(), band.z_top_m());
    auto* strip = out.add_strips();
    strip->set_z_bottom_m(band.z_bottom_m());
    strip->set_z_top_m(band.z_top_m());
    strip->set_volume_m3(s.volume);
    strip->set_wetted_area_m2(
        model.mesh(b).WettedAreaBetween(plane, band.z_bottom_m(), band.z_top_m()));
    strip->set_lateral_area_m2(s.lateral);
    if (s.volume > 0) strip->set_mean_depth_m(plane.Depth(s.Centre()));
  }
  return out;
}

}  // namespace orc::lpp
