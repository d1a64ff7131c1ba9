#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "lib/solver/boat_model.h"

namespace orc::solver::testing {

// An analytic boat whose equilibria are known in closed form, for testing the
// solver apart from the physics: thrust A q cos^2(phi) flat s(TWA), drag
// B v^2, heeling moment C q cos^2(phi) flat, righting moment K sin(phi) +
// crew R cos(phi), with q = TWS^2 and s(TWA) = max(0, sin(TWA - twa0)) + lift
// (no drive closer than twa0). Controls: flat in [0.3, 1], crew in [0, 1].
class ToyBoat : public BoatModel {
 public:
  double a = 40, b = 150, c = 2500, k = 60000, r = 6000;
  double twa0 = 0.35, lift = 0.0;
  // Optional defects of a real model, each off by default: an induced drag
  // i (heeling force)^2 / v^2 that makes a false low-speed root; a drag
  // step by step_factor above step_speed; NaN residuals between nan_from
  // and nan_to m/s; a dip of the drag (below).
  double induced = 0;
  double step_speed = 1e9, step_factor = 1;
  double nan_from = 1e9, nan_to = 1e9;
  // A dip of the drag (the hydro model's RR blending zone may dip 2 %): the
  // drag times 1 - dip_depth exp(-((v - dip_speed) / dip_width)^2).
  double dip_depth = 0, dip_speed = 0, dip_width = 1;
  // A breakpoint of flat (as RED = 1 of 5.1.3, where the mainsail starts
  // reefing): below kink_at the drive also falls by kink_slope per unit of
  // flat, so the forces kink there. Off while kink_at is 0; set by SetKink.
  double kink_at = 0, kink_slope = 0;
  void SetKink(double at, double slope) {
    kink_at = at;
    kink_slope = slope;
    controls_[0].breakpoints = {at};
  }
  double KinkFactor(double flat) const {
    return flat < kink_at ? 1 - kink_slope * (kink_at - flat) : 1.0;
  }

  // A kink of the drag in heel (as where the keel root meets the wave's
  // trough, eqs 6.41-6.44): the drag times exp(heel_curvature / 2 (phi -
  // heel_centre)^2 - heel_kink_drop max(phi - heel_kink_at, 0)), its growth
  // with heel dropping past heel_kink_at. Off while heel_kink_drop is 0;
  // HeelKinks reports it unless hide_heel_kink.
  double heel_curvature = 0, heel_centre = 0, heel_kink_at = 0, heel_kink_drop = 0;
  bool hide_heel_kink = false;
  double HeelDragFactor(double heel) const {
    if (heel_kink_drop == 0) return 1;
    return std::exp(0.5 * heel_curvature * std::pow(heel - heel_centre, 2) -
                    heel_kink_drop * std::max(heel - heel_kink_at, 0.0));
  }
  std::vector<double> HeelKinks(const Wind&, const Motion&, std::span<const double>, double lo,
                                double hi) const override {
    if (heel_kink_drop == 0 || hide_heel_kink || heel_kink_at < lo || heel_kink_at > hi) return {};
    return {heel_kink_at};
  }

  double Drive(double twa) const { return std::max(0.0, std::sin(twa - twa0)) + lift; }

  ToyBoat() {
    controls_ = {ControlSpec{"flat", 0.3, 1.0, 1.0, 1e-5, 0.3, {}},
                 ControlSpec{"crew", 0.0, 1.0, 1.0, 1e-5, 1.0, {}}};
  }

  const std::vector<ControlSpec>& Controls() const override { return controls_; }
  Residuals Evaluate(const Wind& wind, const Motion& m, std::span<const double> u) const override {
    const double q = wind.tws_ms * wind.tws_ms, cos2 = std::pow(std::cos(m.heel_rad), 2);
    const double v = m.speed_ms;
    if (v >= nan_from && v <= nan_to) return {std::nan(""), std::nan("")};
    const double side = c * q * cos2 * u[0] / 10;
    const double dip = 1 - dip_depth * std::exp(-std::pow((v - dip_speed) / dip_width, 2));
    const double drag =
        b * v * v * (v > step_speed ? step_factor : 1.0) * dip * HeelDragFactor(m.heel_rad) +
        induced * side * side / std::max(v * v, 1e-4);
    return {a * q * cos2 * u[0] * KinkFactor(u[0]) * Drive(wind.twa_rad) - drag,
            c * q * cos2 * u[0] - (k * std::sin(m.heel_rad) + u[1] * r * std::cos(m.heel_rad))};
  }
  double ForceScale(const Wind&) const override { return 1000; }
  double MomentScale(const Wind&) const override { return k; }
  double MaxHeel() const override { return 1.2; }
  double MaxSpeed() const override { return 30; }
  void Describe(const Wind&, const Motion&, std::span<const double> u,
                orc::v1::PolarPoint* point) const override {
    point->set_flat(u[0]);
    point->set_crew_arm_m(u[1]);
  }

  // The exact equilibrium heel for a trim (bisection on the closed form).
  double ExactHeel(double tws, double flat, double crew) const {
    const double q = tws * tws;
    auto m = [&](double h) {
      return c * q * std::pow(std::cos(h), 2) * flat - k * std::sin(h) - crew * r * std::cos(h);
    };
    if (m(0) <= 0) return 0;
    double lo = 0, hi = MaxHeel();
    for (int i = 0; i < 200; ++i) (m(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
    return 0.5 * (lo + hi);
  }
  double ExactSpeed(double tws, double twa, double flat, double crew) const {
    const double h = ExactHeel(tws, flat, crew);
    return std::sqrt(a * tws * tws * std::pow(std::cos(h), 2) * flat * KinkFactor(flat) *
                     Drive(twa) / (b * HeelDragFactor(h)));
  }

 private:
  std::vector<ControlSpec> controls_;
};

// Any model, its calls of Evaluate counted: the solver reuses residuals it
// already has (Brent's answer, the state an SQP ended at, a cold start
// solved before), and its evaluation counts must still be the model's
// calls, no more and no fewer.
class CountedModel : public BoatModel {
 public:
  explicit CountedModel(const BoatModel& model) : model_(model) {}
  mutable long calls = 0;

  const std::vector<ControlSpec>& Controls() const override { return model_.Controls(); }
  Residuals Evaluate(const Wind& wind, const Motion& m, std::span<const double> u) const override {
    ++calls;
    return model_.Evaluate(wind, m, u);
  }
  double ForceScale(const Wind& wind) const override { return model_.ForceScale(wind); }
  double MomentScale(const Wind& wind) const override { return model_.MomentScale(wind); }
  double MaxHeel() const override { return model_.MaxHeel(); }
  double MaxSpeed() const override { return model_.MaxSpeed(); }
  void Describe(const Wind& wind, const Motion& m, std::span<const double> u,
                orc::v1::PolarPoint* point) const override {
    model_.Describe(wind, m, u, point);
  }
  bool ControlDerivative(const Wind& wind, const Motion& m, std::span<const double> u, size_t i,
                         Residuals* d) const override {
    return model_.ControlDerivative(wind, m, u, i, d);
  }
  bool InRegime(const Wind& wind, const Motion& m, std::span<const double> u) const override {
    return model_.InRegime(wind, m, u);
  }
  std::string Unsailable(const Wind& wind, const Motion& m,
                         std::span<const double> u) const override {
    return model_.Unsailable(wind, m, u);
  }
  std::vector<double> HeelKinks(const Wind& wind, const Motion& m, std::span<const double> u,
                                double lo, double hi) const override {
    return model_.HeelKinks(wind, m, u, lo, hi);
  }

 private:
  const BoatModel& model_;
};

}  // namespace orc::solver::testing
