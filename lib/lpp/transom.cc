#include "lib/lpp/transom.h"

#include <algorithm>
#include <cmath>

#include "lib/hull/polygon.h"
#include "lib/lpp/lengths.h"

namespace orc::lpp {
namespace {

// The canoe body's contour at station i (the largest piece).
const hull::Piece* CanoePiece(const hull::SectionStation& st) {
  const hull::Piece* best = nullptr;
  for (const hull::Piece& p : st.pieces) {
    if (p.body == 0 && (!best || hull::ContourArea(p.contour) > hull::ContourArea(best->contour)))
      best = &p;
  }
  return best;
}

}  // namespace

orc::v1::Transom DescribeTransom(const HullModel& model, const hull::Waterplane& sailing,
                                 double lsm0_m, double lsm1_m, const orc::v1::LppRules& rules) {
  orc::v1::Transom t;
  const hull::HullGeometry& g = model.geometry();
  const std::vector<int> canoe = g.StationsOf(0);
  if (canoe.empty()) return t;
  const hull::SectionStation& st = g.stations[size_t(canoe.back())];
  const hull::Piece* piece = CanoePiece(st);
  if (!piece || hull::ContourArea(piece->contour) <= 0) return t;
  t.set_present(true);
  t.set_x_m(st.x);
  double lowest = 1e300, ymin = 1e300, ymax = -1e300;
  for (const hull::Point2& p : piece->contour) {
    lowest = std::min(lowest, p.z);
    ymin = std::min(ymin, p.y);
    ymax = std::max(ymax, p.y);
  }
  const double water = sailing.Offset(st.x);
  t.set_z_lowest_m(lowest);
  t.set_z_tran_m(lowest - water);
  t.set_width_m(ymax - ymin);
  // LSM1's length of the hull sunk parallel by dh. Sunk to the lowest
  // point of the transom it is taken with the transom just dry (kTouch
  // short of it): the quadrature of a section that wets changes by some
  // tenths of a per cent, so that a waterplane a rounding error higher or
  // lower would otherwise pick one or the other.
  constexpr double kTouch = 1e-9;  // m
  auto sunk = [&](double dh) {
    const auto& p1 = rules.lengths().lsm1();
    const hull::Immersion im = hull::ImmerseBody(
        g, 0, sailing.Raised(dh), {p1.attenuation() != 0, p1.attenuation() / lsm0_m}, model.sums());
    return Lsm(im, rules.lengths().lsm_coefficient(), p1.section_exponent(), p1.attenuation() != 0,
               rules.lengths().length_exponent());
  };
  const double rise = std::max(0.0, t.z_tran_m());
  t.set_lsm5_m(rise > 0 ? sunk(rise - kTouch) : lsm1_m);
  t.set_overhang_m(t.lsm5_m() - lsm1_m);
  constexpr double kRise = 0.01;  // m, for the derivative
  t.set_overhang_per_rise((sunk(rise + kRise) - t.lsm5_m()) / kRise);

  // H_Tprof: the afterbody's profile regressed to the transom.
  const hull::Immersion wl = hull::ImmerseBody(g, 0, sailing, {}, model.sums());
  const double from = wl.x_aft - rules.transom().afterbody_fraction() * (wl.x_aft - wl.x_forward);
  double n = 0, sx = 0, sz = 0, sxx = 0, sxz = 0;
  for (int i : canoe) {
    const hull::SectionStation& s = g.stations[size_t(i)];
    const hull::Piece* p = CanoePiece(s);
    if (!p || s.x < from) continue;
    double z = 1e300;
    for (const hull::Point2& q : p->contour) z = std::min(z, q.z);
    n += 1;
    sx += s.x;
    sz += z;
    sxx += s.x * s.x;
    sxz += s.x * z;
  }
  const double den = n * sxx - sx * sx;
  if (n >= 2 && den > 0) {
    const double slope = (n * sxz - sx * sz) / den;
    const double z0 = (sz - slope * sx) / n;
    t.set_h_tprof_m(z0 + slope * st.x - water);
  } else {
    t.set_h_tprof_m(t.z_tran_m());
  }
  for (double h : rules.transom().area_heights_m()) {
    t.add_area_height_m(h);
    t.add_area_m2(hull::ContourArea(hull::ClipContour(piece->contour, 0, 1, water + h)));
  }
  return t;
}

}  // namespace orc::lpp
