#include "lib/boat/plausibility.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lib/core/units.h"

namespace orc::boat {
namespace {

// Bands of plausible ratios. Outside them a measurement is more likely
// mistyped than real; each is wide enough for every sample and published
// boat we know (racers, cruisers, sportboats, old and new).
constexpr double kPOverIg[] = {0.6, 1.7};      // mainsail hoist / foretriangle height
constexpr double kEOverJ[] = {0.3, 3.5};       // mainsail foot / foretriangle base
constexpr double kPOverE[] = {1.5, 8.0};       // mainsail aspect ratio
constexpr double kIgOverJ[] = {1.5, 8.0};      // foretriangle aspect ratio
constexpr double kMastOverLoa[] = {0.6, 2.6};  // (P + BAS) / LOA
constexpr double kIspOverIg[] = {0.8, 1.4};    // spinnaker halyard / jib halyard
// Mainsail girths against those of the triangle on P and E (0.75, 0.5,
// 0.25 E at the quarter, half and three-quarter heights): a hollow leech
// below the triangle, a square top about twice it at three quarters.
constexpr double kGirthOverTriangle[] = {0.8, 2.4};
constexpr double kMaxLpOverJ = 1.8;  // a 180 % genoa
// Rated areas against triangles of the measured dimensions.
constexpr double kMainOverTriangle[] = {0.9, 2.0};        // main / (0.5 P E)
constexpr double kJibOverForetriangle[] = {0.4, 2.2};     // jib / (0.5 IG J)
constexpr double kSpinnakerOverIspJ[] = {0.6, 4.0};       // spinnaker / (ISP J)
constexpr double kFlyingOverForetriangle[] = {0.5, 4.0};  // flying headsail / (0.5 IG J)
constexpr double kMaxFootOverTack = 2.8;                  // spinnaker foot / tack distance
// Crew: declared against the default of eq 4.1 and the light ship.
constexpr double kMaxCrewOverDefault = 2.0;
constexpr double kMaxCrewOverDisplacement = 0.6;
// Light displacement / (rho LSM0^3): ultralights about 0.0015, heavy
// cruisers 0.012.
constexpr double kDisplacementLength[] = {0.0006, 0.03};
constexpr double kMaxInclineSpread = 0.15;  // readings' moment per heel, (max - min) / mean
constexpr double kMaxGmOverBeam = 1.0;
// The light ship's G below the water, as a fraction of the draft: a deep
// bulb keel brings it to about a quarter of the draft.
constexpr double kMaxGDepthOverDraft = 0.5;
constexpr double kMinLpsDeg = 80;

std::string Rounded(double v, int decimals = 2) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  std::string s(buf);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

class Warnings {
 public:
  explicit Warnings(const std::string& path) : path_(path) {}
  void Add(const std::string& field, const std::string& what) {
    out_.push_back(path_ + ": " + field + ": " + what);
  }
  // A ratio outside [band[0], band[1]].
  void Ratio(const std::string& field, double value, double reference, const char* value_name,
             const char* reference_name, const double (&band)[2], const std::string& check) {
    if (!(reference > 0) || !(value > 0)) return;
    const double r = value / reference;
    if (r >= band[0] && r <= band[1]) return;
    Add(field, std::string(value_name) + " " + Rounded(value) + " m is " + Rounded(r) + " " +
                   reference_name + " (" + Rounded(value / r) + " m), " +
                   (r < band[0] ? "less" : "more") + " than a yacht's " + Rounded(band[0], 3) +
                   " to " + Rounded(band[1], 3) + " — check " + check);
  }
  std::vector<std::string> Take() { return std::move(out_); }

 private:
  std::string path_;
  std::vector<std::string> out_;
};

bool Defaulted(const orc::v1::Boat& boat, const std::string& prefix) {
  return std::any_of(boat.defaulted().begin(), boat.defaulted().end(),
                     [&](const auto& d) { return d.field().rfind(prefix, 0) == 0; });
}

}  // namespace

std::vector<std::string> RigPlausibility(const orc::v1::Boat& boat, double loa_m,
                                         const orc::v1::RatedAreas* areas,
                                         const std::string& boat_path) {
  Warnings w(boat_path);
  const auto& r = boat.rig();
  w.Ratio("rig.p_m", r.p_m(), r.ig_m(), "P", "IG", kPOverIg, "P and IG");
  w.Ratio("rig.e_m", r.e_m(), r.j_m(), "E", "J", kEOverJ, "E and J");
  w.Ratio("rig.p_m", r.p_m(), r.e_m(), "P", "E", kPOverE, "P and E");
  w.Ratio("rig.ig_m", r.ig_m(), r.j_m(), "IG", "J", kIgOverJ, "IG and J");
  if (loa_m > 0) {
    const double mast = r.p_m() + r.bas_m();
    const double ratio = mast / loa_m;
    if (ratio < kMastOverLoa[0] || ratio > kMastOverLoa[1]) {
      w.Add("rig.p_m", "the mainsail head (P + BAS) is " + Rounded(mast) +
                           " m above the sheer on a " + Rounded(loa_m) + " m hull, " +
                           Rounded(ratio) + " LOA against a yacht's " + Rounded(kMastOverLoa[0]) +
                           " to " + Rounded(kMastOverLoa[1]) +
                           " — check P, BAS and the offset file");
    }
  }
  if (r.has_isp_m())
    w.Ratio("rig.isp_m", r.isp_m(), r.ig_m(), "ISP", "IG", kIspOverIg, "ISP and IG");

  const auto& sails = boat.sails();
  for (int i = 0; i < sails.mainsails_size(); ++i) {
    const auto& m = sails.mainsails(i);
    const std::string f = "sails.mainsails[" + std::to_string(i) + "]";
    if (Defaulted(boat, f) || !m.has_mqw_m()) continue;
    const std::pair<double, const char*> girths[] = {{m.mqw_m() / (0.75 * r.e_m()), "mqw_m"},
                                                     {m.mhw_m() / (0.5 * r.e_m()), "mhw_m"},
                                                     {m.mtw_m() / (0.25 * r.e_m()), "mtw_m"}};
    for (const auto& [ratio, name] : girths) {
      if (ratio >= kGirthOverTriangle[0] && ratio <= kGirthOverTriangle[1]) continue;
      w.Add(f + "." + name, "the girth is " + Rounded(ratio) +
                                " times that of a triangle on P and E, against a mainsail's " +
                                Rounded(kGirthOverTriangle[0]) + " to " +
                                Rounded(kGirthOverTriangle[1]) + " — check the girths and E (" +
                                Rounded(r.e_m()) + " m)");
      break;
    }
  }
  for (int i = 0; i < sails.headsails_size(); ++i) {
    const auto& h = sails.headsails(i);
    if (r.j_m() > 0 && h.hlp_m() > kMaxLpOverJ * r.j_m()) {
      w.Add("sails.headsails[" + std::to_string(i) + "].hlp_m",
            "HLP " + Rounded(h.hlp_m()) + " m is " + Rounded(h.hlp_m() / r.j_m()) + " J (" +
                Rounded(r.j_m()) + " m), more than a " + Rounded(100 * kMaxLpOverJ, 0) +
                " % genoa — check HLP and J");
    }
  }
  for (int i = 0; i < sails.spinnakers_size(); ++i) {
    const auto& s = sails.spinnakers(i);
    const double tack =
        std::max(r.j_m(), s.tack() == orc::v1::SPINNAKER_TACK_CENTRELINE ? r.tps_m() : r.spl_m());
    if (tack > 0 && s.sfl_m() > kMaxFootOverTack * tack) {
      w.Add("sails.spinnakers[" + std::to_string(i) + "].sfl_m",
            "SFL " + Rounded(s.sfl_m()) + " m is " + Rounded(s.sfl_m() / tack) +
                " times the tack distance (" + Rounded(tack) +
                " m, the larger of J and SPL or TPS), " + "more than a spinnaker's " +
                Rounded(kMaxFootOverTack) + " — check SFL, SPL, TPS and J");
    }
  }
  if (areas != nullptr) {
    auto area = [&](const char* field, double value, double triangle, const char* what,
                    const char* triangle_name, const double(&band)[2]) {
      if (!(value > 0) || !(triangle > 0)) return;
      const double ratio = value / triangle;
      if (ratio >= band[0] && ratio <= band[1]) return;
      w.Add(field, std::string("the rated ") + what + " area " + Rounded(value, 1) + " m2 is " +
                       Rounded(ratio) + " times " + triangle_name + " (" + Rounded(triangle, 1) +
                       " m2), against a yacht's " + Rounded(band[0]) + " to " + Rounded(band[1]) +
                       " — check its measurements and the rig's");
    };
    const double foretriangle = 0.5 * r.ig_m() * r.j_m();
    area("sails.mainsails", areas->main_m2(), 0.5 * r.p_m() * r.e_m(), "mainsail", "0.5 P E",
         kMainOverTriangle);
    area("sails.headsails", areas->jib_m2(), foretriangle, "jib", "the foretriangle 0.5 IG J",
         kJibOverForetriangle);
    area("sails.spinnakers", std::max(areas->symmetric_m2(), areas->asymmetric_m2()),
         r.isp_m() * r.j_m(), "spinnaker", "ISP J", kSpinnakerOverIspJ);
    area("sails.flying_headsails", areas->flying_headsail_m2(), foretriangle, "flying headsail",
         "the foretriangle 0.5 IG J", kFlyingOverForetriangle);
  }
  return w.Take();
}

HullFacts HullFactsOf(const orc::v1::Lpp& lpp) {
  HullFacts h;
  h.loa_m = lpp.hull().loa_m();
  h.bmax_m = lpp.hull().bmax_m();
  h.lsm0_m = lpp.lsm0_m();
  const auto& m = lpp.measurement_trim();
  h.light_displacement_kg = m.displacement_kg();
  h.default_crew_kg = lpp.sailing_trim_weights().crew_default_kg();
  h.crew_count = lpp.stability().crew().crew_count();
  const auto& s = lpp.stability();
  h.gm_m = lpp.inputs().inclining_gm_m() > 0 ? s.gm_measurement_m() : 0;
  h.vcg_m = s.vcg_measurement_m();
  const double water = m.plane().height_m() + m.plane().slope() * s.lcg_measurement_m();
  h.g_depth_m = water - h.vcg_m;
  h.tmax_m = m.tmax_m();
  double sheer = 1e300;
  for (const auto& p : lpp.hull().sheer()) sheer = std::min(sheer, p.sheer_z_m());
  h.g_below_sheer_m = lpp.hull().sheer_size() > 0 ? sheer - h.vcg_m : 0;
  h.lps_rad = s.lps_rad();
  return h;
}

std::vector<std::string> HullPlausibility(const orc::v1::Boat& boat, const HullFacts& hull,
                                          const std::string& boat_path) {
  Warnings w(boat_path);
  const double light = hull.light_displacement_kg;
  if (boat.crew().has_crew_weight_kg() && light > 0) {
    const double crew = boat.crew().crew_weight_kg();
    const double of_light = crew / light;
    const double of_default = hull.default_crew_kg > 0 ? crew / hull.default_crew_kg : 0;
    if (of_light > kMaxCrewOverDisplacement || of_default > kMaxCrewOverDefault) {
      w.Add("crew.crew_weight_kg",
            "a declared crew of " + Rounded(crew, 0) + " kg (" + Rounded(hull.crew_count) +
                " persons) is " + Rounded(100 * of_light, 0) + " % of the light displacement (" +
                Rounded(light, 0) + " kg)" +
                (of_default > 0
                     ? " and " + Rounded(of_default) + " times the default crew of eq 4.1 (" +
                           Rounded(hull.default_crew_kg, 0) + " kg)"
                     : std::string()) +
                "; a yacht's crew is at most " + Rounded(100 * kMaxCrewOverDisplacement, 0) +
                " % of it and " + Rounded(kMaxCrewOverDefault, 1) +
                " times the default — check the crew weight");
    }
  }
  if (hull.lsm0_m > 0 && light > 0) {
    const double density =
        boat.afloat().has_water_density_kgm3() ? boat.afloat().water_density_kgm3() : 1025;
    const double ratio = light / (density * std::pow(hull.lsm0_m, 3));
    if (ratio < kDisplacementLength[0] || ratio > kDisplacementLength[1]) {
      w.Add("afloat", "the freeboards float the hull at " + Rounded(light, 0) + " kg, " +
                          Rounded(ratio, 4) + " of the cube of LSM0 (" + Rounded(hull.lsm0_m) +
                          " m) in water, against a yacht's " + Rounded(kDisplacementLength[0], 4) +
                          " to " + Rounded(kDisplacementLength[1], 3) +
                          " — check FFM, FAM and that the offset file is this boat's");
    }
  }
  const auto& incline = boat.afloat().inclining();
  double lo = 1e300, hi = 0, sum = 0;
  int n = 0;
  for (const auto& reading : incline.readings()) {
    const double tan_heel = reading.has_heel_deg()
                                ? std::tan(units::Radians(reading.heel_deg()))
                                : reading.deflection_m() / reading.pendulum_length_m();
    if (!(tan_heel > 0)) continue;
    const double per_heel = reading.weight_kg() * reading.arm_m() / tan_heel;
    lo = std::min(lo, per_heel);
    hi = std::max(hi, per_heel);
    sum += per_heel;
    ++n;
  }
  if (n >= 2 && (hi - lo) / (sum / n) > kMaxInclineSpread) {
    w.Add("afloat.inclining.readings",
          "the readings give " + Rounded(lo * units::kGravity * std::tan(units::Radians(1)), 0) +
              " to " + Rounded(hi * units::kGravity * std::tan(units::Radians(1)), 0) +
              " N m per degree of heel, " + Rounded(100 * (hi - lo) / (sum / n), 0) +
              " % apart, more than an inclining test's " + Rounded(100 * kMaxInclineSpread, 0) +
              " % — check the weights, arms and heels");
  }
  if (hull.gm_m > 0 || incline.readings_size() > 0 || incline.has_measured_rm1_nm()) {
    if (hull.tmax_m > 0 && hull.g_depth_m > kMaxGDepthOverDraft * hull.tmax_m) {
      w.Add("afloat.inclining", "the inclining test puts the light ship's centre of gravity " +
                                    Rounded(hull.g_depth_m) + " m below the water, " +
                                    Rounded(100 * hull.g_depth_m / hull.tmax_m, 0) +
                                    " % of the draft (" + Rounded(hull.tmax_m) +
                                    " m), lower than any yacht's " +
                                    Rounded(100 * kMaxGDepthOverDraft, 0) +
                                    " % — check the inclining test and the freeboards");
    }
    if (hull.g_below_sheer_m < 0) {
      w.Add("afloat.inclining",
            "the inclining test puts the light ship's centre of gravity " +
                Rounded(-hull.g_below_sheer_m) +
                " m above the lowest sheer — check the inclining test and the freeboards");
    }
    if (hull.gm_m > kMaxGmOverBeam * hull.bmax_m && hull.bmax_m > 0) {
      w.Add("afloat.inclining", "GM " + Rounded(hull.gm_m) + " m is more than the beam (" +
                                    Rounded(hull.bmax_m) + " m) — check the inclining test");
    }
  }
  if (hull.lps_rad > 0 && units::Degrees(hull.lps_rad) < kMinLpsDeg) {
    w.Add("afloat.inclining", "the limit of positive stability is " +
                                  Rounded(units::Degrees(hull.lps_rad), 1) + " deg, below the " +
                                  Rounded(kMinLpsDeg, 0) +
                                  " deg of any ballasted yacht — check the inclining test");
  }
  return w.Take();
}

}  // namespace orc::boat
