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

orc::v1::BallastedStability BallastedStabilityOf(const BallastContext& c, const LppInputs& inputs,
                                                 const orc::v1::Appendage* keel,
                                                 const orc::v1::StabilityRules& rules,
                                                 std::vector<std::string>* warnings) {
  orc::v1::BallastedStability out;
  const Loading& sailing = *c.sailing;
  double mass = sailing.volume_m3 * sailing.density_kgm3;
  hull::Point3 moment{mass * sailing.g.x, mass * sailing.g.y, mass * sailing.g.z};
  double moved = 0;
  hull::Point3 moved_at{0, 0, 0};  // mass moment of what moved, at its final place
  auto add = [&](double m, double x, double y, double z) {
    moved += m;
    moved_at = {moved_at.x + m * x, moved_at.y + m * y, moved_at.z + m * z};
  };
  for (const WaterBallastInput& wb : inputs.water_ballast) {
    const double m = wb.volume_m3 * wb.density_kgm3;
    const double x = wb.x_m ? *wb.x_m : rules.water_ballast_lcg_loa() * c.loa_m;
    const double z = wb.z_m ? *wb.z_m
                            : c.sailing_plane.Offset(x) +
                                  rules.water_ballast_vcg_freeboard_aft() * c.freeboard_aft_m;
    const double arm = wb.arm_m ? *wb.arm_m : rules.water_ballast_arm_crew_arm() * c.crew_arm_m;
    mass += m;
    moment = {moment.x + m * x, moment.y - m * arm, moment.z + m * z};
    add(m, x, -arm, z);
  }
  const HullModel* model = c.model;
  std::unique_ptr<HullModel> canted;
  if (inputs.canting_keel) {
    const CantingKeelInput& ck = *inputs.canting_keel;
    const double a = ck.max_cant_rad;
    const double pivot = ck.pivot_z_m ? *ck.pivot_z_m : keel->z_root_m();
    const double bulb_z =
        ck.bulb_cg_z_m ? *ck.bulb_cg_z_m
                       : c.sailing_plane.Offset(keel->lcb_m()) - keel->strips(0).mean_depth_m();
    const double x = keel ? keel->lcb_m() : sailing.g.x;
    // The bulb and the fin swing up and to port about the pivot.
    for (auto [m, d] : {std::pair{ck.bulb_mass_kg, pivot - bulb_z},
                        std::pair{ck.fin_mass_kg, 0.5 * (pivot - bulb_z)}}) {
      moment.y -= m * d * std::sin(a);
      moment.z += m * d * (1.0 - std::cos(a));
      add(m, x, -d * std::sin(a), pivot - d * std::cos(a));
    }
    canted = std::make_unique<HullModel>(CantKeel(model->geometry(), a, pivot), c.mesh_samples);
    model = canted.get();
    out.set_cant_rad(a);
  }
  if (moved > 0) {
    out.set_mass_kg(moved);
    out.set_x_m(moved_at.x / moved);
    out.set_arm_m(-moved_at.y / moved);
    out.set_z_m(moved_at.z / moved);
  }
  Loading loaded = sailing;
  loaded.volume_m3 = mass / sailing.density_kgm3;
  loaded.g = {moment.x / mass, moment.y / mass, moment.z / mass};
  const Equilibrium upright = SolveFreeTrim(*model, c.sailing_plane, loaded.volume_m3, loaded.g);
  std::vector<double> heels;
  const int n = int(std::lround(2 * units::kPi / c.step_rad));
  for (int i = 0; i <= n; ++i) heels.push_back(-units::kPi + 2 * units::kPi * i / n);
  for (const auto& r : RightingArmCurve(*model, upright.flotation.plane, loaded, heels, warnings)) {
    *out.add_curve() = r;
  }
  return out;
}

}  // namespace orc::lpp
