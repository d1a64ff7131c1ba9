#pragma once

#include "lib/rules/rules.h"

namespace orc::boat {

// The compiled-in rules data, which the boat tests run with.
inline const orc::v1::Rules& Rules() { return orc::rules::DefaultRules().rules; }

}  // namespace orc::boat
