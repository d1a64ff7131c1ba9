#include "lib/vpp/vpp_solve.h"

#include <cstdio>

#include "lib/core/error.h"
#include "lib/core/units.h"
#include "lib/vpp/models.h"

namespace orc::vpp {

bool VppSolveOptions::IsValid(std::string* why) const {
  std::string problem;
  if (!polar.IsValid(&problem)) problem = "polar: " + problem;
  if (why) *why = problem;
  return problem.empty();
}

std::string VppSolveOptions::Canonical() const {
  std::string out = "tws_kt=";
  char buf[32];
  for (size_t i = 0; i < polar.tws_ms.size(); ++i) {
    std::snprintf(buf, sizeof(buf), "%s%.6g", i ? "," : "", units::MsToKnots(polar.tws_ms[i]));
    out += buf;
  }
  std::snprintf(buf, sizeof(buf), ";step_deg=%.6g", units::Degrees(polar.twa_step_rad));
  return out + buf;
}

VppSolveResult RunVppSolve(const VppSolveOptions& options, const VppSolveInputs& in,
                           const orc::v1::Rules& rules) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("vpp-solve options: " + why);
  const VppModels models(in, rules, options.polar.optimizer);
  VppSolveResult result;
  result.flat8 = models.flat8();
  result.warnings = models.warnings();
  result.polar = solver::SolvePolar(models.SolverConfigurations(), options.polar, &result.summary);
  for (int c = 0; c < in.rig->configurations_size(); ++c) {
    result.polar.mutable_configurations(c)->set_non_spinnaker(
        in.rig->configurations(c).non_spinnaker());
  }
  result.warnings.insert(result.warnings.end(), result.summary.warnings.begin(),
                         result.summary.warnings.end());
  return result;
}

}  // namespace orc::vpp
