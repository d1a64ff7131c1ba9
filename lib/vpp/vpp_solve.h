#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "lib/solver/polar_solver.h"
#include "lib/vpp/models.h"
#include "proto/boat.pb.h"
#include "proto/lpp.pb.h"
#include "proto/polar.pb.h"
#include "proto/rig.pb.h"
#include "proto/rules.pb.h"

namespace orc::vpp {

// The part of the rules data RunVppSolve reads itself; the models it
// composes read hydro::kRulesRead and aero::kRulesRead.
inline constexpr std::string_view kRulesRead[] = {"vpp"};

struct VppSolveOptions {
  // Wind speeds, angles and solver settings (defaults: 2 to 24 kt every 2
  // kt, the 2-degree grid and the certificate angles).
  solver::PolarOptions polar;

  bool IsValid(std::string* why) const;
  // The options that change the result, for the output's Provenance.
  std::string Canonical() const;
};

struct VppSolveResult {
  orc::v1::Polar polar;  // Provenance left to the caller
  solver::PolarSummary summary;
  double flat8 = 1;                   // Flat_8 of 5.1.3
  std::vector<std::string> warnings;  // to record in the Provenance
};

// The velocity prediction of chapter 3: the boat models of every sail
// configuration in every VPP run (VppModels), and the polar of every
// configuration at every wind speed with the beat and run optima and the
// best polar (solver::SolvePolar). InputError naming the file and field
// when the inputs cannot give a model.
VppSolveResult RunVppSolve(const VppSolveOptions& options, const VppSolveInputs& inputs,
                           const orc::v1::Rules& rules);

}  // namespace orc::vpp
