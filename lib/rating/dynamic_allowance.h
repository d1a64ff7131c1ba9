#pragma once

#include <vector>

#include "proto/rated.pb.h"
#include "proto/rules_rating.pb.h"

namespace orc::rating {

// The yacht's measures the five ratios of 3.6.1 are made of.
struct DaMeasures {
  double imsl_m = 0;                     // IMS L
  double volume_m3 = 0;                  // displacement volume, sailing trim
  double wetted_surface_m2 = 0;          // ws
  double beating_sail_area_m2 = 0;       // btgsa: mainsail + genoa
  double running_sail_area_m2 = 0;       // runsa: mainsail + spinnaker
  double main_foretriangle_area_m2 = 0;  // BSA: mainsail + foretriangle
};

// The five credits of eq 3.20, in the rules' order of ratios: Credit =
// MaxCredit (racer line - RATIO) / (racer line - cruiser line), the lines
// slope x L + intercept, held within [0, MaxCredit]. The ratios:
// btgsa/vol is BSA / vol^(2/3) (3.6.1: "BSA/Volume Credit is calculated with
// Sail Area = Mainsail + foretriangle"), runsa/vol runsa / vol^(2/3),
// btgsa/ws btgsa / ws, runsa/ws runsa / ws, L/vol L / vol^(1/3) (exponents
// from the rules data).
std::vector<orc::v1::DaRatioCredit> DaCredits(const orc::v1::DynamicAllowanceRules& rules,
                                              const DaMeasures& measures);

// The credit, percent, at a true wind speed and angle (3.6.1): the beating
// credit (eq 3.21) in full up to the beat angle and falling linearly to
// zero at beating_zero_twa; the running credit (eq 3.22) in full from the
// run angle and falling to zero at running_zero_twa; the L/vol credit at
// every angle.
class DaCreditField {
 public:
  DaCreditField(const orc::v1::DynamicAllowanceRules& rules,
                const std::vector<orc::v1::DaRatioCredit>& credits);

  // eq 3.21, 3.22 at a wind: wetted-area credit x (upper - TWS)/(upper -
  // lower) + volume credit x TWS/upper, TWS held within [lower, upper].
  double Beating(double tws_kt) const;
  double Running(double tws_kt) const;
  double At(double tws_kt, double twa_rad, double beat_twa_rad, double run_twa_rad) const;

 private:
  double Credit(const char* name) const;
  double Blend(double wetted, double volume, double tws_kt) const;

  orc::v1::DynamicAllowanceRules rules_;
  std::vector<orc::v1::DaRatioCredit> credits_;
};

}  // namespace orc::rating
