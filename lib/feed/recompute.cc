#include "lib/feed/recompute.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lib/core/text.h"
#include "lib/core/units.h"
#include "lib/rating/allowance_table.h"
#include "lib/rating/courses.h"
#include "lib/rating/published_polar.h"
#include "lib/rating/single_numbers.h"
#include "lib/rating/time_allowances.h"

namespace orc::feed {
namespace {

using orc::v1::Certificate;
using orc::v1::RatingRules;
using orc::v1::TimeAllowances;
namespace pb = google::protobuf;

constexpr double kSlack = 1e-9;  // floating-point noise on top of the rounding bounds

// Half the rounding of a value of the column at a wind: a published column
// carries half its rounding increment; WL and OC, recomputed, carry that of
// their inputs through their weights.
double InputHalfWidth(const RatingRules& rules, const rating::Column& column, double tws_kt) {
  const double half = rules.rounding().allowance_s_per_nm() / 2;
  using Kind = rating::Column::Kind;
  const orc::v1::CourseRule* course = column.kind == Kind::kWindwardLeeward
                                          ? &rules.windward_leeward()
                                      : column.kind == Kind::kCoastal ? &rules.coastal()
                                                                      : nullptr;
  if (course == nullptr) return half;
  double sum = 0;
  for (const auto& at : course->at()) {
    if (std::abs(at.wind_speed_kt() - tws_kt) > 1e-6) continue;
    for (const auto& term : at.terms()) sum += std::abs(term.weight()) * half;
  }
  return sum;
}

double TermsHalfWidth(const RatingRules& rules,
                      const pb::RepeatedPtrField<orc::v1::AllowanceTerm>& terms) {
  double sum = 0;
  for (const auto& term : terms) {
    sum += std::abs(term.weight()) *
           InputHalfWidth(rules, *rating::ParseColumn(term.column()), term.wind_speed_kt());
  }
  return sum;
}

FieldComparison ScalarComparison(const std::string& field, double published, double computed,
                                 double bound) {
  return {field, false, {published}, {computed}, {bound}};
}

void AddNumber(const RatingRules& rules, const std::string& tod_field, const std::string& tot_field,
               const orc::v1::SingleNumberRule& rule, const orc::v1::SingleNumber& published,
               const orc::v1::SingleNumber& computed, std::vector<FieldComparison>* out) {
  const double u = TermsHalfWidth(rules, rule.terms());
  const double tod = computed.tod_s_per_nm();
  out->push_back(ScalarComparison(tod_field, published.tod_s_per_nm(), tod,
                                  u + rules.rounding().allowance_s_per_nm() / 2 + kSlack));
  // ToT is published from the unrounded ToD: only the inputs' rounding carries.
  out->push_back(ScalarComparison(
      tot_field, published.tot(), computed.tot(),
      rules.tot_numerator_s_per_nm() / (tod * tod) * u + rules.rounding().tot() / 2 + kSlack));
}

void AddTriple(const RatingRules& rules, const std::string& where,
               const orc::v1::TripleNumberRule& rule, const orc::v1::TripleNumber& published,
               const orc::v1::TripleNumber& computed, std::vector<FieldComparison>* out) {
  struct Range {
    const char* name;
    const orc::v1::SingleNumberRule& rule;
    const orc::v1::SingleNumber& published;
    const orc::v1::SingleNumber& computed;
  };
  const Range ranges[] = {{"Low", rule.low(), published.low(), computed.low()},
                          {"Medium", rule.medium(), published.medium(), computed.medium()},
                          {"High", rule.high(), published.high(), computed.high()}};
  for (const Range& r : ranges) {
    AddNumber(rules, "TND_" + where + "_" + r.name, "TN_" + where + "_" + r.name, r.rule,
              r.published, r.computed, out);
  }
}

FieldComparison PerWind(const RatingRules& rules, const std::string& field,
                        const TimeAllowances& published, const TimeAllowances& computed) {
  const rating::Column column = *rating::ParseColumn(field);
  FieldComparison f{field, true, {}, {}, {}};
  for (int i = 0; i < published.wind_speed_kt_size(); ++i) {
    const double tws = published.wind_speed_kt(i);
    f.published.push_back(rating::At(published, column, tws));
    f.computed.push_back(rating::At(computed, column, tws));
    f.bound.push_back(InputHalfWidth(rules, column, tws) +
                      rules.rounding().allowance_s_per_nm() / 2 + kSlack);
  }
  return f;
}

// Appends a JSON number: the shortest text that reads back the same double.
void AppendNumber(std::string* out, double v) { *out += FormatNumber(v); }

void AppendString(std::string* out, const std::string& s) {
  *out += '"';
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      *out += '\\';
      *out += char(c);
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", c);
      *out += buf;
    } else {
      *out += char(c);
    }
  }
  *out += '"';
}

void AppendValues(std::string* out, const FieldComparison& f, const std::vector<double>& values) {
  if (!f.per_wind) {
    AppendNumber(out, values[0]);
    return;
  }
  *out += '[';
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) *out += ',';
    AppendNumber(out, values[i]);
  }
  *out += ']';
}

}  // namespace

CertificateComparison Recompute(const RatingRules& rules, const Certificate& certificate,
                                const RecomputeOptions& options) {
  const TimeAllowances& published = certificate.allowances();
  TimeAllowances computed = published;
  rating::ComputeCourses(rules, &computed);  // replaces WL and OC
  if (options.with_cr) {
    const double step = units::Radians(rules.continuous_polar_step_deg());
    for (int i = 0; i < computed.wind_speed_kt_size(); ++i) {
      computed.set_cr_s_per_nm(
          i, rating::AllPurposeAllowance(rating::PolarFromAllowances(published, i, step)));
    }
  }
  // Single numbers from the table with recomputed WL and OC; CR as published
  // (unless rebuilt above, for the comparison of CR only).
  TimeAllowances for_numbers = computed;
  for_numbers.mutable_cr_s_per_nm()->CopyFrom(published.cr_s_per_nm());
  const orc::v1::Scoring s =
      rating::ScoringFromAllowances(rules, for_numbers, certificate.data().imsl_m());
  const orc::v1::Scoring& p = certificate.scoring();

  CertificateComparison out;
  out.ref_no = certificate.identity().ref_no();
  auto& f = out.fields;
  f.push_back(PerWind(rules, "WL", published, computed));
  f.push_back(PerWind(rules, "OC", published, computed));
  if (options.with_cr) {
    FieldComparison cr = PerWind(rules, "CR", published, computed);
    std::fill(cr.bound.begin(), cr.bound.end(), 0.1 + kSlack);
    f.push_back(cr);
  }
  AddNumber(rules, "APHD", "APHT", rules.all_purpose(), p.all_purpose(), s.all_purpose(), &f);
  AddNumber(rules, "ILCWA", "TMF_Inshore", rules.windward_leeward_single(), p.windward_leeward(),
            s.windward_leeward(), &f);
  AddNumber(rules, "OSN", "TMF_Offshore", rules.coastal_single(), p.coastal(), s.coastal(), &f);
  AddNumber(rules, "Pred_Up_TOD", "Pred_Up_TOT", rules.predominantly_upwind(),
            p.predominantly_upwind(), s.predominantly_upwind(), &f);
  AddNumber(rules, "Pred_Down_TOD", "Pred_Down_TOT", rules.predominantly_downwind(),
            p.predominantly_downwind(), s.predominantly_downwind(), &f);
  AddTriple(rules, "Offshore", rules.triple_offshore(), p.triple_offshore(), s.triple_offshore(),
            &f);
  AddTriple(rules, "Inshore", rules.triple_inshore(), p.triple_inshore(), s.triple_inshore(), &f);

  // CDL: d RL / d Beat = -2 RL / Beat; IMSL is published to the CDL's rounding.
  const double beat12 = rating::At(published, *rating::ParseColumn(rules.cdl().column()),
                                   rules.cdl().wind_speed_kt());
  const double rl = 2 * s.cdl_m() - certificate.data().imsl_m();
  const double half = rules.rounding().cdl_m() / 2;
  const double cdl_bound =
      0.5 * (half + 2 * rl / beat12 * rules.rounding().allowance_s_per_nm() / 2) + half + kSlack;
  f.push_back(ScalarComparison("CDL", p.cdl_m(), s.cdl_m(), cdl_bound));
  return out;
}

std::string ComparisonJson(const CertificateComparison& c) {
  std::string out = "{\"RefNo\":";
  AppendString(&out, c.ref_no);
  out += ",\"values\":{";
  for (size_t i = 0; i < c.fields.size(); ++i) {
    const FieldComparison& f = c.fields[i];
    if (i) out += ',';
    AppendString(&out, f.field);
    out += ":{\"published\":";
    AppendValues(&out, f, f.published);
    out += ",\"computed\":";
    AppendValues(&out, f, f.computed);
    out += '}';
  }
  out += "}}";
  return out;
}

double Agreement::Field::Median() const {
  if (abs_errors.empty()) return 0;
  std::vector<double> sorted(abs_errors);
  std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
  return sorted[sorted.size() / 2];
}

void Agreement::Add(const CertificateComparison& comparison) {
  ++certificates_;
  for (const FieldComparison& f : comparison.fields) {
    auto it = std::find_if(fields_.begin(), fields_.end(),
                           [&](const Field& s) { return s.field == f.field; });
    if (it == fields_.end()) {
      fields_.push_back(Field{f.field, 0, 0, 0, {}});
      it = fields_.end() - 1;
    }
    for (size_t i = 0; i < f.published.size(); ++i) {
      const double diff = std::abs(f.published[i] - f.computed[i]);
      ++it->values;
      if (diff <= f.bound[i]) ++it->within;
      it->max_abs = std::max(it->max_abs, diff);
      it->abs_errors.push_back(diff);
    }
  }
}

std::string Agreement::Table() const {
  std::string out = "field                 values   within rounding      median |d|   max |d|\n";
  char line[160];
  for (const Field& f : fields_) {
    std::snprintf(line, sizeof(line), "%-20s %7ld %8ld %9.3f %%   %10.5f %9.4f\n", f.field.c_str(),
                  f.values, f.within, 100.0 * f.Fraction(), f.Median(), f.max_abs);
    out += line;
  }
  return out;
}

}  // namespace orc::feed
