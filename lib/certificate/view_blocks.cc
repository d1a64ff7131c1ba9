#include "lib/certificate/view_blocks.h"

#include <algorithm>
#include <cmath>

#include "lib/certificate/dates.h"
#include "lib/core/units.h"

namespace orc::certificate {
namespace {

using orc::v1::Certificate;

bool FromFeed(const Certificate& c) { return c.source() == orc::v1::CERTIFICATE_SOURCE_ORC_FEED; }

// "Not in ORC's feed: a, b and c."
std::string NotInFeed(const std::vector<std::string>& missing) {
  std::string s = "Not in ORC's feed: ";
  for (size_t i = 0; i < missing.size(); ++i) {
    s += missing[i];
    s += i + 2 < missing.size() ? ", " : i + 2 == missing.size() ? " and " : ".";
  }
  return s;
}

void Add(Block* b, const std::string& label, const std::string& value) {
  if (!value.empty()) b->items.push_back({label, value});
}

std::string Metres(double v) { return WithUnit(v, 3, "m"); }

// Righting moments as ORC prints them, kg m.
std::string KgM(double nm) { return WithUnit(nm / units::kGravity, 0, "kg\u00b7m"); }

std::string Spar(orc::v1::SparMaterial m) {
  switch (m) {
    case orc::v1::SPAR_MATERIAL_ALUMINIUM: return "Aluminium";
    case orc::v1::SPAR_MATERIAL_CARBON: return "Carbon";
    case orc::v1::SPAR_MATERIAL_WOOD: return "Wood";
    case orc::v1::SPAR_MATERIAL_STEEL: return "Steel";
    default: return "-";
  }
}

std::string Construction(orc::v1::HullMaterial m) {
  switch (m) {
    case orc::v1::HULL_MATERIAL_CARBON: return "Carbon";
    case orc::v1::HULL_MATERIAL_LIGHT: return "Light";
    case orc::v1::HULL_MATERIAL_CORED: return "Cored";
    case orc::v1::HULL_MATERIAL_SOLID: return "Solid";
    default: return "-";
  }
}

std::string Installation(orc::v1::PropellerInstallation i) {
  switch (i) {
    case orc::v1::PROPELLER_INSTALLATION_NONE: return "None";
    case orc::v1::PROPELLER_INSTALLATION_SHAFT: return "Exposed shaft";
    case orc::v1::PROPELLER_INSTALLATION_STRUT_DRIVE: return "Strut drive";
    case orc::v1::PROPELLER_INSTALLATION_IN_APERTURE: return "In aperture";
    case orc::v1::PROPELLER_INSTALLATION_TRACTOR: return "Tractor, out of aperture";
    default: return "-";
  }
}

std::string PropellerType(orc::v1::PropellerType t) {
  switch (t) {
    case orc::v1::PROPELLER_TYPE_FOLDING: return "Folding";
    case orc::v1::PROPELLER_TYPE_FEATHERING: return "Feathering";
    case orc::v1::PROPELLER_TYPE_SOLID: return "Solid";
    default: return "";
  }
}

std::string SailTypeName(const orc::v1::CertificateSail& s) {
  const bool pole = s.tack() == orc::v1::SPINNAKER_TACK_POLE;
  switch (s.type()) {
    case orc::v1::CERTIFICATE_SAIL_TYPE_MAINSAIL: return "Mainsail";
    case orc::v1::CERTIFICATE_SAIL_TYPE_HEADSAIL:
      return s.roller_furling() ? "Jib / genoa, furling" : "Jib / genoa";
    case orc::v1::CERTIFICATE_SAIL_TYPE_SYMMETRIC_SPINNAKER: return "Symmetric spinnaker";
    case orc::v1::CERTIFICATE_SAIL_TYPE_ASYMMETRIC_SPINNAKER:
      return pole ? "Asymmetric, on pole" : "Asymmetric, centreline";
    case orc::v1::CERTIFICATE_SAIL_TYPE_HEADSAIL_SET_FLYING:
      return pole ? "Set flying, on pole" : "Headsail set flying";
    case orc::v1::CERTIFICATE_SAIL_TYPE_MIZZEN: return "Mizzen";
    case orc::v1::CERTIFICATE_SAIL_TYPE_MIZZEN_STAYSAIL: return "Mizzen staysail";
    default: return "-";
  }
}

// "On board: 1 mainsail, 2 jibs, 3 spinnakers." (the inventory ORC counts).
std::string InventoryCount(
    const google::protobuf::RepeatedPtrField<orc::v1::CertificateSail>& sails) {
  int mains = 0, jibs = 0, spinnakers = 0, flying = 0, mizzen = 0;
  for (const auto& s : sails) {
    switch (s.type()) {
      case orc::v1::CERTIFICATE_SAIL_TYPE_MAINSAIL: ++mains; break;
      case orc::v1::CERTIFICATE_SAIL_TYPE_HEADSAIL: ++jibs; break;
      case orc::v1::CERTIFICATE_SAIL_TYPE_SYMMETRIC_SPINNAKER:
      case orc::v1::CERTIFICATE_SAIL_TYPE_ASYMMETRIC_SPINNAKER: ++spinnakers; break;
      case orc::v1::CERTIFICATE_SAIL_TYPE_HEADSAIL_SET_FLYING: ++flying; break;
      default: ++mizzen;
    }
  }
  std::string s;
  auto add = [&](int n, const char* one, const char* many) {
    if (n == 0) return;
    s += (s.empty() ? "" : ", ") + std::to_string(n) + " " + (n == 1 ? one : many);
  };
  add(mains, "mainsail", "mainsails");
  add(jibs, "jib", "jibs");
  add(spinnakers, "spinnaker", "spinnakers");
  add(flying, "headsail set flying", "headsails set flying");
  add(mizzen, "mizzen sail", "mizzen sails");
  return "On board: " + s + ".";
}

std::string Division(const std::string& d) {
  return d == "C" ? "Cruiser/Racer" : d == "R" ? "Racer" : d == "S" ? "Sportboat" : d;
}

}  // namespace

std::string WithUnit(double value, int decimals, const char* unit) {
  return value > 0 && std::isfinite(value) ? Decimals(value, decimals) + " " + unit : "-";
}

Block IdentityBlock(const Certificate& c) {
  const auto& id = c.identity();
  Block b{"Yacht", {}, ""};
  Add(&b, "Sail number", id.sail_no());
  Add(&b, "Class", id.class_name());
  Add(&b, "Designer", id.designer());
  Add(&b, "Builder", id.builder());
  std::string age = PrintedYearMonth(id.age_date());
  if (age.empty() && id.age_year() > 0) age = std::to_string(id.age_year());
  Add(&b, "Age date", age);
  Add(&b, "Series date", PrintedYearMonth(id.series_date()));
  Add(&b, "Owner", id.owner().empty() ? "-" : id.owner());
  Add(&b, "Club", id.club().empty() ? "-" : id.club());
  Add(&b, "National authority", id.nat_auth());
  Add(&b, "Division", Division(id.division()));
  Add(&b, "Offset file", id.offset_file());
  std::string measured = id.measurer();
  const std::string when = PrintedYearMonth(id.measurement_date());
  if (!when.empty()) measured += (measured.empty() ? "" : ", ") + when;
  Add(&b, "Measured", measured);
  if (FromFeed(c)) {
    std::vector<std::string> missing;
    if (id.owner().empty()) missing.push_back("the owner");
    if (id.club().empty()) missing.push_back("the club");
    missing.push_back("the age month and series date");
    missing.push_back("the offset file and measurer");
    b.note = NotInFeed(missing);
  }
  return b;
}

Block HullBlock(const Certificate& c) {
  const auto& d = c.data();
  Block b{"Hull", {}, ""};
  Add(&b, "LOA", Metres(d.loa_m()));
  Add(&b, "IMS L", Metres(d.imsl_m()));
  Add(&b, "Max. beam (MB)", Metres(d.max_beam_m()));
  Add(&b, "Draft", Metres(d.draft_m()));
  Add(&b, "Displacement, measurement", WithUnit(d.displacement_kg(), 0, "kg"));
  Add(&b, "Displacement, sailing", WithUnit(d.sailing_displacement_kg(), 0, "kg"));
  Add(&b, "Wetted surface", WithUnit(d.wetted_surface_m2(), 2, "m\u00b2"));
  if (c.measurements().has_hull()) {
    const auto& h = c.measurements().hull();
    Add(&b, "LSM0", Metres(h.lsm0_m()));
    Add(&b, "LWL, sailing", Metres(h.lwl_m()));
    Add(&b, "Freeboard forward (FFM)", Metres(h.freeboard_forward_m()));
    Add(&b, "Freeboard aft (FAM)", Metres(h.freeboard_aft_m()));
    Add(&b, "Construction", Construction(h.construction()));
  } else if (FromFeed(c)) {
    b.note = NotInFeed({"LSM0", "the freeboards", "the hull construction"});
  } else {
    b.note = "LSM0, freeboards and construction: not given (hull quantities not from lpp).";
  }
  return b;
}

Block StabilityBlock(const Certificate& c, RightingCurve* curve) {
  const auto& d = c.data();
  Block b{"Stability and crew", {}, ""};
  const bool feed = FromFeed(c);
  if (d.stability_index() > 0) {
    Add(&b, "Stability index", Decimals(d.stability_index(), 1));
  } else {
    Add(&b, "Stability index", feed ? "not published" : "not computed");
  }
  if (c.measurements().has_stability()) {
    const auto& s = c.measurements().stability();
    Add(&b, "LPS", Decimals(s.lps_deg(), 1) + "\u00b0");
    Add(&b, "RM at 1\u00b0", KgM(s.rm1_nm()));
    Add(&b, "RM at 25\u00b0", KgM(s.rm25_nm()));
    Add(&b, "RM from", s.inclining_test() ? "inclining test" : "default RM (4.4.5)");
    curve->heel_deg.assign(s.curve_heel_deg().begin(), s.curve_heel_deg().end());
    curve->gz_m.assign(s.curve_gz_m().begin(), s.curve_gz_m().end());
    curve->lps_deg = s.lps_deg();
  }
  std::string crew = WithUnit(d.crew_weight_kg(), 0, "kg");
  if (d.crew_weight_source() == orc::v1::CREW_WEIGHT_SOURCE_DECLARED) crew += ", declared";
  if (d.crew_weight_source() == orc::v1::CREW_WEIGHT_SOURCE_DEFAULT) crew += ", default (eq 4.1)";
  Add(&b, "Crew weight", crew);
  if (d.crew_weight_source() == orc::v1::CREW_WEIGHT_SOURCE_DECLARED &&
      d.default_crew_weight_kg() > 0) {
    Add(&b, "Default crew weight", WithUnit(d.default_crew_weight_kg(), 0, "kg"));
  }
  if (feed) {
    b.note = NotInFeed({"the limit of positive stability", "the righting moments and curve",
                        "how the crew weight was set"});
  } else if (!c.measurements().has_stability()) {
    b.note =
        "Limit of positive stability and righting moments: not given (hull quantities not from "
        "lpp).";
  } else if (d.stability_index() <= 0) {
    b.note =
        "The stability index is defined in ORC's rules, not in the VPP documentation; lpp does not "
        "compute it.";
  }
  return b;
}

Block RigBlock(const Certificate& c) {
  Block b{"Rig", {}, ""};
  if (!c.measurements().has_rig()) {
    b.note = FromFeed(c) ? NotInFeed({"the rig measurements"}) : "No rig measurements recorded.";
    return b;
  }
  const auto& r = c.measurements().rig();
  auto dim = [&](const char* name, double v, bool none_when_zero) {
    std::string value = v > 0 ? Metres(v) : none_when_zero ? "none" : "-";
    if (std::find(r.defaulted().begin(), r.defaulted().end(), name) != r.defaulted().end()) {
      value += " (default)";
    }
    Add(&b, name, value);
  };
  dim("IG", r.ig_m(), false);
  dim("ISP", r.isp_m(), true);
  dim("J", r.j_m(), false);
  dim("P", r.p_m(), false);
  dim("E", r.e_m(), false);
  dim("BAS", r.bas_m(), false);
  dim("SPL", r.spl_m(), true);
  dim("TPS", r.tps_m(), true);
  if (r.wpl_m() > 0) dim("WPL", r.wpl_m(), true);
  Add(&b, "Mast", Spar(r.mast_material()) + (r.rotating_mast() ? ", rotating" : ""));
  Add(&b, "Boom", Spar(r.boom_material()));
  Add(&b, "Spreader sets", std::to_string(r.spreader_sets()));
  Add(&b, "Rigging", r.rigging_material() == orc::v1::RIGGING_MATERIAL_FIBRE ? "Fibre" : "Steel");
  return b;
}

Block PropellerBlock(const Certificate& c) {
  Block b{"Propeller", {}, ""};
  if (!c.measurements().has_propeller()) {
    b.note =
        FromFeed(c) ? NotInFeed({"the propeller and its installation"}) : "No propeller recorded.";
    return b;
  }
  const auto& p = c.measurements().propeller();
  Add(&b, "Installation", Installation(p.installation()) + (p.twin() ? ", twin" : ""));
  if (p.installation() != orc::v1::PROPELLER_INSTALLATION_NONE) {
    Add(&b, "Type", PropellerType(p.type()));
    if (p.blades() > 0) Add(&b, "Blades", std::to_string(p.blades()));
    Add(&b, "Diameter (PRD)", Metres(p.prd_m()));
  }
  return b;
}

Table SailsTable(const Certificate& c) {
  if (FromFeed(c) || c.measurements().sails().empty()) {
    const auto& d = c.data();
    Table t{"Sails", {"Sail", "Area"}, {}, {}, "", 1};
    auto add = [&](const char* name, double area) {
      if (area > 0) t.rows.push_back({name, WithUnit(area, 2, "m\u00b2")});
    };
    add("Mainsail", d.area_main_m2());
    add("Jib / genoa", d.area_jib_m2());
    add("Symmetric spinnaker", d.area_symmetric_m2());
    add("Asymmetric spinnaker", d.area_asymmetric_m2());
    t.note = FromFeed(c) ? "Areas as ORC's feed publishes them. " +
                               NotInFeed({"the sail inventory", "the sails' measurements"})
                         : "The largest sail of each type; no inventory recorded.";
    return t;
  }
  Table t{"Sails", {"Sail", "Type", "Measured", "Rated"}, {}, {}, "", 2};
  bool any_default = false, any_flying = false;
  for (const auto& s : c.measurements().sails()) {
    std::string rated =
        s.rated_area_m2() > 0 ? WithUnit(s.rated_area_m2(), 2, "m\u00b2") : "not run";
    if (s.default_area()) {
      rated += " *";
      any_default = true;
    }
    if (s.run_as_flying()) {
      rated += " \u2020";
      any_flying = true;
    }
    t.rows.push_back(
        {s.name(), SailTypeName(s), WithUnit(s.measured_area_m2(), 2, "m\u00b2"), rated});
  }
  t.note = InventoryCount(c.measurements().sails()) +
           " Rated: the area the VPP runs the sail with; smaller sails of a type are not run.";
  if (any_default) t.note += " * At its default area, larger than the measured one.";
  if (any_flying) t.note += " \u2020 SHW/SFL below 0.85: run as a headsail set flying.";
  return t;
}

Table NationalTable(const Certificate& c) {
  const std::string& nat = c.identity().nat_auth();
  Table t{"Scoring options of " + (nat.empty() ? std::string("the national authority") : nat),
          {"Option", "ToD", "ToT"},
          {},
          {},
          "",
          1};
  if (nat.empty()) return t;
  const std::string prefix = nat + "_";
  for (const auto& n : c.national_scores()) {
    if (n.field().compare(0, prefix.size(), prefix) != 0) continue;
    if (n.kind() != "TOD" && n.kind() != "TOT") continue;
    // Without the feed's name for it: the field less its country and kind.
    std::string name = n.name();
    if (name.empty()) {
      name = n.field().substr(prefix.size());
      const std::string kind = "_" + n.kind();
      if (name.size() > kind.size() &&
          name.compare(name.size() - kind.size(), kind.size(), kind) == 0) {
        name.resize(name.size() - kind.size());
      }
    }
    auto row = std::find_if(t.rows.begin(), t.rows.end(),
                            [&](const std::vector<std::string>& r) { return r[0] == name; });
    if (row == t.rows.end()) {
      t.rows.push_back({name, "-", "-"});
      row = t.rows.end() - 1;
    }
    (*row)[n.kind() == "TOD" ? 1 : 2] = Decimals(n.value(), n.kind() == "TOD" ? 1 : 4);
  }
  t.note = "As ORC's feed publishes them for " + nat + ".";
  return t;
}

}  // namespace orc::certificate
