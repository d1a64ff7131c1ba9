#include "lib/rating/rules_check.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/rating/allowance_table.h"

namespace orc::rating {
namespace {

using orc::v1::RatingRules;
namespace pb = google::protobuf;

[[noreturn]] void Fail(const std::string& field, const std::string& what) {
  throw InputError("rules data: rating." + field + ": " + what);
}

void Positive(double value, const std::string& field) {
  if (!(value > 0)) Fail(field, "is " + FormatNumber(value) + " — expected a positive number");
}

void Increasing(const pb::RepeatedField<double>& values, double lo, double hi,
                const std::string& field) {
  if (values.empty()) Fail(field, "is empty — expected at least one value");
  for (int i = 0; i < values.size(); ++i) {
    if (!(values[i] > lo && values[i] <= hi) || (i > 0 && values[i] <= values[i - 1])) {
      Fail(field + "[" + std::to_string(i) + "]",
           "is " + FormatNumber(values[i]) + " — expected strictly increasing values in (" +
               FormatNumber(lo) + ", " + FormatNumber(hi) + "]");
    }
  }
}

bool Contains(const pb::RepeatedField<double>& values, double x) {
  return std::any_of(values.begin(), values.end(),
                     [&](double v) { return std::abs(v - x) < 1e-6; });
}

// A column of the table; course rules may use only the measured rows.
void CheckColumn(const RatingRules& rules, const std::string& name, bool measured_only,
                 const std::string& field) {
  auto column = ParseColumn(name);
  const char* expected =
      measured_only
          ? " — expected Beat, Run, R<fixed angle> or DW<straight-line angle>"
          : " — expected Beat, Run, R<fixed angle>, DW<straight-line angle>, WL, CR or OC";
  if (!column) Fail(field, "unknown column " + Quote(name) + expected);
  using Kind = Column::Kind;
  if (column->kind == Kind::kFixedAngle && !Contains(rules.fixed_angles_deg(), column->twa_deg)) {
    Fail(field, "column " + Quote(name) + " is not among fixed_angles_deg" + expected);
  }
  if (column->kind == Kind::kStraightLine &&
      !Contains(rules.straight_line_angles_deg(), column->twa_deg)) {
    Fail(field, "column " + Quote(name) + " is not among straight_line_angles_deg" + expected);
  }
  bool course = column->kind == Kind::kWindwardLeeward || column->kind == Kind::kAllPurpose ||
                column->kind == Kind::kCoastal;
  if (measured_only && course) Fail(field, "column " + Quote(name) + expected);
}

void CheckWind(const RatingRules& rules, double tws_kt, const std::string& field) {
  if (!Contains(rules.certificate_wind_speeds_kt(), tws_kt)) {
    Fail(field, FormatNumber(tws_kt) +
                    " kt is not a wind speed of the table — expected one of "
                    "certificate_wind_speeds_kt");
  }
}

void CheckTerms(const RatingRules& rules, const pb::RepeatedPtrField<orc::v1::AllowanceTerm>& terms,
                const std::string& field) {
  if (terms.empty()) Fail(field, "has no terms — expected weighted allowances");
  for (int i = 0; i < terms.size(); ++i) {
    const std::string at = field + ".terms[" + std::to_string(i) + "]";
    CheckColumn(rules, terms[i].column(), false, at + ".column");
    CheckWind(rules, terms[i].wind_speed_kt(), at + ".wind_speed_kt");
  }
}

void CheckCourse(const RatingRules& rules, const orc::v1::CourseRule& rule,
                 const std::string& field) {
  for (double tws : rules.certificate_wind_speeds_kt()) {
    int found = 0;
    for (int i = 0; i < rule.at_size(); ++i) {
      if (std::abs(rule.at(i).wind_speed_kt() - tws) >= 1e-6) continue;
      ++found;
      const std::string at = field + ".at[" + std::to_string(i) + "]";
      if (rule.at(i).terms().empty()) Fail(at, "has no terms — expected weighted allowances");
      for (int j = 0; j < rule.at(i).terms_size(); ++j) {
        CheckColumn(rules, rule.at(i).terms(j).column(), true,
                    at + ".terms[" + std::to_string(j) + "].column");
      }
    }
    if (found != 1) {
      Fail(field, std::to_string(found) + " entries for " + FormatNumber(tws) +
                      " kt — expected exactly one per certificate wind speed");
    }
  }
}

void CheckSingle(const RatingRules& rules, const orc::v1::SingleNumberRule& rule,
                 const std::string& field) {
  CheckTerms(rules, rule.terms(), field);
}

void CheckTriple(const RatingRules& rules, const orc::v1::TripleNumberRule& rule,
                 const std::string& field) {
  CheckSingle(rules, rule.low(), field + ".low");
  CheckSingle(rules, rule.medium(), field + ".medium");
  CheckSingle(rules, rule.high(), field + ".high");
}

void CheckDa(const orc::v1::DynamicAllowanceRules& da) {
  for (const char* name : {"btgsa/vol", "runsa/vol", "btgsa/ws", "runsa/ws", "L/vol"}) {
    int count = 0;
    for (int i = 0; i < da.ratios_size(); ++i) {
      const auto& r = da.ratios(i);
      if (r.name() != name) continue;
      ++count;
      const std::string at = "da.ratios[" + std::to_string(i) + "]";
      if (!(r.max_credit_percent() >= 0)) Fail(at, "max_credit_percent is negative");
      // eq 3.20's denominator at L = 0 and its slope must not both vanish.
      if (r.racer_slope() == r.cruiser_slope() && r.racer_intercept() == r.cruiser_intercept()) {
        Fail(at, "racer and cruiser lines coincide — expected distinct boundary lines");
      }
    }
    if (count != 1) {
      Fail("da.ratios", std::to_string(count) + " entries named " + Quote(name) +
                            " — expected exactly one of each of the five ratios of 3.6.1");
    }
  }
  Positive(da.sail_area_volume_exponent(), "da.sail_area_volume_exponent");
  Positive(da.length_volume_exponent(), "da.length_volume_exponent");
  if (!(da.beating_zero_twa_deg() > 0 && da.beating_zero_twa_deg() < 180)) {
    Fail("da.beating_zero_twa_deg", "expected an angle in (0, 180) deg");
  }
  if (!(da.running_zero_twa_deg() > 0 && da.running_zero_twa_deg() < 180)) {
    Fail("da.running_zero_twa_deg", "expected an angle in (0, 180) deg");
  }
  Positive(da.blend_lower_tws_kt(), "da.blend_lower_tws_kt");
  if (!(da.blend_upper_tws_kt() > da.blend_lower_tws_kt())) {
    Fail("da.blend_upper_tws_kt", "expected more than blend_lower_tws_kt");
  }
  if (!(da.blend_volume_zero_tws_kt() >= 0 &&
        da.blend_volume_zero_tws_kt() <= da.blend_lower_tws_kt())) {
    Fail("da.blend_volume_zero_tws_kt", "expected a wind in [0, blend_lower_tws_kt]");
  }
  if (da.older_than_years() <= 0)
    Fail("da.older_than_years", "expected a positive number of years");
}

}  // namespace

void CheckRatingRules(const RatingRules& rules) {
  if (rules.rating_year() <= 0) Fail("rating_year", "expected the year of the rule");
  Increasing(rules.certificate_wind_speeds_kt(), 0, 100, "certificate_wind_speeds_kt");
  Increasing(rules.fixed_angles_deg(), 0, 180, "fixed_angles_deg");
  Increasing(rules.straight_line_angles_deg(), 0, 180, "straight_line_angles_deg");
  Positive(rules.continuous_polar_step_deg(), "continuous_polar_step_deg");
  Positive(rules.polar_max_angle_step_deg(), "polar_max_angle_step_deg");
  Positive(rules.tot_numerator_s_per_nm(), "tot_numerator_s_per_nm");
  CheckCourse(rules, rules.windward_leeward(), "windward_leeward");
  CheckCourse(rules, rules.coastal(), "coastal");
  CheckSingle(rules, rules.all_purpose(), "all_purpose");
  CheckSingle(rules, rules.windward_leeward_single(), "windward_leeward_single");
  CheckSingle(rules, rules.coastal_single(), "coastal_single");
  CheckSingle(rules, rules.predominantly_upwind(), "predominantly_upwind");
  CheckSingle(rules, rules.predominantly_downwind(), "predominantly_downwind");
  CheckTriple(rules, rules.triple_offshore(), "triple_offshore");
  CheckTriple(rules, rules.triple_inshore(), "triple_inshore");

  const auto& gph = rules.gph();
  CheckColumn(rules, gph.column(), false, "gph.column");
  if (gph.wind_average().empty())
    Fail("gph.wind_average", "is empty — expected the weights of 8.1.2");
  if (gph.winds().empty()) Fail("gph.winds", "is empty — expected the GPH winds (8 and 12 kt)");
  for (int i = 0; i < gph.winds_size(); ++i) {
    for (const auto& p : gph.wind_average()) {
      if (gph.winds(i).wind_speed_kt() + p.offset_kt() < -1e-6) {
        Fail("gph.winds[" + std::to_string(i) + "]", "the averaging reaches below 0 kt");
      }
    }
  }

  const auto& cdl = rules.cdl();
  CheckColumn(rules, cdl.column(), true, "cdl.column");
  CheckWind(rules, cdl.wind_speed_kt(), "cdl.wind_speed_kt");
  Positive(cdl.froude_number(), "cdl.froude_number");
  Positive(cdl.gravity_ms2(), "cdl.gravity_ms2");
  Positive(cdl.knot_ms(), "cdl.knot_ms");

  const auto& r = rules.rounding();
  Positive(r.allowance_s_per_nm(), "rounding.allowance_s_per_nm");
  Positive(r.tot(), "rounding.tot");
  Positive(r.cdl_m(), "rounding.cdl_m");
  Positive(r.angle_deg(), "rounding.angle_deg");
  Positive(r.percent(), "rounding.percent");
  Positive(r.speed_kt(), "rounding.speed_kt");

  CheckDa(rules.da());

  const auto& nmp = rules.nmp();
  if (!(nmp.long_loa_m() > nmp.short_loa_m() && nmp.short_loa_m() > 0)) {
    Fail("nmp.long_loa_m", "expected 0 < short_loa_m < long_loa_m");
  }

  const auto& s = rules.scoring();
  Positive(s.pcs_min_wind_kt(), "scoring.pcs_min_wind_kt");
  if (!(s.pcs_max_wind_kt() > s.pcs_min_wind_kt())) {
    Fail("scoring.pcs_max_wind_kt", "expected more than pcs_min_wind_kt");
  }
  if (!(s.triple_high_from_kt() > s.triple_low_below_kt())) {
    Fail("scoring.triple_high_from_kt", "expected more than triple_low_below_kt");
  }
}

}  // namespace orc::rating
