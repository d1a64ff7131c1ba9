#include "lib/hydro/rules_tables.h"

#include <cmath>
#include <vector>

#include "lib/core/error.h"

namespace orc::hydro {

void RulesCheck(bool condition, const std::string& field, const std::string& what) {
  if (!condition) throw InputError("rules data: hydro." + field + ": " + what);
}

Table1D RulesTable(const google::protobuf::RepeatedField<double>& xs,
                   const google::protobuf::RepeatedField<double>& ys, const std::string& field,
                   Interpolation between) {
  RulesCheck(!xs.empty() && xs.size() == ys.size(), field,
             std::to_string(ys.size()) + " values for " + std::to_string(xs.size()) +
                 " abscissae — expected one value per abscissa, at least one");
  for (int i = 0; i < xs.size(); ++i) {
    RulesCheck(std::isfinite(xs[i]) && std::isfinite(ys[i]), field, "a value is not finite");
    RulesCheck(i == 0 || xs[i] > xs[i - 1], field,
               "abscissae not strictly increasing at " + std::to_string(i));
  }
  return Table1D(std::vector<double>(xs.begin(), xs.end()),
                 std::vector<double>(ys.begin(), ys.end()), Extrapolation::kClamp, between);
}

}  // namespace orc::hydro
