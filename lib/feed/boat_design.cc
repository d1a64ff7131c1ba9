#include "lib/feed/boat_design.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "lib/core/text.h"
#include "lib/core/units.h"
#include "lib/feed/feed_record.h"

namespace orc::feed {
namespace {

using orc::v1::Division;

// Written to 0.1 mm: well inside the tolerances checked. Dividing by the
// whole number of steps per unit gives the double nearest the decimal, which
// the text format prints as written.
double Round(double v, double step = 1e-4) {
  const double per_unit = std::round(1 / step);
  return std::round(v * per_unit) / per_unit;
}

bool Racing(Division d) { return d == orc::v1::DIVISION_RACER || d == orc::v1::DIVISION_SPORTBOAT; }

Division DivisionOf(const std::string& letter, std::vector<std::string>* notes) {
  if (letter == "R") return orc::v1::DIVISION_RACER;
  if (letter == "S") return orc::v1::DIVISION_SPORTBOAT;
  if (letter != "C") notes->push_back("division not published: taken as Cruiser/Racer");
  return orc::v1::DIVISION_CRUISER_RACER;
}

void Require(double value, const char* field, const char* what) {
  if (!(value > 0) || !std::isfinite(value)) {
    throw RecordError(std::string("no ") + what + " (" + field + " " + FormatNumber(value) +
                      ") — the boat cannot be synthesized without it");
  }
}

// The foretriangle base J at which the default spinnaker of eqs 5.13-5.18
// (0.95 hypot(ISP, J) x 1.8 J x 4/6) stays below the published area:
// otherwise riganal would rate the default instead.
double JBelowDefaultSpinnaker(double j, double isp, double area) {
  for (int i = 0; i < 60 && 1.2 * j * 0.95 * std::hypot(isp, j) > 0.99 * area; ++i) j *= 0.97;
  return j;
}

// The inclining test giving this metacentric height (m) in measurement
// trim: readings as a measurer takes them, a weight heeling the boat about
// 2 degrees moved across 80 % of the beam, and half of it.
void SetIncliningTest(const BoatTargets& t, double gm, orc::v1::Boat* boat) {
  // A weight giving about 2 degrees of heel, in 5 kg steps.
  const double arm = Round(0.8 * t.max_beam_m, 0.01);
  const double weight =
      std::max(5.0, std::round(t.displacement_kg * gm * std::tan(units::Radians(2)) / arm / 5) * 5);
  auto* test = boat->mutable_afloat()->mutable_inclining();
  test->clear_readings();
  for (double w : {weight, weight, 0.5 * weight, 0.5 * weight}) {
    auto* r = test->add_readings();
    r->set_weight_kg(w);
    r->set_arm_m(arm);
    r->set_heel_deg(Round(units::Degrees(std::atan(w * arm / (t.displacement_kg * gm))), 1e-4));
  }
}

}  // namespace

void DesignRig(const BoatTargets& t, Division division, int age_year, orc::v1::Boat* boat) {
  const bool racing = Racing(division);
  const bool modern = age_year >= 2005;
  const bool cruiser = division == orc::v1::DIVISION_CRUISER_RACER;
  auto* rig = boat->mutable_rig();
  auto* sails = boat->mutable_sails();

  // Mainsail: aspect ratio P/E and girths as fractions of E by type (a
  // stand-in: square-topped racing mains, moderate roach on cruisers). The
  // measured area (footnote 6 of 5.2.1) is P E (1 + 2 MQW + 2 MHW + 1.5 MTW
  // + MUW + 0.5 MHB) / 8 with the girths in units of E.
  const double aspect = division == orc::v1::DIVISION_SPORTBOAT ? 2.8 : racing ? 3.1 : 2.9;
  const std::array<double, 5> g = racing && modern
                                      ? std::array<double, 5>{0.88, 0.71, 0.50, 0.32, 0.14}
                                  : modern ? std::array<double, 5>{0.87, 0.68, 0.44, 0.26, 0.08}
                                           : std::array<double, 5>{0.86, 0.66, 0.40, 0.22, 0.04};
  const double k = (1 + 2 * g[0] + 2 * g[1] + 1.5 * g[2] + g[3] + 0.5 * g[4]) / 8;
  const double p = std::sqrt(t.area_main_m2 * aspect / k), e = p / aspect;
  const double bas = (racing ? 0.075 : 0.09) * p;
  rig->set_p_m(Round(p));
  rig->set_e_m(Round(e));
  rig->set_bas_m(Round(bas));
  auto* main = sails->add_mainsails();
  main->set_name("M1");
  main->set_mqw_m(Round(g[0] * e));
  main->set_mhw_m(Round(g[1] * e));
  main->set_mtw_m(Round(g[2] * e));
  main->set_muw_m(Round(g[3] * e));
  main->set_mhb_m(Round(g[4] * e));
  const bool low_tech = cruiser && age_year < 2000;
  main->set_material(low_tech ? orc::v1::SAIL_MATERIAL_LOW_TECH : orc::v1::SAIL_MATERIAL_HIGH_TECH);

  // Foretriangle: masthead on older cruiser-racers, fractional otherwise.
  const bool masthead = cruiser && age_year < 1990;
  const double ig = (masthead ? 1.03 : 0.87) * (p + bas);
  const double isp = t.area_asymmetric_m2 > 0 ? std::max(ig, 0.99 * (p + bas))
                     : masthead               ? ig
                                              : 1.04 * ig;
  // Jib: girths as fractions of HLP (HQW 3/4, HHW 1/2, HTW 1/4, HUW 1/8, HHB
  // 1/50), so that eq 5.8 gives 0.1125 HLU HLP 4.455; genoas of 145 % on
  // older cruiser-racers, jibs of 100 % otherwise; J within 22-45 % of IG.
  const double overlap = cruiser && age_year < 2000 ? 1.45 : 1.0;
  double j = 0.3 * ig, hlu = 0, hlp = 0;
  for (int i = 0; i < 6; ++i) {
    hlu = 0.96 * std::hypot(ig, j);
    hlp = t.area_jib_m2 / (0.1125 * 4.455 * hlu);
    j = std::clamp(hlp / overlap, 0.22 * ig, std::min(0.45 * ig, 0.45 * t.loa_m));
  }
  for (double area : {t.area_symmetric_m2, t.area_asymmetric_m2}) {
    if (area > 0) j = JBelowDefaultSpinnaker(j, isp, area);
  }
  rig->set_ig_m(Round(ig));
  rig->set_isp_m(Round(isp));
  rig->set_j_m(Round(j));
  rig->set_sfj_m(0);
  if (t.area_jib_m2 > 0) {
    auto* jib = sails->add_headsails();
    jib->set_name(overlap > 1 ? "G1" : "J1");
    jib->set_hlu_m(Round(hlu));
    jib->set_hlp_m(Round(hlp));
    jib->set_hqw_m(Round(0.75 * hlp));
    jib->set_hhw_m(Round(0.5 * hlp));
    jib->set_htw_m(Round(0.25 * hlp));
    jib->set_huw_m(Round(0.125 * hlp));
    jib->set_hhb_m(Round(0.02 * hlp));
    jib->set_roller_furling(cruiser);
    jib->set_material(main->material());
  }

  // Spinnakers (eq 5.12: SL (SFL + 4 SHW) / 6): the luff from the halyard
  // height, the foot from the area. A symmetric one on a pole of J, an
  // asymmetric one tacked on the centreline at TPS 1.1 J (below the 1.125 J
  // where eq 5.17's default would take over), both longer for a wide foot.
  // The foot is at most 2.7 times the tack distance (a spinnaker's is up to
  // 2.8): a longer pole or sprit where the area asks for a wider sail.
  // Mid-girths (stand-ins): a symmetric runner's shoulders are nearly as
  // wide as its foot, SHW 0.9 SFL, so it is not also run as a headsail set
  // flying (5.2.5, SHW/SFL below 0.85); the asymmetric one at 0.78 stands
  // for the code zero or reacher that most inventories with asymmetrics
  // hold and 5.2.5 runs (the feed gives only the largest area). With the
  // symmetric at 0.8 too, its flying-headsail run made the boats with
  // symmetrics only the fastest against ORC on every reach, while ORC
  // rates them below their asymmetric sisters (docs/fidelity.md, item 10).
  if (t.area_symmetric_m2 > 0) {
    constexpr double kShwSfl = 0.9;
    const double sl = 0.95 * std::hypot(isp, j);
    const double sfl = t.area_symmetric_m2 / ((1 + 4 * kShwSfl) / 6 * sl);
    rig->set_spl_m(Round(std::max(j, sfl / 2.7)));
    auto* s = sails->add_spinnakers();
    s->set_name("S1");
    s->set_kind(orc::v1::SPINNAKER_KIND_SYMMETRIC);
    s->set_tack(orc::v1::SPINNAKER_TACK_POLE);
    s->set_slu_m(Round(sl));
    s->set_sle_m(Round(sl));
    s->set_sfl_m(Round(sfl));
    s->set_shw_m(Round(kShwSfl * sfl));
  }
  if (t.area_asymmetric_m2 > 0) {
    double tps = 1.1 * j, slu = 0, sle = 0, sfl = 0;
    for (int i = 0; i < 3; ++i) {
      slu = 0.98 * std::hypot(isp, tps);
      sle = 0.88 * slu;
      sfl = t.area_asymmetric_m2 / (0.5 * (slu + sle) * (1 + 4 * 0.78) / 6);  // SHW 0.78 SFL
      tps = std::max(1.1 * j, sfl / 2.7);
    }
    rig->set_tps_m(Round(tps));
    auto* s = sails->add_spinnakers();
    s->set_name("A1");
    s->set_kind(orc::v1::SPINNAKER_KIND_ASYMMETRIC);
    s->set_tack(orc::v1::SPINNAKER_TACK_CENTRELINE);
    s->set_slu_m(Round(slu));
    s->set_sle_m(Round(sle));
    s->set_sfl_m(Round(sfl));
    s->set_shw_m(Round(0.78 * sfl));
  }

  // Spars: section from P, carbon on racers since 1998 and big boats since
  // 2005; spreaders by height.
  const bool carbon = (racing && age_year >= 1998) || (t.loa_m > 15 && modern);
  const double mdl = 0.013 * p + 0.035;
  rig->set_mdl1_m(Round(mdl, 1e-3));
  rig->set_mdt1_m(Round(0.68 * mdl, 1e-3));
  rig->set_mdl2_m(Round(0.75 * mdl, 1e-3));
  rig->set_mdt2_m(Round(0.75 * 0.68 * mdl, 1e-3));
  rig->set_mast_material(carbon ? orc::v1::SPAR_MATERIAL_CARBON : orc::v1::SPAR_MATERIAL_ALUMINIUM);
  rig->set_boom_material(rig->mast_material());
  rig->set_spreader_sets(p < 9 ? 1 : p < 13 ? 2 : p < 20 ? 3 : 4);
  rig->set_rigging_material(orc::v1::RIGGING_MATERIAL_STEEL);
  auto* stays = rig->mutable_stays();
  stays->mutable_forestay()->set_adjustment(orc::v1::ADJUSTMENT_FIXED);
  stays->set_backstay(orc::v1::ADJUSTMENT_ADJUSTABLE);
  const bool runners = racing && t.loa_m > 12;
  stays->set_running_backstay_pairs(runners ? 1 : 0);
  if (runners) stays->set_running_backstays(orc::v1::ADJUSTMENT_ADJUSTABLE);
  stays->set_checkstay_pairs(0);
  stays->set_mast_base(orc::v1::ADJUSTMENT_FIXED);
}

// The feed has no stability data but a stability index on about one
// certificate in ten. The GM was once fitted until lpp's LPS met that index
// or the division's median (120, 116, 105 degrees), but an LPS says little
// of the GM on a hull synthesized without deck or coachroof: the fitted GM
// ran from 0.3 to 2 times this one (10th to 90th percentile) among boats of
// one type, and the speeds at 12-24 kt followed it (by sixths of that
// ratio, 110 degrees at 20 kt from -4.5 to +7 % against ORC's). So the GM
// is the type's. k on Cruiser/Racers (0.30 before) was chosen on the
// samples C and D of docs/fidelity.md (277 boats) among 0.30, 0.36 and
// 0.42 (the fitted GMs' median level): GPH median |error| 1.20, 1.04 and
// 1.06 % on their 202 Cruiser/Racers, the beat at 12-20 kt -2.5 to -4.9,
// -0.2 to -1.9 and -0.2 to +1.9 %. Judged on the other 1,184 boats the
// feed makes: GPH median |error| 1.22 -> 1.11 %, 90th percentile 4.10 ->
// 3.40 % (docs/fidelity.md, item 9). Racers keep 0.38 and sportboats 0.30.
double TypicalGm(const BoatTargets& t, Division division) {
  const double k = division == orc::v1::DIVISION_RACER       ? 0.38
                   : division == orc::v1::DIVISION_SPORTBOAT ? 0.30
                                                             : 0.36;
  const double depth = std::clamp(std::sqrt(t.draft_m / (0.55 * t.max_beam_m)), 0.8, 1.25);
  return k * depth * t.max_beam_m;
}

BoatDesign DesignFromCertificate(const orc::v1::Certificate& c) {
  BoatDesign d;
  const auto& data = c.data();
  const auto& id = c.identity();
  BoatTargets& t = d.targets;
  t.loa_m = data.loa_m();
  t.imsl_m = data.imsl_m();
  t.max_beam_m = data.max_beam_m();
  t.draft_m = data.draft_m();
  t.displacement_kg = data.displacement_kg();
  t.wetted_surface_m2 = data.wetted_surface_m2();
  t.area_main_m2 = data.area_main_m2();
  t.area_jib_m2 = data.area_jib_m2();
  t.area_symmetric_m2 = data.area_symmetric_m2();
  t.area_asymmetric_m2 = data.area_asymmetric_m2();
  Require(t.loa_m, "LOA", "length overall");
  Require(t.imsl_m, "IMSL", "IMS L");
  Require(t.max_beam_m, "MB", "maximum beam");
  Require(t.draft_m, "Draft", "draft");
  Require(t.displacement_kg, "Dspl_Measurement", "measurement displacement");
  Require(t.wetted_surface_m2, "WSS", "wetted surface");
  Require(t.area_main_m2, "Area_Main", "mainsail area");
  if (t.max_beam_m > 0.45 * t.loa_m) {
    throw RecordError("beam " + FormatNumber(t.max_beam_m) + " m is " +
                      FormatNumber(std::round(100 * t.max_beam_m / t.loa_m)) +
                      " % of LOA: a multihull — expected a monohull (at most 45 %)");
  }
  if (!(t.loa_m >= 3 && t.loa_m <= 60)) {
    throw RecordError("LOA " + FormatNumber(t.loa_m) + " m — hullgen builds 3 to 60 m");
  }
  if (!(t.imsl_m > 0.6 * t.loa_m && t.imsl_m < 1.05 * t.loa_m)) {
    throw RecordError("IMS L " + FormatNumber(t.imsl_m) + " m with LOA " + FormatNumber(t.loa_m) +
                      " m — expected 60 % to 105 % of LOA");
  }
  if (!(t.draft_m > 0.06 * t.loa_m && t.draft_m < 0.4 * t.loa_m)) {
    throw RecordError(
        "draft " + FormatNumber(t.draft_m) + " m with LOA " + FormatNumber(t.loa_m) +
        " m — a centreboard or lifting keel the feed has no data for (expected 6 % to "
        "40 % of LOA for a fixed keel)");
  }

  const Division division = DivisionOf(id.division(), &d.notes);
  const int age = id.age_year() > 1800 ? id.age_year() : 2000;
  if (id.age_year() <= 1800) d.notes.push_back("age not published: taken as 2000");
  const bool modern = age >= 2005, mid = age >= 1990 && !modern;

  // The hull: proportions of the type and era (stand-ins); LWL, displacement
  // and wetted surface are fitted against lpp afterwards.
  offsets::HullgenOptions& h = d.hull;
  h.loa_m = t.loa_m;
  h.beam_m = t.max_beam_m;
  h.draft_m = t.draft_m;
  h.displacement_kg = t.displacement_kg;
  h.lwl_m = std::min(t.loa_m, 1.02 * t.imsl_m);
  h.canoe_draft_m = std::min(0.042 * h.lwl_m, 0.5 * (t.draft_m - 0.05));
  h.freeboard_bow_m = Round(std::max(0.4, 0.095 * t.loa_m), 1e-3);
  h.freeboard_stern_m = Round(std::max(0.3, 0.072 * t.loa_m), 1e-3);
  h.max_beam_position = modern ? 0.60 : mid ? 0.56 : 0.52;
  h.transom_beam_fraction = modern ? 0.85 : mid ? 0.72 : 0.6;
  h.transom_height_m = Round((modern ? 0.008 : 0.02) * t.loa_m, 1e-3);
  h.keel = Racing(division) || modern ? offsets::KeelType::kBulb : offsets::KeelType::kFin;
  h.type = division == orc::v1::DIVISION_RACER       ? offsets::YachtType::kRacer
           : division == orc::v1::DIVISION_SPORTBOAT ? offsets::YachtType::kSportboat
                                                     : offsets::YachtType::kCruiser;
  const std::string ref = id.ref_no();
  h.file_name = ref.size() > 7 ? ref.substr(ref.size() - 7) : ref;
  std::string cls = id.class_name();
  std::replace(cls.begin(), cls.end(), ',', ' ');
  h.class_name = cls.substr(0, 24);
  h.age_date = "101" + std::string(age % 100 < 10 ? "0" : "") + std::to_string(age % 100);

  orc::v1::Boat& b = d.boat;
  b.mutable_provenance()->set_schema("orc.v1.Boat");
  b.mutable_provenance()->set_schema_major(1);
  auto* bi = b.mutable_identity();
  bi->set_name(id.yacht_name().empty() ? "RefNo " + ref : id.yacht_name());
  bi->set_sail_number(id.sail_no());
  bi->set_nation(id.nat_auth());
  bi->set_class_name(id.class_name());
  bi->set_designer(id.designer());
  bi->set_builder(id.builder());
  bi->set_certificate_type(id.cert_type() == "CLUB" ? orc::v1::CERTIFICATE_TYPE_CLUB
                                                    : orc::v1::CERTIFICATE_TYPE_INTERNATIONAL);
  bi->set_division(division);
  // 3.6: the Dynamic Allowance a certificate shows is the one applied to
  // its GPH, and a Cruiser/Racer has it when it complies with IMS Appendix
  // 1 (other boats only past 30 years). The feed has no field for the
  // compliance; a Cruiser/Racer whose certificate shows a DA is taken to
  // comply (which also adds C/R_ADJ to its pitch gyradius, 6.8). On the 146
  // boats of sample C (docs/fidelity.md) da-nmp then gives every one of the
  // 119 with a published DA one, within 0.06 points at the median.
  if (division == orc::v1::DIVISION_CRUISER_RACER && data.dynamic_allowance_percent() > 0) {
    bi->set_cruiser_racer_appendix1(true);
  }
  bi->mutable_age_date()->set_year(age);
  bi->mutable_series_date()->set_year(age);
  bi->set_offset_file("boat.off");
  b.mutable_afloat()->set_water_density_kgm3(units::kSeaWaterDensity);
  const double index = c.data().stability_index();
  t.lps_rad = index > 0 ? units::Radians(index) : 0;
  SetIncliningTest(t, TypicalGm(t, division), &b);
  if (data.crew_weight_kg() > 0) b.mutable_crew()->set_crew_weight_kg(data.crew_weight_kg());
  if (division == orc::v1::DIVISION_SPORTBOAT) {
    b.mutable_crew()->set_arm_extension(orc::v1::CREW_ARM_EXTENSION_HIKING);
  }
  DesignRig(t, division, age, &b);

  auto* prop = b.mutable_propeller();
  if (division == orc::v1::DIVISION_SPORTBOAT) {
    prop->set_installation(orc::v1::PROPELLER_INSTALLATION_NONE);  // an outboard, lifted
  } else {
    const double prd = std::clamp(0.03 * t.loa_m + 0.08, 0.3, 0.6);
    prop->set_installation(orc::v1::PROPELLER_INSTALLATION_STRUT_DRIVE);
    prop->set_type(orc::v1::PROPELLER_TYPE_FOLDING);
    prop->set_blades(2);
    prop->set_prd_m(Round(prd, 1e-3));
    prop->set_phd_m(Round(0.25 * prd, 1e-3));
    prop->set_st1_m(Round(0.85 * prd, 1e-3));
    prop->set_st4_m(Round(0.25 * prd, 1e-3));
    prop->set_st5_m(Round(1.1 * prd, 1e-3));
  }
  auto* build = b.mutable_construction();
  build->set_hull(division == orc::v1::DIVISION_RACER && modern ? orc::v1::HULL_MATERIAL_CARBON
                  : age < 1985                                  ? orc::v1::HULL_MATERIAL_SOLID
                                                                : orc::v1::HULL_MATERIAL_CORED);
  build->set_carbon_rudder(Racing(division) && modern);
  return d;
}

}  // namespace orc::feed
