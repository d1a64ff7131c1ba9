#include "lib/lpp/movable_ballast.h"

#include <cmath>
#include <memory>

#include "lib/core/units.h"

namespace orc::lpp {

hull::HullGeometry CantKeel(const hull::HullGeometry& geometry, double cant_rad, double pivot_z) {
  hull::HullGeometry out = geometry;
  // Clockwise in (y, z) by the cant: the tip (0, -d) goes to (-d sin, -d cos).
  const double c = std::cos(cant_rad), s = std::sin(-cant_rad);
  auto rotate = [&](hull::Point2* p) {
    const double y = p->y, z = p->z - pivot_z;
    p->y = y * c - z * s;
    p->z = pivot_z + y * s + z * c;
  };
  for (hull::SectionStation& st : out.stations) {
    for (hull::Piece& piece : st.pieces) {
      if (out.bodies[size_t(piece.body)].kind != hull::BodyKind::kKeel) continue;
      for (hull::Point2& p : piece.contour) rotate(&p);
      for (hull::Point2& p : piece.surface) rotate(&p);
      for (hull::Point2& p : piece.offsets) rotate(&p);
      piece.bottom_z = piece.top_z = piece.contour.empty() ? 0 : piece.contour[0].z;
      for (const hull::Point2& p : piece.contour) {
        piece.bottom_z = std::min(piece.bottom_z, p.z);
        piece.top_z = std::max(piece.top_z, p.z);
      }
    }
  }
  return out;
}

BallastedLoading LoadBallast(const BallastContext& c, const LppInputs& inputs,
                             const orc::v1::Appendage* keel, const orc::v1::StabilityRules& rules,
                             const BallastSetting& setting) {
  BallastedLoading out;
  const Loading& sailing = *c.sailing;
  double mass = sailing.volume_m3 * sailing.density_kgm3;
  hull::Point3 moment{mass * sailing.g.x, mass * sailing.g.y, mass * sailing.g.z};
  hull::Point3 water{0, 0, 0}, moved{0, 0, 0};  // mass moments
  auto add = [&](hull::Point3* at, double m, double x, double y, double z) {
    *at = {at->x + m * x, at->y + m * y, at->z + m * z};
    moment = {moment.x + m * x, moment.y + m * y, moment.z + m * z};
  };
  if (setting.tanks) {
    for (const WaterBallastInput& wb : inputs.water_ballast) {
      const double m = wb.volume_m3 * wb.density_kgm3;
      const double x = wb.x_m ? *wb.x_m : rules.water_ballast_lcg_loa() * c.loa_m;
      const double z = wb.z_m ? *wb.z_m
                              : c.sailing_plane.Offset(x) +
                                    rules.water_ballast_vcg_freeboard_aft() * c.freeboard_aft_m;
      const double arm = wb.arm_m ? *wb.arm_m : rules.water_ballast_arm_crew_arm() * c.crew_arm_m;
      const double y = setting.tanks_to_windward ? -arm : 0.0;
      mass += m;
      out.water_kg += m;
      add(&water, m, x, y, z);
      if (y != 0) {
        out.moved_kg += m;
        moved = {moved.x + m * x, moved.y + m * y, moved.z + m * z};
      }
    }
  }
  out.model = c.model;
  if (setting.keel_canted && inputs.canting_keel) {
    const CantingKeelInput& ck = *inputs.canting_keel;
    const double a = ck.max_cant_rad;
    const double pivot = ck.pivot_z_m ? *ck.pivot_z_m : keel->z_root_m();
    const double bulb_z =
        ck.bulb_cg_z_m ? *ck.bulb_cg_z_m
                       : c.sailing_plane.Offset(keel->lcb_m()) - keel->strips(0).mean_depth_m();
    const double x = keel ? keel->lcb_m() : sailing.g.x;
    // The bulb and the fin swing up and to port about the pivot: their
    // weight was in the sailing trim at the centreline, so only the change
    // enters the loading's moment.
    for (auto [m, d] : {std::pair{ck.bulb_mass_kg, pivot - bulb_z},
                        std::pair{ck.fin_mass_kg, 0.5 * (pivot - bulb_z)}}) {
      moment.y -= m * d * std::sin(a);
      moment.z += m * d * (1.0 - std::cos(a));
      out.moved_kg += m;
      moved = {moved.x + m * x, moved.y + m * (-d * std::sin(a)),
               moved.z + m * (pivot - d * std::cos(a))};
    }
    out.canted =
        std::make_unique<HullModel>(CantKeel(c.model->geometry(), a, pivot), c.mesh_samples);
    out.model = out.canted.get();
  }
  if (out.water_kg > 0)
    out.water = {water.x / out.water_kg, water.y / out.water_kg, water.z / out.water_kg};
  if (out.moved_kg > 0)
    out.moved = {moved.x / out.moved_kg, moved.y / out.moved_kg, moved.z / out.moved_kg};
  out.loading = sailing;
  out.loading.volume_m3 = mass / sailing.density_kgm3;
  out.loading.g = {moment.x / mass, moment.y / mass, moment.z / mass};
  return out;
}

std::vector<orc::v1::RightingArm> BallastedCurve(const BallastContext& c, const BallastedLoading& b,
                                                 const std::vector<double>& heels,
                                                 std::vector<std::string>* warnings) {
  const Equilibrium upright =
      SolveFreeTrim(*b.model, c.sailing_plane, b.loading.volume_m3, b.loading.g);
  return RightingArmCurve(*b.model, upright.flotation.plane, b.loading, heels, warnings);
}

orc::v1::BallastedStability BallastedStabilityOf(const BallastContext& c, const LppInputs& inputs,
                                                 const orc::v1::Appendage* keel,
                                                 const orc::v1::StabilityRules& rules,
                                                 std::vector<std::string>* warnings) {
  orc::v1::BallastedStability out;
  const BallastedLoading b = LoadBallast(c, inputs, keel, rules, {true, true, true});
  if (inputs.canting_keel) out.set_cant_rad(inputs.canting_keel->max_cant_rad);
  if (b.moved_kg > 0) {
    out.set_mass_kg(b.moved_kg);
    out.set_x_m(b.moved.x);
    out.set_arm_m(-b.moved.y);
    out.set_z_m(b.moved.z);
  }
  std::vector<double> heels;
  const int n = int(std::lround(2 * units::kPi / c.step_rad));
  for (int i = 0; i <= n; ++i) heels.push_back(-units::kPi + 2 * units::kPi * i / n);
  for (const auto& r : BallastedCurve(c, b, heels, warnings)) *out.add_curve() = r;
  if (inputs.canting_keel && !inputs.water_ballast.empty()) {
    const BallastedLoading dry = LoadBallast(c, inputs, keel, rules, {false, true, true});
    std::vector<double> half(heels.begin() + n / 2, heels.end());
    for (const auto& r : BallastedCurve(c, dry, half, warnings)) *out.add_keel_canted_curve() = r;
  }
  return out;
}

}  // namespace orc::lpp
