#pragma once

#include <string>

#include <google/protobuf/repeated_field.h>

#include "lib/core/interpolation.h"

// Tables of the hydro rules data turned into interpolation tables, with the
// rules field named when the data are unusable (a --rules file is user input).

namespace orc::hydro {

// InputError "rules data: hydro.<field>: <what>" unless condition holds.
void RulesCheck(bool condition, const std::string& field, const std::string& what);

// A 1-D table from two repeated fields (held at its ends): the abscissae
// strictly increasing, one value per abscissa. Tables against heel run as
// monotone cubics (the optimiser chooses the heel, and would settle on the
// kinks of a linear table).
Table1D RulesTable(const google::protobuf::RepeatedField<double>& xs,
                   const google::protobuf::RepeatedField<double>& ys, const std::string& field,
                   Interpolation between = Interpolation::kLinear);

}  // namespace orc::hydro
