#include "lib/fleet/numbers.h"

#include <cmath>
#include <limits>

#include "lib/core/text.h"

namespace orc::fleet {
namespace {

std::vector<double> Speeds(const google::protobuf::RepeatedField<double>& s_per_nm) {
  std::vector<double> kt;
  for (double s : s_per_nm) kt.push_back(s > 0 ? 3600 / s : 0);
  return kt;
}

}  // namespace

std::string CellName(const SpeedGrid& g, size_t course, size_t wind) {
  return FormatNumber(g.wind_speed_kt[wind]) + " kt, " + g.courses[course];
}

RatingNumbers NumbersOf(const orc::v1::Certificate& c) {
  const auto& s = c.scoring();
  RatingNumbers n;
  n.gph = s.gph_s_per_nm();
  n.cdl = s.cdl_m();
  n.ilcwa = s.windward_leeward().tod_s_per_nm();
  n.aphd = s.all_purpose().tod_s_per_nm();
  n.osn = s.coastal().tod_s_per_nm();
  const orc::v1::TripleNumber* triples[] = {&s.triple_offshore(), &s.triple_inshore()};
  double* into[] = {n.triple_offshore, n.triple_inshore};
  for (int k = 0; k < 2; ++k) {
    into[k][0] = triples[k]->low().tod_s_per_nm();
    into[k][1] = triples[k]->medium().tod_s_per_nm();
    into[k][2] = triples[k]->high().tod_s_per_nm();
  }
  return n;
}

const std::vector<Quantity>& Quantities() {
  static const std::vector<Quantity> q = {
      {"GPH", "s/NM", [](const RatingNumbers& n) { return n.gph; }},
      {"ILCWA", "s/NM", [](const RatingNumbers& n) { return n.ilcwa; }},
      {"APHD", "s/NM", [](const RatingNumbers& n) { return n.aphd; }},
      {"OSN", "s/NM", [](const RatingNumbers& n) { return n.osn; }},
      {"CDL", "m", [](const RatingNumbers& n) { return n.cdl; }},
  };
  return q;
}

SpeedGrid SpeedsOf(const orc::v1::Certificate& c) {
  const auto& a = c.allowances();
  SpeedGrid g;
  g.wind_speed_kt.assign(a.wind_speed_kt().begin(), a.wind_speed_kt().end());
  g.courses.push_back("beat");
  g.kt.push_back(Speeds(a.beat_s_per_nm()));
  for (const auto& row : a.fixed_angles()) {
    g.courses.push_back(FormatNumber(row.twa_deg()) + "\u00b0");
    g.kt.push_back(Speeds(row.s_per_nm()));
  }
  g.courses.push_back("run");
  g.kt.push_back(Speeds(a.run_s_per_nm()));
  for (auto& row : g.kt) row.resize(g.wind_speed_kt.size(), 0);
  return g;
}

std::vector<std::vector<double>> SpeedDeltas(const SpeedGrid& a, const SpeedGrid& b) {
  std::vector<std::vector<double>> d(
      a.courses.size(),
      std::vector<double>(a.wind_speed_kt.size(), std::numeric_limits<double>::quiet_NaN()));
  for (size_t c = 0; c < a.courses.size(); ++c) {
    size_t cb = 0;
    while (cb < b.courses.size() && b.courses[cb] != a.courses[c]) ++cb;
    if (cb == b.courses.size()) continue;
    for (size_t w = 0; w < a.wind_speed_kt.size(); ++w) {
      for (size_t wb = 0; wb < b.wind_speed_kt.size(); ++wb) {
        if (std::fabs(b.wind_speed_kt[wb] - a.wind_speed_kt[w]) > 1e-6) continue;
        if (a.kt[c][w] > 0 && b.kt[cb][wb] > 0) d[c][w] = PercentChange(b.kt[cb][wb], a.kt[c][w]);
      }
    }
  }
  return d;
}

void WorstCell(const SpeedGrid& grid, const std::vector<std::vector<double>>& deltas, double* worst,
               std::string* where) {
  *worst = 0;
  where->clear();
  for (size_t c = 0; c < deltas.size(); ++c) {
    for (size_t w = 0; w < deltas[c].size(); ++w) {
      const double v = deltas[c][w];
      if (std::isfinite(v) && (where->empty() || std::fabs(v) > std::fabs(*worst))) {
        *worst = v;
        *where = CellName(grid, c, w);
      }
    }
  }
}

double PercentChange(double a, double b) { return a > 0 && b > 0 ? (a / b - 1) * 100 : 0; }

}  // namespace orc::fleet
