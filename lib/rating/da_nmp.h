#pragma once

#include <string>
#include <vector>

#include "proto/boat.pb.h"
#include "proto/polar.pb.h"
#include "proto/rated.pb.h"
#include "proto/rules_rating.pb.h"

namespace orc::rating {

// What da-nmp needs besides the polar, from the boat file, lpp.pb and rig.pb
// (lib/rating/da_nmp_input.h fills it from those files; tests fill it
// directly).
struct DaNmpInput {
  // boat.txtpb identity: DA applies in full to Cruiser/Racers complying with
  // IMS Appendix 1, and to boats older than 30 years (3.6).
  orc::v1::Division division = orc::v1::DIVISION_UNSPECIFIED;
  bool cruiser_racer_appendix1 = false;
  int age_year = 0;  // year of the age date
  // Non-manual power of 3.7 (orc::boat::NonManualPowerOf).
  bool nmp_rig = false;
  bool nmp_sheets = false;
  double loa_m = 0;  // LOA, for the 3.7 penalty
  // lpp.pb, sailing trim: IMS L, displacement volume, wetted area of hull
  // and appendages.
  double imsl_m = 0;
  double volume_m3 = 0;
  double wetted_surface_m2 = 0;
  // rig.pb, rated areas: mainsail + largest genoa (btgsa), mainsail +
  // largest spinnaker (runsa), mainsail + foretriangle 0.5 IG J (BSA).
  double beating_sail_area_m2 = 0;
  double running_sail_area_m2 = 0;
  double main_foretriangle_area_m2 = 0;
  // rig.pb: the RS assessment of 5.1.2 (Table 5.1), capped at 1.5 %.
  double rs_percent = 0;
  std::vector<orc::v1::RsAssessmentItem> rs_items;

  // "" when usable; else "field: what — expected".
  std::string Problem() const;
};

struct DaNmpOptions {
  // Dynamic Allowance by the rule (3.6), or forced on or off for studies of
  // the rule; kByRule for certificates.
  enum class Da { kByRule, kAlways, kNever };
  Da da = Da::kByRule;

  bool IsValid(std::string* why) const;
};

// The rated polar (3.6.2): every speed of the solver's best polar, the beat
// and run optima included, times (1 + RS %)(1 + NMP %), then divided by
// (1 + DA credit %) at its wind and angle when DA applies. The credit fades
// from the solver's optimum angles, so the rated polar's own VMG optimum
// may sit a fraction of a degree wider, with a credit a hair below full. The displayed DA
// is 100 (GPH credited / GPH uncredited - 1), both GPH of the polar after RS
// and NMP. The polar is checked first (CheckPolar; InputError naming
// polar_path); warnings (unconverged solver points) are returned through
// warnings. The polar's producing tool and its own warnings are kept in the
// result (polar_tool, polar_warnings) for the certificate.
orc::v1::Rated RunDaNmp(const DaNmpOptions& options, const DaNmpInput& input,
                        const orc::v1::Polar& polar, const orc::v1::RatingRules& rules,
                        const std::string& polar_path, std::vector<std::string>* warnings);

// Whether DA applies (3.6) and why.
orc::v1::DaApplication DaApplicationOf(const DaNmpInput& input, const orc::v1::RatingRules& rules);

}  // namespace orc::rating
