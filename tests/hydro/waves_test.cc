#include "lib/hydro/waves.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/core/units.h"
#include "lib/rules/rules.h"

namespace orc::hydro {
namespace {

WavesModel Model() { return WavesModel(rules::DefaultRules().rules.hydro().waves(), 1025); }

// The base boat of Table 6.3: L 30 ft, L/B 3.327, B/Tc 4.443, GYR 0.25, Fn
// 0.325, 40 deg true wind: every parametric term is zero, f(L30) = f(beta)
// = 1, and eq 6.66 is 0.64 x 2 rho g L f(Vt) x 0.55 x 0.00146.
WavesInputs BaseBoat() {
  WavesInputs in;
  in.length_m = units::FeetToMetres(30);
  in.beam_m = in.length_m / 3.327;
  in.btr = 4.443;
  in.gyradius = 0.25;
  in.speed_ms = 0.325 * std::sqrt(units::kGravity * in.length_m);
  in.twa_rad = units::Radians(40);
  in.tws_kt = 20;
  return in;
}

TEST(Waves, BaseBoatByHand) {
  // f(Vt) at 20 kt, 30 ft: a quarter of the way from the 25 ft baseline of
  // the rules (1.9885 at 20 kt) to the 45 ft one (1.9991); RAW = 0.64 x 2 x
  // 1025 x 9.81 x 9.144 x f(Vt) x 0.55 x 0.00146.
  const double energy = 0.75 * 1.9885 + 0.25 * 1.9991;
  EXPECT_NEAR(Model().WaveEnergy(20, 30), energy, 1e-12);
  // 1e-12 relative: the same arithmetic (the base boat's other terms are
  // zero to rounding).
  const double raw = 0.64 * 2 * 1025 * 9.81 * units::FeetToMetres(30) * energy * 0.55 * 0.00146;
  EXPECT_NEAR(Model().AddedResistance(BaseBoat()), raw, 154 * 1e-12);
}

TEST(Waves, GyradiusTermAndItsRange) {
  WavesInputs in = BaseBoat();
  in.gyradius = 0.30;  // eq 6.69: + 0.010395 x 0.05 in the bracket
  EXPECT_NEAR(Model().AddedResistance(in),
              Model().AddedResistance(BaseBoat()) * (0.00146 + 0.010395 * 0.05) / 0.00146,
              255 * 1e-12);
  in.gyradius = 0.40;  // held at the series' 0.32
  WavesInputs top = BaseBoat();
  top.gyradius = 0.32;
  EXPECT_DOUBLE_EQ(Model().AddedResistance(in), Model().AddedResistance(top));
}

TEST(Waves, HeadingIsACosineAboutFortyDegrees) {
  const WavesModel m = Model();
  WavesInputs in = BaseBoat();
  const double at40 = m.AddedResistance(in);
  in.twa_rad = units::Radians(60);
  EXPECT_NEAR(m.AddedResistance(in) / at40,
              std::cos(units::Radians(60)) / std::cos(units::Radians(40)), 1e-12);
  in.twa_rad = units::Radians(90);
  EXPECT_EQ(m.AddedResistance(in), 0);  // abeam and downwind: none
  in.twa_rad = units::Radians(150);
  EXPECT_EQ(m.AddedResistance(in), 0);
}

// Trends of eq 6.66 and Figure 6.14: more with wind, speed, pitch inertia and
// beam; less on a slimmer hull and a deeper one (B/T).
TEST(Waves, Trends) {
  const WavesModel m = Model();
  const double base = m.AddedResistance(BaseBoat());
  auto with = [&](auto change) {
    WavesInputs in = BaseBoat();
    change(in);
    return m.AddedResistance(in);
  };
  EXPECT_LT(with([](WavesInputs& in) { in.tws_kt = 12; }), base);
  EXPECT_GT(with([](WavesInputs& in) { in.speed_ms *= 1.3; }), base);
  EXPECT_LT(with([](WavesInputs& in) { in.beam_m *= 0.9; }), base);
  EXPECT_LT(with([](WavesInputs& in) { in.btr = 3.5; }), base);
  EXPECT_EQ(with([](WavesInputs& in) { in.tws_kt = 0; }), 0);
  // Light air: the dimple leaves a small fraction of the linear law.
  EXPECT_LT(with([](WavesInputs& in) { in.tws_kt = 6; }), 0.1 * base);
  // Longer boats: more energy in moderate air (baselines) and eq 6.72.
  EXPECT_GT(m.WaveEnergy(10, 75), m.WaveEnergy(10, 45));
  EXPECT_GT(m.WaveEnergy(10, 45), m.WaveEnergy(10, 25));
  EXPECT_EQ(m.WaveEnergy(10, 100), m.WaveEnergy(10, 75));  // held beyond the baselines
  EXPECT_EQ(m.WaveEnergy(10, 10), m.WaveEnergy(10, 25));
}

}  // namespace
}  // namespace orc::hydro
