#include "lib/certificate/certificate_view.h"

#include <cmath>
#include <cstdio>

#include "lib/certificate/dates.h"
#include "lib/certificate/view_blocks.h"
#include "lib/core/units.h"
#include "lib/rating/continuous_polar.h"
#include "lib/rating/published_polar.h"
#include "lib/rating/time_allowances.h"

namespace orc::certificate {
namespace {

using orc::v1::Certificate;
using orc::v1::TimeAllowances;

std::string Kt(double v) { return Decimals(v, 2); }
std::string Deg(double v) { return Decimals(v, 1) + "\u00b0"; }

std::vector<std::string> WindHeader(const TimeAllowances& t) {
  std::vector<std::string> h = {"Wind velocity"};
  for (double w : t.wind_speed_kt()) h.push_back(Decimals(w, 0) + " kt");
  return h;
}

template <class Row, class Format>
std::vector<std::string> RowOf(const std::string& label, const Row& row, const Format& format) {
  std::vector<std::string> cells = {label};
  for (double v : row) cells.push_back(format(v));
  return cells;
}

// Whether a certificate's own velocities (certify) match its table's shape.
bool HasVelocities(const orc::v1::RatedVelocities& v, const TimeAllowances& t) {
  if (v.wind_speed_kt_size() != t.wind_speed_kt_size() ||
      v.fixed_angles_size() != t.fixed_angles_size()) {
    return false;
  }
  const int n = t.wind_speed_kt_size();
  bool ok = v.beat_vmg_kt_size() == n && v.run_vmg_kt_size() == n;
  for (const auto& row : v.fixed_angles()) ok = ok && row.speed_kt_size() == n;
  return ok;
}

// Table 8.1: the certificate's rated velocities, or for one from the feed
// 3600 / its published allowances.
Table Velocities(const Certificate& c) {
  const TimeAllowances& t = c.allowances();
  Table table{"Rated boat velocities in knots", WindHeader(t), {}, {}, ""};
  auto speed = [](double s_per_nm) { return Kt(3600 / s_per_nm); };
  table.rows.push_back(RowOf("Beat angles", t.beat_angle_deg(), Deg));
  const bool own = HasVelocities(c.velocities(), t);
  const orc::v1::RatedVelocities& v = c.velocities();
  table.rows.push_back(own ? RowOf("Beat VMG", v.beat_vmg_kt(), Kt)
                           : RowOf("Beat VMG", t.beat_s_per_nm(), speed));
  table.sections.push_back({table.rows.size(), ""});
  for (int i = 0; i < t.fixed_angles_size(); ++i) {
    const std::string label = Decimals(t.fixed_angles(i).twa_deg(), 0) + "\u00b0";
    table.rows.push_back(own ? RowOf(label, v.fixed_angles(i).speed_kt(), Kt)
                             : RowOf(label, t.fixed_angles(i).s_per_nm(), speed));
  }
  table.sections.push_back({table.rows.size(), ""});
  table.rows.push_back(own ? RowOf("Run VMG", v.run_vmg_kt(), Kt)
                           : RowOf("Run VMG", t.run_s_per_nm(), speed));
  table.rows.push_back(RowOf("Gybe angles", t.gybe_angle_deg(), Deg));
  if (!own) table.note = "Speeds are 3600 / the published time allowances.";
  return table;
}

Table Allowances(const TimeAllowances& t) {
  Table table{"Time allowances in secs/NM", WindHeader(t), {}, {}, ""};
  auto s = [](double v) { return Decimals(v, 1); };
  table.rows.push_back(RowOf("Beat VMG", t.beat_s_per_nm(), s));
  for (const auto& row : t.fixed_angles()) {
    table.rows.push_back(RowOf(Decimals(row.twa_deg(), 0) + "\u00b0", row.s_per_nm(), s));
  }
  table.rows.push_back(RowOf("Run VMG", t.run_s_per_nm(), s));
  if (!t.straight_line().empty()) {
    table.sections.push_back({table.rows.size(), "Straight line"});
    for (const auto& row : t.straight_line()) {
      table.rows.push_back(RowOf(Decimals(row.twa_deg(), 0) + "\u00b0", row.s_per_nm(), s));
    }
  }
  table.sections.push_back({table.rows.size(), "Selected courses"});
  table.rows.push_back(RowOf("Windward / Leeward", t.wl_s_per_nm(), s));
  table.rows.push_back(RowOf("All purpose", t.cr_s_per_nm(), s));
  table.rows.push_back(RowOf("Coastal / Long distance", t.oc_s_per_nm(), s));
  return table;
}

Table SingleNumbers(const orc::v1::Scoring& s) {
  Table table{
      "Single number scoring options", {"Course", "Time on Distance", "Time on Time"}, {}, {}, ""};
  auto add = [&](const char* name, const orc::v1::SingleNumber& n) {
    table.rows.push_back({name, Decimals(n.tod_s_per_nm(), 1), Decimals(n.tot(), 4)});
  };
  add("Windward / Leeward", s.windward_leeward());
  add("All purpose", s.all_purpose());
  add("Coastal / Long distance", s.coastal());
  add("Predominantly upwind", s.predominantly_upwind());
  add("Predominantly downwind", s.predominantly_downwind());
  return table;
}

Table TripleNumbers(const orc::v1::Scoring& s, const orc::v1::ScoringRules& ranges) {
  Table table{"Triple number",
              {"Wind range", "Offshore ToD", "Offshore ToT", "Inshore ToD", "Inshore ToT"},
              {},
              {},
              ""};
  auto add = [&](const std::string& name, const orc::v1::SingleNumber& offshore,
                 const orc::v1::SingleNumber& inshore) {
    table.rows.push_back({name, Decimals(offshore.tod_s_per_nm(), 1), Decimals(offshore.tot(), 4),
                          Decimals(inshore.tod_s_per_nm(), 1), Decimals(inshore.tot(), 4)});
  };
  const std::string low = Decimals(ranges.triple_low_below_kt(), 0);
  const std::string high = Decimals(ranges.triple_high_from_kt(), 0);
  add("Low < " + low + " kt", s.triple_offshore().low(), s.triple_inshore().low());
  add("Medium " + low + "\u2013" + high + " kt", s.triple_offshore().medium(),
      s.triple_inshore().medium());
  add("High \u2265 " + high + " kt", s.triple_offshore().high(), s.triple_inshore().high());
  return table;
}

std::vector<PlotCurve> Curves(const Certificate& c, const orc::v1::RatingRules& rules,
                              std::string* note) {
  const TimeAllowances& t = c.allowances();
  std::vector<PlotCurve> curves;
  for (int i = 0; i < t.wind_speed_kt_size(); ++i) {
    PlotCurve curve;
    curve.wind_speed_kt = t.wind_speed_kt(i);
    curve.beat_twa_deg = t.beat_angle_deg(i);
    curve.beat_speed_kt = 3600 / t.beat_s_per_nm(i) / std::cos(units::Radians(curve.beat_twa_deg));
    curve.gybe_twa_deg = t.gybe_angle_deg(i);
    curve.gybe_speed_kt =
        3600 / t.run_s_per_nm(i) / std::abs(std::cos(units::Radians(curve.gybe_twa_deg)));
    for (const auto& p : c.polar()) {
      if (std::abs(p.wind_speed_kt() - curve.wind_speed_kt) > 1e-6) continue;
      curve.twa_deg.assign(p.twa_deg().begin(), p.twa_deg().end());
      curve.speed_kt.assign(p.speed_kt().begin(), p.speed_kt().end());
    }
    if (curve.twa_deg.empty()) {
      const rating::ContinuousPolar polar =
          rating::PolarFromAllowances(t, i, units::Radians(rules.continuous_polar_step_deg()));
      const double from = units::Degrees(polar.min_twa_rad()),
                   to = units::Degrees(polar.max_twa_rad());
      for (double a = from; a < to + 1e-9; a += 1) {
        const double twa = std::min(a, to);
        curve.twa_deg.push_back(twa);
        curve.speed_kt.push_back(units::MsToKnots(polar.Speed(units::Radians(twa))));
      }
    }
    curves.push_back(curve);
  }
  *note = c.polar().empty()
              ? "Curves drawn on a spline through the published points, from the beat to the gybe "
                "angle; dots mark the optimum beat and run angles."
              : "Rated speed on the continuous polar (7.2.1), after Dynamic Allowance, non-manual "
                "power and RS; dots mark the optimum beat and run angles.";
  return curves;
}

}  // namespace

std::string Decimals(double value, int decimals) {
  if (!std::isfinite(value)) return "-";
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, value);
  return buf;
}

CertificateView ViewOf(const Certificate& c, const orc::v1::RatingRules& rules) {
  const auto& id = c.identity();
  const auto& d = c.data();
  const auto& s = c.scoring();
  const bool feed = c.source() == orc::v1::CERTIFICATE_SOURCE_ORC_FEED;
  CertificateView v;
  const std::string kind = id.cert_type() == "CLUB" ? "ORC Club" : "ORC International";
  v.title =
      kind + " Certificate " + std::to_string(id.vpp_year() ? id.vpp_year() : rules.rating_year());
  v.family = id.family() == "DH"                           ? "Double handed"
             : id.family() == "NS"                         ? "Non-spinnaker"
             : id.family() == "ORC" || id.family().empty() ? "Full crew"
                                                           : id.family();
  v.yacht = id.yacht_name();
  v.subtitle = id.sail_no() + (id.class_name().empty() ? "" : "  \u00b7  " + id.class_name());

  auto add = [](std::vector<LabelledValue>* to, const std::string& label,
                const std::string& value) {
    if (!value.empty()) to->push_back({label, value});
  };
  add(&v.validity, "Reference", id.ref_no());
  add(&v.validity, "Certificate no.", id.cert_no());
  add(&v.validity, "Issued", id.issue_date().empty() ? "-" : PrintedDate(id.issue_date()));
  add(&v.validity, "Valid until",
      !id.valid_until().empty() ? PrintedDate(id.valid_until())
      : feed                    ? "not in ORC's feed"
                                : "-");

  // A handful of notes keep the first page a page; cert.pb holds them all.
  constexpr int kShownNotes = 6;
  for (int i = 0; i < c.notes_size() && i < kShownNotes - 1; ++i) v.notes.push_back(c.notes(i));
  if (c.notes_size() == kShownNotes) v.notes.push_back(c.notes(kShownNotes - 1));
  if (c.notes_size() > kShownNotes) {
    v.notes.push_back(
        "And " + std::to_string(c.notes_size() - kShownNotes + 1) +
        " more warnings of the input files, all kept in the certificate file (orcdump "
        "cert.pb shows them under notes).");
  }
  if (feed) {
    v.about =
        "Published values of ORC's rating-data feed. The feed publishes the ratings, the time "
        "allowances and the main data; the rig, the sail inventory, the propeller, the stability "
        "curve and the expiry date are not in it and are not shown.";
  }

  v.identity = IdentityBlock(c);
  v.hull = HullBlock(c);
  v.stability = StabilityBlock(c, &v.righting);
  v.rig = RigBlock(c);
  v.propeller = PropellerBlock(c);
  v.sails = SailsTable(c);

  v.ratings.title = "Ratings";
  add(&v.ratings.items, "GPH", Decimals(s.gph_s_per_nm(), 1) + " s/NM");
  add(&v.ratings.items, "CDL", Decimals(s.cdl_m(), 3) + " m");
  add(&v.ratings.items, "Dynamic allowance", Decimals(d.dynamic_allowance_percent(), 2) + " %");
  if (!feed) {
    add(&v.ratings.items, "Non-manual power", Decimals(d.non_manual_power_percent(), 2) + " %");
    add(&v.ratings.items, "RS assessment", Decimals(d.rs_percent(), 2) + " %");
  }

  v.single_numbers = SingleNumbers(s);
  v.triple_numbers = TripleNumbers(s, rules.scoring());
  v.velocities = Velocities(c);
  v.allowances = Allowances(c.allowances());
  v.national = NationalTable(c);
  v.polar = Curves(c, rules, &v.polar_note);

  if (feed) {
    v.source = "Published values of ORC's rating-data feed";
  } else {
    v.source = "Computed with the open ORC VPP 2026 implementation (certify) from the rated polar";
    if (!c.polar_tool().empty()) v.source += " of a velocity prediction by " + c.polar_tool();
  }
  if (!c.provenance().rules_id().empty()) v.source += "; rules data " + c.provenance().rules_id();
  v.units =
      "Time allowances are seconds per nautical mile, TA = 3600 / v (8.1.2); Time on Time = 600 / "
      "Time on Distance (8.2.2). Fixed angles are the best VMC on the continuous polar.";
  return v;
}

}  // namespace orc::certificate
