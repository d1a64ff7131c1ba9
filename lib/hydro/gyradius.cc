#include "lib/hydro/gyradius.h"

#include <algorithm>
#include <cmath>

namespace orc::hydro {
namespace {

// The change of GYR when a mass moment m d^2 (kg m^2) is added to the pitch
// inertia Delta KYY^2 (the text gives no formula for items 1-2 and the
// anchor allowance; this is the pitch inertia they describe).
double InertiaIncrement(double kyy_m, double lsmh_m, double displacement_kg, double moment_kgm2) {
  const double k2 = std::max(kyy_m * kyy_m + moment_kgm2 / displacement_kg, 0.0);
  return (std::sqrt(k2) - kyy_m) / lsmh_m;
}

}  // namespace

GyradiusTerms Gyradius(const GyradiusInputs& in, double lsm1_m, double lsm4_m,
                       double displacement_kg, double imsl_coefficient, double water_density_kgm3,
                       const orc::v1::HydroGyradiusRules& r) {
  GyradiusTerms t;
  t.lsmh_m = imsl_coefficient * (2 * lsm1_m + lsm4_m);  // eq 6.76
  t.kyy_m = r.kyy_factor() * (lsm4_m + t.lsmh_m) / 2;   // eq 6.75
  t.base = t.kyy_m / t.lsmh_m;

  // Items 1-2: the mast and rigging as used against the default aluminium
  // rig, heights above the sailing waterplane (the pitch axis taken there),
  // the adjustment halved since 2019.
  const double h = in.mast_rigging_vcg_m + in.hbi_m;
  const double h0 = in.default_mast_rigging_vcg_m + in.hbi_m;
  const double moment = in.mast_rigging_kg * h * h - in.default_mast_rigging_kg * h0 * h0;
  t.mast = r.mast_factor() * InertiaIncrement(t.kyy_m, t.lsmh_m, displacement_kg, moment);

  if (!in.mast_measured) {  // item 3
    const int count = in.spreader_sets + in.inner_forestays + in.running_backstay_pairs;
    t.rig_count = r.rig_count_step() * std::max(r.rig_count_base() - count, 0.0);
  }
  if (in.mizzen) t.mizzen = r.mizzen();                       // item 4
  if (in.carbon_rudder) t.carbon_rudder = r.carbon_rudder();  // item 6
  if (in.light_lifelines) t.lifelines = r.light_lifelines();  // item 9

  // Items 5, 7, 8: accommodation, reduced with sail area / volume, L in m.
  const double adj = (in.forward_accommodation ? r.forward_accommodation() : 0) +
                     (in.cruiser_racer_appendix1 ? r.cruiser_racer() : 0);
  if (adj > 0) {
    const double sa_vol =
        in.sail_area_m2 / std::pow(displacement_kg / water_density_kgm3, 2.0 / 3.0);
    const double share = std::clamp(
        (r.acc_a() * t.lsmh_m + r.acc_b() - sa_vol) / (r.acc_c() * t.lsmh_m + r.acc_d()), 0.0, 1.0);
    t.accommodation = adj * share;
  }

  // Cruiser/Racer allowance: anchor and chain in the forward 30 % of the
  // boat, their pitch inertia about the centre of gravity, at most 0.013.
  if (in.cruiser_racer_division && in.anchor_chain_kg > 0 &&
      in.anchor_chain_x_m <= r.anchor_forward_fraction() * in.loa_m) {
    const double d = in.lcg_x_m - in.anchor_chain_x_m;
    t.anchor =
        std::min(InertiaIncrement(t.kyy_m, t.lsmh_m, displacement_kg, in.anchor_chain_kg * d * d),
                 r.anchor_max());
  }
  t.gyr = t.base + t.mast + t.rig_count + t.mizzen + t.accommodation + t.carbon_rudder +
          t.lifelines + t.anchor;  // eq 6.77
  return t;
}

}  // namespace orc::hydro
