#pragma once

#include <span>

#include "lib/hydro/parameters.h"
#include "proto/rules_hydro.pb.h"

// Hydrodynamic forces of lifting foils and DSS (3.5, eqs 3.9-3.13, 3.16-3.19).

namespace orc::hydro {

struct FoilForces {
  double side_force_n = 0;      // towards windward (eq 3.10), subtracted in eq 3.15
  double vertical_force_n = 0;  // up (eqs 3.11, 3.16)
  double roll_moment_nm =
      0;  // of the vertical force, about the centreline at the waterplane, righting positive
  double induced_drag_n = 0;  // eqs 3.12-3.13
};

// The foils at lift coefficient cl (capped at 0.9), dynamic head q and heel
// (leeward side down), each lifting along its normal rotated with the heel.
FoilForces FoilLoads(std::span<const FoilGeometry> foils, double cl, double q_pa, double heel_rad,
                     const orc::v1::HydroFoilRules& rules);

// Eq 3.19: the lift coefficient at which the foils carry the weight at
// dynamic head q and heel (infinite when they cannot lift).
double FlyingCl(std::span<const FoilGeometry> foils, double weight_n, double q_pa, double heel_rad);

// Eq 3.18: the speed at which the foils' horizontal area carries the weight
// at the largest lift coefficient (infinite without horizontal area).
double TakeoffSpeed(std::span<const FoilGeometry> foils, double weight_n, double water_density_kgm3,
                    const orc::v1::HydroFoilRules& rules);

}  // namespace orc::hydro
