#include "lib/aero/aero_constants.h"

#include <cmath>
#include <string>
#include <vector>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/core/units.h"

namespace orc::aero {
namespace {

namespace pb = google::protobuf;

[[noreturn]] void Fail(const std::string& field, const std::string& what) {
  throw InputError("rules data: aero." + field + ": " + what);
}

double Positive(double value, const std::string& field) {
  if (!(value > 0) || !std::isfinite(value)) {
    Fail(field, "is " + FormatNumber(value) + " — expected a positive number");
  }
  return value;
}

double NonNegative(double value, const std::string& field) {
  if (!(value >= 0) || !std::isfinite(value)) {
    Fail(field, "is " + FormatNumber(value) + " — expected a number of at least 0");
  }
  return value;
}

// A table of values against strictly increasing abscissae, scaled by
// x_scale (degrees to radians).
Table1D CheckedTable(const pb::RepeatedField<double>& xs, const pb::RepeatedField<double>& ys,
                     double x_scale, const std::string& x_field, const std::string& y_field,
                     Interpolation between = Interpolation::kLinear) {
  if (xs.empty()) Fail(x_field, "is empty — expected at least one value");
  if (xs.size() != ys.size()) {
    Fail(y_field, "has " + std::to_string(ys.size()) + " values but " + x_field + " has " +
                      std::to_string(xs.size()) + " — expected one value per abscissa");
  }
  std::vector<double> x, y;
  for (int i = 0; i < xs.size(); ++i) {
    if (!std::isfinite(xs[i]) || (i > 0 && !(xs[i] > xs[i - 1]))) {
      Fail(x_field + "[" + std::to_string(i) + "]",
           "is " + FormatNumber(xs[i]) + " — expected strictly increasing values");
    }
    NonNegative(ys[i], y_field + "[" + std::to_string(i) + "]");
    x.push_back(xs[i] * x_scale);
    y.push_back(ys[i]);
  }
  return Table1D(std::move(x), std::move(y), Extrapolation::kClamp, between);
}

}  // namespace

AeroConstants CompileAeroRules(const orc::v1::AeroRules& rules) {
  AeroConstants c;
  const auto& wind = rules.wind_gradient();
  const double z0 = Positive(wind.z0_m(), "wind_gradient.z0_m");
  const double zref = Positive(wind.zref_m(), "wind_gradient.zref_m");
  if (!(zref > z0)) {
    Fail("wind_gradient.zref_m",
         "is " + FormatNumber(zref) + " — expected more than z0_m (" + FormatNumber(z0) + ")");
  }
  c.wind = WindProfile(z0, zref);
  c.air_density_kgm3 = Positive(rules.air_density_kgm3(), "air_density_kgm3");

  const auto& bk = rules.blanketing();
  const double rad = units::Radians(1);
  auto angle = [&](double deg, const char* field) {
    return Positive(deg, std::string("blanketing.") + field) * rad;
  };
  c.blanketing.mainsail_onset = angle(bk.mainsail_onset_awa_deg(), "mainsail_onset_awa_deg");
  c.blanketing.mainsail_factor = Positive(bk.mainsail_factor(), "blanketing.mainsail_factor");
  c.blanketing.jib_onset = angle(bk.jib_onset_awa_deg(), "jib_onset_awa_deg");
  c.blanketing.step_centre = angle(bk.step_centre_awa_deg(), "step_centre_awa_deg");
  c.blanketing.step_half_width = angle(bk.step_half_width_deg(), "step_half_width_deg");
  c.blanketing.staysail_onset = angle(bk.staysail_onset_awa_deg(), "staysail_onset_awa_deg");
  c.blanketing.staysail_full = angle(bk.staysail_full_awa_deg(), "staysail_full_awa_deg");
  c.blanketing.staysail_ramp = angle(bk.staysail_ramp_deg(), "staysail_ramp_deg");
  if (!(c.blanketing.staysail_full < c.blanketing.staysail_onset)) {
    Fail("blanketing.staysail_full_awa_deg", "is " + FormatNumber(bk.staysail_full_awa_deg()) +
                                                 " — expected less than staysail_onset_awa_deg (" +
                                                 FormatNumber(bk.staysail_onset_awa_deg()) + ")");
  }

  c.twist = rules.twist();
  Positive(c.twist.flat_coefficient(), "twist.flat_coefficient");
  NonNegative(c.twist.fractionality_coefficient(), "twist.fractionality_coefficient");
  NonNegative(c.twist.overlap_reference(), "twist.overlap_reference");
  Positive(c.twist.overlap_span(), "twist.overlap_span");

  const auto& span = rules.effective_span();
  c.effective_span = span;
  c.effective_span.clear_kheff_awa_deg();
  c.effective_span.clear_kheff();
  Positive(span.base(), "effective_span.base");
  NonNegative(span.roach_coefficient(), "effective_span.roach_coefficient");
  NonNegative(span.roach_reference(), "effective_span.roach_reference");
  NonNegative(span.geometry_weight(), "effective_span.geometry_weight");
  NonNegative(span.geometry_constant(), "effective_span.geometry_constant");
  NonNegative(span.fractionality_coefficient(), "effective_span.fractionality_coefficient");
  NonNegative(span.overlap_coefficient(), "effective_span.overlap_coefficient");
  NonNegative(span.geometry_reference(), "effective_span.geometry_reference");
  // Figure 5.15's curve, smooth between the traced points (a kink at each
  // would be a local optimum for the AWA of a state to sit on).
  c.kheff = CheckedTable(span.kheff_awa_deg(), span.kheff(), rad, "effective_span.kheff_awa_deg",
                         "effective_span.kheff", Interpolation::kMonotoneCubic);
  for (int i = 0; i < span.kheff().size(); ++i) {
    Positive(span.kheff(i), "effective_span.kheff[" + std::to_string(i) + "]");
  }
  // Against flat, the optimiser's control: a monotone cubic through the
  // table's points (the text does not say how it is interpolated; a linear
  // table's kinks would hold the optimum flat on its points).
  c.fcdmult =
      CheckedTable(rules.sail_drag().fcdmult_flat(), rules.sail_drag().fcdmult(), 1,
                   "sail_drag.fcdmult_flat", "sail_drag.fcdmult", Interpolation::kMonotoneCubic);
  for (int i = 0; i < rules.sail_drag().fcdmult().size(); ++i) {
    Positive(rules.sail_drag().fcdmult(i), "sail_drag.fcdmult[" + std::to_string(i) + "]");
  }

  const auto& dep = rules.depowering();
  c.flat8_tws_ms = units::KnotsToMs(Positive(dep.flat8_tws_kt(), "depowering.flat8_tws_kt"));
  c.flat8_twa_rad = Positive(dep.flat8_twa_deg(), "depowering.flat8_twa_deg") * rad;
  c.min_jib_overlap = Positive(dep.min_jib_overlap(), "depowering.min_jib_overlap");
  return c;
}

}  // namespace orc::aero
