#include "lib/offsets/hullgen.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "lib/core/error.h"
#include "lib/core/solve1d.h"
#include "lib/core/text.h"
#include "lib/core/units.h"
#include "lib/offsets/hullgen_bodies.h"
#include "lib/offsets/hullgen_integrals.h"
#include "lib/offsets/off_parser.h"

namespace orc::offsets {
namespace {

using hullgen::Body;

// Stations inside an appendage are set this far in from a profile vertex, so
// that the station cuts the appendage instead of grazing it.
constexpr double kVertexInset = 0.002;  // m
// Stations closer than this are merged.
constexpr double kMinStationGap = 0.003;  // m
// Offsets closer than this along Z are merged.
constexpr double kMinPointGap = 0.001;  // m
// Y of the marker point in a poke-through gap: below -0.3 ft, as Appendix A
// describes poke-throughs.
constexpr double kPokeThroughY = -0.1;  // m

struct Yacht {
  HullgenOptions options;
  hullgen::CanoeShape canoe;
  std::vector<std::unique_ptr<Body>> appendages;
  std::vector<double> vertex_stations;  // appendage profile vertices, DWL ends, widest section
  // The appendages' shapes, for their wetted surface: each foil with the
  // part of its span that is outside the hull.
  struct WettedFoil {
    hullgen::FoilShape shape;
    double z_bottom, z_top;
    int copies;
  };
  std::vector<WettedFoil> foils;
  std::optional<hullgen::BulbShape> bulb;
};

std::string Range(const char* name, double value, const char* expected) {
  return std::string(name) + " " + FormatNumber(value) + " — expected " + expected;
}

// Highest keel-line point along [x0, x1]: a foil root must reach above it to
// meet the canoe body without a gap.
double HighestKeel(const hullgen::CanoeShape& canoe, double x0, double x1) {
  double z = -1e9;
  for (int i = 0; i <= 20; ++i) z = std::max(z, canoe.KeelZ(x0 + (x1 - x0) * i / 20.0));
  return z;
}

Yacht BuildYacht(const HullgenOptions& o) {
  Yacht y;
  y.options = o;
  hullgen::CanoeShape& c = y.canoe;
  c.loa = o.loa_m;
  c.lwl = o.lwl_m;
  c.bow_overhang = *o.bow_overhang_m;
  c.beam = o.beam_m;
  c.canoe_draft = o.canoe_draft_m;
  c.freeboard_bow = o.freeboard_bow_m;
  c.freeboard_stern = o.freeboard_stern_m;
  c.max_beam_position = o.max_beam_position;
  c.transom_beam_fraction = o.transom_beam_fraction;
  c.transom_height = o.transom_height_m;
  c.transom_immersion = o.transom_immersion_m;
  c.keel_line_exponent = o.keel_line_exponent;
  c.points = o.points_per_station;
  // lpp finds the waterline's ends between stations: a station on each end
  // of the DWL puts them where they are. A station at the widest section
  // makes the offsets' maximum beam the beam.
  for (double x : {c.bow_overhang, c.bow_overhang + c.lwl, c.max_beam_position * c.loa}) {
    y.vertex_stations.push_back(x);
  }
  if (o.keel != KeelType::kNone) {
    hullgen::FoilShape fin;
    fin.x_le = *o.keel_x_m;
    fin.root_chord = *o.keel_root_chord_m;
    fin.tip_chord = *o.keel_tip_chord_m;
    fin.sweep_rad = units::Radians(o.keel_sweep_deg);
    fin.thickness_ratio = o.keel_thickness_ratio;
    fin.z_root = y.canoe.KeelZ(fin.x_le + 0.5 * fin.root_chord);
    fin.z_top = HighestKeel(y.canoe, fin.x_le, fin.x_le + fin.root_chord) + 0.03;
    fin.z_tip = o.keel == KeelType::kBulb ? -o.draft_m + 0.5 * *o.bulb_height_m : -o.draft_m;
    const double tip_le = fin.LeadingEdge(fin.z_tip), tip_te = fin.TrailingEdge(fin.z_tip);
    for (double x : {fin.x_le + kVertexInset, fin.x_le + fin.root_chord - kVertexInset,
                     tip_le + kVertexInset, tip_te - kVertexInset, fin.x_le + 0.25 * fin.root_chord,
                     fin.x_le + 0.5 * fin.root_chord, fin.x_le + 0.75 * fin.root_chord}) {
      y.vertex_stations.push_back(x);
    }
    if (o.keel == KeelType::kBulb) {
      hullgen::BulbShape bulb;
      bulb.length = *o.bulb_length_m;
      bulb.height = *o.bulb_height_m;
      bulb.width = *o.bulb_width_m;
      bulb.z_axis = fin.z_tip;
      // The fin tip's mid-chord sits just ahead of the bulb's widest section.
      bulb.x_nose = 0.5 * (tip_le + tip_te) - 0.45 * bulb.length;
      for (double x : {bulb.x_nose + kVertexInset, bulb.x_nose + 0.4 * bulb.length,
                       bulb.x_nose + bulb.length - kVertexInset}) {
        y.vertex_stations.push_back(x);
      }
      y.appendages.push_back(hullgen::MakeBulb(bulb));
      y.bulb = bulb;
    }
    // The fin is wetted from its tip (the bulb's top) to its root.
    y.foils.push_back({fin,
                       o.keel == KeelType::kBulb ? fin.z_tip + 0.5 * *o.bulb_height_m : fin.z_tip,
                       fin.z_root, 1});
    y.appendages.push_back(hullgen::MakeFoil(fin));
  }
  if (o.rudder && !o.twin_rudders) {
    hullgen::FoilShape rudder;
    rudder.x_le = *o.rudder_x_m;
    rudder.root_chord = *o.rudder_root_chord_m;
    rudder.tip_chord = *o.rudder_tip_chord_m;
    rudder.sweep_rad = units::Radians(5.0);
    rudder.thickness_ratio = o.rudder_thickness_ratio;
    rudder.z_root = y.canoe.KeelZ(rudder.x_le + 0.5 * rudder.root_chord);
    rudder.z_top = HighestKeel(y.canoe, rudder.x_le, rudder.x_le + rudder.root_chord) + 0.03;
    rudder.z_tip = rudder.z_root - *o.rudder_span_m;
    for (double x : {rudder.x_le + kVertexInset, rudder.x_le + rudder.root_chord - kVertexInset,
                     rudder.LeadingEdge(rudder.z_tip) + kVertexInset,
                     rudder.TrailingEdge(rudder.z_tip) - kVertexInset}) {
      y.vertex_stations.push_back(x);
    }
    y.foils.push_back({rudder, rudder.z_tip, rudder.z_root, 1});
    y.appendages.push_back(hullgen::MakeFoil(rudder));
  }
  if (o.rudder && o.twin_rudders) {
    // The double-rudder line's rudders, for the wetted surface only: a
    // vertical foil of the same planform each side.
    hullgen::FoilShape twin;
    twin.x_le = *o.rudder_x_m;
    twin.root_chord = *o.rudder_root_chord_m;
    twin.tip_chord = *o.rudder_tip_chord_m;
    twin.sweep_rad = 0;
    twin.thickness_ratio = o.rudder_thickness_ratio;
    twin.z_root = 0;
    twin.z_top = 0;
    twin.z_tip = -*o.rudder_span_m;
    y.foils.push_back({twin, twin.z_tip, twin.z_root, 2});
  }
  return y;
}

// Half-breadth of the union of bodies at (x, z).
double UnionHalfBreadth(const std::vector<const Body*>& bodies, double x, double z) {
  double y = 0;
  for (const Body* b : bodies) {
    double lo, hi;
    if (b->Span(x, &lo, &hi) && z >= lo - 1e-9 && z <= hi + 1e-9) {
      y = std::max(y, b->HalfBreadth(x, z));
    }
  }
  return y;
}

std::vector<const Body*> AllBodies(const Yacht& yacht, const Body& canoe) {
  std::vector<const Body*> bodies{&canoe};
  for (const auto& a : yacht.appendages) bodies.push_back(a.get());
  return bodies;
}

// The offsets of one station, bottom up: each connected part of the section
// (bulb, fin, canoe body...) from its bottom to its top, with a poke-through
// marker in every gap between parts. The canoe body's top is the sheer.
// Where an appendage hanging from the canoe body meets it at x: the lowest
// z above the canoe's keel where the canoe is at least as wide as the
// appendage, or nothing when no appendage reaches the canoe body there.
std::optional<double> Junction(const std::vector<const Body*>& bodies, double x, double canoe_lo,
                               double canoe_hi) {
  const Body& canoe = *bodies.front();
  auto appendage = [&](double z) {
    double y = 0;
    for (size_t k = 1; k < bodies.size(); ++k) {
      double lo, hi;
      if (bodies[k]->Span(x, &lo, &hi) && z >= lo - 1e-9 && z <= hi + 1e-9) {
        y = std::max(y, bodies[k]->HalfBreadth(x, z));
      }
    }
    return y;
  };
  auto wider = [&](double z) { return canoe.HalfBreadth(x, z) >= appendage(z); };
  if (appendage(canoe_lo) <= kMinPointGap) return std::nullopt;
  // Scan up to the first z where the canoe is the wider, then bisect.
  constexpr int steps = 200;
  double below = canoe_lo;
  for (int i = 1; i <= steps; ++i) {
    const double z = canoe_lo + (canoe_hi - canoe_lo) * i / steps;
    if (!wider(z)) {
      below = z;
      continue;
    }
    double above = z;
    for (int k = 0; k < 40; ++k) {
      const double mid = 0.5 * (below + above);
      (wider(mid) ? above : below) = mid;
    }
    return above;
  }
  return std::nullopt;
}

// The offsets of one station, bottom up: each connected part of the section
// (bulb, fin, canoe body...) from its bottom to its top, with a poke-through
// marker in every gap between parts. The canoe body's top is the sheer. Where
// a fin or rudder joins the canoe body the junction is coded 16, so that
// lpp strips the appendage there whatever the angle between them.
std::vector<orc::v1::OffsetPoint> CutStation(const std::vector<const Body*>& bodies, double x) {
  struct Interval {
    double lo, hi;
    std::vector<double> z;
    bool canoe = false;
    double canoe_lo = 0, canoe_hi = 0;
  };
  std::vector<Interval> parts;
  for (size_t k = 0; k < bodies.size(); ++k) {
    Interval part;
    if (!bodies[k]->Span(x, &part.lo, &part.hi)) continue;
    part.z = bodies[k]->SampleZ(x);
    if (k == 0) {
      part.canoe = true;
      part.canoe_lo = part.lo;
      part.canoe_hi = part.hi;
    }
    parts.push_back(std::move(part));
  }
  std::sort(parts.begin(), parts.end(),
            [](const Interval& a, const Interval& b) { return a.lo < b.lo; });
  std::vector<Interval> merged;
  for (auto& part : parts) {
    if (!merged.empty() && part.lo <= merged.back().hi + kMinPointGap) {
      Interval& m = merged.back();
      m.hi = std::max(m.hi, part.hi);
      m.z.insert(m.z.end(), part.z.begin(), part.z.end());
      if (part.canoe) {
        m.canoe = true;
        m.canoe_lo = part.canoe_lo;
        m.canoe_hi = part.canoe_hi;
      }
    } else {
      merged.push_back(std::move(part));
    }
  }
  std::vector<orc::v1::OffsetPoint> points;
  Check(!merged.empty(), "hullgen: station X " + FormatNumber(x) + " misses the hull");
  auto add = [&](double z, double y, int code) {
    orc::v1::OffsetPoint p;
    p.set_z_m(std::round(z * 1e5) / 1e5);  // 0.01 mm, the file's precision
    p.set_y_m(std::round(y * 1e5) / 1e5);
    p.set_code(code);
    points.push_back(p);
  };
  for (size_t i = 0; i < merged.size(); ++i) {
    Interval& part = merged[i];
    if (i > 0) add(0.5 * (merged[i - 1].hi + part.lo), kPokeThroughY, 2);
    std::optional<double> junction;
    if (part.canoe && part.lo < part.canoe_lo - kMinPointGap) {
      junction = Junction(bodies, x, part.canoe_lo, part.canoe_hi);
    }
    std::vector<double>& z = part.z;
    z.push_back(part.lo);
    z.push_back(part.hi);
    std::sort(z.begin(), z.end());
    std::vector<double> kept;
    for (double v : z) {
      if (v < part.lo || v > part.hi) continue;
      if (junction && std::fabs(v - *junction) < kMinPointGap) continue;
      if (kept.empty() || v - kept.back() >= kMinPointGap) kept.push_back(v);
    }
    if (junction) {
      kept.insert(std::upper_bound(kept.begin(), kept.end(), *junction), *junction);
    }
    if (kept.back() < part.hi) kept.back() = part.hi;
    // A flat foil tip starts at the centreline.
    if (UnionHalfBreadth(bodies, x, kept.front()) > kMinPointGap) add(kept.front(), 0.0, 0);
    for (double v : kept)
      add(v, UnionHalfBreadth(bodies, x, v), junction && v == *junction ? 16 : 0);
    const bool top = i + 1 == merged.size();
    if (!top && points.back().y_m() > kMinPointGap) add(kept.back(), 0.0, 0);
  }
  points.back().set_code(1);  // the canoe body's sheer
  return points;
}

// The appendages as bodies.
std::vector<const Body*> AppendageBodies(const Yacht& yacht) {
  std::vector<const Body*> bodies;
  for (const auto& a : yacht.appendages) bodies.push_back(a.get());
  return bodies;
}

// Displacement of the union of the bodies below the DWL: the canoe body's
// volume in closed form plus what the appendages add outside it.
double DisplacementKg(const hullgen::CanoeShape& shape, double appendage_volume) {
  return (hullgen::IntegrateCanoe(shape).volume_m3 + appendage_volume) * units::kSeaWaterDensity;
}

double AppendageVolume(const Yacht& yacht, const hullgen::CanoeShape& shape) {
  auto canoe = hullgen::MakeCanoe(shape);
  return hullgen::AppendageVolumeOutside(AppendageBodies(yacht), *canoe, shape.loa,
                                         -yacht.options.draft_m - 0.01);
}

double AppendageWettedArea(const Yacht& yacht) {
  double area = 0;
  for (const auto& f : yacht.foils)
    area += f.copies * hullgen::FoilWettedArea(f.shape, f.z_bottom, f.z_top);
  if (yacht.bulb) area += hullgen::BulbWettedArea(*yacht.bulb);
  return area;
}

// A yacht with its section fullness fitted to the displacement target.
struct Fitted {
  Yacht yacht;
  double displacement_kg = 0;
  double wetted_surface_m2 = 0;
  double prismatic = 0;
};

// Builds the yacht of these (resolved) options and fits the section
// fullness to the displacement: displacement grows with the superellipse
// exponent, so the root is bracketed by its bounds. The appendages' share
// depends on the fullness only where they meet the hull: it is updated
// between fits until the fullness settles. Empty, with the reachable range
// in why, when the target lies outside it.
std::optional<Fitted> FitDisplacement(const HullgenOptions& o, std::string* why) {
  Fitted f{BuildYacht(o)};
  hullgen::CanoeShape shape = f.yacht.canoe;
  constexpr double lo = 1.0, hi = 12.0;
  shape.fullness = 2.0;
  double appendages = AppendageVolume(f.yacht, shape);
  for (int round = 0; round < 5; ++round) {
    auto excess = [&](double p) {
      shape.fullness = p;
      return DisplacementKg(shape, appendages) - o.displacement_kg;
    };
    const double e_lo = excess(lo), e_hi = excess(hi);
    if (e_lo > 0 || e_hi < 0) {
      if (why) {
        *why = "displacement " + FormatNumber(o.displacement_kg) +
               " kg cannot be reached with these dimensions — expected between " +
               FormatNumber(std::round(e_lo + o.displacement_kg)) + " and " +
               FormatNumber(std::round(e_hi + o.displacement_kg)) +
               " kg (change beam, canoe draft or LWL)";
      }
      return std::nullopt;
    }
    const double previous = shape.fullness;
    const Root1D root = FindRoot(excess, lo, e_lo, hi, e_hi, 1e-7);
    shape.fullness = root.x;
    const double updated = AppendageVolume(f.yacht, shape);
    const bool settled =
        std::fabs(updated - appendages) < 1e-6 * o.displacement_kg / units::kSeaWaterDensity;
    appendages = updated;
    if (settled && round > 0 && std::fabs(previous - shape.fullness) < 1e-6) break;
  }
  f.yacht.canoe = shape;
  f.displacement_kg = DisplacementKg(shape, appendages);
  f.wetted_surface_m2 = hullgen::CanoeWettedArea(shape) + AppendageWettedArea(f.yacht);
  f.prismatic = hullgen::IntegrateCanoe(shape).Prismatic();
  return f;
}

// Fits one shape parameter (set by `apply` on a copy of the options) so
// that `measure` of the fitted yacht reaches `target`: a scan of `steps`
// values over [lo, hi] finds the bracket nearest `start`, Brent's method
// refines it. Without a bracket the reachable value nearest the target is
// kept, and note says so.
Fitted FitShape(const HullgenOptions& input, double lo, double hi, double start, double target,
                const std::function<void(double, HullgenOptions*)>& apply,
                const std::function<double(const Fitted&)>& measure, const char* what,
                std::string* note) {
  auto build = [&](double v) {
    HullgenOptions o = input;
    apply(v, &o);
    return FitDisplacement(o.Resolve(), nullptr);
  };
  constexpr int steps = 10;
  std::vector<double> vs, es;
  std::optional<Fitted> nearest;
  double nearest_error = 1e300;
  for (int i = 0; i <= steps; ++i) {
    const double v = lo + (hi - lo) * i / steps;
    HullgenOptions trial = input;
    apply(v, &trial);
    if (!trial.IsValid(nullptr)) continue;
    std::optional<Fitted> f = build(v);
    if (!f) continue;
    const double e = measure(*f) - target;
    if (std::fabs(e) < nearest_error) {
      nearest_error = std::fabs(e);
      nearest = std::move(f);
    }
    vs.push_back(v);
    es.push_back(e);
  }
  if (!nearest) {
    throw InputError("hullgen: no " + std::string(what) + " between " + FormatNumber(lo) + " and " +
                     FormatNumber(hi) + " reaches the displacement with these dimensions");
  }
  // The bracket nearest the start.
  int best = -1;
  for (size_t i = 0; i + 1 < vs.size(); ++i) {
    if ((es[i] <= 0) != (es[i + 1] <= 0) &&
        (best < 0 || std::fabs(0.5 * (vs[i] + vs[i + 1]) - start) <
                         std::fabs(0.5 * (vs[best] + vs[best + 1]) - start))) {
      best = int(i);
    }
  }
  if (best < 0) {
    *note = std::string(what) + " out of reach: target " + FormatFixed(target, 4) + ", nearest " +
            FormatNumber(std::round(measure(*nearest) * 1e4) / 1e4);
    return std::move(*nearest);
  }
  std::optional<Fitted> last;
  auto error = [&](double v) {
    last = build(v);
    return last ? measure(*last) - target : 0.0;  // inside a bracket of reachable ends
  };
  const Root1D root =
      FindRoot(error, vs[best], es[best], vs[best + 1], es[best + 1], 1e-5 * (hi - lo), 40);
  error(root.x);  // the yacht of the root itself
  if (!last) return std::move(*nearest);
  return std::move(*last);
}

std::vector<double> StationPositions(const Yacht& yacht) {
  const double loa = yacht.options.loa_m;
  std::vector<double> grid;
  for (int i = 0; i <= 6; ++i) grid.push_back(loa * i / 40.0);     // 2.5 % in the front 15 %
  for (int i = 8; i < 40; i += 2) grid.push_back(loa * i / 40.0);  // then 5 %
  grid.push_back(loa);  // exactly: loa * 40 / 40 may miss the hull by an ulp
  // Stations placed for a purpose win over a grid station too close to
  // them, except the stem and the transom.
  std::vector<double> extra;
  for (double x : yacht.vertex_stations) {
    if (x >= kMinStationGap && x <= loa - kMinStationGap) extra.push_back(x);
  }
  std::sort(extra.begin(), extra.end());
  std::vector<double> kept;
  for (double x : extra) {
    if (kept.empty() || x - kept.back() >= kMinStationGap) kept.push_back(x);
  }
  for (size_t i = 0; i < grid.size(); ++i) {
    const bool end = i == 0 || i + 1 == grid.size();
    const bool clear = std::none_of(kept.begin(), kept.end(), [&](double x) {
      return std::fabs(x - grid[i]) < kMinStationGap;
    });
    if (end || clear) kept.push_back(grid[i]);
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

}  // namespace

std::string HullgenOptions::Invalid() const {
  const HullgenOptions o = Resolve();
  const double x_fwd = *o.bow_overhang_m, x_aft = x_fwd + o.lwl_m;
  if (!(o.loa_m >= 3 && o.loa_m <= 60)) return Range("LOA", o.loa_m, "3 to 60 m");
  if (!(o.lwl_m > 0.5 * o.loa_m && o.lwl_m <= o.loa_m))
    return Range("LWL", o.lwl_m, "between LOA/2 and LOA");
  if (!(x_fwd >= 0 && x_aft <= o.loa_m + 1e-9)) {
    return Range("bow overhang", x_fwd, "between 0 and LOA - LWL");
  }
  if (!(o.beam_m > 0.15 * o.loa_m && o.beam_m < 0.6 * o.loa_m))
    return Range("beam", o.beam_m, "between 15 % and 60 % of LOA");
  if (!(o.canoe_draft_m > 0.02 && o.canoe_draft_m < 0.5 * o.beam_m)) {
    return Range("canoe draft", o.canoe_draft_m, "between 0.02 m and half the beam");
  }
  if (!(o.displacement_kg > 0)) return Range("displacement", o.displacement_kg, "> 0 kg");
  if (!(o.freeboard_bow_m > 0.1 && o.freeboard_bow_m < 0.25 * o.loa_m)) {
    return Range("bow freeboard", o.freeboard_bow_m, "between 0.1 m and LOA/4");
  }
  if (!(o.freeboard_stern_m > 0.1 && o.freeboard_stern_m < 0.25 * o.loa_m)) {
    return Range("stern freeboard", o.freeboard_stern_m, "between 0.1 m and LOA/4");
  }
  if (!(o.max_beam_position >= 0.3 && o.max_beam_position <= 0.8)) {
    return Range("max beam position", o.max_beam_position, "0.3 to 0.8 of LOA");
  }
  if (!(o.transom_beam_fraction >= 0 && o.transom_beam_fraction <= 1)) {
    return Range("transom beam fraction", o.transom_beam_fraction, "0 to 1");
  }
  if (!(o.transom_height_m >= 0 && o.transom_height_m < o.freeboard_stern_m)) {
    return Range("transom height", o.transom_height_m, "0 to the stern freeboard");
  }
  if (!(o.transom_immersion_m >= 0 && o.transom_immersion_m < o.canoe_draft_m)) {
    return Range("transom immersion", o.transom_immersion_m, "0 to the canoe draft");
  }
  if (o.transom_immersion_m > 0 && x_aft < o.loa_m - 0.01) {
    return "transom immersion " + FormatNumber(o.transom_immersion_m) +
           " with a stern overhang of " + FormatNumber(o.loa_m - x_aft) +
           " m — expected an immersed transom only where the DWL runs to the transom";
  }
  if (o.keel != KeelType::kNone) {
    if (!(o.draft_m > o.canoe_draft_m + 0.05 && o.draft_m < 0.4 * o.loa_m)) {
      return Range("draft", o.draft_m,
                   "more than the canoe draft + 0.05 m and less than 40 % of LOA");
    }
    const double root = *o.keel_root_chord_m, tip = *o.keel_tip_chord_m;
    if (!(root > 0.05 && root < 0.5 * o.lwl_m))
      return Range("keel root chord", root, "0.05 m to LWL/2");
    if (!(tip > 0.02 && tip <= 2 * root))
      return Range("keel tip chord", tip, "0.02 m to twice the root chord");
    if (!(o.keel_sweep_deg >= -10 && o.keel_sweep_deg <= 45)) {
      return Range("keel sweep", o.keel_sweep_deg, "-10 to 45 degrees");
    }
    if (!(o.keel_thickness_ratio >= 0.04 && o.keel_thickness_ratio <= 0.25)) {
      return Range("keel t/c", o.keel_thickness_ratio, "0.04 to 0.25");
    }
    if (!(*o.keel_x_m >= x_fwd && *o.keel_x_m + root <= x_aft)) {
      return Range("keel root leading edge X", *o.keel_x_m, "the root chord within the DWL length");
    }
    if (o.keel == KeelType::kBulb) {
      if (!(*o.bulb_length_m > 0.2 && *o.bulb_length_m < o.lwl_m * 0.6)) {
        return Range("bulb length", *o.bulb_length_m, "0.2 m to 60 % of LWL");
      }
      if (!(*o.bulb_height_m > 0.05 && *o.bulb_height_m < 0.8 * (o.draft_m - o.canoe_draft_m))) {
        return Range("bulb height", *o.bulb_height_m, "0.05 m to 80 % of the keel's depth");
      }
      if (!(*o.bulb_width_m > 0.05 && *o.bulb_width_m < 4 * *o.bulb_height_m)) {
        return Range("bulb width", *o.bulb_width_m, "0.05 m to 4 times its height");
      }
    }
  }
  if (o.rudder) {
    const double root = *o.rudder_root_chord_m;
    if (!(root > 0.05 && root < 0.3 * o.lwl_m))
      return Range("rudder root chord", root, "0.05 m to 30 % of LWL");
    if (!(*o.rudder_tip_chord_m > 0.02 && *o.rudder_tip_chord_m <= 2 * root)) {
      return Range("rudder tip chord", *o.rudder_tip_chord_m, "0.02 m to twice the root chord");
    }
    if (!(*o.rudder_span_m > 0.1 && *o.rudder_span_m < o.draft_m + 0.5)) {
      return Range("rudder span", *o.rudder_span_m, "0.1 m to the draft");
    }
    if (!(*o.rudder_x_m >= x_fwd && *o.rudder_x_m + root <= o.loa_m)) {
      return Range("rudder root leading edge X", *o.rudder_x_m, "the root chord within the hull");
    }
    if (!(o.rudder_thickness_ratio >= 0.04 && o.rudder_thickness_ratio <= 0.25)) {
      return Range("rudder t/c", o.rudder_thickness_ratio, "0.04 to 0.25");
    }
    if (!(o.twin_rudder_angle_deg >= 0 && o.twin_rudder_angle_deg < 60)) {
      return Range("twin rudder angle", o.twin_rudder_angle_deg, "0 to 60 degrees");
    }
  }
  if (o.wetted_surface_m2 && o.prismatic) {
    return "both a wetted-surface and a prismatic target — expected at most one";
  }
  if (o.wetted_surface_m2 &&
      !(*o.wetted_surface_m2 > 0 && *o.wetted_surface_m2 < o.loa_m * o.loa_m)) {
    return Range("wetted surface", *o.wetted_surface_m2, "> 0 and less than LOA squared");
  }
  if (o.prismatic && !(*o.prismatic > 0.3 && *o.prismatic < 0.8)) {
    return Range("prismatic coefficient", *o.prismatic, "0.3 to 0.8");
  }
  if (!(o.keel_line_exponent >= 0.5 && o.keel_line_exponent <= 5)) {
    return Range("keel line exponent", o.keel_line_exponent, "0.5 to 5");
  }
  if (!(o.points_per_station >= 6 && o.points_per_station <= 100)) {
    return Range("points per station", o.points_per_station, "6 to 100");
  }
  for (const auto* text : {&o.file_name, &o.class_name, &o.age_date}) {
    if (text->find(',') != std::string::npos)
      return "metadata " + Quote(*text) + " has a comma — expected none";
  }
  if (o.file_name.size() > 7)
    return "file name " + Quote(o.file_name) + " — expected at most 7 characters";
  if (o.class_name.size() > 24)
    return "class " + Quote(o.class_name) + " — expected at most 24 characters";
  return "";
}

bool HullgenOptions::IsValid(std::string* why) const {
  std::string problem = Invalid();
  if (why) *why = problem;
  return problem.empty();
}

HullgenOptions HullgenOptions::Resolve() const {
  HullgenOptions o = *this;
  const bool bulb = o.keel == KeelType::kBulb;
  if (!o.bow_overhang_m) o.bow_overhang_m = 0.55 * (o.loa_m - o.lwl_m);
  if (o.keel == KeelType::kNone) o.draft_m = std::max(o.draft_m, o.canoe_draft_m);
  if (!o.bulb_length_m) o.bulb_length_m = (o.type == YachtType::kCruiser ? 0.24 : 0.28) * o.lwl_m;
  if (!o.bulb_height_m) o.bulb_height_m = 0.12 * *o.bulb_length_m;
  if (!o.bulb_width_m) o.bulb_width_m = 1.2 * *o.bulb_height_m;
  if (o.type) {
    // Sized for the draft: the fin's span below the canoe body and the
    // type's aspect ratio (span / mean chord) and taper give the chords,
    // held within 6 % and 30 % of LWL.
    const YachtType t = *o.type;
    const double span =
        std::max(0.1, o.draft_m - o.canoe_draft_m - (bulb ? 0.5 * *o.bulb_height_m : 0.0));
    const double aspect = t == YachtType::kCruiser ? (bulb ? 1.8 : 1.3)
                          : t == YachtType::kRacer ? 2.6
                                                   : 3.0;
    const double taper = bulb ? 0.8 : o.keel == KeelType::kStub ? 0.9 : 0.6;
    if (!o.keel_root_chord_m) {
      // A shallow draft is a long keel, not a small one: the fin's lateral
      // area at least kMinKeelArea of the displacement volume to the 2/3.
      // Our choice, not ORC's: the smallest keels the type's aspect ratio
      // gave on the shared feed's boats were an eighth of that measure (a
      // 3.3 t boat of 1.0 m draft, whose keel stalled on the beat), against
      // a median of 0.53.
      constexpr double kMinKeelArea = 0.25;
      const double volume = o.displacement_kg / units::kSeaWaterDensity;
      const double mean_chord =
          std::max(span / aspect, kMinKeelArea * std::pow(volume, 2.0 / 3.0) / span);
      o.keel_root_chord_m =
          std::clamp(2 * mean_chord / (1 + taper), 0.06 * o.lwl_m, 0.30 * o.lwl_m);
    }
    if (!o.keel_tip_chord_m) o.keel_tip_chord_m = taper * *o.keel_root_chord_m;
    const double rudder_depth = o.draft_m - o.canoe_draft_m;
    if (!o.rudder_span_m) {
      o.rudder_span_m = std::max(0.3, (t == YachtType::kCruiser ? 0.65 : 0.8) * rudder_depth);
    }
    const double rudder_aspect = t == YachtType::kCruiser ? 2.2 : 3.0;
    if (!o.rudder_root_chord_m) {
      o.rudder_root_chord_m =
          std::clamp(2 * *o.rudder_span_m / rudder_aspect / 1.6, 0.04 * o.lwl_m, 0.12 * o.lwl_m);
    }
  }
  if (!o.keel_root_chord_m) o.keel_root_chord_m = (bulb ? 0.10 : 0.14) * o.lwl_m;
  if (!o.keel_tip_chord_m) {
    o.keel_tip_chord_m = (bulb                        ? 0.80
                          : o.keel == KeelType::kStub ? 0.90
                                                      : 0.60) *
                         *o.keel_root_chord_m;
  }
  // The keel's root sits about mid-length, a little ahead of the centre of
  // buoyancy, as on most yachts.
  if (!o.keel_x_m) o.keel_x_m = *o.bow_overhang_m + 0.45 * o.lwl_m - 0.6 * *o.keel_root_chord_m;
  if (!o.rudder_root_chord_m) o.rudder_root_chord_m = 0.07 * o.lwl_m;
  if (!o.rudder_tip_chord_m) o.rudder_tip_chord_m = 0.6 * *o.rudder_root_chord_m;
  if (!o.rudder_x_m)
    o.rudder_x_m = *o.bow_overhang_m + 0.90 * o.lwl_m - 0.25 * *o.rudder_root_chord_m;
  if (!o.rudder_span_m) o.rudder_span_m = std::max(0.3, 0.75 * (o.draft_m - o.canoe_draft_m));
  return o;
}

HullgenResult GenerateHull(const HullgenOptions& input) {
  std::string why;
  if (!input.IsValid(&why)) throw InputError("hullgen: " + why);
  HullgenResult result;
  std::optional<Fitted> fitted;
  if (input.wetted_surface_m2) {
    // Deeper canoe bodies have slacker, longer-girthed sections at the same
    // displacement: the canoe draft sets the wetted surface.
    const double top = std::min(0.45 * input.beam_m, input.draft_m - 0.06);
    fitted = FitShape(
        input, 0.03, std::max(0.04, top), input.canoe_draft_m, *input.wetted_surface_m2,
        [](double v, HullgenOptions* o) { o->canoe_draft_m = v; },
        [](const Fitted& f) { return f.wetted_surface_m2; }, "wetted surface", &result.target_note);
  } else if (input.prismatic) {
    fitted = FitShape(
        input, 0.6, 4.0, input.keel_line_exponent, *input.prismatic,
        [](double v, HullgenOptions* o) { o->keel_line_exponent = v; },
        [](const Fitted& f) { return f.prismatic; }, "prismatic coefficient", &result.target_note);
  } else {
    fitted = FitDisplacement(input.Resolve(), &why);
    if (!fitted) throw InputError("hullgen: " + why);
  }
  Yacht& yacht = fitted->yacht;
  const HullgenOptions& o = yacht.options;
  const hullgen::CanoeShape& shape = yacht.canoe;
  result.section_fullness = shape.fullness;
  result.displacement_kg = fitted->displacement_kg;
  result.wetted_surface_m2 = fitted->wetted_surface_m2;
  result.prismatic = fitted->prismatic;
  result.canoe_draft_m = o.canoe_draft_m;
  result.keel_line_exponent = o.keel_line_exponent;
  auto canoe = hullgen::MakeCanoe(shape);
  const auto bodies = AllBodies(yacht, *canoe);

  orc::v1::Hull& hull = result.hull;
  auto* h = hull.mutable_header();
  h->set_time("00:00:00");
  h->set_date("01/01/26");
  h->set_measurer("0");
  h->set_machine_code(o.imperial ? 0 : 1);
  h->set_units(o.imperial ? orc::v1::OFFSET_UNITS_FEET_HUNDREDTHS
                          : orc::v1::OFFSET_UNITS_MILLIMETRES);
  h->set_file_name(o.file_name);
  h->set_class_name(o.class_name);
  h->set_age_date(o.age_date);
  h->set_loa_m(o.loa_m);

  const std::vector<double> xs = StationPositions(yacht);
  // Freeboard stations: the stations nearest 5 % and 95 % of LOA.
  auto nearest = [&](double x) {
    return size_t(
        std::min_element(xs.begin(), xs.end(),
                         [&](double a, double b) { return std::fabs(a - x) < std::fabs(b - x); }) -
        xs.begin());
  };
  const size_t forward = nearest(0.05 * o.loa_m), aft = nearest(0.95 * o.loa_m);
  for (size_t i = 0; i < xs.size(); ++i) {
    auto* st = hull.add_stations();
    st->set_x_m(std::round(xs[i] * 1e5) / 1e5);
    st->set_side(orc::v1::STATION_SIDE_BOTH);
    st->set_code(i == forward ? orc::v1::STATION_CODE_FORWARD_FREEBOARD
                 : i == aft   ? orc::v1::STATION_CODE_AFT_FREEBOARD
                              : orc::v1::STATION_CODE_NONE);
    st->set_number(int(i) + 1);
    for (const auto& p : CutStation(bodies, xs[i])) *st->add_points() = p;
    Check(st->points_size() <= kMaxPointsPerStation, "hullgen made too many points");
    st->set_sheer_index(st->points_size() - 1);
  }
  Check(hull.stations_size() <= kMaxStations, "hullgen made too many stations");
  h->set_nst(hull.stations_size());
  result.forward_station_x_m = hull.stations(int(forward)).x_m();
  result.aft_station_x_m = hull.stations(int(aft)).x_m();
  result.freeboard_forward_m = shape.SheerZ(result.forward_station_x_m);
  result.freeboard_aft_m = shape.SheerZ(result.aft_station_x_m);
  auto* m = h->mutable_metric();
  m->set_sffp_starboard_m(result.forward_station_x_m);
  m->set_sffp_port_m(result.forward_station_x_m);
  m->set_safp_starboard_m(result.aft_station_x_m);
  m->set_safp_port_m(result.aft_station_x_m);

  if (o.rudder && o.twin_rudders) {
    // Twin rudders go in the double-rudder line: root stagger at 35 % of the
    // sheer half-breadth there, centroid at the rudder position.
    const double x_centroid = *o.rudder_x_m + 0.45 * *o.rudder_root_chord_m;
    hull.set_has_double_rudder_line(true);
    auto* r = hull.mutable_double_rudder();
    r->set_y_offset_m(std::round(0.35 * shape.SheerHalfBreadth(x_centroid) * 1e3) / 1e3);
    r->set_x_offset_m(std::round(x_centroid * 1e3) / 1e3);
    r->set_span_m(std::round(*o.rudder_span_m * 1e3) / 1e3);
    r->set_chord_root_m(std::round(*o.rudder_root_chord_m * 1e3) / 1e3);
    r->set_chord_tip_m(std::round(*o.rudder_tip_chord_m * 1e3) / 1e3);
    r->set_thickness_root_m(std::round(o.rudder_thickness_ratio * *o.rudder_root_chord_m * 1e3) /
                            1e3);
    r->set_thickness_tip_m(std::round(o.rudder_thickness_ratio * *o.rudder_tip_chord_m * 1e3) /
                           1e3);
    r->set_angle_rad(units::Radians(o.twin_rudder_angle_deg));
  }
  return result;
}

}  // namespace orc::offsets
