#include "lib/boat/validate.h"

#include <google/protobuf/descriptor.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "lib/core/text.h"

namespace orc::boat {
namespace {

namespace pb = google::protobuf;
using orc::v1::Adjustment;
using orc::v1::Boat;

// ERS: a sail is a spinnaker when its half width is at least 75 % of its foot.
constexpr double kErsSpinnakerHalfWidth = 0.75;
// Measurement slack for a luff against the stay it is set on.
constexpr double kLuffSlack = 1.02;

std::string Num(double v) { return FormatNumber(v); }

std::string Join(const std::string& prefix, std::string_view name) {
  return prefix.empty() ? std::string(name) : prefix + "." + std::string(name);
}

std::string Item(const std::string& prefix, std::string_view name, int i) {
  return Join(prefix, name) + "[" + std::to_string(i) + "]";
}

bool EndsWith(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

// The range a number may take by the unit suffix of its field name: what a
// yacht can physically measure, so that a slipped decimal point is caught.
struct UnitRange {
  double low, high;
  const char* unit;
};

UnitRange RangeOf(std::string_view name) {
  if (EndsWith(name, "_kgm3")) return {950, 1100, "kg/m^3"};
  if (EndsWith(name, "_m3")) return {0, 1000, "m^3"};
  if (EndsWith(name, "_kg")) return {0, 1e6, "kg"};
  if (EndsWith(name, "_deg")) return {-90, 90, "degrees"};
  if (EndsWith(name, "_nm")) return {0, 1e9, "N m"};
  // Lateral and vertical positions may be negative; lengths may not.
  if (name == "y_m" || name == "z_m" || name == "vcg_m" || name == "pivot_z_m") {
    return {-150, 150, "m"};
  }
  if (EndsWith(name, "_m")) return {0, 150, "m"};
  return {-1e9, 1e9, ""};
}

class Checker {
 public:
  explicit Checker(const io::TextInput& input) : input_(input) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& what) const {
    input_.Fail(field, what);
  }
  void Require(bool has, const std::string& field, const std::string& expected) const {
    if (!has) Fail(field, "missing — expected " + expected);
  }
  // A present value must be above low (strictly) and at most high.
  void Above(bool has, double value, const std::string& field, double low, double high,
             const std::string& unit) const {
    if (has && !(value > low && value <= high)) {
      Fail(field, Num(value) + " " + unit + " is out of range — expected more than " + Num(low) +
                      " and at most " + Num(high) + " " + unit);
    }
  }
  // A present value must not exceed limit (named what).
  void NotAbove(bool has, double value, const std::string& field, double limit,
                const std::string& what) const {
    if (has && value > limit) {
      Fail(field, Num(value) + " m is larger than " + what + " (" + Num(limit) +
                      " m) — expected at most that");
    }
  }

  // Every number finite (and with ranges, in its unit's range), every count
  // and enum a known value. The unit ranges are checked after the specific
  // checks of each quantity, so that a quantity out of its range gets that
  // range in the message, never two different ones.
  void Walk(const pb::Message& message, const std::string& prefix, bool ranges) const {
    const pb::Reflection* reflection = message.GetReflection();
    std::vector<const pb::FieldDescriptor*> fields;
    reflection->ListFields(message, &fields);
    for (const pb::FieldDescriptor* field : fields) {
      const int n = field->is_repeated() ? reflection->FieldSize(message, field) : 1;
      for (int i = 0; i < n; ++i) {
        const std::string path =
            field->is_repeated() ? Item(prefix, field->name(), i) : Join(prefix, field->name());
        const int index = field->is_repeated() ? i : -1;
        switch (field->cpp_type()) {
          case pb::FieldDescriptor::CPPTYPE_MESSAGE:
            Walk(index < 0 ? reflection->GetMessage(message, field)
                           : reflection->GetRepeatedMessage(message, field, index),
                 path, ranges);
            break;
          case pb::FieldDescriptor::CPPTYPE_DOUBLE:
            CheckNumber(index < 0 ? reflection->GetDouble(message, field)
                                  : reflection->GetRepeatedDouble(message, field, index),
                        field->name(), path, ranges);
            break;
          case pb::FieldDescriptor::CPPTYPE_INT32: {
            const int v = index < 0 ? reflection->GetInt32(message, field)
                                    : reflection->GetRepeatedInt32(message, field, index);
            if (v < 0 || v > 10000) {
              Fail(path, std::to_string(v) + " is out of range — expected a count from 0");
            }
            break;
          }
          case pb::FieldDescriptor::CPPTYPE_ENUM: {
            const int v = index < 0 ? reflection->GetEnumValue(message, field)
                                    : reflection->GetRepeatedEnumValue(message, field, index);
            if (field->enum_type()->FindValueByNumber(v) == nullptr) {
              Fail(path, std::to_string(v) + " is not a value of " +
                             std::string(field->enum_type()->name()) +
                             " — expected one of its names");
            }
            break;
          }
          default: break;
        }
      }
    }
  }

 private:
  void CheckNumber(double v, std::string_view name, const std::string& path, bool ranges) const {
    if (!std::isfinite(v)) Fail(path, "not a finite number — expected a measurement");
    if (!ranges) return;
    const UnitRange range = RangeOf(name);
    if (v < range.low || v > range.high) {
      Fail(path, Num(v) + " " + range.unit + " is out of range — expected " + Num(range.low) +
                     " to " + Num(range.high) + " " + range.unit);
    }
  }

  const io::TextInput& input_;
};

void CheckIdentity(const Checker& c, const Boat& boat) {
  c.Require(boat.has_identity(), "identity", "the identity block (name, division, age_date)");
  const auto& id = boat.identity();
  c.Require(!id.name().empty(), "identity.name", "the yacht's name");
  c.Require(id.division() != orc::v1::DIVISION_UNSPECIFIED, "identity.division",
            "DIVISION_CRUISER_RACER, DIVISION_RACER or DIVISION_SPORTBOAT");
  c.Require(id.age_date().has_year(), "identity.age_date.year", "the year of the age date");
  auto check_date = [&](const orc::v1::YearMonth& d, const std::string& field) {
    if (d.has_year() && (d.year() < 1850 || d.year() > 2100)) {
      c.Fail(field + ".year",
             std::to_string(d.year()) + " is out of range — expected 1850 to 2100");
    }
    if (d.has_month() && (d.month() < 1 || d.month() > 12)) {
      c.Fail(field + ".month", std::to_string(d.month()) + " is not a month — expected 1 to 12");
    }
  };
  check_date(id.age_date(), "identity.age_date");
  check_date(id.series_date(), "identity.series_date");
  check_date(id.measurement_date(), "identity.measurement_date");
  if (id.series_date().has_year()) {
    const int series = id.series_date().year() * 12 + id.series_date().month();
    const int age = id.age_date().year() * 12 + id.age_date().month();
    if (series > age) {
      c.Fail("identity.series_date",
             "the series date is after the age date — expected the first "
             "boat of the series no later than this one");
    }
  }
  if (id.cruiser_racer_appendix1() && id.division() != orc::v1::DIVISION_CRUISER_RACER) {
    c.Fail("identity.cruiser_racer_appendix1",
           "Appendix 1 compliance declared outside the Cruiser/Racer division — expected "
           "DIVISION_CRUISER_RACER or no Appendix 1");
  }
}

void CheckAfloat(const Checker& c, const Boat& boat) {
  c.Require(boat.has_afloat(), "afloat", "the afloat measurement (ffm_m, fam_m)");
  const auto& a = boat.afloat();
  c.Require(a.has_ffm_m(), "afloat.ffm_m", "FFM, the forward freeboard in metres");
  c.Require(a.has_fam_m(), "afloat.fam_m", "FAM, the aft freeboard in metres");
  c.Above(true, a.ffm_m(), "afloat.ffm_m", 0.05, 6, "m");
  c.Above(true, a.fam_m(), "afloat.fam_m", 0.05, 6, "m");
  c.Above(a.has_water_density_kgm3(), a.water_density_kgm3(), "afloat.water_density_kgm3", 990,
          1040, "kg/m^3");
  if (!a.has_inclining()) return;
  const auto& t = a.inclining();
  if (t.readings_size() == 0 && !t.has_measured_rm1_nm()) {
    c.Fail("afloat.inclining",
           "no readings and no measured RM — expected readings { ... } or "
           "measured_rm1_nm");
  }
  if (t.readings_size() > 0 && t.has_measured_rm1_nm()) {
    c.Fail("afloat.inclining.measured_rm1_nm",
           "given with inclining readings — expected either the readings or the measured RM");
  }
  c.Above(t.has_measured_rm1_nm(), t.measured_rm1_nm(), "afloat.inclining.measured_rm1_nm", 0, 1e8,
          "N m");
  for (int i = 0; i < t.readings_size(); ++i) {
    const auto& r = t.readings(i);
    const std::string f = Item("afloat.inclining", "readings", i);
    c.Require(r.has_weight_kg(), f + ".weight_kg", "the inclining weight in kg");
    c.Require(r.has_arm_m(), f + ".arm_m", "the distance the weight was moved, in metres");
    c.Above(true, r.weight_kg(), f + ".weight_kg", 0, 20000, "kg");
    c.Above(true, r.arm_m(), f + ".arm_m", 0, 20, "m");
    const bool pendulum = r.has_pendulum_length_m() || r.has_deflection_m();
    if (r.has_heel_deg() == pendulum) {
      c.Fail(f,
             "heel given both ways or not at all — expected heel_deg, or pendulum_length_m "
             "with deflection_m");
    }
    if (pendulum) {
      c.Require(r.has_pendulum_length_m(), f + ".pendulum_length_m", "the pendulum length");
      c.Require(r.has_deflection_m(), f + ".deflection_m", "the pendulum deflection");
      c.Above(true, r.pendulum_length_m(), f + ".pendulum_length_m", 0.1, 20, "m");
      c.Above(true, r.deflection_m(), f + ".deflection_m", 0, 0.2 * r.pendulum_length_m(), "m");
    } else {
      c.Above(true, r.heel_deg(), f + ".heel_deg", 0, 10, "degrees");
    }
  }
}

void CheckCrew(const Checker& c, const Boat& boat) {
  const auto& crew = boat.crew();
  c.Above(crew.has_crew_weight_kg(), crew.crew_weight_kg(), "crew.crew_weight_kg", 30, 5000, "kg");
  if (crew.arm_extension() != orc::v1::CREW_ARM_EXTENSION_NONE &&
      boat.identity().division() != orc::v1::DIVISION_SPORTBOAT) {
    c.Fail("crew.arm_extension",
           "crew arm extension outside the sportboat division — expected "
           "CREW_ARM_EXTENSION_NONE (4.4.3: sportboats only)");
  }
  if (crew.has_trapeze_crew() && crew.arm_extension() != orc::v1::CREW_ARM_EXTENSION_TRAPEZE) {
    c.Fail(
        "crew.trapeze_crew",
        "trapeze crew without arm_extension CREW_ARM_EXTENSION_TRAPEZE — expected both or neither");
  }
  if (crew.has_trapeze_crew() && crew.trapeze_crew() < 1) {
    c.Fail("crew.trapeze_crew", "no crew on trapezes — expected at least 1");
  }
}

// A stay with a number of pairs: the pairs and their adjustment go together.
void CheckPairs(const Checker& c, bool has_pairs, int pairs, Adjustment adjustment,
                const std::string& pairs_field, const std::string& adjustment_field) {
  if (adjustment == orc::v1::ADJUSTMENT_TURNBUCKLE) {
    c.Fail(adjustment_field, "ADJUSTMENT_TURNBUCKLE — expected it only for the forestay");
  }
  const bool fitted = has_pairs && pairs > 0;
  if (fitted && adjustment == orc::v1::ADJUSTMENT_NONE) {
    c.Fail(adjustment_field, "missing for " + std::to_string(pairs) +
                                 " pairs — expected ADJUSTMENT_FIXED, ADJUSTMENT_ADJUSTABLE or "
                                 "ADJUSTMENT_ADJUSTABLE_NMP");
  }
  if (!fitted && adjustment != orc::v1::ADJUSTMENT_NONE) {
    c.Fail(pairs_field,
           "no pairs fitted but " + adjustment_field + " is given — expected the number of pairs");
  }
}

void CheckStays(const Checker& c, const orc::v1::Stays& s) {
  const auto& fs = s.forestay();
  const bool adjustable =
      fs.adjustment() != orc::v1::ADJUSTMENT_NONE && fs.adjustment() != orc::v1::ADJUSTMENT_FIXED;
  if (adjustable && fs.adjusted_at() == orc::v1::FORESTAY_END_UNSPECIFIED) {
    c.Fail("rig.stays.forestay.adjusted_at",
           "missing for an adjustable forestay — expected "
           "FORESTAY_END_FORWARD, _AFT or _FORWARD_AND_AFT");
  }
  if (!adjustable && fs.adjusted_at() != orc::v1::FORESTAY_END_UNSPECIFIED) {
    c.Fail("rig.stays.forestay.adjusted_at",
           "given for a fixed forestay — expected an adjustable forestay or no adjusted_at");
  }
  for (auto [adj, field] : {std::pair{s.backstay(), "rig.stays.backstay"},
                            std::pair{s.inner_forestay(), "rig.stays.inner_forestay"},
                            std::pair{s.mast_base(), "rig.stays.mast_base"}}) {
    if (adj == orc::v1::ADJUSTMENT_TURNBUCKLE) {
      c.Fail(field, "ADJUSTMENT_TURNBUCKLE — expected it only for the forestay");
    }
  }
  CheckPairs(c, s.has_running_backstay_pairs(), s.running_backstay_pairs(), s.running_backstays(),
             "rig.stays.running_backstay_pairs", "rig.stays.running_backstays");
  CheckPairs(c, s.has_checkstay_pairs(), s.checkstay_pairs(), s.checkstays(),
             "rig.stays.checkstay_pairs", "rig.stays.checkstays");
  // Tables 5.3 and 5.6 call a forestay adjusted from aft without any stay aft
  // of the mast an error.
  const bool adjusted_aft = fs.adjusted_at() == orc::v1::FORESTAY_END_AFT ||
                            fs.adjusted_at() == orc::v1::FORESTAY_END_FORWARD_AND_AFT;
  const bool stay_aft = s.backstay() != orc::v1::ADJUSTMENT_NONE ||
                        s.running_backstay_pairs() > 0 || s.checkstay_pairs() > 0;
  if (adjusted_aft && !stay_aft) {
    c.Fail("rig.stays.forestay.adjusted_at",
           "forestay adjusted from aft with no backstay, running backstays or checkstays — "
           "expected a stay aft of the mast (Tables 5.3, 5.6)");
  }
}

void CheckRig(const Checker& c, const Boat& boat) {
  c.Require(boat.has_rig(), "rig", "the rig block (IG, J, P, E, BAS, mast section)");
  const auto& r = boat.rig();
  c.Require(r.has_ig_m(), "rig.ig_m", "IG, the foretriangle height in metres");
  c.Require(r.has_j_m(), "rig.j_m", "J, the foretriangle base in metres");
  c.Require(r.has_p_m(), "rig.p_m", "P, the mainsail hoist in metres");
  c.Require(r.has_e_m(), "rig.e_m", "E, the mainsail foot in metres");
  c.Require(r.has_bas_m(), "rig.bas_m", "BAS, the boom height above the sheer in metres");
  c.Require(r.has_mdt1_m(), "rig.mdt1_m", "MDT1, the mast transverse diameter in metres");
  c.Require(r.has_mdl1_m(), "rig.mdl1_m", "MDL1, the mast longitudinal diameter in metres");
  c.Require(r.has_spreader_sets(), "rig.spreader_sets",
            "the number of spreader sets including jumpers (0 for none)");
  c.Require(r.mast_material() != orc::v1::SPAR_MATERIAL_UNSPECIFIED, "rig.mast_material",
            "SPAR_MATERIAL_ALUMINIUM, _CARBON, _WOOD or _STEEL");
  c.Above(true, r.p_m(), "rig.p_m", 1, 80, "m");
  c.Above(true, r.e_m(), "rig.e_m", 0.3, 30, "m");
  c.Above(true, r.j_m(), "rig.j_m", 0.3, 30, "m");
  c.Above(true, r.ig_m(), "rig.ig_m", 1, 90, "m");
  c.NotAbove(true, r.bas_m(), "rig.bas_m", 0.3 * r.p_m(), "0.3 P");
  const double mast_head = r.p_m() + r.bas_m();
  c.NotAbove(true, r.ig_m(), "rig.ig_m", 1.2 * mast_head, "1.2 (P + BAS)");
  c.Above(r.has_isp_m(), r.isp_m(), "rig.isp_m", 1, 1.2 * mast_head, "m");
  c.Above(true, r.mdt1_m(), "rig.mdt1_m", 0.02, 2, "m");
  c.Above(true, r.mdl1_m(), "rig.mdl1_m", 0.02, 2, "m");
  c.Above(r.has_mdt2_m(), r.mdt2_m(), "rig.mdt2_m", 0.01, 2, "m");
  c.Above(r.has_mdl2_m(), r.mdl2_m(), "rig.mdl2_m", 0.01, 2, "m");
  c.NotAbove(r.has_bd_m(), r.bd_m(), "rig.bd_m", 0.5 * r.e_m(), "0.5 E");
  for (auto [has, v, field] : {std::tuple{r.has_spl_m(), r.spl_m(), "rig.spl_m"},
                               std::tuple{r.has_tps_m(), r.tps_m(), "rig.tps_m"},
                               std::tuple{r.has_wpl_m(), r.wpl_m(), "rig.wpl_m"}}) {
    c.Above(has, v, field, 0.1, 3 * r.j_m() + 1, "m");
  }
  if (r.has_mwt_kg() != r.has_mcg_m()) {
    c.Fail(r.has_mwt_kg() ? "rig.mwt_kg" : "rig.mcg_m",
           "mast weight and centre of gravity go together — expected both MWT and MCG or neither");
  }
  c.Above(r.has_mwt_kg(), r.mwt_kg(), "rig.mwt_kg", 0, 50000, "kg");
  c.NotAbove(r.has_mcg_m(), r.mcg_m(), "rig.mcg_m", mast_head, "P + BAS");
  if (r.spreader_sets() > 10) {
    c.Fail("rig.spreader_sets",
           std::to_string(r.spreader_sets()) + " is out of range — expected 0 to 10");
  }
  CheckStays(c, r.stays());
  if (r.has_mizzen()) {
    const auto& m = r.mizzen();
    c.Require(m.has_py_m(), "rig.mizzen.py_m", "PY, the mizzen hoist in metres");
    c.Require(m.has_ey_m(), "rig.mizzen.ey_m", "EY, the mizzen foot in metres");
    c.Require(m.has_basy_m(), "rig.mizzen.basy_m", "BASY, the mizzen boom above the sheer");
    c.Require(m.has_stem_to_mizzen_m(), "rig.mizzen.stem_to_mizzen_m",
              "the distance from the stem to the mizzen mast in metres");
    c.Above(true, m.py_m(), "rig.mizzen.py_m", 0.5, r.p_m(), "m");
    c.Above(true, m.ey_m(), "rig.mizzen.ey_m", 0.2, r.e_m() * 1.5, "m");
  }
}

void CheckMainsail(const Checker& c, const orc::v1::Mainsail& m, const std::string& f, double foot,
                   const char* foot_name) {
  const bool any =
      m.has_mhb_m() || m.has_muw_m() || m.has_mtw_m() || m.has_mhw_m() || m.has_mqw_m();
  const bool all =
      m.has_mhb_m() && m.has_muw_m() && m.has_mtw_m() && m.has_mhw_m() && m.has_mqw_m();
  if (any && !all) {
    c.Fail(f,
           "some girths measured and others not — expected all five (MHB, MUW, MTW, MHW, "
           "MQW) or none for the default girths");
  }
  if (!all) return;
  const std::pair<double, const char*> girths[] = {{m.mqw_m(), "mqw_m"},
                                                   {m.mhw_m(), "mhw_m"},
                                                   {m.mtw_m(), "mtw_m"},
                                                   {m.muw_m(), "muw_m"},
                                                   {m.mhb_m(), "mhb_m"}};
  c.NotAbove(true, m.mqw_m(), f + ".mqw_m", foot, std::string("the foot ") + foot_name);
  for (size_t i = 1; i < std::size(girths); ++i) {
    c.NotAbove(true, girths[i].first, f + "." + girths[i].second, girths[i - 1].first,
               std::string("the girth below it, ") + girths[i - 1].second);
  }
  if (m.mqw_m() <= 0) c.Fail(f + ".mqw_m", "zero — expected the quarter width in metres");
}

// The girths of a headsail (jib or flying), widest at the foot: none may be
// wider than the girth below it, nor than HLP.
template <class H>
void CheckHeadsailGirths(const Checker& c, const H& h, const std::string& f) {
  const std::pair<double, const char*> girths[] = {{h.hlp_m(), "hlp_m"}, {h.hqw_m(), "hqw_m"},
                                                   {h.hhw_m(), "hhw_m"}, {h.htw_m(), "htw_m"},
                                                   {h.huw_m(), "huw_m"}, {h.hhb_m(), "hhb_m"}};
  for (size_t i = 1; i < std::size(girths); ++i) {
    c.NotAbove(true, girths[i].first, f + "." + girths[i].second, girths[i - 1].first,
               std::string("the girth below it, ") + girths[i - 1].second);
  }
  c.Above(true, h.hlu_m(), f + ".hlu_m", 0.5, 100, "m");
  c.Above(true, h.hlp_m(), f + ".hlp_m", 0.1, 40, "m");
}

void CheckHeadsail(const Checker& c, const orc::v1::Headsail& h, const std::string& f,
                   const orc::v1::Rig& rig) {
  for (auto [has, name] : {std::pair{h.has_hlu_m(), "hlu_m"}, std::pair{h.has_hlp_m(), "hlp_m"},
                           std::pair{h.has_hhb_m(), "hhb_m"}, std::pair{h.has_huw_m(), "huw_m"},
                           std::pair{h.has_htw_m(), "htw_m"}, std::pair{h.has_hhw_m(), "hhw_m"},
                           std::pair{h.has_hqw_m(), "hqw_m"}}) {
    c.Require(has, f + "." + name, "every jib measurement (HLU, HLP, HHB, HUW, HTW, HHW, HQW)");
  }
  CheckHeadsailGirths(c, h, f);
  const double forestay = std::hypot(rig.ig_m(), rig.j_m());
  c.NotAbove(true, h.hlu_m(), f + ".hlu_m", kLuffSlack * forestay,
             "the forestay length sqrt(IG^2 + J^2)");
  c.NotAbove(true, h.hlp_m(), f + ".hlp_m", 2.5 * rig.j_m(), "2.5 J");
  if (h.hhw_m() >= kErsSpinnakerHalfWidth * h.hlp_m()) {
    c.Fail(f + ".hhw_m", "half width " + Num(h.hhw_m()) +
                             " m is at least 0.75 HLP — expected a "
                             "headsail (ERS: below 0.75), or declare it as a spinnaker");
  }
}

// Room in front of the mast for a sail tacked at distance tack from it.
double SpinnakerLuffLimit(const orc::v1::Rig& rig, double tack) {
  return 1.15 * std::hypot(rig.isp_m(), std::max(tack, rig.j_m()));
}

void CheckSpinnaker(const Checker& c, const orc::v1::Spinnaker& s, const std::string& f,
                    const orc::v1::Rig& rig) {
  c.Require(s.kind() != orc::v1::SPINNAKER_KIND_UNSPECIFIED, f + ".kind",
            "SPINNAKER_KIND_SYMMETRIC or SPINNAKER_KIND_ASYMMETRIC");
  c.Require(s.has_slu_m(), f + ".slu_m", "SLU, the luff length in metres");
  c.Require(s.has_sfl_m(), f + ".sfl_m", "SFL, the foot length in metres");
  c.Require(s.has_shw_m(), f + ".shw_m", "SHW, the half width in metres");
  c.Require(rig.has_isp_m(), "rig.isp_m", "ISP, needed by the spinnakers");
  const bool symmetric = s.kind() == orc::v1::SPINNAKER_KIND_SYMMETRIC;
  if (symmetric) {
    if (s.tack() == orc::v1::SPINNAKER_TACK_CENTRELINE) {
      c.Fail(f + ".tack",
             "a symmetric spinnaker tacked on the centreline — expected "
             "SPINNAKER_TACK_POLE, or declare it asymmetric");
    }
    if (s.has_sle_m() && std::abs(s.sle_m() - s.slu_m()) > 0.01 * s.slu_m()) {
      c.Fail(f + ".sle_m", "leech " + Num(s.sle_m()) + " m differs from the luff " +
                               Num(s.slu_m()) +
                               " m — expected a symmetric spinnaker's equal "
                               "sides, or declare it asymmetric");
    }
  } else {
    c.Require(s.tack() != orc::v1::SPINNAKER_TACK_UNSPECIFIED, f + ".tack",
              "SPINNAKER_TACK_POLE or SPINNAKER_TACK_CENTRELINE for an asymmetric spinnaker");
    c.Require(s.has_sle_m(), f + ".sle_m", "SLE, the leech length of an asymmetric spinnaker");
    if (s.tack() == orc::v1::SPINNAKER_TACK_POLE && !rig.has_spl_m()) {
      c.Fail(f + ".tack",
             "an asymmetric spinnaker tacked on a pole, but rig.spl_m is not "
             "recorded — expected SPL, the pole length");
    }
  }
  c.Above(true, s.sfl_m(), f + ".sfl_m", 0.3, 60, "m");
  c.Above(true, s.slu_m(), f + ".slu_m", 0.5, 100, "m");
  const double tack = s.tack() == orc::v1::SPINNAKER_TACK_CENTRELINE ? rig.tps_m() : rig.spl_m();
  c.NotAbove(true, s.slu_m(), f + ".slu_m", SpinnakerLuffLimit(rig, tack),
             "1.15 times the diagonal of ISP and the tack distance");
  if (s.shw_m() < kErsSpinnakerHalfWidth * s.sfl_m()) {
    c.Fail(f + ".shw_m",
           "half width " + Num(s.shw_m()) +
               " m is below 0.75 SFL — expected a "
               "spinnaker (ERS: at least 0.75), or declare it as a headsail set flying");
  }
  c.NotAbove(true, s.shw_m(), f + ".shw_m", 1.5 * s.sfl_m(), "1.5 SFL");
}

void CheckFlyingHeadsail(const Checker& c, const orc::v1::FlyingHeadsail& h, const std::string& f,
                         const orc::v1::Rig& rig) {
  const bool modern = h.has_hlu_m() || h.has_hlp_m() || h.has_hhb_m() || h.has_huw_m() ||
                      h.has_htw_m() || h.has_hhw_m() || h.has_hqw_m();
  const bool legacy = h.has_slu_m() || h.has_sle_m() || h.has_sfl_m() || h.has_shw_m();
  if (modern == legacy) {
    c.Fail(f, std::string(modern ? "both headsail and legacy code-zero measures" : "no measures") +
                  " — expected HLU, HLP, HHB, HUW, HTW, HHW, HQW, or the legacy SLU, SLE, SFL, "
                  "SHW");
  }
  c.Require(rig.has_isp_m(), "rig.isp_m", "ISP, needed by the headsails set flying");
  if (h.tack() == orc::v1::SPINNAKER_TACK_POLE && !rig.has_spl_m()) {
    c.Fail(f + ".tack", "tacked on a pole, but rig.spl_m is not recorded — expected SPL");
  }
  if (modern) {
    for (auto [has, name] : {std::pair{h.has_hlu_m(), "hlu_m"}, std::pair{h.has_hlp_m(), "hlp_m"},
                             std::pair{h.has_hhb_m(), "hhb_m"}, std::pair{h.has_huw_m(), "huw_m"},
                             std::pair{h.has_htw_m(), "htw_m"}, std::pair{h.has_hhw_m(), "hhw_m"},
                             std::pair{h.has_hqw_m(), "hqw_m"}}) {
      c.Require(has, f + "." + name,
                "every headsail measurement (HLU, HLP, HHB, HUW, HTW, HHW, HQW)");
    }
    CheckHeadsailGirths(c, h, f);
    const double tack = h.tack() == orc::v1::SPINNAKER_TACK_POLE ? rig.spl_m() : rig.tps_m();
    c.NotAbove(true, h.hlu_m(), f + ".hlu_m", SpinnakerLuffLimit(rig, tack),
               "1.15 times the diagonal of ISP and the tack distance");
    if (h.hhw_m() >= kErsSpinnakerHalfWidth * h.hlp_m()) {
      c.Fail(f + ".hhw_m", "half width " + Num(h.hhw_m()) +
                               " m is at least 0.75 HLP — expected "
                               "a headsail (ERS: below 0.75), or declare it as a spinnaker");
    }
    return;
  }
  for (auto [has, name] : {std::pair{h.has_slu_m(), "slu_m"}, std::pair{h.has_sle_m(), "sle_m"},
                           std::pair{h.has_sfl_m(), "sfl_m"}, std::pair{h.has_shw_m(), "shw_m"}}) {
    c.Require(has, f + "." + name, "every legacy code-zero measure (SLU, SLE, SFL, SHW)");
  }
  c.Above(true, h.sfl_m(), f + ".sfl_m", 0.3, 60, "m");
  c.Above(true, h.slu_m(), f + ".slu_m", 0.5, 100, "m");
  c.Above(true, h.sle_m(), f + ".sle_m", 0.5, 100, "m");
  if (h.shw_m() >= kErsSpinnakerHalfWidth * h.sfl_m()) {
    c.Fail(f + ".shw_m", "half width " + Num(h.shw_m()) +
                             " m is at least 0.75 SFL — expected a "
                             "headsail (ERS: below 0.75), or declare it as a spinnaker");
  }
  if (h.shw_m() <= 0) c.Fail(f + ".shw_m", "zero — expected the half width in metres");
}

void CheckSails(const Checker& c, const Boat& boat) {
  c.Require(boat.has_sails(), "sails", "the sail inventory (at least one mainsail)");
  const auto& s = boat.sails();
  const auto& rig = boat.rig();
  if (s.mainsails_size() == 0) c.Fail("sails", "no mainsail — expected mainsails { ... }");
  for (int i = 0; i < s.mainsails_size(); ++i) {
    CheckMainsail(c, s.mainsails(i), Item("sails", "mainsails", i), rig.e_m(), "E");
  }
  for (int i = 0; i < s.headsails_size(); ++i) {
    CheckHeadsail(c, s.headsails(i), Item("sails", "headsails", i), rig);
  }
  for (int i = 0; i < s.spinnakers_size(); ++i) {
    CheckSpinnaker(c, s.spinnakers(i), Item("sails", "spinnakers", i), rig);
  }
  for (int i = 0; i < s.flying_headsails_size(); ++i) {
    CheckFlyingHeadsail(c, s.flying_headsails(i), Item("sails", "flying_headsails", i), rig);
  }
  if ((s.mizzens_size() > 0 || s.mizzen_staysails_size() > 0) && !rig.has_mizzen()) {
    c.Fail(s.mizzens_size() > 0 ? "sails.mizzens" : "sails.mizzen_staysails",
           "mizzen sails without a mizzen mast — expected rig.mizzen { ... }");
  }
  for (int i = 0; i < s.mizzens_size(); ++i) {
    CheckMainsail(c, s.mizzens(i), Item("sails", "mizzens", i), rig.mizzen().ey_m(), "EY");
  }
  for (int i = 0; i < s.mizzen_staysails_size(); ++i) {
    const auto& y = s.mizzen_staysails(i);
    const std::string f = Item("sails", "mizzen_staysails", i);
    c.Require(y.has_ysl_m(), f + ".ysl_m", "YSL, the luff length");
    c.Require(y.has_ysf_m(), f + ".ysf_m", "YSF, the foot length");
    c.Require(y.has_ysmg_m(), f + ".ysmg_m", "YSMG, the mid girth");
    c.Above(true, y.ysl_m(), f + ".ysl_m", 0.5, 100, "m");
    c.Above(true, y.ysf_m(), f + ".ysf_m", 0.2, 60, "m");
  }
}

void CheckPropeller(const Checker& c, const Boat& boat) {
  c.Require(boat.has_propeller(), "propeller",
            "the propeller block (installation: PROPELLER_INSTALLATION_NONE for none)");
  const auto& p = boat.propeller();
  const auto inst = p.installation();
  c.Require(inst != orc::v1::PROPELLER_INSTALLATION_UNSPECIFIED, "propeller.installation",
            "NONE, SHAFT, STRUT_DRIVE, IN_APERTURE or TRACTOR");
  if (inst == orc::v1::PROPELLER_INSTALLATION_NONE) return;
  c.Require(p.type() != orc::v1::PROPELLER_TYPE_UNSPECIFIED, "propeller.type",
            "PROPELLER_TYPE_FOLDING, _FEATHERING or _SOLID");
  c.Require(p.has_blades(), "propeller.blades", "the number of blades");
  if (p.blades() < 2 || p.blades() > 8) {
    c.Fail("propeller.blades", std::to_string(p.blades()) + " blades — expected 2 to 8");
  }
  c.Require(p.has_prd_m(), "propeller.prd_m", "PRD, the propeller diameter in metres");
  c.Above(true, p.prd_m(), "propeller.prd_m", 0.05, 3, "m");
  const bool folding = p.type() != orc::v1::PROPELLER_TYPE_SOLID;
  auto require = [&](bool has, const char* field, const char* what) {
    c.Require(has, std::string("propeller.") + field, what);
  };
  switch (inst) {
    case orc::v1::PROPELLER_INSTALLATION_SHAFT:
      require(p.has_psd_m(), "psd_m", "PSD, the shaft diameter (eq 6.17)");
      require(p.has_esl_m(), "esl_m", "ESL, the exposed shaft length (eq 6.17)");
      require(p.has_psa_deg(), "psa_deg", "PSA, the shaft angle in degrees (eq 6.17)");
      require(p.has_phl_m(), "phl_m", "PHL, the hub length (eq 6.17)");
      for (auto [has, name] :
           {std::pair{p.has_st1_m(), "st1_m"}, std::pair{p.has_st2_m(), "st2_m"},
            std::pair{p.has_st4_m(), "st4_m"}, std::pair{p.has_st5_m(), "st5_m"}}) {
        require(has, name,
                "the strut dimensions ST1, ST2, ST4, ST5 of eq 6.17 (0 without a strut)");
      }
      if (folding) require(p.has_phd_m(), "phd_m", "PHD, the hub diameter (eqs 6.18-6.20)");
      if (p.esl_m() < p.st2_m() + p.phl_m()) {
        c.Fail("propeller.esl_m", "ESL " + Num(p.esl_m()) +
                                      " m is shorter than ST2 + PHL — "
                                      "expected the exposed shaft to contain the strut and hub");
      }
      break;
    case orc::v1::PROPELLER_INSTALLATION_STRUT_DRIVE:
      for (auto [has, name] : {std::pair{p.has_st1_m(), "st1_m"}, std::pair{p.has_st4_m(), "st4_m"},
                               std::pair{p.has_st5_m(), "st5_m"}}) {
        require(has, name, "the strut dimensions ST1, ST4, ST5 of eqs 6.24-6.29");
      }
      break;
    case orc::v1::PROPELLER_INSTALLATION_IN_APERTURE:
      require(p.has_apt_m(), "apt_m", "APT, the aperture width above the shaft (eq 6.32)");
      require(p.has_apb_m(), "apb_m", "APB, the aperture width below the shaft (eq 6.34)");
      require(p.has_aph_m(), "aph_m", "APH, the aperture height (eq 6.33)");
      break;
    default: break;
  }
  c.Above(p.has_psa_deg(), p.psa_deg(), "propeller.psa_deg", -1, 30, "degrees");
}

void CheckBoard(const Checker& c, const orc::v1::Board& b, const std::string& f) {
  using orc::v1::BoardKind;
  c.Require(b.kind() != orc::v1::BOARD_KIND_UNSPECIFIED, f + ".kind",
            "BOARD_KIND_DAGGERBOARD, _BILGEBOARD, _CANARD, _TWIN_RUDDER or _TWIN_KEEL");
  c.Require(b.has_x_m(), f + ".x_m", "the distance of the root centroid from the stem");
  c.Require(b.has_span_m(), f + ".span_m", "the span in metres");
  c.Require(b.has_chord_root_m(), f + ".chord_root_m", "the root chord in metres");
  c.Require(b.has_thickness_root_m(), f + ".thickness_root_m", "the root thickness in metres");
  c.Above(true, b.span_m(), f + ".span_m", 0.02, 15, "m");
  c.Above(true, b.chord_root_m(), f + ".chord_root_m", 0.01, 10, "m");
  c.Above(b.has_chord_tip_m(), b.chord_tip_m(), f + ".chord_tip_m", 0, 10, "m");
  c.NotAbove(true, b.thickness_root_m(), f + ".thickness_root_m", 0.5 * b.chord_root_m(),
             "half the root chord");
  if (b.has_chord_tip_m()) {
    c.NotAbove(b.has_thickness_tip_m(), b.thickness_tip_m(), f + ".thickness_tip_m",
               0.5 * b.chord_tip_m(), "half the tip chord");
  }
  const bool paired = b.kind() == orc::v1::BOARD_KIND_BILGEBOARD ||
                      b.kind() == orc::v1::BOARD_KIND_TWIN_RUDDER ||
                      b.kind() == orc::v1::BOARD_KIND_TWIN_KEEL;
  if (paired && !(b.has_y_m() && b.y_m() != 0)) {
    c.Fail(f + ".y_m",
           "missing or zero for a pair of boards — expected the lateral offset of "
           "the root from the centreline");
  }
  if (b.kind() == orc::v1::BOARD_KIND_DAGGERBOARD && b.y_m() != 0) {
    c.Fail(f + ".y_m", "a daggerboard off the centreline — expected 0, or BOARD_KIND_BILGEBOARD");
  }
  if (b.has_retract_fraction()) {
    if (!b.retractable()) {
      c.Fail(f + ".retract_fraction", "given for a fixed board — expected retractable: true");
    }
    c.Above(true, b.retract_fraction(), f + ".retract_fraction", 0, 1, "");
  }
  const bool any_bulb = b.has_bulb_length_m() || b.has_bulb_width_m() || b.has_bulb_height_m();
  const bool all_bulb = b.has_bulb_length_m() && b.has_bulb_width_m() && b.has_bulb_height_m();
  if (any_bulb && (!all_bulb || b.kind() != orc::v1::BOARD_KIND_TWIN_KEEL)) {
    c.Fail(f,
           "bulb measures incomplete or on a board that is not a twin keel — expected "
           "bulb_length_m, bulb_width_m and bulb_height_m on BOARD_KIND_TWIN_KEEL");
  }
}

void CheckAppendages(const Checker& c, const Boat& boat) {
  const auto& a = boat.appendages();
  for (int i = 0; i < a.boards_size(); ++i)
    CheckBoard(c, a.boards(i), Item("appendages", "boards", i));
  if (a.has_centreboard()) {
    const auto& cb = a.centreboard();
    c.Require(cb.has_ecm_m(), "appendages.centreboard.ecm_m", "ECM, the centreboard extension");
    c.Require(cb.has_x_m(), "appendages.centreboard.x_m",
              "the distance from the stem to the board's deepest point");
    c.Above(true, cb.ecm_m(), "appendages.centreboard.ecm_m", 0.02, 10, "m");
    const int chords = cb.has_cbtc_m() + cb.has_cbmc_m() + cb.has_cbrc_m();
    if (chords != 0 && chords != 3) {
      c.Fail("appendages.centreboard",
             "some chords given and others not — expected CBTC, CBMC "
             "and CBRC, or none (eq 6.12)");
    }
    c.NotAbove(cb.has_ece_m(), cb.ece_m(), "appendages.centreboard.ece_m", cb.ecm_m(), "ECM");
  }
  for (int i = 0; i < a.foils_size(); ++i) {
    const auto& foil = a.foils(i);
    const std::string f = Item("appendages", "foils", i);
    c.Require(foil.kind() != orc::v1::FOIL_KIND_UNSPECIFIED, f + ".kind",
              "FOIL_KIND_LIFTING or FOIL_KIND_DSS");
    if (foil.leading_edge_size() < 2) {
      c.Fail(f + ".leading_edge",
             "fewer than two points — expected the leading-edge curve root "
             "to tip");
    }
    for (int k = 0; k < foil.leading_edge_size(); ++k) {
      const auto& p = foil.leading_edge(k);
      const std::string pf = Item(f, "leading_edge", k);
      for (auto [has, name] : {std::pair{p.has_x_m(), "x_m"}, std::pair{p.has_y_m(), "y_m"},
                               std::pair{p.has_z_m(), "z_m"}, std::pair{p.has_chord_m(), "chord_m"},
                               std::pair{p.has_thickness_m(), "thickness_m"}}) {
        c.Require(has, pf + "." + name, "x, y, z, chord and thickness of every point");
      }
      c.Above(true, p.chord_m(), pf + ".chord_m", 0.005, 10, "m");
      c.NotAbove(true, p.thickness_m(), pf + ".thickness_m", 0.5 * p.chord_m(), "half the chord");
    }
    if (foil.has_power_axis()) {
      const auto& v = foil.power_axis();
      if (std::hypot(v.x(), v.y(), v.z()) < 1e-9) {
        c.Fail(f + ".power_axis", "a zero vector — expected the direction of the power axis");
      }
    }
  }
}

void CheckMovableBallast(const Checker& c, const Boat& boat) {
  const auto& mb = boat.movable_ballast();
  if (mb.has_canting_keel()) {
    const auto& k = mb.canting_keel();
    c.Require(k.has_max_cant_deg(), "movable_ballast.canting_keel.max_cant_deg",
              "the maximum cant angle in degrees");
    c.Require(k.has_bulb_mass_kg(), "movable_ballast.canting_keel.bulb_mass_kg",
              "the bulb mass in kg");
    c.Above(true, k.max_cant_deg(), "movable_ballast.canting_keel.max_cant_deg", 0, 60, "degrees");
    c.Above(true, k.bulb_mass_kg(), "movable_ballast.canting_keel.bulb_mass_kg", 0, 1e5, "kg");
  }
  for (int i = 0; i < mb.water_ballast_size(); ++i) {
    const auto& t = mb.water_ballast(i);
    const std::string f = Item("movable_ballast", "water_ballast", i);
    c.Require(t.has_volume_m3(), f + ".volume_m3", "the volume of one side's tank in m^3");
    c.Above(true, t.volume_m3(), f + ".volume_m3", 0, 100, "m^3");
    // The runs of 3.4.4 empty the standard tanks and never the fresh water
    // ones; a boat with both kinds has no runs in the text.
    const bool fresh = t.kind() == orc::v1::WATER_BALLAST_KIND_FRESH_WATER;
    if (i > 0 && fresh != (mb.water_ballast(0).kind() == orc::v1::WATER_BALLAST_KIND_FRESH_WATER)) {
      c.Fail(f + ".kind",
             "tanks of both kinds, standard and fresh water — expected every tank of one kind "
             "(3.4.4)");
    }
  }
}

void CheckConstruction(const Checker& c, const Boat& boat) {
  c.Require(boat.construction().hull() != orc::v1::HULL_MATERIAL_UNSPECIFIED, "construction.hull",
            "HULL_MATERIAL_CARBON, _LIGHT, _CORED or _SOLID (Table 6.4)");
  const auto& k = boat.construction();
  if (k.has_anchor_chain_mass_kg() != k.has_anchor_chain_x_m()) {
    c.Fail("construction",
           "anchor and chain mass and position go together — expected "
           "anchor_chain_mass_kg and anchor_chain_x_m, or neither");
  }
  if (boat.deck_gear().spinnaker_retriever() == orc::v1::ADJUSTMENT_FIXED ||
      boat.deck_gear().spinnaker_retriever() == orc::v1::ADJUSTMENT_TURNBUCKLE) {
    c.Fail("deck_gear.spinnaker_retriever",
           "expected ADJUSTMENT_NONE, ADJUSTMENT_ADJUSTABLE (manual) or ADJUSTMENT_ADJUSTABLE_NMP");
  }
}

}  // namespace

void ValidateBoat(const Boat& boat, const io::TextInput& input) {
  const Checker c(input);
  if (boat.defaulted_size() > 0) {
    c.Fail("defaulted",
           "written in the boat file — expected it left to the reader, which lists "
           "the defaults it applies there");
  }
  if (boat.has_provenance() &&
      (boat.provenance().schema() != "orc.v1.Boat" || boat.provenance().schema_major() != 1)) {
    c.Fail("provenance", "schema " + boat.provenance().schema() + " version " +
                             std::to_string(boat.provenance().schema_major()) +
                             " — expected orc.v1.Boat version 1");
  }
  c.Walk(boat, "", false);
  CheckIdentity(c, boat);
  CheckAfloat(c, boat);
  CheckCrew(c, boat);
  CheckRig(c, boat);
  CheckSails(c, boat);
  CheckPropeller(c, boat);
  CheckAppendages(c, boat);
  CheckMovableBallast(c, boat);
  CheckConstruction(c, boat);
  c.Walk(boat, "", true);
}

}  // namespace orc::boat
