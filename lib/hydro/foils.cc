#include "lib/hydro/foils.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lib/core/units.h"

namespace orc::hydro {

FoilForces FoilLoads(std::span<const FoilGeometry> foils, double cl, double q_pa, double heel_rad,
                     const orc::v1::HydroFoilRules& rules) {
  FoilForces f;
  const double c = std::min(cl, rules.cl_max());
  const double cos_h = std::cos(heel_rad), sin_h = std::sin(heel_rad);
  for (const FoilGeometry& foil : foils) {
    const double lift = c * q_pa * foil.area_m2;  // eq 3.9
    // Boat axes (y to leeward, z up) rotated by the heel into the water's.
    const double ny = foil.normal_y * cos_h + foil.normal_z * sin_h;
    const double nz = -foil.normal_y * sin_h + foil.normal_z * cos_h;
    const double py = foil.centre_y_m * cos_h + foil.centre_z_m * sin_h;
    const double fy = lift * ny, fz = lift * nz;  // eqs 3.10-3.11 (fy to leeward)
    f.side_force_n -= fy;
    f.vertical_force_n += fz;
    // 3.5.2: the foils right the boat by their vertical force applied to
    // leeward; their side force is part of FHA, whose moment eq 3.5 takes
    // at RM4 (counted here as well, it would be counted twice). The arm is
    // the horizontal distance from the centreplane at the waterline, as
    // 3.5.3 places the foils "at some transverse distance from the
    // centerplane"; the heeled centre of gravity's own offset is not in
    // the text (about 3 % of foil9's foil moment at 20 deg of heel).
    f.roll_moment_nm += py * fz;
    const double aspect =
        2 * std::pow(rules.span_factor() * foil.span_m, 2) / foil.area_m2;    // eq 3.13
    f.induced_drag_n += c * c * q_pa * foil.area_m2 / (units::kPi * aspect);  // eq 3.12
  }
  return f;
}

double FlyingCl(std::span<const FoilGeometry> foils, double weight_n, double q_pa,
                double heel_rad) {
  double lift_area = 0;  // vertical lift per unit CL and q
  for (const FoilGeometry& foil : foils) {
    lift_area +=
        foil.area_m2 * (-foil.normal_y * std::sin(heel_rad) + foil.normal_z * std::cos(heel_rad));
  }
  if (!(lift_area > 0 && q_pa > 0)) return std::numeric_limits<double>::infinity();
  return weight_n / (q_pa * lift_area);
}

double TakeoffSpeed(std::span<const FoilGeometry> foils, double weight_n, double water_density_kgm3,
                    const orc::v1::HydroFoilRules& rules) {
  double horizontal = 0;  // A_xfoil: projection on the waterplane, upright
  for (const FoilGeometry& foil : foils) horizontal += foil.area_m2 * std::max(foil.normal_z, 0.0);
  if (!(horizontal > 0)) return std::numeric_limits<double>::infinity();
  return std::sqrt(weight_n / (0.5 * water_density_kgm3 * rules.cl_max() * horizontal));
}

}  // namespace orc::hydro
