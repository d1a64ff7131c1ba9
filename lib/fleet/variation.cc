#include "lib/fleet/variation.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/core/units.h"
#include "lib/offsets/off_parser.h"
#include "lib/offsets/off_writer.h"

namespace orc::fleet {
namespace {

using orc::v1::Boat;

std::string Lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// A measurement that can be changed: its value on the base boat (none when
// the boat has no such measurement) and how a new value is written.
struct Measurement {
  std::string name;
  std::vector<std::string> aliases;  // lower case, besides the name
  std::string description;
  std::string unit;
  std::function<std::optional<double>(const BaseBoat&)> value;
  std::function<void(const BaseBoat&, double base, double target, Variant*)> apply;
};

using RigHas = bool (orc::v1::Rig::*)() const;
using RigGet = double (orc::v1::Rig::*)() const;
using RigSet = void (orc::v1::Rig::*)(double);

Measurement RigField(const std::string& name, const std::string& description, RigHas has,
                     RigGet get, RigSet set) {
  return {name,
          {},
          description,
          "m",
          [=](const BaseBoat& b) -> std::optional<double> {
            const orc::v1::Rig& rig = b.defaulted.rig();
            return (rig.*has)() ? std::optional<double>((rig.*get)()) : std::nullopt;
          },
          [=](const BaseBoat&, double, double target, Variant* v) {
            (v->boat.mutable_rig()->*set)(target);
          }};
}

// Every sail of a kind scaled in proportion: the given lengths of each, as
// used (the defaulted boat), times target / base of the first sail's
// representative length.
template <class Sail>
using Sails = google::protobuf::RepeatedPtrField<Sail>;

template <class Sail>
Measurement SailLengths(
    const std::string& name, std::vector<std::string> aliases, const std::string& description,
    const Sails<Sail>& (orc::v1::SailInventory::*sails)() const,
    Sails<Sail>* (orc::v1::SailInventory::*mutable_sails)(),
    std::vector<std::pair<double (Sail::*)() const, void (Sail::*)(double)>> lengths) {
  return {name,
          std::move(aliases),
          description,
          "m",
          [=](const BaseBoat& b) -> std::optional<double> {
            const Sails<Sail>& all = (b.defaulted.sails().*sails)();
            if (all.empty()) return std::nullopt;
            const double v = (all[0].*lengths[0].first)();
            return v > 0 ? std::optional<double>(v) : std::nullopt;
          },
          [=](const BaseBoat& b, double base, double target, Variant* v) {
            const Sails<Sail>& used = (b.defaulted.sails().*sails)();
            Sails<Sail>* written = (v->boat.mutable_sails()->*mutable_sails)();
            const double factor = target / base;
            for (int i = 0; i < written->size() && i < used.size(); ++i) {
              for (const auto& [get, set] : lengths) {
                const double length = (used[i].*get)();
                if (length > 0) ((*written)[i].*set)(length * factor);
              }
            }
          }};
}

// More weight at the centre of gravity: the boat floats lower by the
// weight over the waterplane (parallel sinkage), and the inclining test
// heels it less in proportion (GM kept), so that lpp finds the heavier boat
// with the same stability per tonne.
void AddDisplacement(const BaseBoat& b, double base, double target, Variant* v) {
  const orc::v1::Hydrostatics& h = b.lpp.measurement_trim();
  if (!(h.waterplane_area_m2() > 0 && h.water_density_kgm3() > 0)) {
    throw InputError(
        "displacement: the base boat's lpp.pb has no waterplane area — expected lpp's measurement "
        "trim");
  }
  const double sinkage = (target - base) / (h.water_density_kgm3() * h.waterplane_area_m2());
  orc::v1::AfloatMeasurement* afloat = v->boat.mutable_afloat();
  if (afloat->ffm_m() - sinkage <= 0 || afloat->fam_m() - sinkage <= 0) {
    throw InputError("displacement: " + FormatNumber(target) +
                     " kg puts a freeboard under water — expected a smaller change");
  }
  afloat->set_ffm_m(afloat->ffm_m() - sinkage);
  afloat->set_fam_m(afloat->fam_m() - sinkage);
  if (!afloat->has_inclining()) return;
  const double k = base / target;  // heel per inclining moment
  orc::v1::IncliningTest* test = afloat->mutable_inclining();
  for (orc::v1::InclineReading& r : *test->mutable_readings()) {
    if (r.has_heel_deg()) {
      r.set_heel_deg(units::Degrees(std::atan(std::tan(units::Radians(r.heel_deg())) * k)));
    }
    if (r.has_deflection_m()) r.set_deflection_m(r.deflection_m() * k);
  }
  if (test->has_measured_rm1_nm()) test->set_measured_rm1_nm(test->measured_rm1_nm() / k);
}

// A deeper keel: in the stations that reach the bottom quarter of the
// appendages' depth below the canoe body, the middle half of that depth is
// stretched and the bottom quarter (a bulb, a fin's tip) moved down whole,
// so that the maximum draft grows by the change and the canoe body, the
// keel root and a bulb's shape stay as they are.
void Deepen(const BaseBoat& b, double base, double target, Variant* v) {
  // Our choice, not ORC's: a keel shallower than this is too few offset
  // points to stretch.
  constexpr double kShallowestKeelM = 0.05;
  const orc::v1::Hydrostatics& h = b.lpp.measurement_trim();
  const double span = h.tmax_m() - h.tc_m();
  if (!(span > kShallowestKeelM)) {
    throw InputError("draft: " + b.off_name + " has no keel below the canoe body to deepen (Tmax " +
                     FormatNumber(h.tmax_m()) + " m, Tc " + FormatNumber(h.tc_m()) +
                     " m) — expected appendages more than " + FormatNumber(kShallowestKeelM) +
                     " m deep");
  }
  const double d1 = h.tc_m() + span / 4, d2 = h.tc_m() + 3 * span / 4;
  const double delta = target - base;
  if (d2 - d1 + delta <= 0) {
    throw InputError("draft: " + FormatNumber(delta) + " m — expected a change above " +
                     FormatNumber(-(d2 - d1)) + " m, half the keel's depth");
  }
  std::vector<std::string> warnings;
  orc::v1::Hull hull = offsets::ParseOffsetFile(b.off_bytes, b.off_name, &warnings);
  const orc::v1::Plane& plane = h.plane();
  for (orc::v1::Station& s : *hull.mutable_stations()) {
    const double z_wl = plane.height_m() + plane.slope() * s.x_m();
    double deepest = 0;
    for (const orc::v1::OffsetPoint& p : s.points()) deepest = std::max(deepest, z_wl - p.z_m());
    if (deepest < d2) continue;
    for (orc::v1::OffsetPoint& p : *s.mutable_points()) {
      const double d = z_wl - p.z_m();
      if (d <= d1) continue;
      const double deeper = d < d2 ? d1 + (d - d1) * (d2 - d1 + delta) / (d2 - d1) : d + delta;
      p.set_z_m(z_wl - deeper);
    }
  }
  v->off_bytes = offsets::WriteOffsetFile(hull);
}

const std::vector<Measurement>& Measurements() {
  using orc::v1::Headsail;
  using orc::v1::Mainsail;
  using orc::v1::Rig;
  using orc::v1::SailInventory;
  using orc::v1::Spinnaker;
  static const std::vector<Measurement> all = {
      RigField("P", "mainsail hoist", &Rig::has_p_m, &Rig::p_m, &Rig::set_p_m),
      RigField("E", "mainsail foot", &Rig::has_e_m, &Rig::e_m, &Rig::set_e_m),
      RigField("J", "foretriangle base", &Rig::has_j_m, &Rig::j_m, &Rig::set_j_m),
      RigField("IG", "foretriangle height", &Rig::has_ig_m, &Rig::ig_m, &Rig::set_ig_m),
      RigField("ISP", "spinnaker halyard height", &Rig::has_isp_m, &Rig::isp_m, &Rig::set_isp_m),
      RigField("BAS", "boom above the sheer", &Rig::has_bas_m, &Rig::bas_m, &Rig::set_bas_m),
      RigField("SPL", "spinnaker pole", &Rig::has_spl_m, &Rig::spl_m, &Rig::set_spl_m),
      RigField("TPS", "asymmetric spinnaker tack point", &Rig::has_tps_m, &Rig::tps_m,
               &Rig::set_tps_m),
      SailLengths<Mainsail>("main-girths", {"mgirths", "mhw"},
                            "mainsail girths MHB to MQW in proportion to MHW",
                            &SailInventory::mainsails, &SailInventory::mutable_mainsails,
                            {{&Mainsail::mhw_m, &Mainsail::set_mhw_m},
                             {&Mainsail::mhb_m, &Mainsail::set_mhb_m},
                             {&Mainsail::muw_m, &Mainsail::set_muw_m},
                             {&Mainsail::mtw_m, &Mainsail::set_mtw_m},
                             {&Mainsail::mqw_m, &Mainsail::set_mqw_m}}),
      SailLengths<Headsail>("headsail-girths", {"hgirths", "jib-girths", "hhw"},
                            "headsail girths HHB to HQW in proportion to HHW",
                            &SailInventory::headsails, &SailInventory::mutable_headsails,
                            {{&Headsail::hhw_m, &Headsail::set_hhw_m},
                             {&Headsail::hhb_m, &Headsail::set_hhb_m},
                             {&Headsail::huw_m, &Headsail::set_huw_m},
                             {&Headsail::htw_m, &Headsail::set_htw_m},
                             {&Headsail::hqw_m, &Headsail::set_hqw_m}}),
      SailLengths<Headsail>("HLP", {}, "every headsail's LP", &SailInventory::headsails,
                            &SailInventory::mutable_headsails,
                            {{&Headsail::hlp_m, &Headsail::set_hlp_m}}),
      SailLengths<Headsail>("HLU", {}, "every headsail's luff", &SailInventory::headsails,
                            &SailInventory::mutable_headsails,
                            {{&Headsail::hlu_m, &Headsail::set_hlu_m}}),
      SailLengths<Spinnaker>("SHW", {}, "every spinnaker's half width", &SailInventory::spinnakers,
                             &SailInventory::mutable_spinnakers,
                             {{&Spinnaker::shw_m, &Spinnaker::set_shw_m}}),
      SailLengths<Spinnaker>("SFL", {}, "every spinnaker's foot", &SailInventory::spinnakers,
                             &SailInventory::mutable_spinnakers,
                             {{&Spinnaker::sfl_m, &Spinnaker::set_sfl_m}}),
      {"crew",
       {"crew_weight_kg", "crew-weight"},
       "crew weight (declared, else the default)",
       "kg",
       [](const BaseBoat& b) -> std::optional<double> {
         if (b.raw.crew().has_crew_weight_kg()) return b.raw.crew().crew_weight_kg();
         const double crew = b.lpp.sailing_trim_weights().crew_default_kg();
         return crew > 0 ? std::optional<double>(crew) : std::nullopt;
       },
       [](const BaseBoat&, double, double target, Variant* v) {
         v->boat.mutable_crew()->set_crew_weight_kg(target);
       }},
      {"displacement",
       {"dspl"},
       "DSPL, through freeboards and inclining",
       "kg",
       [](const BaseBoat& b) -> std::optional<double> {
         const double d = b.lpp.measurement_trim().displacement_kg();
         return d > 0 ? std::optional<double>(d) : std::nullopt;
       },
       AddDisplacement},
      {"draft",
       {"tmax"},
       "Tmax, through the keel in the offsets",
       "m",
       [](const BaseBoat& b) -> std::optional<double> {
         const double t = b.lpp.measurement_trim().tmax_m();
         return t > 0 ? std::optional<double>(t) : std::nullopt;
       },
       Deepen},
  };
  return all;
}

const Measurement* Find(const std::string& field) {
  const std::string want = Lower(field);
  for (const Measurement& m : Measurements()) {
    if (Lower(m.name) == want) return &m;
    for (const std::string& alias : m.aliases) {
      if (alias == want) return &m;
    }
  }
  return nullptr;
}

std::string Names() {
  std::string names;
  for (const Measurement& m : Measurements()) names += (names.empty() ? "" : ", ") + m.name;
  return names;
}

}  // namespace

VariationSpec ParseVariation(const std::string& text) {
  const size_t eq = text.find('=');
  const std::string expected = " — expected FIELD=DELTA, e.g. P=0.1 or E=-2%";
  if (eq == std::string::npos) throw InputError("--vary " + Quote(text) + ": no '='" + expected);
  VariationSpec spec;
  spec.text = text;
  spec.field = std::string(Trim(std::string_view(text).substr(0, eq)));
  std::string_view delta = Trim(std::string_view(text).substr(eq + 1));
  if (!delta.empty() && delta.back() == '%') {
    spec.percent = true;
    delta.remove_suffix(1);
  }
  if (!delta.empty() && delta.front() == '+') delta.remove_prefix(1);
  const std::optional<double> value = ParseNumber(delta);
  if (!value) throw InputError("--vary " + Quote(text) + ": the change is not a number" + expected);
  if (*value == 0) throw InputError("--vary " + Quote(text) + ": a change of zero" + expected);
  if (!Find(spec.field)) {
    throw InputError("--vary " + Quote(text) + ": no measurement " + Quote(spec.field) +
                     " — expected one of " + Names());
  }
  spec.delta = *value;
  return spec;
}

std::vector<VariationSpec> DefaultVariations() {
  std::vector<VariationSpec> specs;
  for (const char* text : {"P=2%", "E=2%", "J=2%", "IG=2%", "main-girths=2%", "headsail-girths=2%",
                           "crew=5%", "displacement=2%", "draft=2%"}) {
    specs.push_back(ParseVariation(text));
  }
  return specs;
}

Variant MakeVariant(const VariationSpec& spec, const BaseBoat& base) {
  const Measurement* m = Find(spec.field);
  if (!m) {
    throw InputError("--vary " + Quote(spec.text) + ": no measurement " + Quote(spec.field) +
                     " — expected one of " + Names());
  }
  const std::optional<double> value = m->value(base);
  if (!value || !(*value > 0)) {
    throw InputError("--vary " + Quote(spec.text) + ": the boat has no " + m->name + " (" +
                     m->description + ") — expected a boat that has one");
  }
  Variant v;
  v.measurement = m->name;
  v.description = m->description;
  v.unit = m->unit;
  v.base_value = *value;
  v.delta = spec.percent ? *value * spec.delta / 100 : spec.delta;
  const double target = *value + v.delta;
  if (!(target > 0)) {
    throw InputError("--vary " + Quote(spec.text) + ": " + m->name + " would be " +
                     FormatNumber(target) + " " + m->unit +
                     " — expected a change that leaves it above zero");
  }
  v.boat = base.raw;
  v.off_bytes = base.off_bytes;
  m->apply(base, *value, target, &v);
  return v;
}

std::optional<double> MeasuredByLpp(const std::string& measurement, const orc::v1::Lpp& lpp) {
  if (measurement == "displacement") return lpp.measurement_trim().displacement_kg();
  if (measurement == "draft") return lpp.measurement_trim().tmax_m();
  return std::nullopt;
}

std::string MeasurementsHelp() {
  std::string help;
  for (const Measurement& m : Measurements())
    help += "  " + m.name + " (" + m.unit + "): " + m.description + "\n";
  return help;
}

}  // namespace orc::fleet
