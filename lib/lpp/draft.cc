#include "lib/lpp/draft.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "lib/core/units.h"

namespace orc::lpp {
namespace {

struct StationDepth {
  double x = 0;
  double depth = 0;
};

// Depth of the deepest point of any body at each measured station, by
// station index (so in order of x).
std::map<int, StationDepth> StationDepths(const Flotation& f) {
  std::map<int, StationDepth> depth;
  auto take = [&](const hull::Immersion& im) {
    for (const hull::Node& n : im.nodes) {
      if (n.station < 0) continue;
      auto [it, fresh] = depth.emplace(n.station, StationDepth{n.x, n.m.max_depth});
      if (!fresh) it->second.depth = std::max(it->second.depth, n.m.max_depth);
    }
  };
  take(f.canoe);
  for (const hull::Immersion& a : f.appendages) take(a);
  return depth;
}

// Linear interpolation over nodes (x, value) sorted by x; 0 outside.
template <class Nodes, class Value>
double Interpolate(const Nodes& nodes, double x, Value value) {
  for (size_t i = 1; i < nodes.size(); ++i) {
    const auto& a = nodes[i - 1];
    const auto& b = nodes[i];
    if (x >= a.x && x <= b.x && b.x > a.x) {
      return value(a) + (value(b) - value(a)) * (x - a.x) / (b.x - a.x);
    }
  }
  return 0;
}

}  // namespace

double ReducedDraft(double section_m2, double depth_m, double btr) {
  if (!(section_m2 > 0 && btr > 0 && depth_m > 0)) return 0;
  const double xxb = std::sqrt(4.0 * section_m2 / (units::kPi * btr));  // eq 4.16
  const double r = depth_m / xxb;
  const double e = 0.25 * btr * btr - 1.0;
  const double rad1 = r * r + e;
  if (rad1 < 0) return 0;
  const double xxr1 = 0.5 * (r + std::sqrt(rad1));  // eq 4.17
  const double rad2 = xxr1 * xxr1 - 0.5 * (1.0 + 0.5 * btr);
  if (rad2 <= 0) return 0;
  const double xxr2 = std::sqrt(rad2);                   // eq 4.18
  return std::max(0.0, xxb * (xxr2 - 0.25 * e / xxr2));  // eq 4.19 (printed "xxy =", it is xxy1)
}

HullKeelDraft MhsdOfHullAndKeel(const Flotation& f, double btr,
                                const orc::v1::BeamDepthRules& rules, bool canoe_only) {
  HullKeelDraft out;
  const std::map<int, StationDepth> depth = StationDepths(f);
  for (const hull::Node& n : f.canoe.nodes) {
    if (n.station < 0) continue;
    const double d = canoe_only ? n.m.max_depth : depth.at(n.station).depth;
    const double xxy1 = ReducedDraft(n.m.area, d, btr);
    if (xxy1 > out.trmax_m) {
      out.trmax_m = xxy1;
      out.x_m = n.x;
    }
  }
  out.mhsd_m = rules.mhsd_factor() * out.trmax_m;  // eq 4.20
  return out;
}

double CanoeSectionAt(const Flotation& f, double x) {
  return Interpolate(f.canoe.nodes, x, [](const hull::Node& n) { return n.m.area; });
}

double DepthAt(const Flotation& f, double x) {
  std::vector<StationDepth> points;
  for (const auto& entry : StationDepths(f)) points.push_back(entry.second);
  return Interpolate(points, x, [](const StationDepth& p) { return p.depth; });
}

}  // namespace orc::lpp
