#include "lib/hull/immersion.h"

#include <algorithm>
#include <cmath>

#include "lib/hull/quadrature.h"

namespace orc::hull {
namespace {

// Sub-nodes towards a vanishing waterline end, at these fractions of the
// distance from the end to the first station beyond the end zone.
constexpr int kRefineLevels = 8;

Point2 CentroidMoment(const SectionMoments& m, const SectionFrame& f) {
  const double w = f.offset * m.area - m.zeta;  // integral of (-s y + c z) dA
  return {f.c * m.eta - f.s * w, f.s * m.eta + f.c * w};
}

// The power of u through the values q at uk and q1 at uk1, held in
// [0.5, 4]; 0 when they do not fix one.
double EndPower(double q, double q1, double uk, double uk1) {
  if (!(q != 0 && q1 / q > 1.0 && uk1 > uk && uk > 0)) return 0;
  return std::clamp(std::log(q1 / q) / std::log(uk1 / uk), 0.5, 4.0);
}

// The sectional quantities near a vanishing end at distance u from it,
// through their values at uk and uk1. Where the area grows faster than
// linearly from the end (a bow or a keel's tip edge, whose breadth and
// depth both vanish: A ~ u^2), each quantity is a power of u; otherwise the
// quadratic through zero at the end (exact for the Wigley's and a
// parabolic foil's ends), or the linear where that quadratic would make the
// area negative.
SectionMoments EndModel(const SectionMoments& k, const SectionMoments& k1, double uk, double uk1,
                        double u) {
  SectionMoments m;
  m.max_depth = uk > 0 ? k.max_depth * u / uk : 0;
  if (EndPower(k.area, k1.area, uk, uk1) > 1.0) {
    auto power = [&](double q, double q1) {
      const double p = EndPower(q, q1, uk, uk1);
      return q * std::pow(u / uk, p > 0 ? p : 1.0);
    };
    m.area = power(k.area, k1.area);
    m.eta = power(k.eta, k1.eta);
    m.zeta = power(k.zeta, k1.zeta);
    m.chord = power(k.chord, k1.chord);
    m.chord_eta = power(k.chord_eta, k1.chord_eta);
    m.area_w = power(k.area_w, k1.area_w);
    m.eta_w = power(k.eta_w, k1.eta_w);
    m.eta2_w = power(k.eta2_w, k1.eta2_w);
    return m;
  }
  double wk = uk > 0 ? u / uk : 0, wk1 = 0;
  if (uk1 > uk && uk > 0) {
    const double slope = k.area * uk1 / (uk * (uk1 - uk)) - k1.area * uk / (uk1 * (uk1 - uk));
    if (slope >= -1e-9 * std::fabs(k.area) / uk) {
      wk = u * (u - uk1) / (uk * (uk - uk1));
      wk1 = u * (u - uk) / (uk1 * (uk1 - uk));
    }
  }
  auto mix = [&](double a, double b) { return wk * a + wk1 * b; };
  m.area = std::max(0.0, mix(k.area, k1.area));
  m.eta = mix(k.eta, k1.eta);
  m.zeta = mix(k.zeta, k1.zeta);
  m.chord = std::max(0.0, mix(k.chord, k1.chord));
  m.chord_eta = mix(k.chord_eta, k1.chord_eta);
  m.area_w = std::max(0.0, mix(k.area_w, k1.area_w));
  m.eta_w = mix(k.eta_w, k1.eta_w);
  m.eta2_w = std::max(0.0, mix(k.eta2_w, k1.eta2_w));
  return m;
}

// The nodes replacing those strictly between the end e and the zone end k,
// from the model through k and the node after it (k1, may be k).
std::vector<Node> Zone(const Node& e, const Node& k, const Node& k1, const Waterplane& plane) {
  std::vector<Node> out;
  const double uk = std::fabs(k.x - e.x), uk1 = std::fabs(k1.x - e.x);
  const double dir = k.x > e.x ? 1.0 : -1.0;
  for (int j = kRefineLevels; j >= 1; --j) {
    const double u = uk * std::ldexp(1.0, -j);
    Node node;
    node.x = e.x + dir * u;
    node.m = EndModel(k.m, k1.m, uk, uk1, u);
    node.centroid_moment = CentroidMoment(node.m, SectionFrame(plane, node.x));
    out.push_back(node);
  }
  return out;
}

// The quadrature points of the segment [first, last] of nodes with end
// zones reaching to the nodes kf and kb, appended with their weights scaled
// by share.
void SegmentPoints(const std::vector<Node>& nodes, size_t first, size_t last, size_t kf, size_t kb,
                   const Waterplane& plane, double share, std::vector<Node>* points,
                   std::vector<double>* weights) {
  std::vector<Node> seg;
  seg.push_back(nodes[first]);
  if (kf > first) {
    for (Node& z : Zone(nodes[first], nodes[kf], nodes[kf < last ? kf + 1 : kf], plane))
      seg.push_back(z);
  }
  for (size_t i = std::max(kf, first + 1); i <= kb && i < last; ++i) seg.push_back(nodes[i]);
  if (kb < last) {
    std::vector<Node> zb = Zone(nodes[last], nodes[kb], nodes[kb > first ? kb - 1 : kb], plane);
    std::reverse(zb.begin(), zb.end());
    for (Node& z : zb) seg.push_back(z);
  }
  if (last > first) seg.push_back(nodes[last]);
  std::vector<double> xs(seg.size());
  for (size_t i = 0; i < seg.size(); ++i) xs[i] = seg[i].x;
  const std::vector<double> w = QuadratureWeights(xs, {});
  for (size_t i = 0; i < seg.size(); ++i) {
    points->push_back(seg[i]);
    weights->push_back(share * w[i]);
  }
}

}  // namespace

Point3 Immersion::Centroid() const {
  if (volume <= 0) return {};
  return {moment.x / volume, moment.y / volume, moment.z / volume};
}

double Immersion::Lcf() const { return waterplane_area > 0 ? waterplane_x / waterplane_area : 0; }

void Immersion::AddVolume(const Immersion& other) {
  volume += other.volume;
  moment.x += other.moment.x;
  moment.y += other.moment.y;
  moment.z += other.moment.z;
  max_depth = std::max(max_depth, other.max_depth);
  immersed = immersed || other.immersed;
}

GeometrySums::GeometrySums(const HullGeometry& geometry) {
  for (const SectionStation& st : geometry.stations) {
    std::vector<ContourSums>& here = pieces.emplace_back();
    for (const Piece& piece : st.pieces) here.push_back(SumContour(piece.contour));
  }
}

Immersion ImmerseBody(const HullGeometry& geometry, int body, const Waterplane& plane,
                      const ImmersionOptions& options, const GeometrySums* sums) {
  Immersion im;
  im.options = options;
  // The body's sections at its stations, runs broken where it is absent.
  std::vector<Node> stations;
  int last = -2;
  for (size_t i = 0; i < geometry.stations.size(); ++i) {
    const SectionStation& st = geometry.stations[i];
    bool present = false;
    Node node;
    node.x = st.x;
    node.station = int(i);
    const SectionFrame frame(plane, st.x);
    for (size_t j = 0; j < st.pieces.size(); ++j) {
      const Piece& piece = st.pieces[j];
      if (piece.body != body) continue;
      present = true;
      node.m += sums ? ImmersedMoments(piece.contour, sums->pieces[i][j], frame, options.attenuated,
                                       options.k)
                     : ImmersedMoments(piece.contour, frame, options.attenuated, options.k);
    }
    if (!present) continue;
    node.centroid_moment = CentroidMoment(node.m, frame);
    node.run_start = int(i) != last + 1;
    last = int(i);
    stations.push_back(node);
  }

  // Immersed segments, with crossing nodes where the waterline ends.
  std::vector<Node>& nodes = im.nodes;
  auto wet = [](const Node& n) { return n.m.max_depth > 0; };
  std::vector<std::pair<size_t, size_t>> segments;  // [first, last] in nodes
  bool open = false;
  for (size_t i = 0; i < stations.size(); ++i) {
    const Node& cur = stations[i];
    const bool joined = i > 0 && !cur.run_start && cur.x > stations[i - 1].x;
    if (joined && wet(cur) != wet(stations[i - 1])) {
      const Node& a = stations[i - 1];
      Node cross;
      cross.x = a.x + (cur.x - a.x) * a.m.max_depth / (a.m.max_depth - cur.m.max_depth);
      cross.m.max_depth = 0;
      if (!wet(cur)) {
        nodes.push_back(cross);
        segments.back().second = nodes.size() - 1;
        open = false;
      } else {
        cross.run_start = true;
        nodes.push_back(cross);
        segments.push_back({nodes.size() - 1, nodes.size() - 1});
        open = true;
      }
    }
    if (!wet(cur)) {
      open = false;
      continue;
    }
    Node n = cur;
    if (!open || !joined) {
      n.run_start = true;
      nodes.push_back(n);
      segments.push_back({nodes.size() - 1, nodes.size() - 1});
      open = true;
    } else {
      n.run_start = false;
      nodes.push_back(n);
      segments.back().second = nodes.size() - 1;
    }
  }
  if (nodes.empty()) return im;

  // The quadrature: end zones modelled towards vanishing ends (see
  // ImmerseBody), each a blend of two zones so that the integrals change
  // smoothly as a station near an end wets or dries.
  for (const auto& [first, last_node] : segments) {
    const size_t lastn = last_node;
    struct Choice {
      size_t k;
      double share;
    };
    // The two zones of one end: to station a (share) or to station b.
    auto zones = [&](size_t end, size_t a, size_t b) -> std::vector<Choice> {
      if (a == end) return {{end, 1.0}};
      const double u = std::fabs(nodes[a].x - nodes[end].x);
      const double next = std::fabs(nodes[b].x - nodes[a].x);
      const double share = b == a || next <= 0 ? 1.0 : std::clamp(2.0 * u / next, 0.0, 1.0);
      std::vector<Choice> out{{a, share}};
      if (share < 1.0) out.push_back({b, 1.0 - share});
      return out;
    };
    const bool front = lastn > first + 1 && nodes[first].m.area == 0;
    const bool back = lastn > first + 1 && nodes[lastn].m.area == 0;
    const std::vector<Choice> fz = front ? zones(first, first + 1, std::min(first + 2, lastn - 1))
                                         : std::vector<Choice>{{first, 1.0}};
    const std::vector<Choice> bz = back ? zones(lastn, lastn - 1, std::max(lastn - 2, first + 1))
                                        : std::vector<Choice>{{lastn, 1.0}};
    for (const Choice& f : fz) {
      for (const Choice& b : bz) {
        if (f.share * b.share <= 0) continue;
        SegmentPoints(nodes, first, lastn, f.k, std::max(b.k, f.k), plane, f.share * b.share,
                      &im.points, &im.weights);
      }
    }
  }

  im.x_forward = nodes.front().x;
  im.x_aft = nodes.back().x;
  for (size_t i = 0; i < im.points.size(); ++i) {
    const Node& n = im.points[i];
    const double w = im.weights[i];
    im.volume += w * n.m.area;
    im.moment.x += w * n.m.area * n.x;
    im.moment.y += w * n.centroid_moment.y;
    im.moment.z += w * n.centroid_moment.z;
    im.waterplane_area += w * n.m.chord;
    im.waterplane_x += w * n.m.chord * n.x;
    im.waterplane_xx += w * n.m.chord * n.x * n.x;
    im.waterplane_eta += w * n.m.chord_eta;
    if (n.station >= 0) {
      im.max_chord = std::max(im.max_chord, n.m.chord);
      if (n.m.area > im.max_area) {
        im.max_area = n.m.area;
        im.x_max_area = n.x;
      }
      im.max_depth = std::max(im.max_depth, n.m.max_depth);
    }
  }
  im.immersed = im.volume > 0;
  return im;
}

}  // namespace orc::hull
