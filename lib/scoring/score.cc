#include "lib/scoring/score.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/rating/allowance_table.h"
#include "lib/scoring/course_curve.h"
#include "lib/scoring/elapsed_time.h"

namespace orc::scoring {
namespace {

// Beyond these a race is a typing error, and arithmetic would overflow.
constexpr double kMaxDistanceNm = 10000;
constexpr double kMaxElapsedS = 1e7;  // 115 days

using orc::v1::CourseKind;
using orc::v1::EntryStatus;
using orc::v1::Race;
using orc::v1::RatingRules;
using orc::v1::ScoringMethod;
using orc::v1::TripleRange;

const char* CourseName(CourseKind kind) {
  switch (kind) {
    case CourseKind::COURSE_KIND_WINDWARD_LEEWARD: return "Windward/Leeward";
    case CourseKind::COURSE_KIND_ALL_PURPOSE: return "All Purpose";
    case CourseKind::COURSE_KIND_COASTAL: return "Coastal/Long Distance";
    case CourseKind::COURSE_KIND_CONSTRUCTED: return "constructed course";
    case CourseKind::COURSE_KIND_SINGLE_NUMBER: return "single number";
    default: return "?";
  }
}

const char* StatusName(EntryStatus status) {
  switch (status) {
    case EntryStatus::ENTRY_STATUS_DNF: return "DNF";
    case EntryStatus::ENTRY_STATUS_DNS: return "DNS";
    case EntryStatus::ENTRY_STATUS_DSQ: return "DSQ";
    case EntryStatus::ENTRY_STATUS_OCS: return "OCS";
    default: return "finished";
  }
}

// A number for the words of the results: six significant digits.
std::string Words(double value) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", value);
  return buf;
}

bool Finished(const orc::v1::Entry& e) { return e.status() == EntryStatus::ENTRY_STATUS_FINISHED; }

double Elapsed(const orc::v1::Entry& e) {
  if (!e.elapsed().empty()) return *ParseElapsed(e.elapsed());
  return e.elapsed_s();
}

// The course's own single number (no wind given): ILCWA, APHD or OSN.
const orc::v1::SingleNumber& CourseNumber(const orc::v1::Certificate& c, CourseKind kind) {
  switch (kind) {
    case CourseKind::COURSE_KIND_WINDWARD_LEEWARD: return c.scoring().windward_leeward();
    case CourseKind::COURSE_KIND_ALL_PURPOSE: return c.scoring().all_purpose();
    case CourseKind::COURSE_KIND_COASTAL: return c.scoring().coastal();
    default: throw InternalError("no single number for this course");
  }
}

TripleRange RangeOf(const RatingRules& rules, const Race& race) {
  if (race.triple() != TripleRange::TRIPLE_RANGE_UNSPECIFIED) return race.triple();
  const double w = race.wind_speed_kt();  // 8.2.3 ranges
  if (w < rules.scoring().triple_low_below_kt()) return TripleRange::TRIPLE_RANGE_LOW;
  if (w < rules.scoring().triple_high_from_kt()) return TripleRange::TRIPLE_RANGE_MEDIUM;
  return TripleRange::TRIPLE_RANGE_HIGH;
}

// The boat's coefficient for ToD (s/NM) or ToT, and what it is in words.
double Coefficient(const RatingRules& rules, const Race& race, const orc::v1::Certificate& c,
                   std::string* what) {
  const auto& course = race.course();
  const double n = rules.tot_numerator_s_per_nm();
  const bool tot = race.method() != ScoringMethod::SCORING_METHOD_TIME_ON_DISTANCE;
  if (race.method() == ScoringMethod::SCORING_METHOD_TRIPLE_NUMBER) {
    const bool inshore = course.kind() == CourseKind::COURSE_KIND_WINDWARD_LEEWARD;
    const auto& triple = inshore ? c.scoring().triple_inshore() : c.scoring().triple_offshore();
    const TripleRange range = RangeOf(rules, race);
    *what = std::string("triple number, ") + (inshore ? "inshore " : "offshore ") +
            (range == TripleRange::TRIPLE_RANGE_LOW      ? "low"
             : range == TripleRange::TRIPLE_RANGE_MEDIUM ? "medium"
                                                         : "high");
    return range == TripleRange::TRIPLE_RANGE_LOW      ? triple.low().tot()
           : range == TripleRange::TRIPLE_RANGE_MEDIUM ? triple.medium().tot()
                                                       : triple.high().tot();
  }
  if (course.kind() == CourseKind::COURSE_KIND_SINGLE_NUMBER) {
    const NamedNumber number = *FindNumber(c, course.single_number());
    *what = "single number " + course.single_number();
    if (number.tot == tot) return number.value;
    return n / number.value;  // 8.2.2: ToT = 600 / ToD, and back
  }
  if (race.wind_speed_kt() > 0) {
    const double tod = CourseCurve(rules, c, course)(race.wind_speed_kt());
    *what = std::string(CourseName(course.kind())) + " allowance at " +
            Words(race.wind_speed_kt()) + " kt";
    return tot ? n / tod : tod;
  }
  const orc::v1::SingleNumber& number = CourseNumber(c, course.kind());
  *what = std::string(CourseName(course.kind())) + " single number";
  return tot ? number.tot() : number.tod_s_per_nm();
}

struct ImpliedWind {
  double kt = 0;
  int held = 0;  // -1 below the range, +1 above it, 0 inside
};

// The wind at which the course curve gives the boat's time per mile: the
// first crossing from the light end of the range.
ImpliedWind Implied(const CourseCurve& curve, double s_per_nm, double lo, double hi) {
  if (s_per_nm >= curve(lo)) return {lo, -1};
  constexpr double kScan = 0.05;  // kt
  double a = lo;
  while (a < hi) {
    double b = std::min(hi, a + kScan);
    if (curve(b) <= s_per_nm) {
      for (int i = 0; i < 60; ++i) {
        double m = 0.5 * (a + b);
        (curve(m) > s_per_nm ? a : b) = m;
      }
      return {0.5 * (a + b), 0};
    }
    a = b;
  }
  return {hi, +1};
}

using CertificatesByRef = std::map<std::string, const RaceCertificate*>;

// Every certificate has a RefNo of its own and a usable allowance table.
CertificatesByRef IndexCertificates(const std::vector<RaceCertificate>& certificates) {
  CertificatesByRef by_ref;
  for (const RaceCertificate& c : certificates) {
    const std::string& ref = c.certificate.identity().ref_no();
    if (ref.empty()) throw InputError(c.path, 0, "no RefNo — expected identity.ref_no");
    auto [it, fresh] = by_ref.emplace(ref, &c);
    if (!fresh) {
      throw InputError(c.path, 0,
                       "RefNo " + ref + " is also that of " + it->second->path +
                           " — expected one certificate per boat");
    }
    const std::string problem = rating::TableProblem(c.certificate.allowances());
    if (!problem.empty()) throw InputError(c.path, 0, "allowance table: " + problem);
  }
  return by_ref;
}

// The course's kind, and a constructed course's legs.
void CheckCourse(const io::TextInput& input, const Race& race) {
  const auto& course = race.course();
  using K = CourseKind;
  if (course.kind() == K::COURSE_KIND_UNSPECIFIED) {
    input.Fail("course.kind",
               "missing — expected WINDWARD_LEEWARD, ALL_PURPOSE, COASTAL, "
               "CONSTRUCTED or SINGLE_NUMBER (as COURSE_KIND_...)");
  }
  if (course.kind() == K::COURSE_KIND_CONSTRUCTED) {
    if (course.legs().empty())
      input.Fail("course", "a constructed course without legs — expected legs");
    if (course.distance_nm() != 0) {
      input.Fail("course.distance_nm", "given for a constructed course — its length is its legs'");
    }
    for (int i = 0; i < course.legs_size(); ++i) {
      const auto& leg = course.legs(i);
      const std::string at = "course.legs[" + std::to_string(i) + "]";
      if (!leg.has_twa_deg()) input.Fail(at, "a leg with no angle — expected twa_deg in [0, 180]");
      if (!(leg.twa_deg() >= 0 && leg.twa_deg() <= 180)) {
        input.Fail(at + ".twa_deg", FormatNumber(leg.twa_deg()) + " — expected [0, 180] degrees");
      }
      if (!(leg.distance_nm() > 0 && leg.distance_nm() <= kMaxDistanceNm)) {
        input.Fail(at + ".distance_nm", FormatNumber(leg.distance_nm()) +
                                            " — expected a positive length in NM, at most 10000");
      }
    }
  } else if (!course.legs().empty()) {
    input.Fail("course.legs",
               "legs on a course that is not constructed — expected kind COURSE_KIND_CONSTRUCTED");
  }
}

// The method, and what it needs of the course and the wind.
void CheckMethod(const io::TextInput& input, const Race& race, const RatingRules& rules) {
  const auto& course = race.course();
  const ScoringMethod method = race.method();
  using K = CourseKind;
  if (method == ScoringMethod::SCORING_METHOD_UNSPECIFIED) {
    input.Fail("method",
               "missing — expected SCORING_METHOD_TIME_ON_DISTANCE, _TIME_ON_TIME, "
               "_TRIPLE_NUMBER or _PERFORMANCE_CURVE");
  }
  const bool single = course.kind() == K::COURSE_KIND_SINGLE_NUMBER;
  if (single && course.single_number().empty()) {
    input.Fail("course.single_number",
               "missing — expected the name of a certificate number, e.g. APHD");
  }
  if (!single && !course.single_number().empty()) {
    input.Fail("course.single_number", "given on a course that is not SINGLE_NUMBER");
  }
  if (single && (method == ScoringMethod::SCORING_METHOD_PERFORMANCE_CURVE ||
                 method == ScoringMethod::SCORING_METHOD_TRIPLE_NUMBER)) {
    input.Fail("method",
               "a single-number course is scored by Time on Distance or Time on Time only");
  }
  const bool needs_distance = method == ScoringMethod::SCORING_METHOD_TIME_ON_DISTANCE ||
                              method == ScoringMethod::SCORING_METHOD_PERFORMANCE_CURVE;
  if (needs_distance && !(CourseDistance(course) > 0)) {
    input.Fail("course.distance_nm", "missing or not positive — expected the course length in NM");
  }
  if (!(course.distance_nm() >= 0 && course.distance_nm() <= kMaxDistanceNm)) {
    input.Fail("course.distance_nm", FormatNumber(course.distance_nm()) +
                                         " — expected the course length in NM, at most 10000");
  }
  const auto& winds = rules.certificate_wind_speeds_kt();
  if (race.wind_speed_kt() != 0 &&
      !(race.wind_speed_kt() >= winds[0] && race.wind_speed_kt() <= winds[winds.size() - 1])) {
    input.Fail("wind_speed_kt", FormatNumber(race.wind_speed_kt()) +
                                    " — expected a wind within the "
                                    "certificates' table, " +
                                    FormatNumber(winds[0]) + " to " +
                                    FormatNumber(winds[winds.size() - 1]) + " kt");
  }
  if (course.kind() == K::COURSE_KIND_CONSTRUCTED && race.wind_speed_kt() == 0 &&
      (method == ScoringMethod::SCORING_METHOD_TIME_ON_DISTANCE ||
       method == ScoringMethod::SCORING_METHOD_TIME_ON_TIME)) {
    input.Fail("wind_speed_kt",
               "missing — a constructed course has no single number: expected the "
               "wind at which to take its allowance");
  }
  if (method == ScoringMethod::SCORING_METHOD_TRIPLE_NUMBER &&
      race.triple() == TripleRange::TRIPLE_RANGE_UNSPECIFIED && race.wind_speed_kt() == 0) {
    input.Fail("triple", "missing — expected TRIPLE_RANGE_LOW, _MEDIUM or _HIGH, or wind_speed_kt");
  }
}

// Every entry names one given certificate once, with a time if it finished
// and none if not, and the scratch boat is entered.
void CheckEntries(const io::TextInput& input, const Race& race,
                  const std::vector<RaceCertificate>& certificates,
                  const CertificatesByRef& by_ref) {
  const auto& course = race.course();
  const bool single = course.kind() == CourseKind::COURSE_KIND_SINGLE_NUMBER;
  if (race.entries().empty()) input.Fail("entries", "none — expected at least one boat");
  std::set<std::string> entered;
  for (int i = 0; i < race.entries_size(); ++i) {
    const auto& e = race.entries(i);
    const std::string at = "entries[" + std::to_string(i) + "]";
    auto found = by_ref.find(e.certificate());
    if (found == by_ref.end()) {
      input.Fail(at + ".certificate",
                 Quote(e.certificate()) + " is not among the " +
                     std::to_string(certificates.size()) +
                     " certificates given — expected the RefNo of one of them");
    }
    if (!entered.insert(e.certificate()).second) {
      input.Fail(at + ".certificate",
                 Quote(e.certificate()) + " is entered twice — expected one entry per boat");
    }
    const bool has_text = !e.elapsed().empty(), has_seconds = e.elapsed_s() != 0;
    if (Finished(e)) {
      if (has_text == has_seconds) {
        input.Fail(at, "a finisher needs exactly one of elapsed (\"h:mm:ss\") and elapsed_s");
      }
      if (has_text && !ParseElapsed(e.elapsed())) {
        input.Fail(at + ".elapsed", Quote(e.elapsed()) + " — expected \"h:mm:ss\" or \"mm:ss\"");
      }
      if (has_seconds && !(e.elapsed_s() > 0 && e.elapsed_s() <= kMaxElapsedS)) {
        input.Fail(at + ".elapsed_s", FormatNumber(e.elapsed_s()) +
                                          " — expected a positive time in seconds, at most 1e7");
      }
      if (!(Elapsed(e) > 0 && Elapsed(e) <= kMaxElapsedS)) {
        input.Fail(at + ".elapsed", e.elapsed() + " — expected a positive time, at most 1e7 s");
      }
    } else if (has_text || has_seconds) {
      input.Fail(at, std::string("status ") + StatusName(e.status()) +
                         " with an elapsed time — expected none");
    }
    if (single && !FindNumber(found->second->certificate, course.single_number())) {
      input.Fail("course.single_number",
                 Quote(course.single_number()) + " is not a number of the certificate of " +
                     e.certificate() + " (" + found->second->path +
                     ") — expected a feed name such as APHD, ILCWA, OSN, TN_Offshore_Low, GPH");
    }
  }
  if (!race.scratch().empty() && !entered.count(race.scratch())) {
    input.Fail("scratch",
               Quote(race.scratch()) + " is not entered — expected the RefNo of an entry");
  }
}

using ByRef = std::map<std::string, const orc::v1::Certificate*>;

// One result row an entry, in entry order, before scoring.
std::vector<orc::v1::Result> EntryRows(const Race& race, const ByRef& by_ref) {
  std::vector<orc::v1::Result> rows;
  for (const auto& e : race.entries()) {
    const orc::v1::Certificate& c = *by_ref.at(e.certificate());
    orc::v1::Result r;
    r.set_ref_no(c.identity().ref_no());
    r.set_sail_no(c.identity().sail_no());
    r.set_yacht_name(c.identity().yacht_name());
    r.set_status(e.status());
    if (Finished(e)) r.set_elapsed_s(Elapsed(e));
    rows.push_back(r);
  }
  return rows;
}

// Time on Distance, Time on Time or triple number: one coefficient a boat.
void CorrectByCoefficient(const RatingRules& rules, const Race& race, const ByRef& by_ref,
                          double distance, std::vector<orc::v1::Result>* rows,
                          orc::v1::Results* out) {
  std::string what;
  std::vector<double> coefficient;
  for (const auto& e : race.entries()) {
    coefficient.push_back(Coefficient(rules, race, *by_ref.at(e.certificate()), &what));
  }
  const double lowest = *std::min_element(coefficient.begin(), coefficient.end());
  const bool tod = race.method() == ScoringMethod::SCORING_METHOD_TIME_ON_DISTANCE;
  for (size_t i = 0; i < rows->size(); ++i) {
    orc::v1::Result& r = (*rows)[i];
    r.set_coefficient(coefficient[i]);
    if (r.status() != EntryStatus::ENTRY_STATUS_FINISHED) continue;
    const double et = r.elapsed_s();
    r.set_corrected_s(tod ? et - (coefficient[i] - lowest) * distance  // eq 8.1-8.2
                          : coefficient[i] * et);                      // eq 8.3, 8.4
  }
  out->set_coefficient_name(tod ? "ToD s/NM" : "ToT");
  out->set_method(
      std::string(tod ? "Time on Distance" : "Time on Time") + ", " + what +
      (tod ? ", " + Words(distance) + " NM, against the lowest ToD " + Words(lowest) + " s/NM"
           : ""));
}

// Performance-curve scoring: each finisher's implied wind on its course
// curve, corrected by the scratch boat's allowance there.
void CorrectByPerformanceCurve(const RatingRules& rules, const Race& race, const ByRef& by_ref,
                               double distance, std::vector<orc::v1::Result>* rows,
                               orc::v1::Results* out) {
  const double lo = rules.scoring().pcs_min_wind_kt(), hi = rules.scoring().pcs_max_wind_kt();
  std::vector<CourseCurve> curves;
  for (const auto& e : race.entries()) {
    curves.emplace_back(rules, *by_ref.at(e.certificate()), race.course());
  }
  size_t scratch = 0;
  for (size_t i = 0; i < rows->size(); ++i) {
    const auto& s = by_ref.at(race.entries(int(i)).certificate())->scoring();
    const auto& best = by_ref.at(race.entries(int(scratch)).certificate())->scoring();
    if (race.scratch().empty() ? s.gph_s_per_nm() < best.gph_s_per_nm()
                               : (*rows)[i].ref_no() == race.scratch()) {
      scratch = i;
    }
  }
  out->set_scratch_ref_no((*rows)[scratch].ref_no());
  out->set_coefficient_name("allowance s/NM");
  for (size_t i = 0; i < rows->size(); ++i) {
    orc::v1::Result& r = (*rows)[i];
    if (r.status() != EntryStatus::ENTRY_STATUS_FINISHED) continue;
    const ImpliedWind w = Implied(curves[i], r.elapsed_s() / distance, lo, hi);
    r.set_implied_wind_kt(w.kt);
    r.set_implied_wind_held(w.held != 0);
    r.set_coefficient(curves[i](w.kt));
    r.set_corrected_s(r.elapsed_s() * curves[scratch](w.kt) / curves[i](w.kt));
    if (w.held < 0) {
      r.set_note("slower than its " + Words(lo) + " kt allowance: implied wind held at " +
                 Words(lo) + " kt, corrected by the allowance ratio there");
    } else if (w.held > 0) {
      r.set_note("faster than its " + Words(hi) + " kt allowance: implied wind held at " +
                 Words(hi) + " kt, corrected by the allowance ratio there");
    }
  }
  out->set_method("Performance curve, " + std::string(CourseName(race.course().kind())) + ", " +
                  Words(distance) + " NM, implied wind within " + Words(lo) + ".." + Words(hi) +
                  " kt, scratch " + (*rows)[scratch].ref_no() +
                  (race.scratch().empty() ? " (lowest GPH)" : ""));
}

// Places by corrected time to the second (ties share a place), finishers
// first, then the boats that did not finish with entries + 1 points.
void PlaceAndList(std::vector<orc::v1::Result>* rows_in, orc::v1::Results* out) {
  std::vector<orc::v1::Result>& rows = *rows_in;
  std::vector<size_t> finishers, others;
  for (size_t i = 0; i < rows.size(); ++i) {
    (rows[i].status() == EntryStatus::ENTRY_STATUS_FINISHED ? finishers : others).push_back(i);
  }
  auto second = [&](size_t i) { return std::llround(rows[i].corrected_s()); };
  std::stable_sort(finishers.begin(), finishers.end(),
                   [&](size_t a, size_t b) { return second(a) < second(b); });
  for (size_t k = 0; k < finishers.size(); ++k) {
    orc::v1::Result& r = rows[finishers[k]];
    const bool same_as_before = k > 0 && second(finishers[k]) == second(finishers[k - 1]);
    const int place = same_as_before ? rows[finishers[k - 1]].place() : int(k) + 1;
    r.set_place(place);
    r.set_points(place);
    const bool same_as_next =
        k + 1 < finishers.size() && second(finishers[k]) == second(finishers[k + 1]);
    r.set_tied(same_as_before || same_as_next);
  }
  for (size_t i : finishers) *out->add_results() = rows[i];
  for (size_t i : others) {
    orc::v1::Result& r = rows[i];
    r.set_points(double(rows.size()) + 1);  // RRS A5.2
    r.set_note(StatusName(r.status()));
    *out->add_results() = r;
  }
  if (std::any_of(rows.begin(), rows.end(), [](const auto& r) { return r.tied(); })) {
    out->add_notes("Equal corrected times to the second share a place; the next place is skipped.");
  }
  if (!others.empty()) {
    out->add_notes("Boats that did not finish (DNF, DNS, DSQ, OCS) score entries + 1 points.");
  }
}

}  // namespace

double CourseDistance(const orc::v1::Course& course) {
  if (course.kind() != CourseKind::COURSE_KIND_CONSTRUCTED) return course.distance_nm();
  double d = 0;
  for (const auto& leg : course.legs()) d += leg.distance_nm();
  return d;
}

void CheckRace(const io::TextInput& input, const Race& race,
               const std::vector<RaceCertificate>& certificates, const RatingRules& rules) {
  const CertificatesByRef by_ref = IndexCertificates(certificates);
  CheckCourse(input, race);
  CheckMethod(input, race, rules);
  CheckEntries(input, race, certificates, by_ref);
}

orc::v1::Results RunScore(const RatingRules& rules, const Race& race,
                          const std::vector<RaceCertificate>& certificates) {
  ByRef by_ref;
  for (const RaceCertificate& c : certificates)
    by_ref[c.certificate.identity().ref_no()] = &c.certificate;
  const double distance = CourseDistance(race.course());
  orc::v1::Results out;
  out.set_race_name(race.name());
  out.set_distance_nm(distance);
  std::vector<orc::v1::Result> rows = EntryRows(race, by_ref);
  if (race.method() == ScoringMethod::SCORING_METHOD_PERFORMANCE_CURVE) {
    CorrectByPerformanceCurve(rules, race, by_ref, distance, &rows, &out);
  } else {
    CorrectByCoefficient(rules, race, by_ref, distance, &rows, &out);
  }
  PlaceAndList(&rows, &out);
  return out;
}

}  // namespace orc::scoring
