#include "lib/vpp/runs.h"

#include "lib/core/error.h"

namespace orc::vpp {
namespace {

using Curve = RightingMoment::Curve;

std::string Join(const std::string& a, const std::string& b) {
  return a.empty() ? b : b.empty() ? a : a + ", " + b;
}

void Require(bool present, const std::string& lpp_path, const std::string& field,
             const std::string& what) {
  if (!present) throw InputError(lpp_path + ": " + field + ": empty — expected " + what);
}

}  // namespace

std::vector<VppRun> RunsOf(const orc::v1::Boat& boat, const orc::v1::Lpp& lpp,
                           const std::string& lpp_path) {
  const bool canting = boat.movable_ballast().has_canting_keel();
  const bool tanks = boat.movable_ballast().water_ballast_size() > 0;
  bool fresh = false;
  for (const auto& t : boat.movable_ballast().water_ballast())
    fresh |= t.kind() == orc::v1::WATER_BALLAST_KIND_FRESH_WATER;
  bool boards = false;
  for (const orc::v1::Board& b : boat.appendages().boards()) boards |= b.retractable();
  bool lifting_foils = false;
  for (const orc::v1::Foil& f : boat.appendages().foils())
    lifting_foils |= f.kind() == orc::v1::FOIL_KIND_LIFTING;

  const auto& ballast = lpp.stability().movable_ballast();
  if (canting) {
    Require(ballast.curve_size() > 0, lpp_path, "stability.movable_ballast.curve",
            "the ballasted righting-arm curve of 4.4.1 for a boat with a canting keel");
  }
  if (tanks) {
    const auto& wb = lpp.stability().water_ballast();
    Require(wb.heel_table_size() > 0 && wb.curve_size() > 0, lpp_path, "stability.water_ballast",
            "the heavier sailing trim with the windward tank full (3.4.4), from lpp 1.1 or later");
    if (fresh) {
      Require(wb.centreline_curve_size() > 0, lpp_path, "stability.water_ballast.centreline_curve",
              "the curve with the fresh water ballast on the centreline (3.4.4)");
    }
    if (canting) {
      Require(ballast.keel_canted_curve_size() > 0, lpp_path,
              "stability.movable_ballast.keel_canted_curve",
              "the curve with the keel canted and the tanks empty (3.4.4)");
    }
  }

  // The ballast runs (3.4.1, 3.4.4), boards going down with the keel
  // canted (3.4.2, 3.4.3) or, without one, with the tank filled.
  std::vector<VppRun> runs;
  auto add = [&](const std::string& name, bool canted, bool water, bool down, Curve curve) {
    VppRun r;
    r.name = boards ? Join(name, down ? "boards down" : "boards up") : name;
    r.hydro.keel_canted = canted;
    r.hydro.boards_down = boards && down;
    r.hydro.water_ballast = water;
    r.curve = curve;
    runs.push_back(r);
  };
  const std::string empty = fresh ? "fresh water on centreline" : tanks ? "tanks empty" : "";
  const std::string full = fresh ? "fresh water to windward" : "windward tank full";
  const Curve dry = fresh ? Curve::kWaterOnCentreline : Curve::kSailing;
  if (canting) {
    const Curve canted_dry = !tanks  ? Curve::kBallastToWindward
                             : fresh ? Curve::kWaterOnCentrelineKeelCanted
                                     : Curve::kKeelCanted;
    add(Join(empty, "keel on centreline"), false, fresh, false, dry);
    add(Join(empty, "keel canted"), true, fresh, true, canted_dry);
    if (tanks) {
      add(Join(full, "keel on centreline"), false, true, false, Curve::kWaterToWindward);
      add(Join(full, "keel canted"), true, true, true, Curve::kBallastToWindward);
    }
  } else if (tanks) {
    add(empty, false, fresh, false, dry);
    add(full, false, true, true, Curve::kWaterToWindward);
  } else {
    add("", false, false, false, Curve::kSailing);
    if (boards) add("", false, false, true, Curve::kSailing);
  }

  // Foiling (3.5): every run above semi-foiling, and the first one again
  // fully foiling.
  if (lifting_foils) {
    VppRun flying = runs.front();
    flying.name = Join(flying.name, "full foiling");
    flying.hydro.full_foiling = true;
    if (runs.size() > 1 || !runs.front().name.empty()) {
      for (VppRun& r : runs) r.name = Join(r.name, "semi-foiling");
    } else {
      runs.front().name = "semi-foiling";
    }
    runs.push_back(flying);
  }
  return runs;
}

}  // namespace orc::vpp
