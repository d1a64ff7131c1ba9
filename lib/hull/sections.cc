#include "lib/hull/sections.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

#include "lib/core/text.h"
#include "lib/hull/polygon.h"
#include "lib/hull/smoothing.h"
#include "lib/offsets/off_parser.h"

namespace orc::hull {
namespace {

using orc::v1::OffsetPoint;
using orc::v1::Station;

constexpr double kSameX = 1e-6;         // stations closer than this pair up (m)
constexpr double kOverlapZ = 0.01;      // pieces overlapping by this join a body (m)
constexpr double kMinPieceArea = 1e-8;  // a stripped piece smaller than this is a line (m2)
constexpr double kZeroBreadth = 1e-4;   // a station narrower than this is a profile line (m)

struct HalfPoint {
  Point2 p;
  int code = 0;
};

// The points of one half section between poke-throughs, bottom up.
struct HalfPiece {
  std::vector<HalfPoint> points;
  int gap_above = 0;  // code of the poke-through above it; 0 for the top piece
};

struct Half {
  const Station* station = nullptr;
  std::vector<HalfPiece> pieces;  // bottom up; the last reaches the sheer
  double max_y = 0;
  bool has_code[17] = {};
};

bool IsGapPoint(const OffsetPoint& p) {
  return orc::offsets::IsPokeThroughCode(p.code()) || p.y_m() < 0;
}

Half MakeHalf(const Station& s) {
  Half half;
  half.station = &s;
  HalfPiece piece;
  int gap = 0;
  const int top = std::min(s.sheer_index(), s.points_size() - 1);
  for (int i = 0; i <= top; ++i) {
    const OffsetPoint& p = s.points(i);
    if (p.code() >= 0 && p.code() <= 16) half.has_code[p.code()] = true;
    if (IsGapPoint(p)) {
      // A run of poke-through markers is one gap; 10 (hole) and 11 (sever)
      // name it when present.
      if (p.code() == 10 || p.code() == 11) {
        gap = p.code();
      } else if (gap == 0) {
        gap = 2;
      }
      continue;
    }
    if (gap != 0 && !piece.points.empty()) {
      piece.gap_above = gap;
      half.pieces.push_back(std::move(piece));
      piece = HalfPiece{};
    }
    gap = 0;
    HalfPoint hp{{p.y_m(), p.z_m()}, p.code()};
    if (!piece.points.empty()) {
      const Point2& last = piece.points.back().p;
      if (last.y == hp.p.y && last.z == hp.p.z) continue;  // repeated point
    }
    half.max_y = std::max(half.max_y, hp.p.y);
    piece.points.push_back(hp);
  }
  if (!piece.points.empty()) half.pieces.push_back(std::move(piece));
  return half;
}

// Index in the top piece of the point where it is clipped, or -1. Scans
// down from the sheer: a point coded 16, or a left turn close to the
// centreline that is not coded 12.
int FindClip(const HalfPiece& top, double station_max_y, const orc::v1::StrippingRules& rules) {
  const auto& pts = top.points;
  const int n = int(pts.size());
  for (int i = n - 1; i >= 1; --i) {
    if (pts[size_t(i)].code == 16) return i;
    if (i == n - 1 || pts[size_t(i)].code == 12) continue;
    if (pts[size_t(i)].p.y > rules.left_turn_max_half_breadth_fraction() * station_max_y) continue;
    const double turn = SignedTurn(pts[size_t(i + 1)].p, pts[size_t(i)].p, pts[size_t(i - 1)].p);
    if (turn > rules.left_turn_min_angle_rad()) return i;
  }
  return -1;
}

std::vector<Point2> Points(const std::vector<HalfPoint>& pts, size_t first, size_t last) {
  std::vector<Point2> out;
  for (size_t i = first; i <= last && i < pts.size(); ++i) out.push_back(pts[i].p);
  return out;
}

// One half's share of a piece, bottom up, and its root height.
struct HalfShare {
  std::vector<Point2> points;
  double root_z = 0;
  bool appendage = false;
};

void AppendDistinct(std::vector<Point2>* out, const Point2& p) {
  if (!out->empty() && out->back().y == p.y && out->back().z == p.z) return;
  out->push_back(p);
}

// The closed contour: starboard bottom up, then port top down (mirrored).
std::vector<Point2> Contour(const std::vector<Point2>& starboard, const std::vector<Point2>& port) {
  std::vector<Point2> c;
  for (const Point2& p : starboard) AppendDistinct(&c, p);
  for (auto it = port.rbegin(); it != port.rend(); ++it) AppendDistinct(&c, {-it->y, it->z});
  while (c.size() > 1 && c.front().y == c.back().y && c.front().z == c.back().z) c.pop_back();
  return c;
}

Piece MakePiece(const HalfShare& starboard_share, const HalfShare& port_share, int body) {
  Piece piece;
  piece.body = body;
  piece.offsets = starboard_share.points;
  HalfShare starboard = starboard_share, port = port_share;
  starboard.points = SmoothHalfSection(starboard.points);
  port.points = SmoothHalfSection(port.points);
  piece.contour = Contour(starboard.points, port.points);
  piece.root_z = 0.5 * (starboard.root_z + port.root_z);
  piece.bottom_z = piece.top_z = piece.contour.empty() ? 0 : piece.contour[0].z;
  for (const Point2& p : piece.contour) {
    piece.bottom_z = std::min(piece.bottom_z, p.z);
    piece.top_z = std::max(piece.top_z, p.z);
  }
  if (!starboard.appendage) {
    // Canoe body: closed, from the middle of the bottom closure.
    piece.closed_surface = true;
    const Point2& sb = starboard.points.front();
    const Point2& pb = port.points.front();
    const Point2 start{0.5 * (sb.y - pb.y), 0.5 * (sb.z + pb.z)};
    piece.surface.push_back(start);
    for (const Point2& p : piece.contour) AppendDistinct(&piece.surface, p);
    AppendDistinct(&piece.surface, start);
  } else {
    for (auto it = port.points.rbegin(); it != port.points.rend(); ++it) {
      AppendDistinct(&piece.surface, {-it->y, it->z});
    }
    for (const Point2& p : starboard.points) AppendDistinct(&piece.surface, p);
  }
  return piece;
}

// How one station (one or two halves) is split into canoe and appendage.
struct StationSplit {
  std::vector<HalfShare> canoe;       // one per canoe piece
  std::vector<HalfShare> appendages;  // bottom up
  std::vector<int> hole_above;        // per appendage: joined to the next one up
  bool clipped_whole = false, clipped_at_point = false, never_clipped = false;
};

StationSplit SplitHalf(const Half& half, bool clip_whole, bool never_clip,
                       const orc::v1::StrippingRules& rules) {
  StationSplit split;
  split.never_clipped = never_clip;
  split.clipped_whole = clip_whole && !never_clip;
  const size_t np = half.pieces.size();
  for (size_t k = 0; k < np; ++k) {
    const HalfPiece& piece = half.pieces[k];
    const bool top = k + 1 == np;
    HalfShare share;
    share.points = Points(piece.points, 0, piece.points.size() - 1);
    if (never_clip) {
      split.canoe.push_back(share);
      continue;
    }
    if (!top || split.clipped_whole) {
      share.appendage = true;
      // Code 11 limits the appendage to the points below the poke-through;
      // otherwise its profile reaches up to the hull above the gap.
      const bool severed = piece.gap_above == 11 || top;
      share.root_z = severed ? share.points.back().z : half.pieces[k + 1].points.front().p.z;
      split.appendages.push_back(share);
      split.hole_above.push_back(piece.gap_above == 10);
      continue;
    }
    const int clip = FindClip(piece, half.max_y, rules);
    if (clip < 0) {
      split.canoe.push_back(share);
      continue;
    }
    split.clipped_at_point = true;
    HalfShare below;
    below.appendage = true;
    below.points = Points(piece.points, 0, size_t(clip));
    below.root_z = piece.points[size_t(clip)].p.z;
    split.appendages.push_back(below);
    split.hole_above.push_back(false);
    HalfShare above;
    above.points = Points(piece.points, size_t(clip), piece.points.size() - 1);
    split.canoe.push_back(above);
  }
  // A piece below a hole (code 10) continues the appendage above the hole.
  for (size_t k = 0; k + 1 < split.appendages.size(); ++k) {
    if (split.hole_above[k]) split.appendages[k].root_z = split.appendages[k + 1].root_z;
  }
  return split;
}

// Union-find over appendage bodies while they are being joined.
int Find(std::vector<int>* parent, int i) {
  while ((*parent)[size_t(i)] != i)
    i = (*parent)[size_t(i)] = (*parent)[size_t((*parent)[size_t(i)])];
  return i;
}

// A port and a starboard record at the same X are one station measured on
// both sides; anything else at the same X is a step.
struct Group {
  const Station* starboard = nullptr;
  const Station* port = nullptr;
  const Station* both = nullptr;
  int number = 0;

  const Station& Any() const { return both ? *both : starboard ? *starboard : *port; }
};

std::vector<Group> GroupStations(const orc::v1::Hull& hull) {
  std::vector<Group> groups;
  for (int i = 0; i < hull.stations_size(); ++i) {
    const Station& s = hull.stations(i);
    if (!groups.empty()) {
      Group& g = groups.back();
      const bool same_x = std::fabs(g.Any().x_m() - s.x_m()) < kSameX;
      if (same_x && !g.both && s.side() == orc::v1::STATION_SIDE_PORT && !g.port && g.starboard) {
        g.port = &s;
        continue;
      }
      if (same_x && !g.both && s.side() == orc::v1::STATION_SIDE_STARBOARD && !g.starboard &&
          g.port) {
        g.starboard = &s;
        continue;
      }
    }
    Group g;
    g.number = i + 1;
    if (s.side() == orc::v1::STATION_SIDE_PORT) {
      g.port = &s;
    } else if (s.side() == orc::v1::STATION_SIDE_STARBOARD) {
      g.starboard = &s;
    } else {
      g.both = &s;
    }
    groups.push_back(g);
  }
  return groups;
}

struct Halves {
  Half starboard, port;
  bool paired = false;

  double Width() const { return starboard.max_y + port.max_y; }
};

// Each group's two halves (one station measured on one side serves both).
std::vector<Halves> HalvesOf(const std::vector<Group>& groups) {
  std::vector<Halves> halves(groups.size());
  for (size_t i = 0; i < groups.size(); ++i) {
    const Group& g = groups[i];
    halves[i].paired = g.starboard && g.port;
    halves[i].starboard = MakeHalf(g.starboard ? *g.starboard : g.Any());
    halves[i].port = MakeHalf(g.port ? *g.port : g.Any());
  }
  return halves;
}

// The appendage pieces of consecutive stations joined into bodies where
// they overlap: a union-find over provisional body numbers.
class BodyJoiner {
 public:
  // Gives each appendage piece of the station its provisional body.
  void Join(const StationSplit& split, std::vector<Piece>* pieces, size_t first_appendage) {
    std::vector<int> bodies_here;
    std::vector<std::pair<double, double>> range_here;
    for (size_t k = 0; k < split.appendages.size(); ++k) {
      Piece& piece = (*pieces)[first_appendage + k];
      int body = -1;
      if (k > 0 && split.hole_above[k - 1] && !bodies_here.empty()) body = bodies_here.back();
      for (size_t q = 0; q < prev_.size(); ++q) {
        const bool overlaps = piece.bottom_z < prev_range_[q].second + kOverlapZ &&
                              piece.top_z > prev_range_[q].first - kOverlapZ;
        if (!overlaps) continue;
        const int other = Root(prev_[q]);
        if (body < 0) {
          body = other;
        } else if (Root(body) != other) {
          parent_[size_t(other)] = Root(body);
        }
      }
      if (body < 0) {
        body = int(parent_.size());
        parent_.push_back(body);
      }
      piece.body = body;  // provisional, renumbered below
      bodies_here.push_back(body);
      range_here.push_back({piece.bottom_z, piece.top_z});
    }
    prev_ = bodies_here;
    prev_range_ = range_here;
  }

  int Root(int body) { return Find(&parent_, body); }
  size_t Provisional() const { return parent_.size(); }

 private:
  std::vector<int> parent_;  // appendage body -> its representative
  std::vector<int> prev_;    // appendage pieces' bodies at the previous station
  std::vector<std::pair<double, double>> prev_range_;
};

// One station's section, its canoe pieces and its appendage pieces (their
// bodies given by the joiner).
SectionStation BuildStation(const Group& group, const Halves& h, bool is_narrow,
                            const orc::v1::StrippingRules& rules, BodyJoiner* joiner,
                            const std::function<void(int, const std::string&)>& warn) {
  SectionStation st;
  const Station& rec = *h.starboard.station;
  st.x = h.paired ? 0.5 * (h.starboard.station->x_m() + h.port.station->x_m()) : rec.x_m();
  st.source_line = std::min(h.starboard.station->source_line(), h.port.station->source_line());
  st.number = group.number;
  st.paired = h.paired;
  st.code = h.starboard.station->code() != orc::v1::STATION_CODE_NONE ? h.starboard.station->code()
                                                                      : h.port.station->code();
  auto sheer = [](const Station& s) {
    const auto& p = s.points(std::min(s.sheer_index(), s.points_size() - 1));
    return Point2{p.y_m(), p.z_m()};
  };
  st.sheer_starboard = sheer(*h.starboard.station);
  const Point2 port_sheer = sheer(*h.port.station);
  st.sheer_port = {-port_sheer.y, port_sheer.z};
  st.max_half_breadth = std::max(h.starboard.max_y, h.port.max_y);

  bool has[17] = {};
  for (int c = 0; c <= 16; ++c) has[c] = h.starboard.has_code[c] || h.port.has_code[c];
  const bool clip_whole = has[14] || (is_narrow && !has[13]);
  const bool never_clip = has[15];

  StationSplit s = SplitHalf(h.starboard, clip_whole, never_clip, rules);
  StationSplit p = h.paired ? SplitHalf(h.port, clip_whole, never_clip, rules) : s;
  if (h.paired &&
      (s.canoe.size() != p.canoe.size() || s.appendages.size() != p.appendages.size())) {
    warn(st.source_line, "station " + std::to_string(st.number) +
                             ": port and starboard sections split into different pieces (" +
                             std::to_string(s.canoe.size() + s.appendages.size()) + " and " +
                             std::to_string(p.canoe.size() + p.appendages.size()) +
                             ") — the starboard section is used for both sides");
    p = s;
  }
  st.clipped_whole = s.clipped_whole;
  st.clipped_at_point = s.clipped_at_point || p.clipped_at_point;
  st.never_clipped = s.never_clipped;
  for (size_t k = 0; k < s.canoe.size(); ++k) {
    if (s.canoe[k].points.empty()) continue;
    st.pieces.push_back(MakePiece(s.canoe[k], p.canoe[k], 0));
  }
  const size_t first_appendage = st.pieces.size();
  for (size_t k = 0; k < s.appendages.size(); ++k) {
    st.pieces.push_back(MakePiece(s.appendages[k], p.appendages[k], -1));
  }
  joiner->Join(s, &st.pieces, first_appendage);
  return st;
}

// A stripped body of no width anywhere (a stem or stern edge drawn as a
// line) is dropped; the others are renumbered 1.. in order of first
// appearance, and each body's first and last station recorded.
void NumberBodies(BodyJoiner* joiner, HullGeometry* geometry) {
  std::vector<double> body_area(joiner->Provisional(), 0.0);
  for (const SectionStation& st : geometry->stations) {
    for (const Piece& piece : st.pieces) {
      if (!piece.closed_surface)
        body_area[size_t(joiner->Root(piece.body))] += ContourArea(piece.contour);
    }
  }
  for (SectionStation& st : geometry->stations) {
    std::erase_if(st.pieces, [&](const Piece& piece) {
      return !piece.closed_surface && body_area[size_t(joiner->Root(piece.body))] < kMinPieceArea;
    });
  }
  std::vector<int> index(joiner->Provisional(), -1);
  for (SectionStation& st : geometry->stations) {
    for (Piece& piece : st.pieces) {
      if (piece.closed_surface) continue;  // canoe body
      const int root = joiner->Root(piece.body);
      if (index[size_t(root)] < 0) {
        index[size_t(root)] = int(geometry->bodies.size());
        geometry->bodies.push_back({BodyKind::kSkeg, "", -1, -1});
      }
      piece.body = index[size_t(root)];
    }
  }
  for (size_t i = 0; i < geometry->stations.size(); ++i) {
    for (const Piece& piece : geometry->stations[i].pieces) {
      Body& b = geometry->bodies[size_t(piece.body)];
      if (b.first_station < 0) b.first_station = int(i);
      b.last_station = int(i);
    }
  }
}

}  // namespace

const char* BodyKindName(BodyKind kind) {
  switch (kind) {
    case BodyKind::kCanoe: return "canoe body";
    case BodyKind::kKeel: return "keel";
    case BodyKind::kRudder: return "rudder";
    case BodyKind::kSkeg: return "skeg";
  }
  return "?";
}

int HullGeometry::Count(BodyKind kind) const {
  return int(
      std::count_if(bodies.begin(), bodies.end(), [&](const Body& b) { return b.kind == kind; }));
}

std::vector<int> HullGeometry::StationsOf(int body) const {
  std::vector<int> out;
  for (size_t i = 0; i < stations.size(); ++i) {
    for (const Piece& p : stations[i].pieces) {
      if (p.body == body) {
        out.push_back(int(i));
        break;
      }
    }
  }
  return out;
}

void NameStrippedBodies(const orc::v1::StrippingRules& rules, HullGeometry* geometry) {
  const Body& canoe = geometry->bodies[0];
  if (canoe.first_station < 0) return;
  const double x0 = geometry->stations[size_t(canoe.first_station)].x;
  const double x1 = geometry->stations[size_t(canoe.last_station)].x;
  const double rudder_from = x1 - rules.rudder_zone_aft_fraction() * (x1 - x0);
  const size_t nb = geometry->bodies.size();
  std::vector<double> centre(nb, 0), bottom(nb, 0);
  for (size_t b = 1; b < nb; ++b) {
    const Body& body = geometry->bodies[b];
    centre[b] = 0.5 * (geometry->stations[size_t(body.first_station)].x +
                       geometry->stations[size_t(body.last_station)].x);
    bottom[b] = 1e300;
    for (int i = body.first_station; i <= body.last_station; ++i) {
      for (const Piece& piece : geometry->stations[size_t(i)].pieces) {
        if (piece.body == int(b)) bottom[b] = std::min(bottom[b], piece.bottom_z);
      }
    }
  }
  int rudder = -1, keel = -1;
  for (size_t b = 1; b < nb; ++b) {
    if (centre[b] >= rudder_from && (rudder < 0 || centre[b] > centre[size_t(rudder)]))
      rudder = int(b);
  }
  for (size_t b = 1; b < nb; ++b) {
    if (int(b) != rudder && (keel < 0 || bottom[b] < bottom[size_t(keel)])) keel = int(b);
  }
  int skegs = 0;
  for (size_t b = 1; b < nb; ++b) {
    Body& body = geometry->bodies[b];
    if (int(b) == keel) {
      body.kind = BodyKind::kKeel;
      body.name = "keel";
    } else if (int(b) == rudder) {
      body.kind = BodyKind::kRudder;
      body.name = "rudder";
    } else {
      body.kind = BodyKind::kSkeg;
      body.name = "skeg " + std::to_string(++skegs);
    }
  }
}

HullGeometry BuildGeometry(const orc::v1::Hull& hull, const orc::v1::StrippingRules& rules,
                           const std::string& file, std::vector<std::string>* warnings) {
  auto warn = [&](int line, const std::string& what) {
    if (warnings) warnings->push_back(file + ":" + std::to_string(line) + ": " + what);
  };
  const std::vector<Group> groups = GroupStations(hull);
  const std::vector<Halves> halves = HalvesOf(groups);
  HullGeometry geometry;
  geometry.loa_m = hull.header().loa_m();
  for (const Halves& h : halves) geometry.bmax_m = std::max(geometry.bmax_m, h.Width());

  // Stations ahead of the first full-width one taper to the stem. Where the
  // last station has no breadth the hull closes there (a canoe or pointed
  // stern, or a file ending in the stern profile), and the stations behind
  // the last full-width one taper to it; a hull ends in a transom only
  // where its last station has breadth.
  const double narrow = rules.narrow_station_fraction() * geometry.bmax_m;
  size_t first_wide = 0;
  while (first_wide < halves.size() && halves[first_wide].Width() < narrow) ++first_wide;
  size_t after_last_wide = halves.size();
  if (!halves.empty() && halves.back().Width() < kZeroBreadth) {
    while (after_last_wide > first_wide && halves[after_last_wide - 1].Width() < narrow) {
      --after_last_wide;
    }
  }

  geometry.bodies.push_back({BodyKind::kCanoe, "canoe body", -1, -1});
  BodyJoiner joiner;
  for (size_t i = 0; i < groups.size(); ++i) {
    const bool is_narrow = halves[i].Width() < narrow && i >= first_wide && i < after_last_wide;
    geometry.stations.push_back(
        BuildStation(groups[i], halves[i], is_narrow, rules, &joiner, warn));
  }
  NumberBodies(&joiner, &geometry);
  NameStrippedBodies(rules, &geometry);
  return geometry;
}

}  // namespace orc::hull
