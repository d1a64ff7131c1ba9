#include "lib/lpp/freeboards.h"

#include <algorithm>
#include <cmath>

#include "lib/hull/quadrature.h"

namespace orc::lpp {
namespace {

// Linear interpolation of a per-station value along x, held at the ends.
template <class F>
double AlongX(const hull::HullGeometry& g, double x, F value) {
  const auto& st = g.stations;
  if (st.empty()) return 0;
  if (x <= st.front().x) return value(st.front());
  if (x >= st.back().x) return value(st.back());
  for (size_t i = 1; i < st.size(); ++i) {
    if (x <= st[i].x) {
      const double span = st[i].x - st[i - 1].x;
      const double t = span > 0 ? (x - st[i - 1].x) / span : 1.0;
      return value(st[i - 1]) + t * (value(st[i]) - value(st[i - 1]));
    }
  }
  return value(st.back());
}

double MeanSheerZ(const hull::SectionStation& s) {
  return 0.5 * (s.sheer_starboard.z + s.sheer_port.z);
}

}  // namespace

double SheerZ(const hull::HullGeometry& g, double x) { return AlongX(g, x, MeanSheerZ); }

double SheerHalfBreadth(const hull::HullGeometry& g, double x) {
  return AlongX(g, x, [](const hull::SectionStation& s) {
    return 0.5 * (s.sheer_starboard.y - s.sheer_port.y);
  });
}

FreeboardStations FindFreeboardStations(const orc::v1::Hull& hull, const hull::HullGeometry& g) {
  FreeboardStations out;
  double fwd_x = 0, aft_x = 0, fwd_z = 0, aft_z = 0;
  int nf = 0, na = 0;
  for (const hull::SectionStation& s : g.stations) {
    if (s.code == orc::v1::STATION_CODE_FORWARD_FREEBOARD) {
      fwd_x += s.x;
      fwd_z += MeanSheerZ(s);
      ++nf;
    } else if (s.code == orc::v1::STATION_CODE_AFT_FREEBOARD) {
      aft_x += s.x;
      aft_z += MeanSheerZ(s);
      ++na;
    }
  }
  const auto& h = hull.header();
  const bool metric = h.has_metric();
  const auto& m = h.metric();
  if (nf > 0) {
    out.x_forward = fwd_x / nf;
    out.sheer_forward_z = fwd_z / nf;
  } else if (metric && (m.sffp_starboard_m() > 0 || m.sffp_port_m() > 0)) {
    out.x_forward = 0.5 * (m.sffp_starboard_m() + m.sffp_port_m());
    out.sheer_forward_z = SheerZ(g, out.x_forward);
    nf = 1;
  }
  if (na > 0) {
    out.x_aft = aft_x / na;
    out.sheer_aft_z = aft_z / na;
  } else if (metric && (m.safp_starboard_m() > 0 || m.safp_port_m() > 0)) {
    out.x_aft = 0.5 * (m.safp_starboard_m() + m.safp_port_m());
    out.sheer_aft_z = SheerZ(g, out.x_aft);
    na = 1;
  }
  if (metric) {
    out.sheer_forward_z += 0.5 * (m.ffpv_starboard_m() + m.ffpv_port_m());
    out.sheer_aft_z += 0.5 * (m.fapv_starboard_m() + m.fapv_port_m());
  }
  out.found = nf > 0 && na > 0 && out.x_aft > out.x_forward;
  return out;
}

hull::Waterplane MeasurementPlane(const FreeboardStations& s, double freeboard_forward,
                                  double freeboard_aft) {
  const double zf = s.sheer_forward_z - freeboard_forward;
  const double za = s.sheer_aft_z - freeboard_aft;
  hull::Waterplane p;
  p.slope = (za - zf) / (s.x_aft - s.x_forward);
  p.height_m = zf - p.slope * s.x_forward;
  return p;
}

double AverageFreeboard(const hull::HullGeometry& g, const hull::Waterplane& plane,
                        const orc::v1::StabilityRules& rules) {
  std::vector<double> xs, fb, w;
  for (const hull::SectionStation& st : g.stations) {
    double top = -1e300;
    const hull::SectionFrame frame(plane, st.x);
    for (const hull::Piece& piece : st.pieces) {
      if (piece.body != 0) continue;
      for (const hull::Point2& p : piece.contour) top = std::max(top, -frame.Zeta(p));
    }
    if (top < -1e299) continue;
    xs.push_back(st.x);
    fb.push_back(top);
  }
  if (xs.size() < 2) return xs.empty() ? 0 : fb[0];
  const double x0 = xs.front(), x1 = xs.back();
  for (double x : xs) {
    w.push_back(rules.hsa_weight_stern() +
                (rules.hsa_weight_bow() - rules.hsa_weight_stern()) * (x1 - x) / (x1 - x0));
  }
  const std::vector<double> q = hull::QuadratureWeights(xs, {});
  double num = 0, den = 0;
  for (size_t i = 0; i < xs.size(); ++i) {
    num += q[i] * w[i] * fb[i];
    den += q[i] * w[i];
  }
  return den > 0 ? num / den : 0;
}

double HullSideArea(double average_freeboard_m, double loa_m,
                    const orc::v1::StabilityRules& rules) {
  return average_freeboard_m * loa_m * 0.5 * (rules.hsa_weight_stern() + rules.hsa_weight_bow());
}

std::vector<orc::v1::SheerPoint> SheerTable(const hull::HullGeometry& g,
                                            const hull::Waterplane& measurement,
                                            const hull::Waterplane& sailing) {
  std::vector<orc::v1::SheerPoint> out;
  for (const hull::SectionStation& s : g.stations) {
    orc::v1::SheerPoint p;
    p.set_x_m(s.x);
    p.set_sheer_z_m(MeanSheerZ(s));
    p.set_sheer_half_breadth_m(0.5 * (s.sheer_starboard.y - s.sheer_port.y));
    p.set_height_measurement_m(p.sheer_z_m() - measurement.Offset(s.x));
    p.set_height_sailing_m(p.sheer_z_m() - sailing.Offset(s.x));
    p.set_max_half_breadth_m(s.max_half_breadth);
    out.push_back(p);
  }
  return out;
}

}  // namespace orc::lpp
