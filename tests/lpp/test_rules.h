#pragma once

#include "lib/rules/rules.h"

namespace orc::lpp {

// The compiled-in LPP rules, which the lpp tests run with.
inline const orc::v1::LppRules& Rules() { return orc::rules::DefaultRules().rules.lpp(); }

}  // namespace orc::lpp
