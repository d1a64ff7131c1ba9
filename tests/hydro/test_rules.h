#pragma once

#include "lib/rules/rules.h"

namespace orc::hydro {

// The compiled-in hydro rules, which the hydro tests run with.
inline const orc::v1::HydroRules& Hydro() { return rules::DefaultRules().rules.hydro(); }

}  // namespace orc::hydro
