#include "lib/lpp/dimensioned_appendages.h"

#include <algorithm>
#include <cmath>

namespace orc::lpp {
namespace {

using hull::Point2;
using hull::Point3;
using orc::v1::AppendageKind;

// The lowest z at which the canoe body's section at station st crosses the
// vertical y = y0 (its lowest point when y0 is beyond it); with all bodies,
// the lowest point of any body at the centreline.
double BottomAt(const hull::SectionStation& st, double y0, bool all_bodies) {
  double best = 1e300, lowest = 1e300;
  for (const hull::Piece& piece : st.pieces) {
    if (!all_bodies && piece.body != 0) continue;
    const auto& c = piece.contour;
    for (size_t i = 0; i < c.size(); ++i) {
      const Point2& a = c[i];
      const Point2& b = c[(i + 1) % c.size()];
      lowest = std::min(lowest, a.z);
      if ((a.y - y0) * (b.y - y0) <= 0 && a.y != b.y) {
        const double t = (y0 - a.y) / (b.y - a.y);
        best = std::min(best, a.z + t * (b.z - a.z));
      } else if (a.y == y0) {
        best = std::min(best, a.z);
      }
    }
  }
  return best < 1e299 ? best : lowest;
}

double HullBottom(const hull::HullGeometry& g, double x, double y, bool all_bodies) {
  const auto& st = g.stations;
  if (st.empty()) return 0;
  if (x <= st.front().x) return BottomAt(st.front(), y, all_bodies);
  for (size_t i = 1; i < st.size(); ++i) {
    if (x <= st[i].x) {
      const double za = BottomAt(st[i - 1], y, all_bodies), zb = BottomAt(st[i], y, all_bodies);
      const double span = st[i].x - st[i - 1].x;
      return span > 0 ? za + (zb - za) * (x - st[i - 1].x) / span : zb;
    }
  }
  return BottomAt(st.back(), y, all_bodies);
}

double Norm(const Point3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
Point3 Sub(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double Dot(const Point3& a, const Point3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Point3 Cross(const Point3& a, const Point3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

bool Pair(const DimensionedAppendageInput& in) {
  return in.leading_edge.empty() && in.y_offset_m > 0 && in.kind != orc::v1::APPENDAGE_KIND_BULB;
}

}  // namespace

bool IsBoard(AppendageKind kind) {
  return kind == orc::v1::APPENDAGE_KIND_CENTREBOARD ||
         kind == orc::v1::APPENDAGE_KIND_DAGGERBOARD ||
         kind == orc::v1::APPENDAGE_KIND_BILGEBOARD || kind == orc::v1::APPENDAGE_KIND_TWIN_KEEL;
}

DimensionedAppendageInput FromDoubleRudder(const orc::v1::DoubleRudder& r) {
  DimensionedAppendageInput in;
  in.kind = orc::v1::APPENDAGE_KIND_TWIN_RUDDER;
  in.name = "twin rudders";
  in.x_m = r.x_offset_m();
  in.y_offset_m = r.y_offset_m();
  in.angle_rad = r.angle_rad();
  in.span_m = r.span_m();
  in.root_chord_m = r.chord_root_m();
  in.tip_chord_m = r.chord_tip_m();
  in.root_thickness_m = r.thickness_root_m();
  in.tip_thickness_m = r.thickness_tip_m();
  return in;
}

std::vector<PlacedAppendage> PlaceAppendages(const HullModel& model,
                                             const std::vector<DimensionedAppendageInput>& inputs) {
  std::vector<PlacedAppendage> out;
  for (const DimensionedAppendageInput& in : inputs) {
    PlacedAppendage a;
    a.input = in;
    if (!in.leading_edge.empty()) {
      PlacedAppendage::Ribbon r;
      for (const auto& p : in.leading_edge) {
        r.leading_edge.push_back({p.x_m, p.y_m, p.z_m});
        r.chord.push_back(p.chord_m);
        r.thickness.push_back(p.thickness_m);
      }
      a.ribbons.push_back(r);
    } else if (in.kind != orc::v1::APPENDAGE_KIND_BULB) {
      const double tip_chord = in.tip_chord_m > 0 ? in.tip_chord_m : in.root_chord_m;
      const double tip_t = in.tip_thickness_m > 0 ? in.tip_thickness_m : in.root_thickness_m;
      const bool centreboard = in.kind == orc::v1::APPENDAGE_KIND_CENTREBOARD;
      for (int side : Pair(in) ? std::vector<int>{1, -1} : std::vector<int>{1}) {
        const double y = side * in.y_offset_m;
        const double z = HullBottom(model.geometry(), in.x_m, std::fabs(y), centreboard);
        // Chords run aft from the leading edge; x is the centroid.
        const double x_le = in.x_m - 0.25 * (in.root_chord_m + tip_chord);
        PlacedAppendage::Ribbon r;
        r.leading_edge.push_back({x_le, y, z});
        r.leading_edge.push_back({x_le, y + side * in.span_m * std::sin(in.angle_rad),
                                  z - in.span_m * std::cos(in.angle_rad)});
        r.chord = {in.root_chord_m, tip_chord};
        r.thickness = {in.root_thickness_m, tip_t};
        a.ribbons.push_back(r);
      }
    }
    out.push_back(std::move(a));
  }
  return out;
}

double ImmersedWettedArea(const PlacedAppendage& a, const hull::Waterplane& plane) {
  if (a.input.kind == orc::v1::APPENDAGE_KIND_BULB) {
    return 0;  // no position: the bulb's figures stand alone (4.2.6)
  }
  double area = 0;
  for (const auto& r : a.ribbons) {
    for (size_t k = 0; k + 1 < r.leading_edge.size(); ++k) {
      const Point3& p = r.leading_edge[k];
      const Point3& q = r.leading_edge[k + 1];
      const double len = std::hypot(q.y - p.y, q.z - p.z);
      const double dp = plane.Depth(p), dq = plane.Depth(q);
      if (dp <= 0 && dq <= 0) continue;
      // The wet fraction [u0, u1] of the panel, chord linear along it.
      double u0 = 0, u1 = 1;
      if (dp <= 0) u0 = dp / (dp - dq);
      if (dq <= 0) u1 = dp / (dp - dq);
      auto chord = [&](double u) { return r.chord[k] + u * (r.chord[k + 1] - r.chord[k]); };
      area += 2.0 * len * (u1 - u0) * 0.5 * (chord(u0) + chord(u1));
    }
  }
  return area;
}

double ImmersedWettedArea(const orc::v1::DimensionedAppendage& d, const PlacedAppendage& a,
                          const hull::Waterplane& plane) {
  if (a.input.kind == orc::v1::APPENDAGE_KIND_BULB) return d.wetted_area_m2();
  const double full = 2.0 * d.planform_area_m2() * d.count();
  if (!(full > 0)) return TipDepth(a, plane) > 0 ? d.wetted_area_m2() : 0.0;
  return d.wetted_area_m2() * ImmersedWettedArea(a, plane) / full;
}

double TipDepth(const PlacedAppendage& a, const hull::Waterplane& plane) {
  double depth = 0;
  for (const auto& r : a.ribbons) {
    for (const Point3& p : r.leading_edge) depth = std::max(depth, plane.Depth(p));
  }
  return depth;
}

double BoardDraft(const PlacedAppendage& a, const hull::Waterplane& plane) {
  if (a.input.kind == orc::v1::APPENDAGE_KIND_CENTREBOARD && a.input.mhsd_span_m > 0 &&
      !a.ribbons.empty()) {
    return plane.Depth(a.ribbons.front().leading_edge.front()) +
           a.input.mhsd_span_m * std::cos(a.input.angle_rad);
  }
  return TipDepth(a, plane);
}

orc::v1::DimensionedAppendage DescribeDimensioned(const PlacedAppendage& a,
                                                  const hull::Waterplane& sailing,
                                                  const orc::v1::BeamDepthRules& rules) {
  const DimensionedAppendageInput& in = a.input;
  orc::v1::DimensionedAppendage d;
  d.set_kind(in.kind);
  d.set_name(in.name.empty() ? orc::v1::AppendageKind_Name(in.kind) : in.name);
  d.set_count(Pair(in) ? 2 : 1);
  d.set_x_m(in.x_m);
  d.set_y_offset_m(in.y_offset_m);
  d.set_angle_rad(in.angle_rad);
  d.set_retractable(in.retractable);
  d.set_retracted_fraction(in.retracted_fraction);
  if (in.kind == orc::v1::APPENDAGE_KIND_BULB) {
    // 4.2.6: thickness-chord ratio, wetted area and volume of a bulb.
    d.set_root_chord_m(in.bulb_length_m);
    d.set_mean_chord_m(in.bulb_length_m);
    d.set_thickness_m(in.bulb_width_m);
    d.set_tc(in.bulb_width_m / in.bulb_length_m);
    d.set_wetted_area_m2(rules.bulb_wetted_factor() * (in.bulb_width_m + in.bulb_height_m) *
                         in.bulb_length_m);
    d.set_immersed_wetted_area_m2(d.wetted_area_m2());
    d.set_volume_m3(rules.bulb_volume_factor() * in.bulb_width_m * in.bulb_height_m *
                    in.bulb_length_m);
    return d;
  }
  // Planform, projections and thickness over the first ribbon (the pair's
  // other is its mirror image).
  const auto& r = a.ribbons.front();
  Point3 axis{in.power_axis[0], in.power_axis[1], in.power_axis[2]};
  const Point3 ex{1, 0, 0};
  Point3 normal = Cross(axis, ex);  // the lift direction n_F
  const double nn = Norm(normal);
  double planform = 0, projected = 0, span = 0, horizontal = 0, lateral = 0, t_area = 0;
  const Point3 axis_perp = Sub(axis, Point3{Dot(axis, ex), 0, 0});
  const double ap = Norm(axis_perp);
  double span_total = 0;
  for (size_t k = 0; k + 1 < r.leading_edge.size(); ++k) {
    const Point3 ds = Sub(r.leading_edge[k + 1], r.leading_edge[k]);
    const double c = 0.5 * (r.chord[k] + r.chord[k + 1]);
    const double t = 0.5 * (r.thickness[k] + r.thickness[k + 1]);
    const double len = std::hypot(ds.y, ds.z);
    const Point3 area_vector = Cross(ex, ds);  // chord along x times the panel
    planform += c * len;
    t_area += t * c * len;
    span_total += len;
    if (nn > 0) projected += c * std::fabs(Dot(area_vector, normal)) / nn;
    if (ap > 0) span += std::fabs(Dot(ds, axis_perp)) / ap;
    horizontal += c * std::fabs(ds.y);
    lateral += c * len * std::fabs(0.5 * (r.leading_edge[k].y + r.leading_edge[k + 1].y));
  }
  const int count = d.count();
  d.set_span_m(span_total);
  d.set_root_chord_m(r.chord.front());
  d.set_tip_chord_m(r.chord.back());
  d.set_mean_chord_m(span_total > 0 ? planform / span_total : 0);
  d.set_thickness_m(planform > 0 ? t_area / planform : 0);
  if (d.mean_chord_m() > 0) d.set_tc(d.thickness_m() / d.mean_chord_m());
  d.set_root_z_m(r.leading_edge.front().z);
  d.set_tip_z_m(r.leading_edge.back().z);
  d.set_depth_tip_m(TipDepth(a, sailing));
  d.set_planform_area_m2(planform);
  double wetted = 2.0 * planform * count;
  if (in.kind == orc::v1::APPENDAGE_KIND_CENTREBOARD) {
    // eq 6.11, or eq 6.12 without chords.
    const double ecm = in.span_m;
    const double mid =
        in.mid_chord_m > 0 ? in.mid_chord_m : 0.5 * (in.root_chord_m + d.tip_chord_m());
    wetted = in.root_chord_m > 0 ? 2.0 * ecm * (d.tip_chord_m() + 2.0 * mid + in.root_chord_m) / 4.0
                                 : 2.0 * 0.6 * ecm * ecm;
  }
  d.set_wetted_area_m2(wetted);
  d.set_immersed_wetted_area_m2(ImmersedWettedArea(d, a, sailing));
  d.set_projected_area_m2(projected);
  d.set_projected_span_m(span);
  d.set_horizontal_area_m2(horizontal);
  d.set_lateral_arm_m(planform > 0 ? lateral / planform : 0);
  return d;
}

}  // namespace orc::lpp
