#pragma once

#include "lib/rules/rules.h"

namespace orc::rig {

// The compiled-in rig rules, which the rig tests run with.
inline const orc::v1::RigRules& Rules() { return orc::rules::DefaultRules().rules.rig(); }

}  // namespace orc::rig
