#include "lib/certificate/certify.h"

#include <cctype>
#include <cmath>

#include "lib/certificate/certificate_notes.h"
#include "lib/certificate/dates.h"
#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/core/units.h"
#include "lib/rating/allowance_table.h"
#include "lib/rating/polar_check.h"
#include "lib/rating/rated_polar.h"
#include "lib/rating/rules_check.h"
#include "lib/rating/single_numbers.h"
#include "lib/rating/time_allowances.h"

namespace orc::certificate {
namespace {

using orc::v1::PublicationRounding;

// To the increment; for 0.1, 0.01, ... by multiplying with its exact
// reciprocal, so that 568.3 comes out as the double nearest 568.3.
double Round(double value, double increment) {
  const double per_unit = std::round(1 / increment);
  if (std::abs(per_unit * increment - 1) < 1e-12) return std::round(value * per_unit) / per_unit;
  return std::round(value / increment) * increment;
}

void RoundRow(google::protobuf::RepeatedField<double>* row, double increment) {
  for (double& v : *row) v = Round(v, increment);
}

void RoundTable(const PublicationRounding& r, orc::v1::TimeAllowances* t) {
  RoundRow(t->mutable_beat_angle_deg(), r.angle_deg());
  RoundRow(t->mutable_gybe_angle_deg(), r.angle_deg());
  for (auto* row : {t->mutable_beat_s_per_nm(), t->mutable_run_s_per_nm(), t->mutable_wl_s_per_nm(),
                    t->mutable_cr_s_per_nm(), t->mutable_oc_s_per_nm()}) {
    RoundRow(row, r.allowance_s_per_nm());
  }
  for (auto& row : *t->mutable_fixed_angles())
    RoundRow(row.mutable_s_per_nm(), r.allowance_s_per_nm());
  for (auto& row : *t->mutable_straight_line())
    RoundRow(row.mutable_s_per_nm(), r.allowance_s_per_nm());
}

void RoundNumber(const PublicationRounding& r, orc::v1::SingleNumber* n) {
  n->set_tod_s_per_nm(Round(n->tod_s_per_nm(), r.allowance_s_per_nm()));
  n->set_tot(Round(n->tot(), r.tot()));  // from the unrounded ToD, as ORC does
}

void RoundScoring(const PublicationRounding& r, orc::v1::Scoring* s) {
  s->set_gph_s_per_nm(Round(s->gph_s_per_nm(), r.allowance_s_per_nm()));
  for (auto* n : {s->mutable_all_purpose(), s->mutable_windward_leeward(), s->mutable_coastal(),
                  s->mutable_predominantly_upwind(), s->mutable_predominantly_downwind()}) {
    RoundNumber(r, n);
  }
  for (auto* t : {s->mutable_triple_offshore(), s->mutable_triple_inshore()}) {
    RoundNumber(r, t->mutable_low());
    RoundNumber(r, t->mutable_medium());
    RoundNumber(r, t->mutable_high());
  }
  s->set_cdl_m(Round(s->cdl_m(), r.cdl_m()));
}

const orc::v1::RatedWind& WindAt(const orc::v1::Rated& rated, double tws_kt) {
  for (const auto& w : rated.winds()) {
    if (std::abs(units::MsToKnots(w.tws_ms()) - tws_kt) < 1e-6) return w;
  }
  throw InternalError("unchecked rated polar: no " + FormatNumber(tws_kt) + " kt");
}

// Table 8.1 from the unrounded allowances: knots = 3600 / (s/NM).
orc::v1::RatedVelocities VelocitiesOf(const orc::v1::TimeAllowances& t, double increment) {
  orc::v1::RatedVelocities v;
  auto knots = [&](double s_per_nm) { return Round(3600 / s_per_nm, increment); };
  for (double w : t.wind_speed_kt()) v.add_wind_speed_kt(w);
  for (double s : t.beat_s_per_nm()) v.add_beat_vmg_kt(knots(s));
  for (const auto& row : t.fixed_angles()) {
    orc::v1::VelocityRow* out = v.add_fixed_angles();
    out->set_twa_deg(row.twa_deg());
    for (double s : row.s_per_nm()) out->add_speed_kt(knots(s));
  }
  for (double s : t.run_s_per_nm()) v.add_run_vmg_kt(knots(s));
  return v;
}

bool DateOption(const std::string& value, const char* name, std::string* why) {
  Date date;
  if (value.empty() || ParseIsoDate(value, &date)) return true;
  if (why) *why = std::string(name) + " " + Quote(value) + ": expected a date YYYY-MM-DD";
  return false;
}

void Require(bool ok, const char* field, const char* expected, std::string* p) {
  if (p->empty() && !ok) *p = std::string(field) + ": " + expected;
}

}  // namespace

std::string CertifyInput::Problem() const {
  std::string p;
  Require(!yacht_name.empty(), "yacht_name", "empty — expected the yacht's name", &p);
  Require(age_year > 0, "age_year", "missing — expected the year of the age date", &p);
  Require(loa_m > 0, "loa_m", "not positive — expected LOA in metres", &p);
  Require(imsl_m > 0, "imsl_m", "not positive — expected IMS L in metres", &p);
  for (double v : {draft_m, max_beam_m, displacement_kg, sailing_displacement_kg, crew_weight_kg,
                   default_crew_weight_kg, wetted_surface_m2, stability_index, area_main_m2,
                   area_jib_m2, area_symmetric_m2, area_asymmetric_m2}) {
    Require(v >= 0 && std::isfinite(v), "data", "a negative or infinite measure — expected >= 0",
            &p);
  }
  return p;
}

bool CertifyOptions::IsValid(std::string* why) const {
  if (!DateOption(issue_date, "issue_date", why) || !DateOption(valid_until, "valid_until", why)) {
    return false;
  }
  if (!issue_date.empty() && !valid_until.empty() && valid_until < issue_date) {
    if (why) *why = "valid_until " + valid_until + " is before issue_date " + issue_date;
    return false;
  }
  if (!(plot_step_deg > 0 && plot_step_deg <= 10)) {
    if (why) *why = "plot_step_deg must be in (0, 10] degrees";
    return false;
  }
  for (char c : ref_no) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') {
      if (why) *why = "ref_no " + Quote(ref_no) + ": letters, digits, '-' and '_' only";
      return false;
    }
  }
  return true;
}

RatedCourses UnroundedCourses(const orc::v1::Rated& rated, const orc::v1::RatingRules& rules,
                              double imsl_m) {
  const double step = units::Radians(rules.continuous_polar_step_deg());
  RatedCourses out;
  for (double tws : rules.certificate_wind_speeds_kt()) {
    out.curves.push_back({tws, rating::PolarOfRatedWind(WindAt(rated, tws), step)});
  }
  out.table = rating::AllowancesFromPolars(rules, out.curves);
  out.scoring = rating::ScoringFromAllowances(rules, out.table, imsl_m);
  out.scoring.set_gph_s_per_nm(rating::GphOfRated(rules, rated));
  return out;
}

std::string DefaultRefNo(const CertifyInput& input) {
  std::string ref;
  for (char c : input.sail_no.empty() ? input.yacht_name : input.sail_no) {
    if (std::isalnum(static_cast<unsigned char>(c))) ref += c;
  }
  return ref.empty() ? "BOAT" : ref;
}

orc::v1::Certificate RunCertify(const CertifyOptions& options, const CertifyInput& input,
                                const orc::v1::Rated& rated, const orc::v1::RatingRules& rules,
                                const std::string& rated_path) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("certify options: " + why);
  rating::CheckRatingRules(rules);
  const std::string problem = input.Problem();
  if (!problem.empty()) throw InputError("certify input: " + problem);
  rating::CheckRated(rated, rules, rated_path);

  RatedCourses courses = UnroundedCourses(rated, rules, input.imsl_m);
  const std::vector<rating::WindCurve>& curves = courses.curves;
  orc::v1::TimeAllowances& table = courses.table;
  orc::v1::Scoring& scoring = courses.scoring;
  orc::v1::Certificate c;
  c.set_source(orc::v1::CERTIFICATE_SOURCE_CERTIFY);
  const PublicationRounding& r = rules.rounding();
  *c.mutable_velocities() = VelocitiesOf(table, r.speed_kt());
  RoundTable(r, &table);
  RoundScoring(r, &scoring);
  *c.mutable_allowances() = table;
  *c.mutable_scoring() = scoring;

  for (const rating::WindCurve& w : curves) {
    orc::v1::PolarCurve* plot = c.add_polar();
    plot->set_wind_speed_kt(w.tws_kt);
    const double from = units::Degrees(w.polar.min_twa_rad()),
                 to = units::Degrees(w.polar.max_twa_rad());
    for (double a = from; a < to + 1e-9; a += options.plot_step_deg) {
      const double twa = std::min(a, to);
      plot->add_twa_deg(Round(twa, 0.01));
      plot->add_speed_kt(Round(units::MsToKnots(w.polar.Speed(units::Radians(twa))), 0.001));
    }
  }

  orc::v1::CertificateIdentity* id = c.mutable_identity();
  id->set_ref_no(options.ref_no.empty() ? DefaultRefNo(input) : options.ref_no);
  id->set_nat_auth(input.nat_auth);
  id->set_sail_no(input.sail_no);
  id->set_yacht_name(input.yacht_name);
  id->set_class_name(input.class_name);
  id->set_builder(input.builder);
  id->set_designer(input.designer);
  id->set_owner(input.owner);
  id->set_club(input.club);
  id->set_age_year(input.age_year);
  id->mutable_age_date()->set_year(input.age_year);
  if (input.age_month > 0) id->mutable_age_date()->set_month(input.age_month);
  if (input.series_date.has_year()) *id->mutable_series_date() = input.series_date;
  if (input.measurement_date.has_year()) *id->mutable_measurement_date() = input.measurement_date;
  id->set_offset_file(input.offset_file);
  id->set_measurer(input.measurer);
  id->set_issue_date(options.issue_date);
  std::string valid_until = options.valid_until;
  if (valid_until.empty()) valid_until = IsoDate({rules.rating_year(), 12, 31});
  if (!options.issue_date.empty() && valid_until < options.issue_date) {
    throw InputError("certify options: issue_date " + options.issue_date +
                     " is after the default valid_until " + valid_until +
                     " (31 December of the rating year) — expected valid_until");
  }
  id->set_valid_until(valid_until);
  id->set_cert_type(input.cert_type);
  id->set_family("ORC");
  id->set_division(input.division);
  id->set_vpp_year(rules.rating_year());

  orc::v1::BoatData* d = c.mutable_data();
  d->set_loa_m(input.loa_m);
  d->set_imsl_m(input.imsl_m);
  d->set_draft_m(input.draft_m);
  d->set_max_beam_m(input.max_beam_m);
  d->set_displacement_kg(input.displacement_kg);
  d->set_sailing_displacement_kg(input.sailing_displacement_kg);
  d->set_crew_weight_kg(input.crew_weight_kg);
  d->set_crew_weight_source(input.crew_weight_declared ? orc::v1::CREW_WEIGHT_SOURCE_DECLARED
                                                       : orc::v1::CREW_WEIGHT_SOURCE_DEFAULT);
  d->set_default_crew_weight_kg(input.default_crew_weight_kg);
  d->set_wetted_surface_m2(input.wetted_surface_m2);
  d->set_stability_index(input.stability_index);
  d->set_area_main_m2(input.area_main_m2);
  d->set_area_jib_m2(input.area_jib_m2);
  d->set_area_symmetric_m2(input.area_symmetric_m2);
  d->set_area_asymmetric_m2(input.area_asymmetric_m2);
  d->set_dynamic_allowance_percent(Round(rated.da().displayed_percent(), r.percent()));
  d->set_non_manual_power_percent(Round(rated.nmp().penalty_percent(), r.percent()));
  d->set_rs_percent(Round(rated.rs().percent(), r.percent()));

  *c.mutable_measurements() = input.measurements;
  c.set_polar_tool(rated.polar_tool());
  for (const std::string& note : CertificateNotes(input, rated)) c.add_notes(note);
  return c;
}

}  // namespace orc::certificate
