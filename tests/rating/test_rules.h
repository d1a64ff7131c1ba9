#pragma once

#include "lib/rules/rules.h"

namespace orc::rating {

// The compiled-in rating rules, which the rating tests run with.
inline const orc::v1::RatingRules& Rules() { return rules::DefaultRules().rules.rating(); }

}  // namespace orc::rating
