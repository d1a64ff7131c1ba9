#pragma once

#include "lib/certificate/certify.h"
#include "lib/rating/rating_hull.h"
#include "proto/boat.pb.h"
#include "proto/lpp.pb.h"
#include "proto/rig.pb.h"

namespace orc::certificate {

// The certificate's identity from the boat file and its data block from the
// hull (lpp.pb), the boat file's crew weight (else the hull's default) and
// the rig analysis's rated areas; the measurements and the warnings of
// lpp.pb (null when the hull quantities came from a RatingHullInputs file)
// and rig.pb.
CertifyInput CertifyInputOf(const orc::v1::Boat& boat, const orc::v1::RigAnalysis& rig,
                            const rating::RatingHull& hull, const orc::v1::Lpp* lpp);

}  // namespace orc::certificate
