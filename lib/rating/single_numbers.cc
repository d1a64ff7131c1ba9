#include "lib/rating/single_numbers.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/rating/allowance_table.h"

namespace orc::rating {
namespace {

using orc::v1::RatingRules;
using orc::v1::TimeAllowances;

constexpr double kWindTolerance = 1e-6;  // kt

orc::v1::SingleNumber Single(const RatingRules& rules, const TimeAllowances& table,
                             const orc::v1::SingleNumberRule& rule) {
  return MakeSingleNumber(rules, WeightedSum(table, rule.terms()));
}

orc::v1::TripleNumber Triple(const RatingRules& rules, const TimeAllowances& table,
                             const orc::v1::TripleNumberRule& rule) {
  orc::v1::TripleNumber triple;
  *triple.mutable_low() = Single(rules, table, rule.low());
  *triple.mutable_medium() = Single(rules, table, rule.medium());
  *triple.mutable_high() = Single(rules, table, rule.high());
  return triple;
}

}  // namespace

orc::v1::SingleNumber MakeSingleNumber(const RatingRules& rules, double tod_s_per_nm) {
  Check(tod_s_per_nm > 0, "a Time-on-Distance number that is not positive");
  orc::v1::SingleNumber number;
  number.set_tod_s_per_nm(tod_s_per_nm);
  number.set_tot(rules.tot_numerator_s_per_nm() / tod_s_per_nm);  // eq 8.3, 8.4
  return number;
}

double ClassDivisionLength(const RatingRules& rules, const TimeAllowances& table, double imsl_m) {
  const orc::v1::CdlRule& cdl = rules.cdl();
  auto column = ParseColumn(cdl.column());
  Check(column.has_value(), "unchecked rules: cdl.column");
  const double up = At(table, *column, cdl.wind_speed_kt());
  const double vmg_ms = 3600.0 / up * cdl.knot_ms();  // 8.2.4: VMG_UP12
  const double fn = cdl.froude_number();
  const double rated_length_m = vmg_ms * vmg_ms / (fn * fn * cdl.gravity_ms2());  // RL
  return (imsl_m + rated_length_m) / 2;                                           // eq 8.5
}

orc::v1::Scoring ScoringFromAllowances(const RatingRules& rules, const TimeAllowances& table,
                                       double imsl_m) {
  orc::v1::Scoring scoring;
  *scoring.mutable_all_purpose() = Single(rules, table, rules.all_purpose());
  *scoring.mutable_windward_leeward() = Single(rules, table, rules.windward_leeward_single());
  *scoring.mutable_coastal() = Single(rules, table, rules.coastal_single());
  *scoring.mutable_predominantly_upwind() = Single(rules, table, rules.predominantly_upwind());
  *scoring.mutable_predominantly_downwind() = Single(rules, table, rules.predominantly_downwind());
  *scoring.mutable_triple_offshore() = Triple(rules, table, rules.triple_offshore());
  *scoring.mutable_triple_inshore() = Triple(rules, table, rules.triple_inshore());
  scoring.set_cdl_m(ClassDivisionLength(rules, table, imsl_m));
  return scoring;
}

std::vector<double> GphWinds(const orc::v1::GphRule& rule) {
  std::vector<double> winds;
  for (const auto& at : rule.winds()) {
    for (const auto& p : rule.wind_average()) {
      double w = at.wind_speed_kt() + p.offset_kt();
      if (w <= kWindTolerance) continue;
      bool known = std::any_of(winds.begin(), winds.end(),
                               [&](double x) { return std::abs(x - w) < kWindTolerance; });
      if (!known) winds.push_back(w);
    }
  }
  std::sort(winds.begin(), winds.end());
  return winds;
}

double GeneralPurposeHandicap(const orc::v1::GphRule& rule, const std::vector<WindAllowance>& cr) {
  // Boat speed in knots on the All Purpose course at a wind speed.
  auto speed_kt = [&](double tws_kt) {
    if (std::abs(tws_kt) < kWindTolerance) return rule.speed_at_zero_wind_kt();
    for (const WindAllowance& w : cr) {
      if (std::abs(w.tws_kt - tws_kt) < kWindTolerance) return 3600.0 / w.s_per_nm;
    }
    throw InputError("the polar has no " + FormatNumber(tws_kt) +
                     " kt wind, which the wind averaging of GPH needs (8.1.2) — expected "
                     "every wind of 2, 4, ..., 20 kt");
  };
  double gph = 0;
  for (const auto& at : rule.winds()) {
    double averaged = 0;  // 8.1.2: the wind average is taken on boat speed
    for (const auto& p : rule.wind_average()) {
      averaged += p.weight() * speed_kt(at.wind_speed_kt() + p.offset_kt());
    }
    Check(averaged > 0, "GPH: wind-averaged speed is not positive");
    gph += at.weight() * 3600.0 / averaged;  // and the average of winds on time
  }
  return gph;
}

}  // namespace orc::rating
