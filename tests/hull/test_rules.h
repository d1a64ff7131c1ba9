#pragma once

#include "lib/rules/rules.h"

namespace orc::hull {

// The compiled-in appendage-stripping rules (4.1), which the hull tests run with.
inline const orc::v1::StrippingRules& Stripping() {
  return orc::rules::DefaultRules().rules.lpp().stripping();
}

}  // namespace orc::hull
