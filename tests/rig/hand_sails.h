#pragma once

// The sail areas and centres of 5.2.1 and 5.2.2 worked from the equations as
// printed, independently of lib/rig (which integrates a planform): the hand
// computation the rig tests compare the library and riganal against.

namespace orc::rig::hand {

struct MainsailByHand {
  double mwh, mqwh, mtwh, muwh;  // eq 5.1, in the order printed
  double area_m2;                // eq 5.2
  double upper_area_m2;          // eq 5.4
  double roach;                  // eq 5.3 with the printed 0.375 and 0.844
  double ceh_m;                  // eq 5.7 with the printed 0.024 P
};

inline MainsailByHand Mainsail(double p, double e, double mhb, double muw, double mtw, double mhw,
                               double mqw) {
  MainsailByHand m;
  m.mwh = p / 2 + (mhw - e / 2) / p * e;
  m.mqwh = m.mwh / 2 + (mqw - (e + mhw) / 2) / m.mwh * (e - mhw);
  m.mtwh = (m.mwh + p) / 2 + (mtw - mhw / 2) / (p - m.mwh) * mhw;
  m.muwh = (m.mtwh + p) / 2 + (muw - mtw / 2) / (p - m.mtwh) * mtw;
  // The five trapezoids from the foot up; one of widths a below and b above,
  // height t, has its centroid t (a + 2b) / 3 (a + b) above its foot.
  const double z[] = {0, m.mqwh, m.mwh, m.mtwh, m.muwh, p};
  const double w[] = {e, mqw, mhw, mtw, muw, mhb};
  double area = 0, moment = 0;
  for (int i = 0; i < 5; ++i) {
    const double t = z[i + 1] - z[i], a = w[i], b = w[i + 1];
    area += (a + b) / 2 * t;
    moment += (a + b) / 2 * t * (z[i] + t * (a + 2 * b) / (3 * (a + b)));
  }
  m.area_m2 = area;
  m.upper_area_m2 = p / 8 * (mqw + 2 * mhw + 1.5 * mtw + muw + 0.5 * mhb);
  const double roach = (m.upper_area_m2 / (0.375 * p * mqw) - 1) / 0.844;
  m.roach = roach > 0 ? roach : 0;
  m.ceh_m = moment / area + 0.024 * p;
  return m;
}

// Eq 5.8 (hlp_factor 1.445) and eq 5.23 (1.444444).
inline double HeadsailArea(double hlu, double hlp, double hqw, double hhw, double htw, double huw,
                           double hhb, double hlp_factor) {
  return 0.1125 * hlu * (hlp_factor * hlp + 2 * hqw + 2 * hhw + 1.5 * htw + huw + 0.5 * hhb);
}

}  // namespace orc::rig::hand
