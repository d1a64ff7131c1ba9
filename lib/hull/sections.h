#pragma once

#include <string>
#include <vector>

#include "lib/hull/waterplane.h"
#include "proto/hull.pb.h"
#include "proto/rules_lpp.pb.h"

namespace orc::hull {

enum class BodyKind {
  kCanoe,   // the canoe body left by stripping (4.2.4)
  kKeel,    // the deepest stripped body
  kRudder,  // the aftmost stripped body in the aft part of the hull
  kSkeg,    // any other stripped body (skeg, fixed fin, stripped tip)
};
const char* BodyKindName(BodyKind kind);

// The part of one station that belongs to one body.
struct Piece {
  int body = 0;  // index into HullGeometry::bodies
  // Closed contour of the whole section of the piece (both sides, y to
  // starboard), for areas and moments.
  std::vector<Point2> contour;
  // The piece's share of the hull surface, for wetted areas: the closed
  // contour from the bottom centre for the canoe body; for an appendage the
  // open curve from the port root round the tip to the starboard root (its
  // root, where it meets the hull, is not wetted).
  std::vector<Point2> surface;
  bool closed_surface = false;
  // The measured offset points of its starboard half (as written, before
  // smoothing), bottom up: the bulb and wing tests and the bulb strip's
  // chord look at measured points.
  std::vector<Point2> offsets;
  // Appendage: height of its root, where its profile meets the canoe body.
  double root_z = 0;
  double bottom_z = 0;  // lowest point
  double top_z = 0;     // highest point
};

// One measured station (or a port and starboard pair at the same X).
struct SectionStation {
  double x = 0;
  int source_line = 0;  // the station record in the .OFF file
  int number = 0;       // station number in file order, 1-based
  bool paired = false;  // port and starboard measured apart
  orc::v1::StationCode code = orc::v1::STATION_CODE_NONE;
  Point2 sheer_starboard;  // y >= 0
  Point2 sheer_port;       // y <= 0
  double max_half_breadth = 0;
  // What stripping did here (for the report and the tests).
  bool clipped_whole = false;     // narrow or code 14: all appendage
  bool clipped_at_point = false;  // a left turn or code 16
  bool never_clipped = false;     // code 15
  std::vector<Piece> pieces;
};

struct Body {
  BodyKind kind = BodyKind::kCanoe;
  std::string name;  // "canoe body", "keel", "rudder", "skeg 1", ...
  int first_station = -1;
  int last_station = -1;
};

// The hull as sections split into bodies: stations in increasing X, the
// canoe body first among the bodies.
struct HullGeometry {
  std::vector<SectionStation> stations;
  std::vector<Body> bodies;
  double bmax_m = 0;  // BMAX, the maximum beam of the hull
  double loa_m = 0;

  int Count(BodyKind kind) const;
  // The stations carrying a piece of body, in order.
  std::vector<int> StationsOf(int body) const;
};

// Builds the sections of a Hull and strips the appendages off the canoe body
// (4.2.4): poke-throughs (codes 2, 8-11 or Y < 0) separate the pieces of a
// section, code 10 marks a hole inside one appendage; a section is clipped at
// the first left turn met scanning down from the sheer (unless coded 12 there)
// or at a point coded 16; a station narrower than the narrow fraction of BMAX
// goes whole to the appendages (unless coded 13; code 14 forces it; code 15
// keeps a station whole in the canoe body). Narrow stations ahead of the
// first full-width station are the stem's taper and stay in the canoe body;
// so do those behind the last full-width station when the last station has
// no breadth: the hull closes there (a pointed stern). Only a last station
// with breadth leaves a transom.
// The stripped pieces are joined into bodies where they overlap from station
// to station. Odd but usable input adds warnings ("file:line: ...").
HullGeometry BuildGeometry(const orc::v1::Hull& hull, const orc::v1::StrippingRules& rules,
                           const std::string& file, std::vector<std::string>* warnings);

// The last step of BuildGeometry: names the stripped bodies (bodies 1..,
// their stations set). The aftmost one centred in the aft part of the canoe
// body (rules.rudder_zone_aft_fraction) is the rudder, the deepest of the
// others the keel, the rest skegs numbered from forward.
void NameStrippedBodies(const orc::v1::StrippingRules& rules, HullGeometry* geometry);

}  // namespace orc::hull
