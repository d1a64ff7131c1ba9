#include "lib/solver/optimizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "lib/core/solve1d.h"
#include "tests/solver/toy_boat.h"

namespace orc::solver {
namespace {

using testing::ToyBoat;

// The best flat by a fine scan of the closed form (crew full to windward is
// always best here: it only adds righting moment).
double BestSpeedByScanAt(const ToyBoat& boat, double tws, double twa, double* best_flat) {
  double best = 0;
  auto scan = [&](double from, double to, double step) {
    for (double flat = from; flat <= to + 1e-12; flat += step) {
      const double v = boat.ExactSpeed(tws, twa, flat, 1.0);
      if (v > best) {
        best = v;
        *best_flat = flat;
      }
    }
  };
  scan(0.3, 1.0, 1e-3);
  scan(std::max(0.3, *best_flat - 1e-3), std::min(1.0, *best_flat + 1e-3), 1e-6);
  return best;
}
double BestSpeedByScan(const ToyBoat& boat, double tws, double* best_flat) {
  return BestSpeedByScanAt(boat, tws, 0.8, best_flat);
}

TEST(Optimizer, FindsTheBestTrimOfTheClosedForm) {
  ToyBoat boat;
  for (double tws : {2.0, 5.0, 8.0, 12.0}) {
    double flat = 0;
    const double exact = BestSpeedByScan(boat, tws, &flat);
    Optimum o = MaximizeSpeed(boat, {tws, 0.8});
    ASSERT_TRUE(o.ok()) << tws;
    // The scan's 1e-6 step in flat bounds its speed error to ~1e-11 near the
    // optimum; the SQP ends with steps below 1e-8 of the scaled variables.
    EXPECT_TRUE(o.optimal) << tws;
    EXPECT_NEAR(o.equilibrium.motion.speed_ms, exact, 1e-7) << tws;
    if (flat < 0.999) {
      EXPECT_NEAR(o.controls[0], flat, 2e-3) << tws;
    }
    EXPECT_NEAR(o.controls[1], 1.0, 1e-3) << tws;  // crew to windward
  }
}

TEST(Optimizer, DepowersAnOverpoweredBoatUntilItBalances) {
  ToyBoat boat;
  boat.k = 6000;  // at full power it heels past MaxHeel in 6 m/s of wind
  std::vector<double> full{1.0, 1.0};
  ASSERT_EQ(SolveEquilibrium(boat, {6, 0.8}, full, {2, 0.5}).status,
            EquilibriumStatus::kOverpowered);
  Optimum o = MaximizeSpeed(boat, {6, 0.8});
  ASSERT_TRUE(o.ok()) << StatusName(o.equilibrium.status);
  EXPECT_LT(o.controls[0], 1.0);
}

// A boat the model calls unsailable past a heel (as vpp-solve's beyond
// vpp.max_leeway_deg): every balanced state here heels more, so there is
// no optimum. The cold start's full-power equilibrium, the answer of last
// resort, was once reported as one (a real boat's beat at 33 deg of leeway).
class StallingBoat : public ToyBoat {
 public:
  std::string Unsailable(const Wind&, const Motion& m, std::span<const double>) const override {
    return m.heel_rad > 0.1 ? "stalled" : "";
  }
};

TEST(Optimizer, AStateTheModelCallsUnsailableIsNeverAnOptimum) {
  StallingBoat boat;
  std::vector<double> full{1.0, 1.0};
  const Equilibrium e = SolveEquilibrium(boat, {8, 0.8}, full, {2, 0.5});
  ASSERT_TRUE(e.ok()) << StatusName(e.status);  // balanced, but stalled
  ASSERT_GT(e.motion.heel_rad, 0.1);
  const Optimum o = MaximizeSpeed(boat, {8, 0.8});
  EXPECT_FALSE(o.ok()) << o.equilibrium.motion.heel_rad;
  EXPECT_FALSE(o.optimal);
  EXPECT_EQ(o.unsailable, "stalled");
}

TEST(Optimizer, WarmStartIsCheaperAndAgrees) {
  ToyBoat boat;
  Optimum cold = MaximizeSpeed(boat, {8, 0.80});
  Optimum near = MaximizeSpeed(boat, {8, 0.82});
  Optimum warm = MaximizeSpeed(boat, {8, 0.82}, &cold);
  EXPECT_NEAR(warm.equilibrium.motion.speed_ms, near.equilibrium.motion.speed_ms, 1e-6);
  EXPECT_LT(warm.evaluations, near.evaluations);
}

// The same optimum to 1e-6 relative from cold, from a neighbour at
// another angle and from one at another wind speed, so a certificate does
// not move with the search's start.
TEST(Optimizer, TheOptimumDoesNotDependOnTheStart) {
  ToyBoat boat;
  const Optimum cold = MaximizeSpeed(boat, {9, 0.9});
  ASSERT_TRUE(cold.optimal);
  for (const Wind& other : {Wind{9, 0.6}, Wind{9, 1.4}, Wind{4, 0.9}, Wind{14, 0.9}}) {
    const Optimum from = MaximizeSpeed(boat, other);
    const Optimum warm = MaximizeSpeed(boat, {9, 0.9}, &from);
    ASSERT_TRUE(warm.optimal) << other.tws_ms << " " << other.twa_rad;
    EXPECT_NEAR(warm.equilibrium.motion.speed_ms, cold.equilibrium.motion.speed_ms,
                1e-6 * cold.equilibrium.motion.speed_ms);
  }
}

// A boat whose drag is least at a heel of 0.15 rad, with a crew that can sit
// to leeward (crew in [-1, 1]): in light air the optimiser heels it there.
class HeelingBoat : public ToyBoat {
 public:
  double best_heel = 0.15, penalty = 3;
  HeelingBoat() {
    controls_ = {ControlSpec{"flat", 0.3, 1.0, 1.0, 1e-5, 0.3, {}},
                 ControlSpec{"crew", -1.0, 1.0, 1.0, 1e-5, 1.0, {}}};
  }
  const std::vector<ControlSpec>& Controls() const override { return controls_; }
  Residuals Evaluate(const Wind& wind, const Motion& m, std::span<const double> u) const override {
    Residuals out = ToyBoat::Evaluate(wind, m, u);
    const double dh = m.heel_rad - best_heel;
    out.drive_n -= b * m.speed_ms * m.speed_ms * penalty * dh * dh;
    return out;
  }

 private:
  std::vector<ControlSpec> controls_;
};

TEST(Optimizer, TheCrewSitsToLeewardForTheBestHeelInLightAir) {
  HeelingBoat boat;
  const Wind wind{1.5, 0.9};
  const Optimum o = MaximizeSpeed(boat, wind);
  ASSERT_TRUE(o.optimal) << StatusName(o.equilibrium.status);
  // Thrust falls with cos^2(heel) while drag is least at best_heel: the
  // best heel is a little below it. A scan over heel (the crew balances any
  // heel it can) finds it.
  double best_v = 0, best_h = 0;
  for (double h = 0; h <= 0.3; h += 1e-5) {
    const double q = wind.tws_ms * wind.tws_ms, cos2 = std::pow(std::cos(h), 2);
    const double v =
        std::sqrt(boat.a * q * cos2 * boat.Drive(wind.twa_rad) /
                  (boat.b * (1 + boat.penalty * (h - boat.best_heel) * (h - boat.best_heel))));
    const double crew = (boat.c * q * cos2 - boat.k * std::sin(h)) / (boat.r * std::cos(h));
    if (crew >= -1 && crew <= 1 && v > best_v) {
      best_v = v;
      best_h = h;
    }
  }
  EXPECT_NEAR(o.equilibrium.motion.speed_ms, best_v, 1e-7);
  EXPECT_NEAR(o.equilibrium.motion.heel_rad, best_h, 1e-4);
  EXPECT_LT(o.controls[1], 0);  // to leeward
  EXPECT_DOUBLE_EQ(o.controls[0], 1.0);
}

// A foil's lift both cuts the drag and rights the boat (a DSS downwind):
// drive a q cos^2(phi) - b v^2 (1 - 0.3 foil), heeling moment c q cos^2(phi),
// righting moment k sin(phi) + crew r cos(phi) + g foil v^2 cos(phi), crew
// in [-1, 1] with its leeward end at -1. Heeled, more lift brings the heel to
// zero and then needs the crew to leeward to keep the moments balanced, so
// the heeled problem ends with the crew at -1 and the lift short of its
// largest (here 0.728, 5.65 m/s); the boat sails upright with moment to
// spare at the largest lift, faster: sqrt(a q / (0.7 b)).
class LiftingFoilBoat : public BoatModel {
 public:
  double a = 40, b = 40, c = 100, k = 20000, r = 1000, g = 150;
  LiftingFoilBoat() {
    controls_ = {ControlSpec{"crew", -1.0, 1.0, 1.0, 1e-6, 1.0, {}, true},
                 ControlSpec{"foil", 0.0, 1.0, 0.0, 1e-6, 0.0, {}}};
  }
  const std::vector<ControlSpec>& Controls() const override { return controls_; }
  Residuals Evaluate(const Wind& wind, const Motion& m, std::span<const double> u) const override {
    const double q = wind.tws_ms * wind.tws_ms, cos2 = std::pow(std::cos(m.heel_rad), 2);
    const double v2 = m.speed_ms * m.speed_ms;
    return {a * q * cos2 - b * v2 * (1 - 0.3 * u[1]),
            c * q * cos2 -
                (k * std::sin(m.heel_rad) + (u[0] * r + g * u[1] * v2) * std::cos(m.heel_rad))};
  }
  double ForceScale(const Wind&) const override { return 1000; }
  double MomentScale(const Wind&) const override { return k; }
  double MaxHeel() const override { return 1.2; }
  double MaxSpeed() const override { return 30; }
  void Describe(const Wind&, const Motion&, std::span<const double>,
                orc::v1::PolarPoint*) const override {}

 private:
  std::vector<ControlSpec> controls_;
};

TEST(Optimizer, AHeeledOptimumHeldAtZeroHeelByTheCrewToLeewardGoesOnUpright) {
  LiftingFoilBoat boat;
  const Wind wind{5.0, 2.3};
  const Optimum o = MaximizeSpeed(boat, wind);
  ASSERT_TRUE(o.ok()) << StatusName(o.equilibrium.status);
  const double q = wind.tws_ms * wind.tws_ms;
  // The closed form of the upright optimum; 1e-6 m/s is the SQP's
  // resolution of the speed here.
  EXPECT_NEAR(o.equilibrium.motion.speed_ms, std::sqrt(boat.a * q / (0.7 * boat.b)), 1e-6);
  EXPECT_TRUE(o.upright);
  EXPECT_NEAR(o.controls[1], 1.0, 1e-6);
}

// The VMG objective with the angle free gives the best v cos(TWA) of a fine
// scan of the closed form.
TEST(Optimizer, BeatAndRunVmgWithTheAngleFree) {
  ToyBoat boat;
  for (double tws : {4.0, 10.0}) {
    // Nested golden sections (both unimodal) to 1e-10.
    auto best_speed = [&](double twa) {
      return MaximizeGolden([&](double flat) { return boat.ExactSpeed(tws, twa, flat, 1.0); }, 0.3,
                            1.0, 1e-10)
          .f;
    };
    const Max1D exact = MaximizeGolden([&](double twa) { return best_speed(twa) * std::cos(twa); },
                                       0.4, 1.2, 1e-10);
    const double beat = exact.f, beat_twa = exact.x;
    const Optimum o = Optimize(boat, {{tws, 0.8}, Objective::kBeatVmg, 0.4, 1.2}, boat.Controls());
    ASSERT_TRUE(o.optimal);
    // VMG is flat at its optimum: 1e-7 relative in VMG, ~1e-3 rad in angle.
    EXPECT_NEAR(o.equilibrium.motion.speed_ms * std::cos(o.twa_rad), beat, 1e-7 * beat);
    EXPECT_NEAR(o.twa_rad, beat_twa, 1e-3);
  }
}

// A toy whose heel costs drag (as HeelingBoat, upright best), so that in a
// breeze the best flat lies inside its range, with a breakpoint of flat.
class KinkedBoat : public ToyBoat {
 public:
  double penalty = 1.5;
  Residuals Evaluate(const Wind& wind, const Motion& m, std::span<const double> u) const override {
    Residuals out = ToyBoat::Evaluate(wind, m, u);
    out.drive_n -= b * m.speed_ms * m.speed_ms * penalty * m.heel_rad * m.heel_rad;
    return out;
  }
};

// The fastest equilibrium over a fine grid of flat, the crew to windward.
double BestByGrid(const BoatModel& boat, const Wind& wind) {
  double best = 0;
  for (double flat = 0.3; flat <= 1.0 + 1e-12; flat += 1e-3) {
    const Equilibrium e = SolveEquilibrium(boat, wind, std::vector<double>{flat, 1.0}, {2, 0.3});
    if (e.ok()) best = std::max(best, e.motion.speed_ms);
  }
  return best;
}

// A neighbour solved on one side of a breakpoint (Optimum::side) starts the
// next problem on that side: the optimum is the same as from cold (to 1e-6
// relative, the optimiser's tolerance on speed) whether it lies on that
// side, on the other or on the breakpoint, and cheaper where it stays on
// the side. The cold optimum is checked against a grid of flat (to 1e-5:
// the grid's step of 1e-3 in flat, at a smooth maximum).
TEST(Optimizer, ANeighboursSideOfABreakpointIsSolvedFirst) {
  KinkedBoat boat;
  boat.SetKink(0.7, 0.2);
  const double twa = 0.8;
  std::set<int> where;  // -1 below the breakpoint, 0 on it, 1 above
  for (double tws : {4.0, 5.0, 5.5, 6.0, 7.0, 8.0, 10.0, 12.0}) {
    const Optimum cold = MaximizeSpeed(boat, {tws, twa});
    ASSERT_TRUE(cold.ok()) << tws;
    const double best = cold.equilibrium.motion.speed_ms;
    EXPECT_GE(best, BestByGrid(boat, {tws, twa}) * (1 - 1e-5)) << tws;
    const double flat = cold.controls[0];
    where.insert(std::fabs(flat - 0.7) < 1e-4 ? 0 : flat < 0.7 ? -1 : 1);
    for (bool above : {false, true}) {
      std::vector<ControlSpec> side = boat.Controls();
      (above ? side[0].lower : side[0].upper) = 0.7;
      Optimum from = MaximizeSpeed(boat, {tws - 0.5, twa}, side);
      ASSERT_TRUE(from.ok()) << tws;
      from.side = side;
      const Optimum warm = MaximizeSpeed(boat, {tws, twa}, &from);
      ASSERT_TRUE(warm.ok()) << tws << (above ? " above" : " below");
      EXPECT_NEAR(warm.equilibrium.motion.speed_ms, best, 1e-6 * best)
          << tws << (above ? " above" : " below");
      const bool inside = above ? flat > 0.7 + 1e-4 : flat < 0.7 - 1e-4;
      if (inside) {
        EXPECT_LT(warm.evaluations, cold.evaluations) << tws;
      }
    }
  }
  EXPECT_EQ(where, (std::set<int>{-1, 0, 1}))
      << "the winds must put the optimum on each side and on the breakpoint";
}

// The optimum of each side of the breakpoint solved alone, the better of
// the two: the truth the optimiser must find on the whole range.
double BestOfBothSides(const KinkedBoat& boat, double at, const Wind& wind) {
  double best = 0;
  for (bool above : {false, true}) {
    std::vector<ControlSpec> side = boat.Controls();
    (above ? side[0].lower : side[0].upper) = at;
    side[0].breakpoints.clear();
    const Optimum o = MaximizeSpeed(boat, wind, side);
    if (o.ok()) best = std::max(best, o.equilibrium.motion.speed_ms);
  }
  return best;
}

// A neighbour solved on the whole range (no side recorded) on the other
// side of the kink: the SQP crosses it, the step across teaches its
// Hessian a curvature the forces do not have, and it used to claim
// convergence a hair past the breakpoint (flat within 1e-5 of it) short of
// the optimum by up to 1.5e-3 of the speed. Ended at the breakpoint, each
// side is solved: the same speed as the better side's optimum, to 1e-6
// relative (the optimiser's tolerance on speed).
TEST(Optimizer, AnOptimumEndedAtABreakpointIsCheckedOnBothSides) {
  struct Case {
    double penalty, at, slope, tws, from_tws;
  };
  for (const Case& k : {Case{1.5, 0.7, 0.1, 6.5, 6.0}, Case{3.0, 0.8, 0.2, 5.25, 4.75},
                        Case{1.5, 0.6, 0.2, 7.75, 6.75}, Case{0.5, 0.7, 0.1, 8.25, 9.25}}) {
    KinkedBoat boat;
    boat.penalty = k.penalty;
    boat.SetKink(k.at, k.slope);
    const Wind wind{k.tws, 0.8};
    const double best = BestOfBothSides(boat, k.at, wind);
    Optimum from = MaximizeSpeed(boat, {k.from_tws, 0.8});
    ASSERT_TRUE(from.ok()) << k.tws;
    from.side.clear();
    const Optimum warm = MaximizeSpeed(boat, wind, &from);
    const Optimum cold = MaximizeSpeed(boat, wind);
    ASSERT_TRUE(warm.ok() && cold.ok()) << k.tws;
    EXPECT_NEAR(warm.equilibrium.motion.speed_ms, best, 1e-6 * best) << k.tws;
    EXPECT_NEAR(cold.equilibrium.motion.speed_ms, best, 1e-6 * best) << k.tws;
  }
}

// Genuinely bimodal: with the drive falling steeply below the kink, the
// speed has a local optimum inside the range below it (a low flat) and one
// on the kink itself, 6e-4 faster. The SQP from full power crosses the
// kink and settles on the low flat; a neighbour's start may settle on
// either. OptimizerOptions::every_side solves the other side of the
// breakpoint too and takes the better: the same speed from any start, to
// 1e-6 relative (the optimiser's tolerance on speed).
TEST(Optimizer, EverySideTakesTheBetterOfTwoLocalOptima) {
  KinkedBoat boat;
  boat.SetKink(0.7, 0.3);
  const Wind wind{9.25, 0.8};
  std::vector<ControlSpec> inner = boat.Controls(), above = boat.Controls();
  inner[0].upper = 0.6;
  inner[0].start = 0.45;
  inner[0].breakpoints.clear();
  above[0].lower = 0.7;
  above[0].breakpoints.clear();
  const Optimum low = MaximizeSpeed(boat, wind, inner), high = MaximizeSpeed(boat, wind, above);
  ASSERT_TRUE(low.optimal && high.optimal);
  ASSERT_LT(low.controls[0], 0.59) << "a local optimum inside the range below the kink";
  const double best = std::max(low.equilibrium.motion.speed_ms, high.equilibrium.motion.speed_ms);
  ASSERT_GT(high.equilibrium.motion.speed_ms - low.equilibrium.motion.speed_ms, 1e-4 * best);
  OptimizerOptions options;
  options.every_side = true;
  std::vector<Optimum> starts{Optimum(), low, high};
  for (double tws : {8.25, 8.75, 9.75, 10.25}) starts.push_back(MaximizeSpeed(boat, {tws, 0.8}));
  for (Optimum& s : starts) {
    s.side.clear();
    const Optimum o = MaximizeSpeed(boat, wind, s.ok() ? &s : nullptr, options);
    ASSERT_TRUE(o.ok());
    EXPECT_NEAR(o.equilibrium.motion.speed_ms, best, 1e-6 * best) << s.controls.size();
  }
}

// A kink of the drag in heel where its growth drops (the keel root meeting
// the wave's trough, eqs 6.41-6.44) holds an optimum on either side: here
// at 0.388 rad, flat 0.53, and at 0.417 rad, flat 0.57, 0.8 % faster (the
// toy's closed form, checked on a grid of flat by hand). From the slower
// one, a neighbour's continuation stays there unless the model reports the
// kink: the optimiser then solves the other side too, and finds the faster
// to 1e-6 relative (its tolerance on speed).
TEST(Optimizer, AnOptimumAcrossAKinkOfTheDragInHeelIsFound) {
  ToyBoat boat;
  boat.heel_kink_at = 0.40;
  boat.heel_kink_drop = 6;
  boat.heel_curvature = 200;
  boat.heel_centre = 0.40 - 0.0215;
  const Wind wind{5, 1.2};
  std::vector<ControlSpec> below = boat.Controls(), above = boat.Controls();
  below[0].upper = 0.54;
  below[0].start = 0.5;
  above[0].lower = 0.56;
  const Optimum low = MaximizeSpeed(boat, wind, below), high = MaximizeSpeed(boat, wind, above);
  ASSERT_TRUE(low.optimal && high.optimal);
  ASSERT_LT(low.equilibrium.motion.heel_rad, boat.heel_kink_at);
  ASSERT_LT(low.controls[0], 0.535) << "a local optimum inside the side below the kink";
  ASSERT_GT(high.controls[0], 0.565) << "a local optimum inside the side above the kink";
  const double best = high.equilibrium.motion.speed_ms;
  ASSERT_GT(best - low.equilibrium.motion.speed_ms, 5e-3 * best);
  EXPECT_NEAR(best, boat.ExactSpeed(wind.tws_ms, wind.twa_rad, high.controls[0], 1), 1e-6 * best);

  boat.hide_heel_kink = true;
  const Optimum stays = MaximizeSpeed(boat, wind, &low);
  ASSERT_TRUE(stays.ok());
  EXPECT_LT(stays.equilibrium.motion.speed_ms, (1 - 1e-3) * best) << "the test can fail";
  boat.hide_heel_kink = false;
  const Optimum o = MaximizeSpeed(boat, wind, &low);
  ASSERT_TRUE(o.optimal);
  EXPECT_NEAR(o.equilibrium.motion.speed_ms, best, 1e-6 * best);
  EXPECT_GT(o.equilibrium.motion.heel_rad, boat.heel_kink_at);
}

// HeelingBoat running, its drive with a corner at an angle (as the sail
// coefficients' tables interpolated linearly in the apparent wind angle
// have at their rows): the run VMG optimum lies on the corner, where the
// SQP may stall. A stalled heeled answer, the crew to leeward, used to
// lose to the upright problem's answer whenever the cold start's
// equilibrium (the crew to windward) was upright: 2.4 % slower, from some
// seeds only. From every seed the same VMG to 1e-5 relative (the SQP ends
// at the corner within its step tolerance), heeled.
class CorneredRunBoat : public HeelingBoat {
 public:
  double corner_twa = 2.7, corner = 0.3;
  Residuals Evaluate(const Wind& wind, const Motion& m, std::span<const double> u) const override {
    Residuals out = HeelingBoat::Evaluate(wind, m, u);
    const double q = wind.tws_ms * wind.tws_ms, cos2 = std::pow(std::cos(m.heel_rad), 2);
    out.drive_n -=
        a * q * cos2 * u[0] * Drive(wind.twa_rad) * corner * std::fabs(wind.twa_rad - corner_twa);
    return out;
  }
};

TEST(Optimizer, TheRunVmgHeeledByTheCrewDoesNotDependOnTheSeed) {
  CorneredRunBoat boat;
  const double tws = 1.5;
  ASSERT_EQ(SolveEquilibrium(boat, {tws, 2.7}, std::vector<double>{1.0, 1.0}, {1, 0.1}).status,
            EquilibriumStatus::kUpright);
  std::vector<double> vmg;
  for (double seed_twa = 2.2; seed_twa <= 3.05; seed_twa += 0.1) {
    const Optimum seed = MaximizeSpeed(boat, {tws, seed_twa});
    ASSERT_TRUE(seed.ok()) << seed_twa;
    const Optimum o =
        Optimize(boat, {{tws, seed_twa}, Objective::kRunVmg, 2.0, 3.14}, boat.Controls(), &seed);
    ASSERT_TRUE(o.ok()) << seed_twa;
    EXPECT_FALSE(o.upright) << seed_twa;
    EXPECT_GT(o.equilibrium.motion.heel_rad, 0.05) << seed_twa;
    vmg.push_back(-o.equilibrium.motion.speed_ms * std::cos(o.twa_rad));
  }
  const auto [lo, hi] = std::minmax_element(vmg.begin(), vmg.end());
  EXPECT_LT(*hi - *lo, 1e-5 * *hi);
}

TEST(Optimizer, RespectsNarrowerBounds) {
  ToyBoat boat;
  std::vector<ControlSpec> bounds = boat.Controls();
  bounds[0].lower = 0.95;  // e.g. Flat_MIN of 5.1.3
  Optimum o = MaximizeSpeed(boat, {12, 0.8}, bounds);
  EXPECT_GE(o.controls[0], 0.95);
}

// The evaluations an optimum reports are the model's calls, where the
// optimiser reuses what it has: the state each SQP ended at, and the cold
// starts of a verdict reached in both modes (no drive closer than the toy's
// twa0, from a neighbour sailed upright: upright first, then heeled), or
// on a side and on the whole range, or on both sides of a breakpoint.
TEST(Optimizer, TheEvaluationsReportedAreTheModelsCalls) {
  KinkedBoat boat;
  boat.SetKink(0.7, 0.3);
  testing::CountedModel counted(boat);
  OptimizerOptions every_side;
  every_side.every_side = true;
  // The crew kept to windward: in light air the toy then sails upright.
  std::vector<ControlSpec> to_windward = boat.Controls();
  to_windward[1].lower = 1.0;
  auto expect_counted = [&](std::span<const ControlSpec> bounds, const Wind& wind,
                            const Optimum* start, const OptimizerOptions& options) {
    counted.calls = 0;
    const Optimum o = MaximizeSpeed(counted, wind, bounds, start, options);
    EXPECT_EQ(o.evaluations, counted.calls) << StatusName(o.equilibrium.status) << " at TWS "
                                            << wind.tws_ms << ", TWA " << wind.twa_rad;
    return o;
  };
  for (std::span<const ControlSpec> bounds :
       {std::span<const ControlSpec>(boat.Controls()), std::span<const ControlSpec>(to_windward)}) {
    for (double tws : {1.0, 5.0, 6.0, 9.25, 12.0}) {
      const Optimum cold = expect_counted(bounds, {tws, 0.8}, nullptr, every_side);
      ASSERT_TRUE(cold.ok()) << tws;
      expect_counted(bounds, {tws, 0.9}, &cold, every_side);
      const Optimum verdict = expect_counted(bounds, {tws, 0.2}, &cold, {});
      EXPECT_EQ(verdict.equilibrium.status, EquilibriumStatus::kNoDrive) << tws;
    }
  }
  EXPECT_TRUE(MaximizeSpeed(boat, {1.0, 0.8}, to_windward).upright)
      << "a verdict's neighbour must be sailed upright";
}

}  // namespace
}  // namespace orc::solver
