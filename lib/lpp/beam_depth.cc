#include "lib/lpp/beam_depth.h"

#include <cmath>

namespace orc::lpp {

double SmoothMaximum(const hull::Immersion& im, double (*value)(const hull::Node&), double* x_at) {
  int best = -1;
  for (size_t i = 0; i < im.nodes.size(); ++i) {
    if (im.nodes[i].station < 0) continue;
    if (best < 0 || value(im.nodes[i]) > value(im.nodes[size_t(best)])) best = int(i);
  }
  if (best < 0) {
    if (x_at) *x_at = 0;
    return 0;
  }
  const size_t i = size_t(best);
  const hull::Node& n = im.nodes[i];
  double top = value(n), x = n.x;
  if (i > 0 && i + 1 < im.nodes.size() && !n.run_start && !im.nodes[i + 1].run_start) {
    const hull::Node& a = im.nodes[i - 1];
    const hull::Node& b = im.nodes[i + 1];
    const double ha = n.x - a.x, hb = b.x - n.x;
    const double fa = value(a), fb = value(b);
    // Parabola through (-ha, fa), (0, top), (hb, fb): vertex.
    const double d1 = (top - fa) / ha, d2 = (fb - top) / hb;
    const double curvature = (d2 - d1) / (ha + hb);  // half the second derivative
    if (curvature < 0) {
      const double slope0 = d1 + curvature * ha;  // derivative at 0
      const double u = -slope0 / (2 * curvature);
      if (u > -ha && u < hb) {
        top = top + slope0 * u + curvature * u * u;
        x = n.x + u;
      }
    }
  }
  if (x_at) *x_at = x;
  return top;
}

BeamDepth ComputeBeamDepth(const hull::Immersion& canoe, const orc::v1::BeamDepthRules& rules) {
  BeamDepth out;
  const double w = canoe.Integrate([](const hull::Node& n) { return n.m.area_w; });
  if (!(w > 0)) return out;
  const double eta = canoe.Integrate([](const hull::Node& n) { return n.m.eta_w; }) / w;
  const double second = canoe.Integrate([&](const hull::Node& n) {
    return n.m.eta2_w - 2 * eta * n.m.eta_w + eta * eta * n.m.area_w;
  });
  out.b_m = rules.beam_coefficient() * std::sqrt(std::max(0.0, 2.0 * second / w));
  out.ams1_m2 = SmoothMaximum(
      canoe, [](const hull::Node& n) { return n.m.area; }, &out.x_ams1_m);
  out.ams2_m2 = SmoothMaximum(
      canoe, [](const hull::Node& n) { return n.m.area_w; }, nullptr);
  if (out.b_m > 0) {
    out.t_m = rules.depth_coefficient() * out.ams2_m2 / out.b_m;
    out.btr = out.t_m > 0 ? out.b_m / out.t_m : 0;
  }
  return out;
}

}  // namespace orc::lpp
