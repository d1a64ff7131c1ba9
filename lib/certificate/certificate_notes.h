#pragma once

#include <string>
#include <vector>

#include "lib/certificate/certify.h"
#include "proto/rated.pb.h"

namespace orc::certificate {

// The tool whose velocity prediction rates a boat.
inline constexpr const char* kRatingVpp = "vpp-solve";

// What a computed certificate must say on its face before anything else: a
// velocity prediction not written by vpp-solve (it rates no real boat),
// hull quantities not from lpp, and every warning recorded in rated.pb, in
// its velocity prediction and in the other inputs, in that order, each
// once.
std::vector<std::string> CertificateNotes(const CertifyInput& input, const orc::v1::Rated& rated);

}  // namespace orc::certificate
