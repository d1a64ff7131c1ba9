#pragma once

#include "lib/rules/rules.h"

namespace orc::certificate {

// The compiled-in rating rules, which the certificate tests run with.
inline const orc::v1::RatingRules& Rules() { return orc::rules::DefaultRules().rules.rating(); }

}  // namespace orc::certificate
