#include "lib/rig/coefficients.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "lib/core/error.h"
#include "lib/core/interpolation.h"
#include "lib/core/units.h"
#include "lib/rig/repeated.h"

namespace orc::rig {
namespace {

using orc::v1::MatrixSet;

// Rows of Tables 5.3 and 5.6: the stays aft of the mast.
enum class Row { kNone, kBackstayOnly, kRunnersOnly, kTwoOrMore };
// Columns: where the forestay is adjusted.
enum class Column { kFixed, kForward, kAft, kForwardAndAft };

// Backstays of any type count (5.2.1: "two or more backstays regardless of
// type"): the backstay, each pair of running backstays and of checkstays.
Row RowOf(const orc::v1::Stays& s, bool inner_forestay_counts) {
  const int backstay = s.backstay() != orc::v1::ADJUSTMENT_NONE ? 1 : 0;
  const int runners = s.running_backstay_pairs() + s.checkstay_pairs();
  const bool adjustable_inner = s.inner_forestay() == orc::v1::ADJUSTMENT_ADJUSTABLE ||
                                s.inner_forestay() == orc::v1::ADJUSTMENT_ADJUSTABLE_NMP;
  if (backstay + runners >= 2 || (inner_forestay_counts && adjustable_inner))
    return Row::kTwoOrMore;
  if (backstay == 1) return Row::kBackstayOnly;
  if (runners == 1) return Row::kRunnersOnly;
  return Row::kNone;
}

Column ColumnOf(const orc::v1::Stays& s) {
  const auto adjustment = s.forestay().adjustment();
  if (adjustment == orc::v1::ADJUSTMENT_NONE || adjustment == orc::v1::ADJUSTMENT_FIXED) {
    return Column::kFixed;
  }
  switch (s.forestay().adjusted_at()) {
    case orc::v1::FORESTAY_END_AFT: return Column::kAft;
    case orc::v1::FORESTAY_END_FORWARD_AND_AFT: return Column::kForwardAndAft;
    default: return Column::kForward;
  }
}

constexpr MatrixSet L = orc::v1::MATRIX_SET_LOW, M = orc::v1::MATRIX_SET_MEDIUM,
                    H = orc::v1::MATRIX_SET_HIGH;

// The cells of a table by row and column; the "error" cells (a forestay
// adjusted from aft with no stay aft) are refused by the boat validation.
MatrixChoice Lookup(const MatrixSet (&table)[4][4], const orc::v1::Stays& s,
                    bool inner_forestay_counts, const char* name) {
  const Row row = RowOf(s, inner_forestay_counts);
  const Column column = ColumnOf(s);
  MatrixChoice choice{table[int(row)][int(column)], ""};
  if (row == Row::kRunnersOnly && (column == Column::kFixed || column == Column::kForward)) {
    choice.warning = std::string(name) +
                     ": running backstays only, with a forestay not adjusted from aft (a "
                     "warning cell of the table)";
  }
  return choice;
}

constexpr MatrixSet kMainsailTable[4][4] = {
    {L, L, M, M}, {L, L, M, M}, {L, L, L, L}, {H, H, H, H}};  // Table 5.3
constexpr MatrixSet kJibTable[4][4] = {
    {L, H, M, H}, {L, H, M, H}, {H, H, H, H}, {H, H, H, H}};  // Table 5.6

}  // namespace

orc::v1::SailCoefficients CoefficientsFromTable(const orc::v1::CoefficientTable& table,
                                                const std::string& source) {
  CheckTable(AsSpan(table.awa_deg()), size_t(table.cl_size()), source.c_str());
  CheckTable(AsSpan(table.awa_deg()), size_t(table.cd_size()), source.c_str());
  orc::v1::SailCoefficients c;
  for (double awa : table.awa_deg()) c.add_awa_rad(units::Radians(awa));
  *c.mutable_cl() = table.cl();
  *c.mutable_cd() = table.cd();
  c.set_kp(table.kp());
  c.set_source(source);
  return c;
}

orc::v1::SailCoefficients BlendCoefficients(const orc::v1::SailCoefficients& a,
                                            const orc::v1::SailCoefficients& b, double w,
                                            const std::string& source) {
  Check(a.awa_rad_size() == b.awa_rad_size(), "blended coefficient tables must share angles");
  orc::v1::SailCoefficients c = a;
  for (int i = 0; i < a.awa_rad_size(); ++i) {
    Check(std::abs(a.awa_rad(i) - b.awa_rad(i)) < 1e-12, "blended tables must share angles");
    c.set_cl(i, (1 - w) * a.cl(i) + w * b.cl(i));
    c.set_cd(i, (1 - w) * a.cd(i) + w * b.cd(i));
  }
  c.set_kp((1 - w) * a.kp() + w * b.kp());
  c.set_source(source);
  return c;
}

void ApplyIncrement(const orc::v1::CoefficientIncrement& change, double scale,
                    const std::string& note, orc::v1::SailCoefficients* c) {
  Check(change.awa_deg_size() == c->awa_rad_size() && change.dcl_size() == c->cl_size() &&
            change.dcd_size() == c->cd_size(),
        "a coefficient change must have its table's angles: " + note);
  for (int i = 0; i < c->awa_rad_size(); ++i) {
    Check(std::abs(units::Radians(change.awa_deg(i)) - c->awa_rad(i)) < 1e-9,
          "a coefficient change must have its table's angles: " + note);
    c->set_cl(i, c->cl(i) - scale * change.dcl(i));
    c->set_cd(i, c->cd(i) + scale * change.dcd(i));
  }
  c->set_source(c->source() + "; " + note);
}

double Fcoef(double fractionality, const orc::v1::MainsailRules& rules) {
  const double x = std::min(rules.fcoef_cap(), std::max(0.0, 1 / fractionality - 1));
  return std::sqrt(std::sin(units::kPi / rules.fcoef_span() * x));  // eq 5.5
}

MatrixChoice MainsailMatrixSet(const orc::v1::Stays& stays) {
  return Lookup(kMainsailTable, stays, true, "Table 5.3");
}

MatrixChoice JibMatrixSet(const orc::v1::Stays& stays) {
  return Lookup(kJibTable, stays, false, "Table 5.6");
}

orc::v1::SailCoefficients MainsailCoefficients(const orc::v1::MainsailRules& rules,
                                               orc::v1::CoefficientScheme scheme,
                                               orc::v1::MatrixSet set, double fcoef,
                                               bool low_tech) {
  const auto low = CoefficientsFromTable(rules.low(), "Table 5.2 low");
  orc::v1::SailCoefficients c = low;
  if (scheme == orc::v1::COEFFICIENT_SCHEME_RIG_MATRIX && set != L) {
    // Table 5.3: H = (low + high_old)/2; M (eq 5.6) = low (1 - fcoef/2) + H fcoef/2.
    const auto high = BlendCoefficients(low, CoefficientsFromTable(rules.high_old(), ""), 0.5,
                                        "Table 5.3 high = (low + high_old)/2");
    c = set == H ? high : BlendCoefficients(low, high, fcoef / 2, "Table 5.3 medium (eq 5.6)");
  }
  if (low_tech) ApplyIncrement(rules.low_tech_credit(), 1, "Table 5.4 low-tech credit", &c);
  return c;
}

orc::v1::SailCoefficients JibCoefficients(const orc::v1::JibRules& rules,
                                          orc::v1::CoefficientScheme scheme, orc::v1::MatrixSet set,
                                          double fcoef, bool roller_furling, bool low_tech) {
  const auto low = CoefficientsFromTable(rules.low(), "Table 5.5 low");
  orc::v1::SailCoefficients c = low;
  if (scheme == orc::v1::COEFFICIENT_SCHEME_RIG_MATRIX && set != L) {
    const auto high = CoefficientsFromTable(rules.high(), "Table 5.5 high");
    // eq 5.9: medium = low fcoef + high (1 - fcoef).
    c = set == H ? high : BlendCoefficients(high, low, fcoef, "Table 5.6 medium (eq 5.9)");
  }
  // Only the lift part of Table 5.7 is fixed; the drag part is eq 5.10.
  orc::v1::CoefficientIncrement lift = rules.roller_furling();
  for (int i = 0; i < lift.dcd_size(); ++i) lift.set_dcd(i, 0);
  if (roller_furling) ApplyIncrement(lift, 1, "Table 5.7 roller furling", &c);
  if (low_tech) ApplyIncrement(lift, rules.low_tech_fraction(), "low-tech credit (5.2.2)", &c);
  return c;
}

orc::v1::RollerFurling RollerFurlingDrag(const orc::v1::JibRules& rules, bool roller_furling,
                                         bool low_tech, double overlap) {
  // 5.2.2 reads the low-tech jib credit as a share of the roller-furling one,
  // its drag part included.
  const double scale = (roller_furling ? 1 : 0) + (low_tech ? rules.low_tech_fraction() : 0);
  orc::v1::RollerFurling rf;
  if (scale == 0) return rf;
  for (int i = 0; i < rules.roller_furling().awa_deg_size(); ++i) {
    rf.add_awa_rad(units::Radians(rules.roller_furling().awa_deg(i)));
    rf.add_dcd0_max(scale * rules.roller_furling().dcd(i));
  }
  rf.set_overlap_full(overlap);
  rf.set_overlap_span(rules.roller_furling_overlap_span());
  return rf;
}

orc::v1::SailCoefficients FlyingHeadsailCoefficients(const orc::v1::FlyingHeadsailRules& rules,
                                                     double ratio, bool battens) {
  const int columns = rules.ratios_size();
  const int rows = rules.awa_deg_size();
  CheckTable(AsSpan(rules.ratios()), size_t(rules.kp_size()), "Table 5.11 ratios");
  Check(rules.cl_size() == rows * columns && rules.cd_size() == rows * columns &&
            rules.batten_kcl_size() == rows && rules.batten_kcd_size() == rows,
        "Table 5.11 must have one value per angle and ratio");
  orc::v1::SailCoefficients c;
  std::vector<double> cl(static_cast<size_t>(columns)), cd(static_cast<size_t>(columns));
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < columns; ++j) {
      cl[size_t(j)] = rules.cl(i * columns + j);
      cd[size_t(j)] = rules.cd(i * columns + j);
    }
    const double kcl = battens ? rules.batten_kcl(i) : 1;
    const double kcd = battens ? rules.batten_kcd(i) : 1;
    c.add_awa_rad(units::Radians(rules.awa_deg(i)));
    c.add_cl(kcl * InterpolateLinear(AsSpan(rules.ratios()), cl, ratio));
    c.add_cd(kcd * InterpolateLinear(AsSpan(rules.ratios()), cd, ratio));
  }
  c.set_kp(InterpolateLinear(AsSpan(rules.ratios()), AsSpan(rules.kp()), ratio));
  char at[32];
  std::snprintf(at, sizeof at, "%.3f", ratio);
  c.set_source(std::string("Table 5.11 at HHW/HLP ") + at +
               (battens ? ", battened (kcl, kcd)" : ""));
  return c;
}

}  // namespace orc::rig
