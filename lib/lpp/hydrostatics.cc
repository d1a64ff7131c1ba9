#include "lib/lpp/hydrostatics.h"

#include <cmath>

#include "lib/core/units.h"
#include "lib/hull/quadrature.h"
#include "lib/lpp/beam_depth.h"
#include "lib/lpp/draft.h"
#include "lib/lpp/freeboards.h"
#include "lib/lpp/lengths.h"
#include "lib/lpp/strips.h"

namespace orc::lpp {
namespace {

// Trapezoidal integrals of the canoe's area and eta moment on one side of
// x_split, with the node interval across it cut there.
struct HalfMoments {
  double area = 0, eta = 0, x = 0;
};

void SplitAt(const hull::Immersion& im, double x_split, HalfMoments* fwd, HalfMoments* aft) {
  const auto& n = im.nodes;
  for (size_t i = 1; i < n.size(); ++i) {
    if (n[i].run_start) continue;
    const double x0 = n[i - 1].x, x1 = n[i].x;
    if (x1 <= x0) continue;
    auto add = [&](HalfMoments* h, double a, double b) {
      // Linear in x between the nodes.
      auto lerp = [&](double v0, double v1, double x) {
        return v0 + (v1 - v0) * (x - x0) / (x1 - x0);
      };
      const double aa = lerp(n[i - 1].m.area, n[i].m.area, a),
                   ab = lerp(n[i - 1].m.area, n[i].m.area, b);
      const double ea = lerp(n[i - 1].m.eta, n[i].m.eta, a),
                   eb = lerp(n[i - 1].m.eta, n[i].m.eta, b);
      h->area += 0.5 * (aa + ab) * (b - a);
      h->eta += 0.5 * (ea + eb) * (b - a);
      h->x += 0.5 * (aa * a + ab * b) * (b - a);
    };
    if (x1 <= x_split) {
      add(fwd, x0, x1);
    } else if (x0 >= x_split) {
      add(aft, x0, x1);
    } else {
      add(fwd, x0, x_split);
      add(aft, x_split, x1);
    }
  }
}

// The canoe body's immersed part projected on the centreplane: at each
// station the height of its immersed section, integrated along the
// waterline (zero at its ends).
double CanoeLateralArea(const hull::HullGeometry& g, const hull::Immersion& canoe,
                        const hull::Waterplane& plane) {
  std::vector<double> xs, h;
  for (const hull::Node& n : canoe.nodes) {
    double height = 0;
    if (n.station >= 0) {
      double lo = 1e300, hi = -1e300;
      for (const hull::Piece& piece : g.stations[size_t(n.station)].pieces) {
        if (piece.body != 0) continue;
        for (const hull::Point2& p :
             hull::ClipContour(piece.contour, -plane.Sin(), plane.Cos(), plane.Offset(n.x))) {
          lo = std::min(lo, p.z);
          hi = std::max(hi, p.z);
        }
      }
      if (hi > lo) height = hi - lo;
    } else if (n.m.area > 0) {
      continue;  // a refinement node: the stations carry the profile
    }
    xs.push_back(n.x);
    h.push_back(height);
  }
  std::vector<char> starts(xs.size(), 0);
  const std::vector<double> w = hull::QuadratureWeights(xs, starts);
  double area = 0;
  for (size_t i = 0; i < xs.size(); ++i) area += w[i] * h[i];
  return area;
}

}  // namespace

hull::ImmersionOptions BeamAttenuation(const orc::v1::LppRules& rules, double lsm0) {
  const double a = rules.beam_depth().attenuation();
  return {a != 0, lsm0 > 0 ? a / lsm0 : 0};
}

orc::v1::Hydrostatics Describe(const DescribeContext& c, const hull::Waterplane& plane,
                               const hull::Point3* g) {
  const HullModel& model = *c.model;
  const orc::v1::LppRules& rules = *c.rules;
  const Flotation f = Float(model, plane, BeamAttenuation(rules, c.lsm0_m));
  const hull::Immersion& canoe = f.canoe;
  orc::v1::Hydrostatics h;
  auto* p = h.mutable_plane();
  p->set_heel_rad(plane.heel_rad);
  p->set_slope(plane.slope);
  p->set_height_m(plane.height_m);
  p->set_trim_rad(std::atan(plane.slope));
  h.set_water_density_kgm3(c.density_kgm3);
  h.set_volume_m3(f.volume);
  h.set_displacement_kg(f.volume * c.density_kgm3);
  h.set_canoe_volume_m3(canoe.volume);
  h.set_appendage_volume_m3(f.volume - canoe.volume);
  h.set_lcb_m(f.centre.x);
  h.set_tcb_m(f.centre.y);
  h.set_vcb_m(f.centre.z);
  const hull::Point3 cc = canoe.Centroid();
  h.set_canoe_lcb_m(cc.x);
  h.set_canoe_vcb_m(cc.z);
  h.set_lcf_m(canoe.Lcf());
  h.set_waterplane_area_m2(canoe.waterplane_area);
  const double lwl = canoe.x_aft - canoe.x_forward;
  h.set_lwl_m(lwl);
  h.set_x_waterline_forward_m(canoe.x_forward);
  h.set_x_waterline_aft_m(canoe.x_aft);
  h.set_bwl_m(canoe.max_chord);
  h.set_tc_m(canoe.max_depth);
  double tmax = canoe.max_depth;
  for (const hull::Immersion& a : f.appendages) tmax = std::max(tmax, a.max_depth);
  h.set_tmax_m(tmax);

  const BeamDepth bd = ComputeBeamDepth(canoe, rules.beam_depth());
  h.set_ams1_m2(bd.ams1_m2);
  h.set_ams2_m2(bd.ams2_m2);
  h.set_x_max_section_m(bd.x_ams1_m);
  h.set_b_m(bd.b_m);
  h.set_t_m(bd.t_m);
  h.set_btr(bd.btr);

  h.set_wetted_area_canoe_m2(model.mesh(0).WettedArea(plane));
  double wa = 0;
  for (int b = 1; b < model.bodies(); ++b) wa += model.mesh(b).WettedArea(plane);
  h.set_wetted_area_appendages_m2(wa);

  const double bwl = canoe.max_chord, tc = canoe.max_depth;
  if (lwl > 0 && bwl > 0 && tc > 0) h.set_cb(canoe.volume / (lwl * bwl * tc));
  if (bd.ams1_m2 > 0 && lwl > 0) h.set_cp(canoe.volume / (bd.ams1_m2 * lwl));
  if (bwl > 0 && tc > 0) h.set_cm(bd.ams1_m2 / (bwl * tc));
  if (lwl > 0 && bwl > 0) h.set_cwp(canoe.waterplane_area / (lwl * bwl));
  if (lwl > 0) {
    h.set_lcb_fraction((cc.x - canoe.x_forward) / lwl);
    h.set_lcf_fraction((h.lcf_m() - canoe.x_forward) / lwl);
    h.set_x_max_section_fraction((bd.x_ams1_m - canoe.x_forward) / lwl);
  }
  if (c.lengths && canoe.volume > 0) {
    *h.mutable_lengths() = ComputeLengths(model, f, c.lsm0_m, rules.lengths());
  }
  const double fb = AverageFreeboard(model.geometry(), plane, rules.stability());
  h.set_freeboard_average_m(fb);
  h.set_hull_side_area_m2(HullSideArea(fb, c.loa_m, rules.stability()));  // eqs 5.28, 5.30

  // Yaw asymmetry: centres of buoyancy of the two halves of the waterline.
  HalfMoments fwd, aft;
  SplitAt(canoe, 0.5 * (canoe.x_forward + canoe.x_aft), &fwd, &aft);
  if (fwd.area > 0 && aft.area > 0) {
    const double ef = fwd.eta / fwd.area, ea = aft.eta / aft.area;
    const double xf = fwd.x / fwd.area, xa = aft.x / aft.area;
    h.set_tcb_forward_m(ef);
    h.set_tcb_aft_m(ea);
    h.set_yaw_rad(std::atan2(ef - ea, xa - xf));
  }
  h.set_canoe_lateral_area_m2(CanoeLateralArea(model.geometry(), canoe, plane));
  h.set_canoe_mhsd_m(MhsdOfHullAndKeel(f, bd.btr, rules.beam_depth(), true).mhsd_m);
  h.set_mhsd_m(MhsdOfHullAndKeel(f, bd.btr, rules.beam_depth()).mhsd_m);
  if (f.volume > 0) {
    const double lcf = canoe.Lcf();
    h.set_bml_m((canoe.waterplane_xx - canoe.waterplane_area * lcf * lcf) / f.volume);
  }
  if (c.appendages != nullptr) {
    for (const orc::v1::Appendage& a : *c.appendages) {
      *h.add_appendage_states() = AppendageAt(model, a, plane);
      if (a.kind() == orc::v1::APPENDAGE_KIND_KEEL) {
        h.set_keel_root_depth_m(
            plane.Depth({0.5 * (a.x_forward_m() + a.x_aft_m()), 0, a.z_root_m()}));
      }
    }
  }
  if (g != nullptr) {
    const double gz = RightingArm(f, *g);
    h.set_gz_m(gz);
    h.set_righting_moment_nm(gz * f.volume * c.density_kgm3 * units::kGravity);
  }
  return h;
}

}  // namespace orc::lpp
