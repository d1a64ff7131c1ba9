// lpp on a 40-station hullgen yacht with a bulb keel and a rudder, with a
// boat's inputs (freeboards, inclining test, sails, a daggerboard): the time
// of one whole RunLpp, and of its parts.
//
// Measured 2026-12-17 on the shared 2-core machine (load about 8), before
// and after the flotation work (continued and extrapolated starts, Broyden
// updates of the free-trim Newton, the immersed polygon summed as it is
// clipped, wetted areas by groups of triangles): BM_RunLpp 140 -> 79 ms
// CPU; the lpp tool over the six sample boats and seven boats from the
// feed 0.176 -> 0.133 s CPU per run (instructions, callgrind: 1.39e9 ->
// 0.81e9 on 04140004O3F; what remains is half ImmersedMoments, then the
// heel and volume tables' Describe, rules loading and digests).
#include <benchmark/benchmark.h>

#include "lib/core/units.h"
#include "lib/lpp/lengths.h"
#include "lib/lpp/lpp.h"
#include "lib/lpp/stability.h"
#include "lib/offsets/hullgen.h"
#include "lib/rules/rules.h"

namespace {

// A station midway between stations i and i + 1, which have as many points.
void InsertMidStation(orc::v1::Hull* hull, int i) {
  const orc::v1::Station& a = hull->stations(i);
  const orc::v1::Station& b = hull->stations(i + 1);
  orc::v1::Station mid = a;
  mid.set_x_m(0.5 * (a.x_m() + b.x_m()));
  mid.set_code(orc::v1::STATION_CODE_NONE);
  for (int k = 0; k < mid.points_size(); ++k) {
    mid.mutable_points(k)->set_y_m(0.5 * (a.points(k).y_m() + b.points(k).y_m()));
    mid.mutable_points(k)->set_z_m(0.5 * (a.points(k).z_m() + b.points(k).z_m()));
  }
  auto* stations = hull->mutable_stations();
  stations->Add(std::move(mid));
  for (int k = stations->size() - 1; k > i + 1; --k) stations->SwapElements(k, k - 1);
  hull->mutable_header()->set_nst(hull->stations_size());
}

const orc::offsets::HullgenResult& Yacht() {
  static const orc::offsets::HullgenResult result = [] {
    orc::offsets::HullgenOptions o;
    o.loa_m = 12;
    o.lwl_m = 10.8;
    o.beam_m = 3.7;
    o.canoe_draft_m = 0.42;
    o.displacement_kg = 5600;
    o.keel = orc::offsets::KeelType::kBulb;
    o.draft_m = 2.5;
    o.freeboard_bow_m = 1.15;
    o.freeboard_stern_m = 0.85;
    orc::offsets::HullgenResult r = orc::offsets::GenerateHull(o);
    // hullgen's Appendix A spacing gives this yacht 38 stations: two more in
    // the forebody's canoe-only stations make the 40 of the issue.
    for (int added = 0, i = 1; added < 2 && i + 1 < r.hull.stations_size(); ++i) {
      const auto& a = r.hull.stations(i);
      const auto& b = r.hull.stations(i + 1);
      if (a.points_size() == b.points_size() && a.code() == orc::v1::STATION_CODE_NONE &&
          a.x_m() > 1.0) {
        InsertMidStation(&r.hull, i);
        ++added;
        ++i;
      }
    }
    return r;
  }();
  return result;
}

orc::lpp::LppInputs Inputs() {
  const auto& y = Yacht();
  orc::lpp::LppInputs in;
  in.defaults = false;
  in.source = "bench";
  in.freeboard_forward_m = y.freeboard_forward_m;
  in.freeboard_aft_m = y.freeboard_aft_m;
  in.inclining = {{100, 2.5, orc::units::Radians(1.0)}, {100, -2.5, orc::units::Radians(-1.0)}};
  in.mast_x_m = 4.2;
  in.sails.p_m = 15;
  in.sails.bas_m = 1.2;
  in.sails.mainsail_area_m2 = 45;
  in.sails.jib_area_m2 = 32;
  in.sails.spinnaker_area_m2 = 120;
  orc::lpp::DimensionedAppendageInput board;
  board.kind = orc::v1::APPENDAGE_KIND_DAGGERBOARD;
  board.x_m = 3.5;
  board.span_m = 2.0;
  board.root_chord_m = 0.35;
  board.root_thickness_m = 0.04;
  in.appendages.push_back(board);
  return in;
}

void BM_RunLpp(benchmark::State& state) {
  const auto& rules = orc::rules::DefaultRules().rules.lpp();
  const orc::lpp::LppInputs in = Inputs();
  const orc::lpp::LppOptions options;
  state.counters["stations"] = Yacht().hull.stations_size();
  for (auto _ : state) {
    benchmark::DoNotOptimize(orc::lpp::RunLpp(Yacht().hull, "bench.off", in, options, rules));
  }
}
BENCHMARK(BM_RunLpp)->Unit(benchmark::kMillisecond);

// The parts: the stripped model with its meshes, one flotation, one free-trim
// heel, one set of LSM lengths.
void BM_BuildModel(benchmark::State& state) {
  const auto& rules = orc::rules::DefaultRules().rules.lpp();
  std::vector<std::string> warnings;
  for (auto _ : state) {
    orc::lpp::HullModel model(
        orc::hull::BuildGeometry(Yacht().hull, rules.stripping(), "b", &warnings), 96);
    benchmark::DoNotOptimize(model);
  }
}
BENCHMARK(BM_BuildModel)->Unit(benchmark::kMillisecond);

void BM_Flotation(benchmark::State& state) {
  const auto& rules = orc::rules::DefaultRules().rules.lpp();
  std::vector<std::string> warnings;
  const orc::lpp::HullModel model(
      orc::hull::BuildGeometry(Yacht().hull, rules.stripping(), "b", &warnings), 96);
  orc::hull::Waterplane p = orc::hull::Waterplane::Level(0);
  p.heel_rad = 0.3;
  for (auto _ : state) benchmark::DoNotOptimize(orc::lpp::Float(model, p));
}
BENCHMARK(BM_Flotation)->Unit(benchmark::kMicrosecond);

void BM_FreeTrimHeel(benchmark::State& state) {
  const auto& rules = orc::rules::DefaultRules().rules.lpp();
  std::vector<std::string> warnings;
  const orc::lpp::HullModel model(
      orc::hull::BuildGeometry(Yacht().hull, rules.stripping(), "b", &warnings), 96);
  const orc::lpp::Flotation f = orc::lpp::Float(model, orc::hull::Waterplane::Level(0));
  const orc::lpp::Loading load{f.volume, {f.centre.x, 0, 0.1}, 1025};
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        orc::lpp::RightingArmAt(model, orc::hull::Waterplane::Level(0), load, 0.4));
  }
}
BENCHMARK(BM_FreeTrimHeel)->Unit(benchmark::kMicrosecond);

void BM_Lengths(benchmark::State& state) {
  const auto& rules = orc::rules::DefaultRules().rules.lpp();
  std::vector<std::string> warnings;
  const orc::lpp::HullModel model(
      orc::hull::BuildGeometry(Yacht().hull, rules.stripping(), "b", &warnings), 96);
  const orc::lpp::Flotation f =
      orc::lpp::Float(model, orc::hull::Waterplane::Level(0), {true, 1.0});
  for (auto _ : state)
    benchmark::DoNotOptimize(orc::lpp::ComputeLengths(model, f, 10.0, rules.lengths()));
}
BENCHMARK(BM_Lengths)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
