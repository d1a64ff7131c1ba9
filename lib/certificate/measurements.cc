#include "lib/certificate/measurements.h"

#include <cctype>
#include <cmath>
#include <map>
#include <string>

#include "lib/core/units.h"
#include "lib/rig/headsail.h"
#include "lib/rig/mainsail.h"

namespace orc::certificate {
namespace {

using orc::v1::CertificateSail;
using orc::v1::CertificateSailType;

// Increments of the curve kept for the plot: a hundredth of a degree and a
// tenth of a millimetre are finer than anything printed.
double RoundTo(double value, double increment) { return std::round(value / increment) * increment; }

orc::v1::CertificateHull HullOf(const orc::v1::Boat& boat, const orc::v1::Lpp& lpp) {
  orc::v1::CertificateHull h;
  h.set_lsm0_m(lpp.lsm0_m());
  h.set_lsm1_m(lpp.sailing_trim().lengths().lsm1_m());
  h.set_lwl_m(lpp.sailing_trim().lwl_m());
  if (lpp.inputs().freeboard_source() == orc::v1::VALUE_SOURCE_MEASURED) {
    h.set_freeboard_forward_m(lpp.inputs().freeboard_forward_m());
    h.set_freeboard_aft_m(lpp.inputs().freeboard_aft_m());
  }
  h.set_construction(boat.construction().hull());
  return h;
}

orc::v1::CertificateStability StabilityOf(const orc::v1::Lpp& lpp) {
  const orc::v1::Stability& s = lpp.stability();
  orc::v1::CertificateStability out;
  out.set_lps_deg(units::Degrees(s.lps_rad()));
  out.set_rm1_nm(s.rm1_nm());
  out.set_rm25_nm(s.rm25_nm());
  out.set_inclining_test(lpp.inputs().vcg_source() == orc::v1::VALUE_SOURCE_MEASURED);
  for (const orc::v1::RightingArm& p : s.curve()) {
    out.add_curve_heel_deg(RoundTo(units::Degrees(p.heel_rad()), 0.01));
    out.add_curve_gz_m(RoundTo(p.gz_m(), 1e-4) + 0.0);  // + 0.0: no negative zero
  }
  return out;
}

// "rig.spl_m" -> "SPL" for the rig dimensions the certificate prints.
std::string OrcName(const std::string& field) {
  static const char* kPrinted[] = {"ig", "isp", "j", "p", "e", "bas", "spl", "tps", "wpl"};
  const std::string prefix = "rig.", suffix = "_m";
  if (field.size() <= prefix.size() + suffix.size() ||
      field.compare(0, prefix.size(), prefix) != 0 ||
      field.compare(field.size() - suffix.size(), suffix.size(), suffix) != 0) {
    return "";
  }
  const std::string name =
      field.substr(prefix.size(), field.size() - prefix.size() - suffix.size());
  for (const char* p : kPrinted) {
    if (name == p) {
      std::string upper;
      for (char c : name) upper += char(std::toupper(static_cast<unsigned char>(c)));
      return upper;
    }
  }
  return "";
}

orc::v1::CertificateRig RigOf(const orc::v1::Boat& boat, const orc::v1::RigAnalysis& rig) {
  orc::v1::CertificateRig r;
  r.set_ig_m(rig.ig_m());
  r.set_isp_m(rig.isp_m());
  r.set_j_m(rig.j_m());
  r.set_p_m(rig.p_m());
  r.set_e_m(rig.e_m());
  r.set_bas_m(rig.bas_m());
  r.set_spl_m(rig.spl_m());
  r.set_tps_m(rig.tps_m());
  r.set_wpl_m(rig.wpl_m());
  const orc::v1::Rig& b = boat.rig();
  r.set_mast_material(b.mast_material());
  r.set_boom_material(b.boom_material() != orc::v1::SPAR_MATERIAL_UNSPECIFIED ? b.boom_material()
                                                                              : b.mast_material());
  r.set_spreader_sets(b.spreader_sets());
  r.set_rotating_mast(b.rotating_mast());
  r.set_rigging_material(b.rigging_material() != orc::v1::RIGGING_MATERIAL_UNSPECIFIED
                             ? b.rigging_material()
                             : orc::v1::RIGGING_MATERIAL_STEEL);
  for (const auto* list : {&boat.defaulted(), &rig.defaulted()}) {
    for (const orc::v1::DefaultedValue& d : *list) {
      const std::string name = OrcName(d.field());
      bool seen = name.empty();
      for (const std::string& n : r.defaulted()) seen = seen || n == name;
      if (!seen) r.add_defaulted(name);
    }
  }
  return r;
}

// The area each sail is run with, by name, from the configurations.
std::map<std::string, double> RunAreas(const orc::v1::RigAnalysis& rig) {
  std::map<std::string, double> areas;
  for (const orc::v1::SailSet& set : rig.configurations()) {
    for (const orc::v1::Sail& sail : set.sails()) areas.emplace(sail.name(), sail.area_m2());
  }
  return areas;
}

bool AllGirths(const orc::v1::Mainsail& m) {
  return m.has_mhb_m() && m.has_muw_m() && m.has_mtw_m() && m.has_mhw_m() && m.has_mqw_m();
}

void AddSails(const orc::v1::Boat& boat, const orc::v1::RigAnalysis& rig,
              google::protobuf::RepeatedPtrField<CertificateSail>* out) {
  const std::map<std::string, double> run = RunAreas(rig);
  auto add = [&](const std::string& name, CertificateSailType type, double measured,
                 orc::v1::SailMaterial material) {
    CertificateSail* s = out->Add();
    s->set_name(name);
    s->set_type(type);
    s->set_measured_area_m2(measured);
    s->set_material(material);
    auto r = run.find(name);
    if (r != run.end()) s->set_rated_area_m2(r->second);
    return s;
  };
  const orc::v1::SailInventory& inv = boat.sails();
  for (const orc::v1::Mainsail& m : inv.mainsails()) {
    const bool rated = m.name() == rig.mainsail().name();
    const double measured = rated ? rig.mainsail().measured_area_m2()
                            : AllGirths(m)
                                ? rig::MainsailMeasuredArea(rig.p_m(), rig.e_m(), rig::GirthsOf(m))
                                : 0;
    add(m.name(), orc::v1::CERTIFICATE_SAIL_TYPE_MAINSAIL, measured, m.material());
  }
  for (const orc::v1::Headsail& h : inv.headsails()) {
    add(h.name(), orc::v1::CERTIFICATE_SAIL_TYPE_HEADSAIL, rig::JibArea(rig::HeadsailGirthsOf(h)),
        h.material())
        ->set_roller_furling(h.roller_furling());
  }
  for (int i = 0; i < rig.spinnakers_size() && i < inv.spinnakers_size(); ++i) {
    const orc::v1::SpinnakerAnalysis& a = rig.spinnakers(i);
    CertificateSail* s = add(a.name(),
                             a.kind() == orc::v1::SPINNAKER_KIND_SYMMETRIC
                                 ? orc::v1::CERTIFICATE_SAIL_TYPE_SYMMETRIC_SPINNAKER
                                 : orc::v1::CERTIFICATE_SAIL_TYPE_ASYMMETRIC_SPINNAKER,
                             a.measured_area_m2(), inv.spinnakers(i).material());
    s->set_tack(a.tack());
    s->set_default_area(a.default_used() && s->rated_area_m2() > 0);
    s->set_run_as_flying(a.run_as_flying() && s->rated_area_m2() > 0);
  }
  for (int i = 0; i < rig.flying_headsails_size() && i < inv.flying_headsails_size(); ++i) {
    const orc::v1::FlyingHeadsailAnalysis& a = rig.flying_headsails(i);
    CertificateSail* s = add(a.name(), orc::v1::CERTIFICATE_SAIL_TYPE_HEADSAIL_SET_FLYING,
                             a.measured_area_m2(), inv.flying_headsails(i).material());
    const orc::v1::SpinnakerTack tack = inv.flying_headsails(i).tack();
    s->set_tack(tack == orc::v1::SPINNAKER_TACK_UNSPECIFIED ? orc::v1::SPINNAKER_TACK_CENTRELINE
                                                            : tack);
    s->set_default_area(a.default_used() && s->rated_area_m2() > 0);
  }
  if (rig.has_mizzen()) {
    const orc::v1::MizzenAnalysis& m = rig.mizzen();
    for (const orc::v1::Mainsail& sail : inv.mizzens()) {
      add(sail.name(), orc::v1::CERTIFICATE_SAIL_TYPE_MIZZEN,
          sail.name() == m.name() ? m.area_m2() : 0, sail.material());
    }
    for (const orc::v1::MizzenStaysail& sail : inv.mizzen_staysails()) {
      add(sail.name(), orc::v1::CERTIFICATE_SAIL_TYPE_MIZZEN_STAYSAIL,
          sail.name() == m.staysail_name() ? m.staysail_area_m2() : 0,
          orc::v1::SAIL_MATERIAL_UNSPECIFIED);
    }
  }
}

}  // namespace

orc::v1::CertificateMeasurements MeasurementsOf(const orc::v1::Boat& boat,
                                                const orc::v1::RigAnalysis& rig,
                                                const orc::v1::Lpp* lpp) {
  orc::v1::CertificateMeasurements m;
  if (lpp != nullptr) {
    *m.mutable_hull() = HullOf(boat, *lpp);
    *m.mutable_stability() = StabilityOf(*lpp);
  }
  *m.mutable_rig() = RigOf(boat, rig);
  AddSails(boat, rig, m.mutable_sails());
  const orc::v1::Propeller& p = boat.propeller();
  orc::v1::CertificatePropeller* out = m.mutable_propeller();
  out->set_installation(p.installation());
  out->set_type(p.type());
  out->set_blades(p.blades());
  out->set_twin(p.twin());
  out->set_prd_m(p.prd_m());
  return m;
}

}  // namespace orc::certificate
