#include "lib/scoring/course_curve.h"

#include "lib/core/error.h"
#include "lib/core/units.h"
#include "lib/rating/continuous_polar.h"
#include "lib/rating/published_polar.h"

namespace orc::scoring {
namespace {

using orc::v1::Certificate;
using orc::v1::CourseKind;

std::vector<double> ConstructedCourse(const orc::v1::RatingRules& rules,
                                      const orc::v1::TimeAllowances& table,
                                      const orc::v1::Course& course) {
  const double step = units::Radians(rules.continuous_polar_step_deg());
  double length = 0;
  for (const auto& leg : course.legs()) length += leg.distance_nm();
  std::vector<double> out;
  for (int i = 0; i < table.wind_speed_kt_size(); ++i) {
    const rating::ContinuousPolar polar = rating::PolarFromAllowances(table, i, step);
    double time = 0;
    for (const auto& leg : course.legs()) {
      time += leg.distance_nm() * units::kNauticalMile / polar.Vmc(units::Radians(leg.twa_deg()));
    }
    out.push_back(time / length);
  }
  return out;
}

}  // namespace

CourseCurve::CourseCurve(const orc::v1::RatingRules& rules, const Certificate& certificate,
                         const orc::v1::Course& course) {
  const auto& t = certificate.allowances();
  winds_.assign(t.wind_speed_kt().begin(), t.wind_speed_kt().end());
  switch (course.kind()) {
    case CourseKind::COURSE_KIND_WINDWARD_LEEWARD:
      allowances_.assign(t.wl_s_per_nm().begin(), t.wl_s_per_nm().end());
      break;
    case CourseKind::COURSE_KIND_ALL_PURPOSE:
      allowances_.assign(t.cr_s_per_nm().begin(), t.cr_s_per_nm().end());
      break;
    case CourseKind::COURSE_KIND_COASTAL:
      allowances_.assign(t.oc_s_per_nm().begin(), t.oc_s_per_nm().end());
      break;
    case CourseKind::COURSE_KIND_CONSTRUCTED:
      allowances_ = ConstructedCourse(rules, t, course);
      break;
    default: throw InternalError("a course curve of a course without allowances");
  }
  spline_ = CubicSpline(winds_, allowances_);
}

std::optional<NamedNumber> FindNumber(const Certificate& c, const std::string& name) {
  const orc::v1::Scoring& s = c.scoring();
  struct Known {
    const char* tod;
    const char* tot;
    const orc::v1::SingleNumber& number;
  };
  const Known known[] = {
      {"APHD", "APHT", s.all_purpose()},
      {"ILCWA", "TMF_Inshore", s.windward_leeward()},
      {"OSN", "TMF_Offshore", s.coastal()},
      {"Pred_Up_TOD", "Pred_Up_TOT", s.predominantly_upwind()},
      {"Pred_Down_TOD", "Pred_Down_TOT", s.predominantly_downwind()},
      {"TND_Offshore_Low", "TN_Offshore_Low", s.triple_offshore().low()},
      {"TND_Offshore_Medium", "TN_Offshore_Medium", s.triple_offshore().medium()},
      {"TND_Offshore_High", "TN_Offshore_High", s.triple_offshore().high()},
      {"TND_Inshore_Low", "TN_Inshore_Low", s.triple_inshore().low()},
      {"TND_Inshore_Medium", "TN_Inshore_Medium", s.triple_inshore().medium()},
      {"TND_Inshore_High", "TN_Inshore_High", s.triple_inshore().high()},
  };
  for (const Known& k : known) {
    if (name == k.tod) return NamedNumber{k.number.tod_s_per_nm(), false};
    if (name == k.tot) return NamedNumber{k.number.tot(), true};
  }
  if (name == "GPH") return NamedNumber{s.gph_s_per_nm(), false};
  for (const auto& n : c.national_scores()) {
    if (n.field() == name && (n.kind() == "TOD" || n.kind() == "TOT")) {
      return NamedNumber{n.value(), n.kind() == "TOT"};
    }
  }
  return std::nullopt;
}

}  // namespace orc::scoring
