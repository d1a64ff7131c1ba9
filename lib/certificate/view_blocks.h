#pragma once

#include <string>

#include "lib/certificate/certificate_view.h"
#include "proto/certificate.pb.h"

namespace orc::certificate {

// The blocks of the certificate's first page: the boat and the
// measurements behind its rating. For a certificate from ORC's feed each
// shows what the feed publishes and its note says what the feed lacks.
Block IdentityBlock(const orc::v1::Certificate& c);
Block HullBlock(const orc::v1::Certificate& c);
Block StabilityBlock(const orc::v1::Certificate& c, RightingCurve* curve);
Block RigBlock(const orc::v1::Certificate& c);
Block PropellerBlock(const orc::v1::Certificate& c);
Table SailsTable(const orc::v1::Certificate& c);

// The scoring options of the certificate's own national authority among
// the feed's national scores (ToD and ToT side by side); no rows when none.
Table NationalTable(const orc::v1::Certificate& c);

// "12.000 m", or "-" when the value is not positive.
std::string WithUnit(double value, int decimals, const char* unit);

}  // namespace orc::certificate
