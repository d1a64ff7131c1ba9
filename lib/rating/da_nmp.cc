#include "lib/rating/da_nmp.h"

#include <cmath>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/core/units.h"
#include "lib/rating/best_curve.h"
#include "lib/rating/dynamic_allowance.h"
#include "lib/rating/non_manual_power.h"
#include "lib/rating/polar_check.h"
#include "lib/rating/rated_polar.h"
#include "lib/rating/rules_check.h"

namespace orc::rating {
namespace {

using orc::v1::DaApplication;

// The rated polar with a speed factor at each wind and angle.
template <class Factor>
orc::v1::Rated Scale(const orc::v1::Polar& polar, const Factor& factor) {
  orc::v1::Rated rated;
  for (const auto& c : polar.configurations()) rated.add_configuration_names(c.name());
  for (const auto& w : polar.winds()) {
    orc::v1::RatedWind* r = rated.add_winds();
    r->set_tws_ms(w.tws_ms());
    const BestCurve best = BestCurveOf(w);
    for (size_t i = 0; i < best.twa_rad.size(); ++i) {
      r->add_twa_rad(best.twa_rad[i]);
      r->add_speed_ms(best.speed_ms[i] * factor(w, best.twa_rad[i]));
      if (w.configuration_size()) r->add_configuration(best.configuration[i]);
    }
    r->set_beat_twa_rad(w.beat().twa_rad());
    r->set_beat_speed_ms(w.beat().speed_ms() * factor(w, w.beat().twa_rad()));
    r->set_run_twa_rad(w.run().twa_rad());
    r->set_run_speed_ms(w.run().speed_ms() * factor(w, w.run().twa_rad()));
    int unconverged = 0;
    for (const auto& c : w.configurations()) {
      for (const auto& p : c.points()) unconverged += !p.converged();
    }
    r->set_unconverged_points(unconverged);
  }
  return rated;
}

void Positive(double value, const char* field, std::string* problem) {
  if (problem->empty() && !(value > 0 && std::isfinite(value))) {
    *problem = std::string(field) + ": " + FormatNumber(value) + " — expected a positive number";
  }
}

}  // namespace

std::string DaNmpInput::Problem() const {
  std::string p;
  if (division == orc::v1::DIVISION_UNSPECIFIED)
    p = "division: unspecified — expected the boat's division";
  if (p.empty() && age_year <= 0)
    p = "age_year: " + std::to_string(age_year) + " — expected the year of the age date";
  if (p.empty() && cruiser_racer_appendix1 && division != orc::v1::DIVISION_CRUISER_RACER) {
    p = "cruiser_racer_appendix1: set for a boat outside the Cruiser/Racer division";
  }
  Positive(loa_m, "loa_m", &p);
  Positive(imsl_m, "imsl_m", &p);
  Positive(volume_m3, "volume_m3", &p);
  Positive(wetted_surface_m2, "wetted_surface_m2", &p);
  Positive(beating_sail_area_m2, "beating_sail_area_m2", &p);
  Positive(running_sail_area_m2, "running_sail_area_m2", &p);
  Positive(main_foretriangle_area_m2, "main_foretriangle_area_m2", &p);
  if (p.empty() && !(rs_percent >= 0 && std::isfinite(rs_percent))) {
    p = "rs_percent: " + FormatNumber(rs_percent) + " — expected a percentage >= 0";
  }
  return p;
}

bool DaNmpOptions::IsValid(std::string* why) const {
  if (da != Da::kByRule && da != Da::kAlways && da != Da::kNever) {
    if (why) *why = "da: unknown mode";
    return false;
  }
  return true;
}

DaApplication DaApplicationOf(const DaNmpInput& input, const orc::v1::RatingRules& rules) {
  if (input.division == orc::v1::DIVISION_CRUISER_RACER && input.cruiser_racer_appendix1) {
    return DaApplication::DA_APPLICATION_CRUISER_RACER_APPENDIX_1;
  }
  if (rules.rating_year() - input.age_year > rules.da().older_than_years()) {
    return DaApplication::DA_APPLICATION_OLDER_THAN_LIMIT;
  }
  return DaApplication::DA_APPLICATION_NOT_APPLIED;
}

orc::v1::Rated RunDaNmp(const DaNmpOptions& options, const DaNmpInput& input,
                        const orc::v1::Polar& polar, const orc::v1::RatingRules& rules,
                        const std::string& polar_path, std::vector<std::string>* warnings) {
  std::string why;
  Check(options.IsValid(&why), "da-nmp options: " + why);
  CheckRatingRules(rules);
  const std::string problem = input.Problem();
  if (!problem.empty()) throw InputError("da-nmp input: " + problem);
  *warnings = CheckPolar(polar, rules, polar_path);

  const orc::v1::NonManualPower nmp =
      NonManualPowerPenalty(rules.nmp(), input.loa_m, input.nmp_rig, input.nmp_sheets);
  // RS (5.1.2) and NMP (3.7) both raise the predicted speed.
  const double base = (1 + input.rs_percent / 100) * (1 + nmp.penalty_percent() / 100);

  const std::vector<orc::v1::DaRatioCredit> credits =
      DaCredits(rules.da(),
                {input.imsl_m, input.volume_m3, input.wetted_surface_m2, input.beating_sail_area_m2,
                 input.running_sail_area_m2, input.main_foretriangle_area_m2});
  const DaCreditField field(rules.da(), credits);
  DaApplication application = DaApplicationOf(input, rules);
  bool applied = application != DaApplication::DA_APPLICATION_NOT_APPLIED;
  if (options.da == DaNmpOptions::Da::kAlways) applied = true;
  if (options.da == DaNmpOptions::Da::kNever) applied = false;
  auto credit = [&](const orc::v1::WindPolar& w, double twa) {
    return applied
               ? field.At(units::MsToKnots(w.tws_ms()), twa, w.beat().twa_rad(), w.run().twa_rad())
               : 0.0;
  };

  // 3.6.2: the polar without credit, then with it; DA as the ratio of GPH.
  const orc::v1::Rated uncredited =
      Scale(polar, [&](const orc::v1::WindPolar&, double) { return base; });
  orc::v1::Rated rated = Scale(polar, [&](const orc::v1::WindPolar& w, double twa) {
    return base / (1 + credit(w, twa) / 100);
  });
  for (int i = 0; i < polar.winds_size(); ++i) {
    const auto& w = polar.winds(i);
    auto* r = rated.mutable_winds(i);
    for (double twa : r->twa_rad()) r->add_da_credit_percent(credit(w, twa));
    r->set_beat_da_credit_percent(credit(w, w.beat().twa_rad()));
    r->set_run_da_credit_percent(credit(w, w.run().twa_rad()));
  }

  orc::v1::DynamicAllowance* da = rated.mutable_da();
  da->set_application(application);
  da->set_applied(applied);
  for (const auto& c : credits) *da->add_credits() = c;
  da->set_age_years(rules.rating_year() - input.age_year);
  da->set_gph_uncredited_s_per_nm(GphOfRated(rules, uncredited));
  da->set_gph_credited_s_per_nm(GphOfRated(rules, rated));
  da->set_displayed_percent(100 *
                            (da->gph_credited_s_per_nm() / da->gph_uncredited_s_per_nm() - 1));
  *rated.mutable_nmp() = nmp;
  orc::v1::RsAssessment* rs = rated.mutable_rs();
  double sum = 0;
  for (const auto& item : input.rs_items) {
    *rs->add_items() = item;
    sum += item.percent();
  }
  rs->set_sum_percent(sum);
  rs->set_percent(input.rs_percent);
  rated.set_polar_tool(polar.provenance().tool());
  for (const std::string& w : polar.provenance().warnings()) rated.add_polar_warnings(w);
  return rated;
}

}  // namespace orc::rating
