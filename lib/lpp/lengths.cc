#include "lib/lpp/lengths.h"

#include <cmath>

#include "lib/core/error.h"

namespace orc::lpp {
namespace {

constexpr int kLsm0Iterations = 30;
constexpr double kLsm0Tolerance = 1e-9;  // m

hull::ImmersionOptions Attenuation(double a, double lsm0) {
  return {a != 0, lsm0 > 0 ? a / lsm0 : 0};
}

double Cube(double v) { return v > 0 ? std::cbrt(v) : 0; }

}  // namespace

double Lsm(const hull::Immersion& canoe, double coefficient, double section_exponent,
           bool attenuated, double length_exponent) {
  auto s5 = [&](const hull::Node& n) {
    const double a = attenuated ? n.m.area_w : n.m.area;
    return a > 0 ? std::pow(a, section_exponent) : 0.0;
  };
  const double m0 = canoe.Integrate(s5);
  if (!(m0 > 0)) return 0;
  const double xm = canoe.Integrate([&](const hull::Node& n) { return n.x * s5(n); }) / m0;
  const double ml = canoe.Integrate(
      [&](const hull::Node& n) { return std::pow(std::fabs(n.x - xm), length_exponent) * s5(n); });
  return coefficient * std::pow(ml / m0, 1.0 / length_exponent);
}

double Lsm0(const HullModel& model, const hull::Waterplane& plane,
            const orc::v1::LengthRules& rules) {
  const auto& p = rules.lsm0();
  const hull::Immersion plain = hull::ImmerseBody(model.geometry(), 0, plane, {}, model.sums());
  double lsm0 = plain.x_aft - plain.x_forward;  // LWL as the first guess
  for (int it = 0; it < kLsm0Iterations; ++it) {
    const hull::Immersion im = hull::ImmerseBody(model.geometry(), 0, plane,
                                                 Attenuation(p.attenuation(), lsm0), model.sums());
    const double next = Lsm(im, rules.lsm_coefficient(), p.section_exponent(), p.attenuation() != 0,
                            rules.length_exponent());
    if (std::fabs(next - lsm0) < kLsm0Tolerance) return next;
    lsm0 = next;
  }
  return lsm0;
}

hull::Waterplane SunkPlane(const hull::Waterplane& plane, double x_forward, double x_aft,
                           double forward_height, double aft_height) {
  hull::Waterplane p = plane;
  const double span = x_aft - x_forward;
  const double rise = span > 0 ? (aft_height - forward_height) / span : 0;
  p.slope += rise;
  p.height_m += forward_height - rise * x_forward;
  return p;
}

orc::v1::Lengths ComputeLengths(const HullModel& model, const Flotation& flotation, double lsm0,
                                const orc::v1::LengthRules& rules) {
  Check(lsm0 > 0, "ComputeLengths: LSM0 must be positive");
  orc::v1::Lengths out;
  const hull::Waterplane& plane = flotation.plane;
  const double k = rules.lsm_coefficient(), l = rules.length_exponent();
  const double x_f = flotation.canoe.x_forward, x_a = flotation.canoe.x_aft;
  const double vol3 = Cube(flotation.canoe.volume);

  // One immersion per flotation and attenuation; the flotation's own canoe
  // immersion serves when it was made with the same attenuation.
  auto immerse = [&](const hull::Waterplane& p, double a) {
    const hull::ImmersionOptions o = Attenuation(a, lsm0);
    const hull::Immersion& own = flotation.canoe;
    if (&p == &plane && own.options.attenuated == o.attenuated && own.options.k == o.k) return own;
    return hull::ImmerseBody(model.geometry(), 0, p, o, model.sums());
  };
  auto lsm = [&](const hull::Immersion& im, const orc::v1::LsmPlane& spec, double a,
                 double exponent) { return Lsm(im, k, spec.section_exponent(), a != 0, exponent); };

  const orc::v1::LsmPlane& p1 = rules.lsm1();
  const hull::Immersion im1 = immerse(plane, p1.attenuation());
  out.set_lsm1_m(lsm(im1, p1, p1.attenuation(), l));
  const double lvr = vol3 > 0 ? out.lsm1_m() / vol3 : 0;
  out.set_lvr(lvr);

  auto sunk = [&](const orc::v1::LsmPlane& spec, double* hf, double* ha) {
    const double scale = lvr > 0 ? out.lsm1_m() * std::pow(lvr, spec.lvr_exponent()) : 0;
    *hf = spec.forward_height() * scale;
    *ha = spec.aft_height() * scale;
    return SunkPlane(plane, x_f, x_a, *hf, *ha);
  };
  double hf, ha;
  const orc::v1::LsmPlane& p4 = rules.lsm4();
  const hull::Waterplane plane4 = sunk(p4, &hf, &ha);
  out.set_lsm4_forward_height_m(hf);
  out.set_lsm4_aft_height_m(ha);
  const hull::Immersion im4 = immerse(plane4, p4.attenuation());
  out.set_lsm4_m(lsm(im4, p4, p4.attenuation(), l));
  const orc::v1::LsmPlane& p6 = rules.lsm6();
  const hull::Waterplane plane6 = sunk(p6, &hf, &ha);
  out.set_lsm6_forward_height_m(hf);
  out.set_lsm6_aft_height_m(ha);
  out.set_lsm6_m(lsm(immerse(plane6, p6.attenuation()), p6, p6.attenuation(), l));
  if (vol3 > 0) {
    out.set_lvr4(out.lsm4_m() / vol3);
    out.set_lvr6(out.lsm6_m() / vol3);
  }

  // The ratios of 6.3.2 at the LSM1 and LSM4 flotations, each with its own
  // section exponent.
  const double ax = rules.ratio_attenuation_x(), ay = rules.ratio_attenuation_y();
  auto ratio = [&](const hull::Waterplane& p, const hull::Immersion& own,
                   const orc::v1::LsmPlane& spec, double exponent) {
    // Plain areas (a = 0) are in every immersion.
    const hull::Immersion ix = ax == spec.attenuation() || ax == 0 ? own : immerse(p, ax);
    const hull::Immersion iy = ay == spec.attenuation() || ay == 0 ? own : immerse(p, ay);
    const double lx = lsm(ix, spec, ax, exponent), ly = lsm(iy, spec, ay, exponent);
    return lx > 0 ? 1.0 - ly / lx : 0.0;
  };
  const double la = rules.ratio_length_exponent_a(), lb = rules.ratio_length_exponent_b();
  out.set_lsm1_ratio_xya(ratio(plane, im1, p1, la));
  out.set_lsm4_ratio_xya(ratio(plane4, im4, p4, la));
  out.set_lsm1_ratio_xyb(ratio(plane, im1, p1, lb));
  out.set_lsm4_ratio_xyb(ratio(plane4, im4, p4, lb));
  out.set_imsl_m(rules.imsl_coefficient() * (2.0 * out.lsm1_m() + out.lsm4_m()));
  return out;
}

}  // namespace orc::lpp
