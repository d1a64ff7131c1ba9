#pragma once

#include "proto/boat.pb.h"
#include "proto/certificate.pb.h"
#include "proto/lpp.pb.h"
#include "proto/rig.pb.h"

namespace orc::certificate {

// The measurements a certificate prints behind its ratings: the hull and
// stability from lpp.pb (none when lpp is null), the rig dimensions as
// riganal used them (defaults named), every sail of the inventory with its
// measured area and the area the VPP runs it with, and the propeller.
orc::v1::CertificateMeasurements MeasurementsOf(const orc::v1::Boat& boat,
                                                const orc::v1::RigAnalysis& rig,
                                                const orc::v1::Lpp* lpp);

}  // namespace orc::certificate
