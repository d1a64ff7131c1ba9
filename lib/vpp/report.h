#pragma once

#include <string>

#include "proto/polar.pb.h"

namespace orc::vpp {

// The velocity prediction as a designer reads it: per wind speed the beat
// and run optima and, per sail configuration, every solved point with its
// speed, heel, leeway, trim (flat, reef, crew), apparent wind, forces and
// drag by component, in knots, degrees and newtons. Points that did not
// converge are marked.
std::string PolarReport(const orc::v1::Polar& polar);

}  // namespace orc::vpp
