#include "lib/hydro/propeller.h"

#include <algorithm>
#include <cmath>

#include "lib/hydro/friction.h"

namespace orc::hydro {
namespace {

// The coefficient of a blade table for 2, 3 or 4-and-more blades.
double ByBlades(const google::protobuf::RepeatedField<double>& table, int blades) {
  const int i = std::clamp(blades, 2, 4) - 2;
  return table[std::min(i, table.size() - 1)];
}

double ShaftPipa(const PropellerData& p, const orc::v1::HydroPropellerRules& r) {
  const double s = std::sin(p.psa_rad);
  const double ipa = (r.shaft_base() + s * s * s) *
                         (p.psd_m * (p.esl_m - p.st2_m - p.phl_m) + p.st4_m * (p.st2_m + p.phl_m)) +
                     r.shaft_strut() * p.st1_m * (p.st5_m - p.st4_m / 2);  // eq 6.17
  double blades = 0;
  if (p.type == PropellerType::kSolid) {
    blades = ByBlades(r.solid_blades(), p.blades) * p.prd_m * p.prd_m;  // eqs 6.21-6.23
  } else {
    const double cap =
        p.type == PropellerType::kFolding ? r.folding_phd_psd_max() : r.feathering_phd_psd_max();
    const double phd = std::min(p.phd_m, cap * p.psd_m);
    const double d = r.hub_diameter_factor() * phd;
    blades = ByBlades(r.folding_hub(), p.blades) * d * d;  // eqs 6.18-6.20
  }
  const double pipa = ipa + blades;
  return p.esl_m < p.prd_m ? r.short_shaft_factor() * pipa : pipa;
}

double StrutPipa(const PropellerData& p, double length_m, const orc::v1::HydroPropellerRules& r) {
  const double st4 = std::min(p.st4_m, St4Limit(length_m, r));  // note 3, eq 6.30
  const double strut = r.strut_st1() * p.st1_m * (p.st5_m - r.strut_st4_half() * st4);
  if (p.type == PropellerType::kSolid) {
    return strut + ByBlades(r.solid_blades(), p.blades) * p.prd_m * p.prd_m;  // eqs 6.27-6.29
  }
  const double d = r.strut_hub_factor() * st4;
  return strut + ByBlades(r.strut_folding_hub(), p.blades) * d * d;  // eqs 6.24-6.26
}

double AperturePipa(const PropellerData& p, const orc::v1::HydroPropellerRules& r) {
  const double d = std::min({p.prd_m, p.apt_m / r.aperture_width(), p.aph_m / r.aperture_height(),
                             p.apb_m / r.aperture_width()});  // eqs 6.31-6.34: the least
  return r.aperture_factor() * d * d;
}

}  // namespace

double St4Limit(double length_m, const orc::v1::HydroPropellerRules& rules) {
  const double poly = Polynomial(rules.st4_limit_coefficients(), length_m);
  return std::max(std::min(poly, rules.st4_limit_max_m()), rules.st4_limit_min_m());
}

double Pipa(const PropellerData& prop, double length_m, const orc::v1::HydroPropellerRules& rules) {
  double pipa = 0;
  switch (prop.installation) {
    case PropellerInstallation::kNone:
    case PropellerInstallation::kTractor:  // 6.2.4: out of aperture, zero
      return 0;
    case PropellerInstallation::kShaft: pipa = ShaftPipa(prop, rules); break;
    case PropellerInstallation::kStrutDrive: pipa = StrutPipa(prop, length_m, rules); break;
    case PropellerInstallation::kInAperture: pipa = AperturePipa(prop, rules); break;
  }
  pipa = std::max(pipa, 0.0);  // a negative strut term (ST5 < ST4 / 2) gives no thrust
  return prop.twin ? rules.twin_factor() * pipa : pipa;
}

}  // namespace orc::hydro
