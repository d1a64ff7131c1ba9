#include "lib/aero/rig_adapter.h"

#include <cmath>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/core/units.h"

namespace orc::aero {
namespace {

std::vector<double> Copy(const google::protobuf::RepeatedField<double>& field) {
  return {field.begin(), field.end()};
}

class Adapter {
 public:
  // prefix: what goes before a field's path in an error.
  Adapter(const orc::v1::RigAnalysis& rig, const std::string& prefix)
      : rig_(rig), prefix_(prefix) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& what) const {
    throw InputError(prefix_ + field + ": " + what);
  }

  Sail SailFrom(const orc::v1::Sail& in, const std::string& field) const {
    Sail s;
    s.name = in.name();
    s.role = Role(in.role(), field + ".role");
    s.area_m2 = in.area_m2();
    // Heights in rig.pb are above the base of I; the mainsail reefs towards
    // its boom (BAS), the mizzen towards its own boom.
    if (s.role == SailRole::kMainsail) s.datum_m = rig_.bas_m();
    if (s.role == SailRole::kMizzen) s.datum_m = rig_.mizzen().zce_m() - rig_.mizzen().ceh_m();
    s.ce_height_m = in.zce_m() - s.datum_m;
    s.coefficients.awa_rad = Copy(in.coefficients().awa_rad());
    s.coefficients.cl = Copy(in.coefficients().cl());
    s.coefficients.cd = Copy(in.coefficients().cd());
    s.coefficients.kp = in.coefficients().kp();
    s.blanketing = BlanketingOf(in.blanketing(), field + ".blanketing");
    s.blanketing_factor = in.blanketing_factor();
    // riganal writes an empty roller_furling for a jib without the change.
    if (in.has_roller_furling() && in.roller_furling().awa_rad_size() > 0) {
      const auto& rf = in.roller_furling();
      s.roller_furling = RollerFurlingDrag{Copy(rf.awa_rad()), Copy(rf.dcd0_max()),
                                           rf.overlap_full(), rf.overlap_span()};
    }
    if (in.has_spinnaker_functions()) s.power = in.spinnaker_functions();
    s.shape = in.has_spinnaker_functions() && s.role == SailRole::kSpinnaker;  // 5.2.3
    return s;
  }

  WindageElement ElementFrom(const orc::v1::WindageElement& in, const HeeledSideArea& hull_side,
                             const std::string& field) const {
    WindageElement w;
    w.kind = Kind(in.kind(), field + ".kind");
    w.cd_front = in.cd_front();
    w.area_front_m2 = in.area_front_m2();
    w.cd_side = in.cd_side();
    w.area_side_m2 = in.area_side_m2();
    if (w.kind == WindageKind::kHull) {
      w.side_area_heel_rad = hull_side.heel_rad;
      w.side_area_by_heel_m2 = hull_side.area_m2;
    }
    switch (in.reef_share()) {
      case orc::v1::REEF_SHARE_RFM: w.reef_share = ReefShare::kRfm; break;
      case orc::v1::REEF_SHARE_ONE_MINUS_RFM: w.reef_share = ReefShare::kOneMinusRfm; break;
      default: w.reef_share = ReefShare::kAll;
    }
    w.zce_m = in.zce_m();
    w.zce_heel_m = in.zce_heel_m();
    w.zce_rfm_m = in.zce_rfm_m();
    return w;
  }

  Depowering DepoweringOf(orc::v1::Depowering d, const std::string& field) const {
    if (d == orc::v1::DEPOWERING_JIB_RED) return Depowering::kJibRed;
    if (d == orc::v1::DEPOWERING_REEF) return Depowering::kReef;
    Fail(field, "is unspecified — expected DEPOWERING_JIB_RED or DEPOWERING_REEF");
  }

 private:
  SailRole Role(orc::v1::SailRole r, const std::string& field) const {
    switch (r) {
      case orc::v1::SAIL_ROLE_MAINSAIL: return SailRole::kMainsail;
      case orc::v1::SAIL_ROLE_JIB: return SailRole::kJib;
      case orc::v1::SAIL_ROLE_SPINNAKER: return SailRole::kSpinnaker;
      case orc::v1::SAIL_ROLE_FLYING_HEADSAIL: return SailRole::kFlyingHeadsail;
      case orc::v1::SAIL_ROLE_JIB_DOWNWIND: return SailRole::kJibDownwind;
      case orc::v1::SAIL_ROLE_MIZZEN: return SailRole::kMizzen;
      case orc::v1::SAIL_ROLE_MIZZEN_STAYSAIL: return SailRole::kMizzenStaysail;
      default: Fail(field, "is " + std::to_string(int(r)) + " — expected a sail role");
    }
  }

  Blanketing BlanketingOf(orc::v1::Blanketing b, const std::string& field) const {
    switch (b) {
      case orc::v1::BLANKETING_MAINSAIL: return Blanketing::kMainsail;
      case orc::v1::BLANKETING_JIB: return Blanketing::kJib;
      case orc::v1::BLANKETING_NONE: return Blanketing::kNone;
      case orc::v1::BLANKETING_MIZZEN_STAYSAIL: return Blanketing::kMizzenStaysail;
      default:
        Fail(field, "is " + std::to_string(int(b)) + " — expected a blanketing function of 5.6");
    }
  }

  WindageKind Kind(orc::v1::WindageKind k, const std::string& field) const {
    switch (k) {
      case orc::v1::WINDAGE_KIND_HULL: return WindageKind::kHull;
      case orc::v1::WINDAGE_KIND_MAST_SAIL: return WindageKind::kMastSail;
      case orc::v1::WINDAGE_KIND_MAST_BARE: return WindageKind::kMastBare;
      case orc::v1::WINDAGE_KIND_RIGGING: return WindageKind::kRigging;
      case orc::v1::WINDAGE_KIND_CREW: return WindageKind::kCrew;
      default:
        Fail(field, "is " + std::to_string(int(k)) + " — expected a windage element of Table 5.12");
    }
  }

  const orc::v1::RigAnalysis& rig_;
  std::string prefix_;
};

}  // namespace

HeeledSideArea HeeledSideAreaFromLpp(const orc::v1::Lpp& lpp, const std::string& where) {
  HeeledSideArea side;
  for (int i = 0; i < lpp.heel_table_size(); ++i) {
    const orc::v1::Hydrostatics& row = lpp.heel_table(i);
    const double heel = row.plane().heel_rad();
    const bool first = side.heel_rad.empty();
    if (!(heel >= 0 && heel <= units::kPi / 2) || (first && heel != 0) ||
        (!first && !(heel > side.heel_rad.back()))) {
      throw InputError(where + ": heel_table[" + std::to_string(i) + "].plane.heel_rad: is " +
                       FormatNumber(heel) + " — expected heels increasing from 0 within [0, pi/2]");
    }
    side.heel_rad.push_back(heel);
    side.area_m2.push_back(row.hull_side_area_m2());  // eq 5.30
  }
  return side;
}

AeroConfiguration ConfigurationFromRig(const orc::v1::RigAnalysis& rig, int index,
                                       const HeeledSideArea& hull_side, const std::string& where) {
  if (index < 0 || index >= rig.configurations_size()) {
    throw InputError(where + ": configurations[" + std::to_string(index) +
                     "]: no such configuration — expected an index below " +
                     std::to_string(rig.configurations_size()));
  }
  const std::string at = where + ": configurations[" + std::to_string(index) + "]";
  const Adapter adapter(rig, at + ".");
  const orc::v1::SailSet& in = rig.configurations(index);
  AeroConfiguration c;
  c.name = in.name();
  for (int i = 0; i < in.sails_size(); ++i) {
    c.sails.push_back(adapter.SailFrom(in.sails(i), "sails[" + std::to_string(i) + "]"));
  }
  c.reference_area_m2 = in.reference_area_m2();
  c.depowering = adapter.DepoweringOf(in.limits().depowering(), "limits.depowering");
  c.min_reef = in.limits().min_reef();
  c.flat_min = in.limits().flat_min();
  c.rig = {rig.p_m(), rig.bas_m(), rig.ig_m(), rig.hbi_m()};
  const auto& e = in.effective_height();
  c.effective_height = {e.spinnaker_weight(), e.roach(), e.overlap(), e.heff_height_max_spi_m()};
  // rig.pb keeps the windage once for every configuration.
  const Adapter shared(rig, where + ": ");
  for (int i = 0; i < rig.windage().elements_size(); ++i) {
    c.windage.push_back(shared.ElementFrom(rig.windage().elements(i), hull_side,
                                           "windage.elements[" + std::to_string(i) + "]"));
  }
  CheckConfiguration(c, at, where);
  return c;
}

}  // namespace orc::aero
