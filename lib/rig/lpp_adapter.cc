#include "lib/rig/lpp_adapter.h"

#include <memory>

#include "lib/core/error.h"
#include "lib/core/interpolation.h"
#include "lib/io/stage_file.h"
#include "proto/lpp.pb.h"
#include "proto/rig.pb.h"

namespace orc::rig {
namespace {

HullInputs FromRigHullInputs(const orc::v1::RigHullInputs& m) {
  HullInputs h;
  h.hbi_m = m.hbi_m();
  h.hbiy_m = m.hbiy_m();
  h.loa_m = m.loa_m();
  h.lsm1_m = m.lsm1_m();
  h.bmax_m = m.bmax_m();
  h.fbav_m = m.fbav_m();
  h.hsa0_m2 = m.hsa0_m2();
  h.rm25_nm = m.rm25_nm();
  h.crew_arm_m = m.crew_arm_m();
  h.default_crew_weight_kg = m.default_crew_weight_kg();
  return h;
}

// The sheer above the sailing waterline at x, from lpp's sheer profile.
double SheerHeightAt(const orc::v1::Lpp& lpp, double x) {
  std::vector<double> xs, zs;
  for (const auto& p : lpp.hull().sheer()) {
    if (!xs.empty() && p.x_m() <= xs.back()) continue;  // port/starboard pairs share an x
    xs.push_back(p.x_m());
    zs.push_back(p.height_sailing_m());
  }
  return xs.empty() ? 0.0 : InterpolateLinear(xs, zs, x);
}

}  // namespace

HullInputs HullInputsFromLpp(const orc::v1::Lpp& lpp, double x_mizzen_m) {
  HullInputs h;
  h.hbi_m = lpp.hull().hbi_m();  // lpp finds the mast at SFJ + J of the boat file
  h.hbiy_m = x_mizzen_m > 0 ? SheerHeightAt(lpp, x_mizzen_m) : 0.0;
  h.loa_m = lpp.hull().loa_m();
  h.lsm1_m = lpp.sailing_trim().lengths().lsm1_m();
  h.bmax_m = lpp.hull().bmax_m();
  h.fbav_m = lpp.sailing_trim().freeboard_average_m();  // fb0 of eq 5.28, upright
  h.hsa0_m2 = lpp.sailing_trim().hull_side_area_m2();
  h.rm25_nm = lpp.stability().rm25_nm();
  h.crew_arm_m = lpp.stability().crew().carm_m();  // CARM, eq 4.30
  h.default_crew_weight_kg = lpp.sailing_trim_weights().crew_default_kg();
  return h;
}

LoadedHullInputs ReadHullInputs(const std::string& path, double x_mizzen_m) {
  const std::unique_ptr<google::protobuf::Message> message =
      io::ReadStageOf(path, {orc::v1::Lpp::descriptor(), orc::v1::RigHullInputs::descriptor()});
  LoadedHullInputs loaded;
  loaded.sha256 = io::LoadFile(path).sha256;
  loaded.schema = message->GetDescriptor()->full_name();
  loaded.provenance = io::ProvenanceOf(*message);
  if (const auto* inputs = dynamic_cast<const orc::v1::RigHullInputs*>(message.get())) {
    loaded.hull = FromRigHullInputs(*inputs);
    return loaded;
  }
  if (const auto* lpp = dynamic_cast<const orc::v1::Lpp*>(message.get())) {
    loaded.hull = HullInputsFromLpp(*lpp, x_mizzen_m);
    return loaded;
  }
  Check(false, "ReadStageOf returned " + loaded.schema);
  return loaded;
}

}  // namespace orc::rig
