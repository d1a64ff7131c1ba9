#include "lib/export/polar_compare.h"

#include <cmath>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/core/units.h"

namespace orc::polars {
namespace {

using units::MsToKnots;
using units::Radians;

std::optional<double> Positive(double v) {
  return v > 0 && std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

// Index of a wind speed in a table, or -1.
int WindIndex(const orc::v1::TimeAllowances& t, double tws_kt) {
  for (int i = 0; i < t.wind_speed_kt_size(); ++i) {
    if (SameWindKt(t.wind_speed_kt(i), tws_kt)) return i;
  }
  return -1;
}

const WindCurve* WindOf(const SailingPolar& p, double tws_ms) {
  for (const WindCurve& w : p.winds) {
    if (SameWindKt(MsToKnots(w.tws_ms()), MsToKnots(tws_ms))) return &w;
  }
  return nullptr;
}

std::vector<SideBySide> Speeds(const std::vector<const WindCurve*>& curves,
                               const CompareOptions& options) {
  constexpr int kKnots = 2, kDegrees = 1;
  auto row = [&](const std::string& label, int decimals, auto value) {
    SideBySide r{label, {}, decimals};
    for (const WindCurve* w : curves) r.values.push_back(value(*w));
    return r;
  };
  std::vector<SideBySide> rows;
  rows.push_back(row("Beat VMG", kKnots,
                     [](const WindCurve& w) { return Positive(MsToKnots(w.beat().vmg_ms())); }));
  rows.push_back(row("Beat angle", kDegrees, [](const WindCurve& w) {
    return Positive(units::Degrees(w.beat().twa_rad));
  }));
  for (double a : options.angles_deg) {
    rows.push_back(
        row(FormatNumber(a) + "\u00b0", kKnots, [&](const WindCurve& w) -> std::optional<double> {
          const SpeedSample s = w.Speed(Radians(a));
          if (s.basis != Basis::kData) return std::nullopt;
          return MsToKnots(s.speed_ms);
        }));
  }
  rows.push_back(row("Run VMG", kKnots,
                     [](const WindCurve& w) { return Positive(MsToKnots(w.run().vmg_ms())); }));
  rows.push_back(row("Gybe angle", kDegrees,
                     [](const WindCurve& w) { return Positive(units::Degrees(w.run().twa_rad)); }));
  return rows;
}

}  // namespace

bool CompareOptions::IsValid(std::string* why) const {
  std::string problem;
  for (double a : angles_deg) {
    if (!(a > 0 && a <= 180)) {
      problem = "angle " + FormatNumber(a) + " deg — expected (0, 180]";
      break;
    }
  }
  if (why) *why = problem;
  return problem.empty();
}

Comparison CompareOf(const std::vector<SailingPolar>& polars, const CompareOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("polar-compare options: " + why);
  if (polars.size() < 2) {
    throw InputError("polar-compare: " + std::to_string(polars.size()) +
                     " polar — expected two or more to compare");
  }
  Comparison c;
  for (const SailingPolar& p : polars) {
    c.labels.push_back(p.label);
    c.descriptions.push_back(p.description);
  }
  for (const WindCurve& w : polars.front().winds) {
    WindComparison wind{w.tws_ms(), {}, {}};
    for (const SailingPolar& p : polars) {
      if (const WindCurve* found = WindOf(p, w.tws_ms())) wind.curves.push_back(found);
    }
    if (wind.curves.size() != polars.size()) continue;
    wind.speeds = Speeds(wind.curves, options);
    c.winds.push_back(std::move(wind));
  }
  if (c.winds.empty()) {
    throw InputError("polar-compare: " + polars[0].label + " and the others share no wind speed");
  }

  auto number = [&](const std::string& label, auto value) {
    SideBySide r{label, {}};
    for (const SailingPolar& p : polars) r.values.push_back(Positive(value(p.scoring)));
    c.single_numbers.push_back(r);
  };
  number("GPH", [](const orc::v1::Scoring& s) { return s.gph_s_per_nm(); });
  number("All purpose", [](const orc::v1::Scoring& s) { return s.all_purpose().tod_s_per_nm(); });
  number("Windward / Leeward",
         [](const orc::v1::Scoring& s) { return s.windward_leeward().tod_s_per_nm(); });
  number("Coastal / Long distance",
         [](const orc::v1::Scoring& s) { return s.coastal().tod_s_per_nm(); });
  number("Predominantly upwind",
         [](const orc::v1::Scoring& s) { return s.predominantly_upwind().tod_s_per_nm(); });
  number("Predominantly downwind",
         [](const orc::v1::Scoring& s) { return s.predominantly_downwind().tod_s_per_nm(); });

  for (double tws : polars.front().allowances.wind_speed_kt()) {
    bool everyone = true;
    for (const SailingPolar& p : polars) everyone = everyone && WindIndex(p.allowances, tws) >= 0;
    if (everyone) c.course_winds_kt.push_back(tws);
  }
  using Row = const google::protobuf::RepeatedField<double>& (orc::v1::TimeAllowances::*)() const;
  const std::pair<const char*, Row> courses[] = {
      {"Windward / Leeward", &orc::v1::TimeAllowances::wl_s_per_nm},
      {"All purpose", &orc::v1::TimeAllowances::cr_s_per_nm},
      {"Coastal / Long distance", &orc::v1::TimeAllowances::oc_s_per_nm}};
  for (const auto& [name, field] : courses) {
    std::vector<SideBySide> rows;
    for (double tws : c.course_winds_kt) {
      SideBySide r{FormatNumber(tws) + " kt", {}};
      for (const SailingPolar& p : polars) {
        const auto& values = (p.allowances.*field)();
        const int i = WindIndex(p.allowances, tws);
        r.values.push_back(i < values.size() ? Positive(values[i]) : std::nullopt);
      }
      rows.push_back(r);
    }
    c.courses.emplace_back(name, rows);
  }
  return c;
}

}  // namespace orc::polars
