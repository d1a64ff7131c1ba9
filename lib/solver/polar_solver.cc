#include "lib/solver/polar_solver.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <initializer_list>
#include <map>
#include <optional>
#include <tuple>

#include "lib/core/error.h"
#include "lib/core/units.h"

namespace orc::solver {
namespace {

using orc::units::Degrees;
using orc::units::Radians;

// Angles are keyed to a thousandth of a degree so that the fine grid, the
// certificate angles and the survey's angles meet exactly.
// A dip in a run's polar below the chord of two neighbouring angles deeper
// than this (relative) is taken for a second, slower equilibrium and solved again
// (RetryDips); shallower ones are the models' own (at 1e-4 they are common
// and solving them again finds nothing better). Passes over the angles at
// most.
constexpr double kDipTolerance = 1e-3;
// A bend of the heel along the angles (its second difference) larger than
// this may be a switch between two branches of optima (RetryDips).
constexpr double kBranchHeelRad = Radians(1.5);
constexpr int kDipPasses = 4;

long Key(double twa) { return std::lround(Degrees(twa) * 1000); }
double Angle(long key) { return Radians(double(key) / 1000); }

std::span<const ControlSpec> BoundsOf(const Run& r) {
  return r.bounds.empty() ? std::span<const ControlSpec>(r.model->Controls())
                          : std::span<const ControlSpec>(r.bounds);
}

std::string PointName(const Configuration& c, const Run& r, double tws, double twa) {
  char buf[256];
  std::snprintf(buf, sizeof(buf), "%s%s%s at TWS %.1f kt, TWA %.1f deg", c.name.c_str(),
                r.name.empty() ? "" : ", run ", r.name.c_str(), units::MsToKnots(tws),
                Degrees(twa));
  return buf;
}

// The optima of one run of one configuration at one wind speed, by angle.
using RunPolar = std::map<long, Optimum>;
// A VMG optimum with the configuration and run that sail it.
using VmgWinner = std::tuple<size_t, size_t, Optimum>;

class WindSolver {
 public:
  WindSolver(const std::vector<Configuration>& configurations, const PolarOptions& options,
             double tws, std::vector<std::vector<RunPolar>>* previous, PolarSummary* summary)
      : configs_(configurations),
        options_(options),
        tws_(tws),
        previous_(*previous),
        summary_(*summary),
        solved_(configurations.size()) {
    for (size_t c = 0; c < configs_.size(); ++c) solved_[c].resize(configs_[c].runs.size());
  }

  orc::v1::WindPolar Solve() {
    // The runs with a take-off speed (full foiling, 3.5.3) after the
    // others, once one of those reaches it; checked again after the fine
    // grid, where a faster angle may reach it.
    for (size_t c = 0; c < configs_.size(); ++c) {
      for (size_t r = 0; r < configs_[c].runs.size(); ++r) {
        if (!Gated(c, r)) Survey(c, r);
      }
    }
    std::vector<std::vector<bool>> open(configs_.size());
    for (size_t c = 0; c < configs_.size(); ++c) {
      for (size_t r = 0; r < configs_[c].runs.size(); ++r) {
        open[c].push_back(!Gated(c, r) || TakenOff(c, r));
        if (Gated(c, r) && open[c][r]) Survey(c, r);
      }
    }
    for (size_t c = 0; c < configs_.size(); ++c) {
      for (size_t r = 0; r < configs_[c].runs.size(); ++r) {
        if (!open[c][r]) continue;
        for (const auto& [from, to] : CompetitiveIntervals(c, r)) Fine(c, r, from, to);
      }
    }
    for (size_t c = 0; c < configs_.size(); ++c) {
      for (size_t r = 0; r < configs_[c].runs.size(); ++r) {
        if (open[c][r] || !TakenOff(c, r)) continue;
        Survey(c, r);
        for (const auto& [from, to] : CompetitiveIntervals(c, r)) Fine(c, r, from, to);
      }
    }
    orc::v1::WindPolar wind;
    wind.set_tws_ms(tws_);
    std::optional<VmgWinner> beat;
    const bool has_beat = Vmg(Objective::kBeatVmg, wind.mutable_beat(), &beat);
    if (has_beat) FillTowardsBeat(*beat);
    const bool has_run = Vmg(Objective::kRunVmg, wind.mutable_run(), nullptr);
    for (size_t c = 0; c < configs_.size(); ++c) Write(c, wind.add_configurations());
    BestPolar(has_beat, has_run, &wind);
    // The next wind speed starts from this one's survey.
    previous_.assign(solved_.begin(), solved_.end());
    return wind;
  }

 private:
  // A configuration is not sailed where it cannot drive, or where even fully
  // de-powered it heels past the limit (a spinnaker close-hauled in a
  // breeze): those angles end its range, they are no failure.
  bool NotSailed(const Optimum& o) const {
    return o.equilibrium.status == EquilibriumStatus::kNoDrive ||
           o.equilibrium.status == EquilibriumStatus::kOverpowered;
  }

  bool Gated(size_t c, size_t r) const { return configs_[c].runs[r].takeoff_speed_ms > 0; }

  // Eq 3.18's rule (3.5.3): some run without a take-off speed reaches this
  // run's at one solved angle.
  bool TakenOff(size_t c, size_t r) const {
    const double takeoff = configs_[c].runs[r].takeoff_speed_ms;
    for (size_t o = 0; o < configs_.size(); ++o) {
      for (size_t k = 0; k < configs_[o].runs.size(); ++k) {
        if (Gated(o, k)) continue;
        for (const auto& [key, opt] : solved_[o][k]) {
          if (opt.ok() && opt.equilibrium.motion.speed_ms >= takeoff) return true;
        }
      }
    }
    return false;
  }

  // One optimum, never throwing: a model that fails is a point not converged.
  Optimum SolvePoint(size_t c, size_t r, double twa, const Optimum* start, bool every_side) {
    const Run& run = configs_[c].runs[r];
    Optimum o;
    try {
      OptimizerOptions optimizer = options_.optimizer;
      optimizer.every_side |= every_side;
      o = Optimize(*run.model, {{tws_, twa}, Objective::kSpeed, 0, 0}, BoundsOf(run), start,
                   optimizer);
      // Out of its regime (a full-foiling run that does not fly) the run
      // does not sail here: no drive of its own.
      if (o.ok() && !run.model->InRegime({tws_, twa}, o.equilibrium.motion, o.controls)) {
        o.equilibrium.status = EquilibriumStatus::kNoDrive;
        o.optimal = false;
      }
    } catch (const std::exception& e) {
      o = Optimum();
      o.twa_rad = twa;
      failure_[{c, r, Key(twa)}] = e.what();
    }
    ++summary_.points;
    summary_.evaluations += o.evaluations;
    summary_.sqp_runs += o.sqp_runs;
    solved_[c][r][Key(twa)] = o;
    return o;
  }

  // The nearest solved optimum to start from.
  const Optimum* Nearest(size_t c, size_t r, double twa) const {
    const RunPolar& p = solved_[c][r];
    const Optimum* best = nullptr;
    long distance = 0;
    for (const auto& [key, o] : p) {
      if (!o.ok()) continue;
      const long d = std::labs(key - Key(twa));
      if (!best || d < distance) {
        best = &o;
        distance = d;
      }
    }
    return best;
  }

  std::vector<double> CoarseAngles(const Configuration& cfg) const {
    std::vector<double> out;
    const double step = options_.coarse_step_rad;
    for (long k = long(std::ceil(cfg.twa_min_rad / step - 1e-9));
         k * step <= cfg.twa_max_rad + 1e-9; ++k) {
      if (k * step >= options_.beat_min_rad - 1e-9) out.push_back(k * step);
    }
    if (out.empty() || out.back() < cfg.twa_max_rad - 1e-9) out.push_back(cfg.twa_max_rad);
    return out;
  }

  // March along angles from home outward in both directions, each point
  // starting from its neighbour (angles already solved are kept); towards
  // the wind the march stops where the configuration no longer drives.
  // every_side: each point solved on both sides of a control's breakpoint
  // (the survey, so that the fine grid starts from the better side).
  void March(size_t c, size_t r, const std::vector<double>& angles, size_t home,
             const Optimum* first_start, bool every_side) {
    if (angles.empty()) return;
    auto at = [&](size_t i, const Optimum* start) {
      auto it = solved_[c][r].find(Key(angles[i]));
      if (it != solved_[c][r].end()) return it->second;
      return SolvePoint(c, r, angles[i], start ? start : Nearest(c, r, angles[i]), every_side);
    };
    const Optimum at_home = at(home, first_start);
    // The start of each step: the last optimum, moved along the line
    // through the two before it (a secant predictor; the corrector is the
    // SQP, which then needs an iteration or two fewer).
    std::optional<Optimum> before;
    Optimum last = at_home;
    auto start_for = [&](double twa, Optimum* predicted) -> const Optimum* {
      if (!last.ok()) return nullptr;
      if (!before) return &last;
      *predicted = Extrapolated(*before, last, twa);
      return predicted;
    };
    Optimum predicted;
    for (size_t i = home + 1; i < angles.size(); ++i) {
      const Optimum o = at(i, start_for(angles[i], &predicted));
      if (o.ok()) {
        if (last.ok()) before = last;
        last = o;
      }
    }
    before.reset();
    last = at_home;
    for (size_t i = home; i-- > 0;) {
      Optimum o = at(i, start_for(angles[i], &predicted));
      // A run with a take-off speed (3.5.3) may land out of its regime from
      // its neighbour's optimum where a cold start flies (foil9 at 24 kt,
      // 80 degrees): tried once before the march stops.
      if (NotSailed(o) && Gated(c, r)) o = SolvePoint(c, r, angles[i], nullptr, every_side);
      if (NotSailed(o)) break;
      if (o.ok()) {
        if (last.ok()) before = last;
        last = o;
      }
    }
  }

  // The optimum at `twa` predicted from two solved ones on a line through
  // them, no further than one and a half of their spacing; `last` itself
  // where they were solved in different ways.
  static Optimum Extrapolated(const Optimum& before, const Optimum& last, double twa) {
    Optimum out = last;
    const double spacing = last.twa_rad - before.twa_rad;
    if (before.upright != last.upright || before.controls.size() != last.controls.size() ||
        !(std::fabs(spacing) > 1e-9)) {
      return out;
    }
    const double t = std::clamp((twa - last.twa_rad) / spacing, -1.5, 1.5);
    Motion& m = out.equilibrium.motion;
    const Motion& a = before.equilibrium.motion;
    m.speed_ms = std::max(m.speed_ms + t * (m.speed_ms - a.speed_ms), 0.5 * m.speed_ms);
    m.heel_rad = std::max(m.heel_rad + t * (m.heel_rad - a.heel_rad), 0.0);
    for (size_t k = 0; k < out.controls.size(); ++k) {
      out.controls[k] += t * (last.controls[k] - before.controls[k]);
    }
    return out;
  }

  void Survey(size_t c, size_t r) {
    const Configuration& cfg = configs_[c];
    const std::vector<double> angles = CoarseAngles(cfg);
    if (angles.empty()) return;
    const double middle = 0.5 * (std::max(angles.front(), Radians(30)) + angles.back());
    size_t home = 0;
    for (size_t i = 0; i < angles.size(); ++i) {
      if (std::fabs(angles[i] - middle) < std::fabs(angles[home] - middle)) home = i;
    }
    std::optional<Optimum> start;
    if (c < previous_.size() && r < previous_[c].size()) {
      auto it = previous_[c][r].find(Key(angles[home]));
      if (it != previous_[c][r].end() && it->second.ok()) start = it->second;
    }
    // At another wind the sides of a breakpoint are compared afresh: a side
    // far slower in a lighter wind may be the faster one now (the main
    // reefed in a breeze).
    if (start) start->other_side_deficit = 0;
    March(c, r, angles, home, start ? &*start : nullptr, true);
  }

  // The configuration's best speed over its runs at an angle (0 if none).
  double BestOfRuns(size_t c, long key) const {
    double best = 0;
    for (const RunPolar& p : solved_[c]) {
      auto it = p.find(key);
      if (it != p.end() && it->second.ok())
        best = std::max(best, it->second.equilibrium.motion.speed_ms);
    }
    return best;
  }

  // The survey's speed of one run at an angle (0 if it does not sail there).
  double RunSpeed(size_t c, size_t r, long key) const {
    auto it = solved_[c][r].find(key);
    return it != solved_[c][r].end() && it->second.ok() ? it->second.equilibrium.motion.speed_ms
                                                        : 0.0;
  }

  // Angle intervals of the fine grid for one run: each step of the survey
  // with the configuration within the margin of the fastest (of all, or of
  // the non-spinnaker set) at one of its two ends and, of a configuration
  // with several runs, the run within the run margin of the configuration's
  // fastest run at one of its ends. Not necessarily the same end: where the
  // configuration becomes competitive as this run takes the lead, each
  // holds at one end only (ck15's Code 0 at 20 kt between 120 and 130
  // degrees, this run fastest from 126). Below the survey's first angle,
  // where both hold at it.
  std::vector<std::pair<double, double>> CompetitiveIntervals(size_t c, size_t r) const {
    const Configuration& cfg = configs_[c];
    const std::vector<double> angles = CoarseAngles(cfg);
    const double keep = 1 - options_.competitive_margin;
    std::vector<bool> config_near(angles.size(), false), run_near(angles.size(), false);
    for (size_t i = 0; i < angles.size(); ++i) {
      const long key = Key(angles[i]);
      const double own = BestOfRuns(c, key);
      if (!(own > 0)) continue;
      run_near[i] = cfg.runs.size() == 1 || RunSpeed(c, r, key) >= (1 - options_.run_margin) * own;
      double best_all = 0, best_set = 0;
      for (size_t o = 0; o < configs_.size(); ++o) {
        const double v = BestOfRuns(o, key);
        best_all = std::max(best_all, v);
        if (configs_[o].non_spinnaker) best_set = std::max(best_set, v);
      }
      config_near[i] = own >= keep * best_all || (cfg.non_spinnaker && own >= keep * best_set);
    }
    // Step k of the survey ends at angles[k]; step 0 is the one below angles[0].
    auto solved = [&](size_t k) {
      if (k == 0) return config_near[0] && run_near[0];
      return (config_near[k - 1] || config_near[k]) && (run_near[k - 1] || run_near[k]);
    };
    std::vector<std::pair<double, double>> out;
    for (size_t k = 0; k < angles.size(); ++k) {
      if (!solved(k)) continue;
      size_t j = k;
      while (j + 1 < angles.size() && solved(j + 1)) ++j;
      // Towards the wind the fine grid goes on below the survey's first
      // angle, as far as the configuration drives.
      out.push_back(
          {k == 0 ? std::max(cfg.twa_min_rad, options_.beat_min_rad) : angles[k - 1], angles[j]});
      k = j;
    }
    return out;
  }

  void Fine(size_t c, size_t r, double from, double to) {
    const Configuration& cfg = configs_[c];
    std::vector<long> keys;
    const double step = options_.twa_step_rad;
    for (long k = long(std::ceil(from / step - 1e-9)); k * step <= to + 1e-9; ++k)
      keys.push_back(Key(k * step));
    for (double a : options_.fixed_twa_rad) {
      if (a >= from - 1e-9 && a <= to + 1e-9) keys.push_back(Key(a));
    }
    for (long& k : keys) k = std::clamp(k, Key(cfg.twa_min_rad), Key(cfg.twa_max_rad));
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    std::vector<double> angles;
    for (long k : keys) angles.push_back(Angle(k));
    if (angles.empty()) return;
    // Start where the survey solved this run well, nearest the middle.
    size_t home = 0;
    bool found = false;
    for (size_t i = 0; i < angles.size(); ++i) {
      auto it = solved_[c][r].find(Key(angles[i]));
      if (it == solved_[c][r].end() || !it->second.ok()) continue;
      if (!found ||
          std::fabs(angles[i] - 0.5 * (from + to)) < std::fabs(angles[home] - 0.5 * (from + to))) {
        home = i;
        found = true;
      }
    }
    if (!found) return;  // the run does not sail here
    March(c, r, angles, home, nullptr, false);
    RetryInterior(c, r, angles);
    RetryDips(c, r, angles);
  }

  // A run sails on both sides of an angle, so "no drive" or "overpowered"
  // there is a false verdict of the start the march gave it (03620004VTT at
  // 24 kt: 58 deg between 56 and 60 sailed, and a gap in the polar that
  // da-nmp refuses): solved again from each sailed neighbour.
  void RetryInterior(size_t c, size_t r, const std::vector<double>& angles) {
    const RunPolar& p = solved_[c][r];
    auto sailed = [&](size_t i) {
      auto it = p.find(Key(angles[i]));
      return it != p.end() && it->second.ok();
    };
    auto retry = [&](size_t i) {
      // A verdict, or an angle never solved: the march towards the wind
      // stops at its first verdict, which may lie above angles the survey
      // sailed (03080004NUI at 20 kt: 62-64 deg below 66, 60 sailed).
      auto it = p.find(Key(angles[i]));
      if (it != p.end() && !NotSailed(it->second)) return;
      size_t lo = i, hi = i;
      while (lo > 0 && !sailed(lo)) --lo;
      while (hi + 1 < angles.size() && !sailed(hi)) ++hi;
      if (!sailed(lo) || !sailed(hi)) return;
      bool mended = false;
      for (size_t n : {i - 1, i + 1}) {
        if (!sailed(n)) continue;
        const Optimum start = p.at(Key(angles[n]));
        mended = !NotSailed(SolvePoint(c, r, angles[i], &start, false));
        if (mended) break;
      }
      // Neither neighbour's optimum leads to a balance in one step: halfway
      // first (03080004NUI at 20 kt: the main and genoa at 66 deg, reached
      // from 68 through 67; a cold start there finds no drive).
      for (size_t n : {i - 1, i + 1}) {
        if (mended || !sailed(n)) continue;
        const Optimum start = p.at(Key(angles[n]));
        const Optimum half =
            SolvePoint(c, r, Angle(Key(0.5 * (angles[n] + angles[i]))), &start, false);
        if (half.ok()) mended = !NotSailed(SolvePoint(c, r, angles[i], &half, false));
      }
    };
    // Up and down, so that a run of several is mended from either end.
    for (size_t i = 1; i + 1 < angles.size(); ++i) retry(i);
    for (size_t i = angles.size() - 1; i-- > 1;) retry(i);
  }

  // A run's speed has no dip between two neighbouring angles: an angle
  // below the chord of its neighbours is the optimum of the start the march
  // gave it, a second, slower equilibrium (dss10 at 24 kt: 10-13 kt at
  // 92-94 deg between neighbours at 19-20 kt, when the wind speeds solved
  // before it were 10 and 20 kt; foil9 at 12 kt after 11 kt, 100 deg on
  // the asymmetric: 10.49 kt between 10.48 and 10.64, the crew to leeward
  // and the foil's lift up, 0.8 % below the 10.57 of the optimum continued
  // from 102 deg). And where the heel bends sharply along the angles
  // (kBranchHeelRad) the optimum may have switched between two branches,
  // the slower of which is the start's (cb11 at 22 kt: 42 deg at 23.2 deg
  // of heel, 3.3e-3 slower than at 20.8 as at 40 deg). Such an angle is
  // solved again from its neighbours (a dip) or from the neighbour across
  // the larger step of heel (a bend), the faster optimum kept, in both
  // directions until nothing improves, so that a run of several is mended
  // from its faster end; the first and the last angle against the line
  // through their next two.
  void RetryDips(size_t c, size_t r, const std::vector<double>& angles) {
    RunPolar& p = solved_[c][r];
    auto sailed = [&](size_t i) {
      auto it = p.find(Key(angles[i]));
      return it != p.end() && it->second.ok() ? &it->second : nullptr;
    };
    auto speed = [&](size_t i) {
      const Optimum* o = sailed(i);
      return o ? o->equilibrium.motion.speed_ms : 0.0;
    };
    // Solves angle i again from each start of `from`, keeping the fastest.
    auto retry = [&](size_t i, std::initializer_list<size_t> from) {
      Optimum best = *sailed(i);
      bool better = false;
      for (size_t n : from) {
        const Optimum start = *sailed(n);
        const Optimum o = SolvePoint(c, r, angles[i], &start, false);
        if (o.ok() && o.equilibrium.motion.speed_ms > best.equilibrium.motion.speed_ms) {
          best = o;
          better = true;
        }
      }
      p[Key(angles[i])] = best;
      return better;
    };
    // Whether angle i, sailed, is slower than the line through the sailed
    // angles a and b (its chord between them, or its extension) by more
    // than the dip tolerance.
    auto below_line = [&](size_t i, size_t a, size_t b) {
      const double va = speed(a), vb = speed(b);
      const double line = va + (vb - va) * (angles[i] - angles[a]) / (angles[b] - angles[a]);
      return speed(i) < (1 - kDipTolerance) * line;
    };
    auto mend = [&](size_t i) {
      const Optimum* here = sailed(i);
      if (!here || !sailed(i - 1) || !sailed(i + 1)) return false;
      const bool dip = below_line(i, i - 1, i + 1);
      // The heel's second difference: smooth along one branch (it rises
      // steeply towards the beat, but steadily), large where it switches.
      const double h_lo = sailed(i - 1)->equilibrium.motion.heel_rad;
      const double h = here->equilibrium.motion.heel_rad;
      const double h_hi = sailed(i + 1)->equilibrium.motion.heel_rad;
      if (dip) return retry(i, {i - 1, i + 1});
      if (!(std::fabs(h_lo - 2 * h + h_hi) > kBranchHeelRad)) return false;
      // A bend: from the neighbour across the larger step of heel, the
      // other branch.
      return retry(i, {std::fabs(h_lo - h) > std::fabs(h_hi - h) ? i - 1 : i + 1});
    };
    // The first and last angles have one neighbour: a dip is a speed below
    // the line through the next two (foil9 at 24 kt, 180 deg on the
    // asymmetric after 23 kt: 9.57 kt, the foil's lift up and the crew to
    // leeward, where the line through 176 and 178 deg gives 9.83 and the
    // optimum continued from 178 deg is 9.87).
    auto mend_end = [&](size_t i, size_t n1, size_t n2) {
      if (!sailed(i) || !sailed(n1) || !sailed(n2) || !below_line(i, n1, n2)) return false;
      return retry(i, {n1});
    };
    for (int pass = 0; pass < kDipPasses; ++pass) {
      bool improved = false;
      for (size_t i = 1; i + 1 < angles.size(); ++i) improved |= mend(i);
      for (size_t i = angles.size() - 1; i-- > 1;) improved |= mend(i);
      if (angles.size() >= 3) {
        const size_t last = angles.size() - 1;
        improved |= mend_end(0, 1, 2);
        improved |= mend_end(last, last - 1, last - 2);
      }
      if (!improved) break;
    }
  }

  // The best of the runs at each solved angle, as the configuration's polar.
  void Write(size_t c, orc::v1::ConfigurationPolar* out) {
    const Configuration& cfg = configs_[c];
    out->set_configuration(int(c));
    std::map<long, std::pair<size_t, const Optimum*>> best;
    for (size_t r = 0; r < cfg.runs.size(); ++r) {
      for (const auto& [key, o] : solved_[c][r]) {
        if (NotSailed(o)) continue;
        auto it = best.find(key);
        const bool better = it == best.end() || (o.ok() && !it->second.second->ok()) ||
                            (o.ok() && o.equilibrium.motion.speed_ms >
                                           it->second.second->equilibrium.motion.speed_ms);
        if (better) best[key] = {r, &o};
      }
    }
    for (const auto& [key, choice] : best) {
      const auto& [r, o] = choice;
      const Run& run = cfg.runs[r];
      orc::v1::PolarPoint* p = out->add_points();
      p->set_twa_rad(Angle(key));
      p->set_speed_ms(o->equilibrium.motion.speed_ms);
      p->set_heel_rad(o->equilibrium.motion.heel_rad);
      p->set_converged(o->ok());
      p->set_optimal(o->optimal);
      if (o->ok() && !o->optimal) ++summary_.not_optimal;
      p->set_run(int(r));
      if (!o->controls.empty()) {
        run.model->Describe({tws_, Angle(key)}, o->equilibrium.motion, o->controls, p);
      }
      if (!o->ok()) {
        ++summary_.not_converged;
        auto f = failure_.find({c, r, key});
        const std::string why = f != failure_.end()      ? f->second
                                : !o->unsailable.empty() ? o->unsailable
                                                         : StatusName(o->equilibrium.status);
        summary_.warnings.push_back(PointName(cfg, run, tws_, Angle(key)) + ": " + why);
      }
    }
  }

  // The beat optimum may lie further below the first grid angle sailed than
  // the grid's step (found on a real boat in 24 kt: optimum 54.7 deg, grid
  // from 60 deg, the march down from the survey having stopped at a cold
  // start that found no balance): the grid angles between are solved from
  // the optimum up, so that the best polar keeps its step (da-nmp needs it).
  void FillTowardsBeat(const VmgWinner& winner) {
    const auto& [c, r, beat] = winner;
    const double step = options_.twa_step_rad;
    std::optional<long> next;  // the first angle sailed above the optimum
    for (const auto& runs : solved_) {
      for (const RunPolar& p : runs) {
        for (auto it = p.upper_bound(Key(beat.twa_rad)); it != p.end(); ++it) {
          if (!it->second.ok()) continue;
          if (!next || it->first < *next) next = it->first;
          break;
        }
      }
    }
    if (!next || Angle(*next) - beat.twa_rad <= step + 1e-9) return;
    // An angle solved before without a balance is solved again from below
    // (03080004NUI at 22 kt with the type's GM: 70 deg, where the main and
    // genoa's fine grid began from the survey, unbalanced between 68 and 72
    // sailed).
    const Optimum* start = &beat;
    for (long k = long(std::floor(beat.twa_rad / step + 1e-9)) + 1; Key(k * step) < *next; ++k) {
      const auto it = solved_[c][r].find(Key(k * step));
      if (it != solved_[c][r].end() && it->second.ok()) {
        start = &it->second;
        continue;
      }
      const Optimum o = SolvePoint(c, r, k * step, start, false);
      if (o.ok()) start = &solved_[c][r][Key(k * step)];
    }
  }

  // The VMG optimum over every configuration that sails in the range: from
  // the best grid point of each run by VMG, with the angle free; its
  // configuration, run and optimum in *who where asked.
  bool Vmg(Objective objective, orc::v1::VmgOptimum* out, std::optional<VmgWinner>* who) {
    const bool beat = objective == Objective::kBeatVmg;
    const double lo = beat ? options_.beat_min_rad : options_.run_min_rad;
    const double hi = beat ? options_.beat_max_rad : options_.run_max_rad;
    const double sign = beat ? 1.0 : -1.0;
    // The best grid point by VMG of each run that sails in the range.
    struct Seed {
      size_t c, r;
      double a, b;  // the range of angles it sails in
      const Optimum* seed;
      double vmg;
    };
    std::vector<Seed> seeds;
    for (size_t c = 0; c < configs_.size(); ++c) {
      const Configuration& cfg = configs_[c];
      const double a = std::max(lo, cfg.twa_min_rad), b = std::min(hi, cfg.twa_max_rad);
      if (!(b > a)) continue;
      for (size_t r = 0; r < cfg.runs.size(); ++r) {
        const Optimum* seed = nullptr;
        for (const auto& [key, o] : solved_[c][r]) {
          const double twa = Angle(key);
          if (!o.ok() || twa < a - 1e-9 || twa > b + 1e-9) continue;
          const double v = sign * o.equilibrium.motion.speed_ms * std::cos(twa);
          if (!seed || v > sign * seed->equilibrium.motion.speed_ms * std::cos(seed->twa_rad))
            seed = &o;
        }
        if (seed) seeds.push_back({c, r, a, b, seed, VmgOf(*seed, sign)});
      }
    }
    // Refined from the best grid VMG down, so that the margin below prunes
    // against the best there is from the first refinement on (in the order
    // of the configurations, a slow first run let every later one through:
    // ck15 refined eight runs per optimum, three in this order). The order
    // of equal grid VMGs is the configurations'.
    std::stable_sort(seeds.begin(), seeds.end(),
                     [](const Seed& x, const Seed& y) { return x.vmg > y.vmg; });
    std::optional<VmgWinner> winner;
    auto best_vmg = [&] { return VmgOf(std::get<2>(*winner), sign); };
    for (const auto& [c, r, a, b, seed, seed_vmg] : seeds) {
      const Configuration& cfg = configs_[c];
      // Only runs whose grid VMG comes near the best so far are refined.
      if (winner && seed_vmg < (1 - options_.competitive_margin) * best_vmg()) continue;
      const Run& run = cfg.runs[r];
      Optimum o;
      try {
        o = Optimize(*run.model, {{tws_, seed->twa_rad}, objective, a, b}, BoundsOf(run), seed,
                     options_.optimizer);
      } catch (const std::exception& e) {
        summary_.warnings.push_back(PointName(cfg, run, tws_, seed->twa_rad) + ": " +
                                    (beat ? "beat" : "run") + " VMG: " + e.what());
        continue;
      }
      summary_.evaluations += o.evaluations;
      ++summary_.points;
      const bool in_regime =
          o.ok() && run.model->InRegime({tws_, o.twa_rad}, o.equilibrium.motion, o.controls);
      // The grid point is the better answer.
      if (!in_regime || VmgOf(o, sign) < seed_vmg) o = *seed;
      if (!winner || VmgOf(o, sign) > best_vmg()) winner.emplace(c, r, o);
    }
    if (!winner) {
      char buf[96];
      std::snprintf(buf, sizeof(buf), "no configuration reaches a %s VMG at TWS %.1f kt",
                    beat ? "beat" : "run", units::MsToKnots(tws_));
      summary_.warnings.push_back(buf);
      return false;
    }
    const auto& [c, r, o] = *winner;
    out->set_twa_rad(o.twa_rad);
    out->set_speed_ms(o.equilibrium.motion.speed_ms);
    out->set_vmg_ms(VmgOf(o, sign));
    out->set_configuration(int(c));
    if (who) *who = winner;
    return true;
  }
  static double VmgOf(const Optimum& o, double sign) {
    return sign * o.equilibrium.motion.speed_ms * std::cos(o.twa_rad);
  }

  // Best converged speed per solved angle over every configuration, from
  // the beat to the run optimum.
  void BestPolar(bool has_beat, bool has_run, orc::v1::WindPolar* wind) const {
    std::map<long, std::pair<double, int>> best;
    for (size_t c = 0; c < configs_.size(); ++c) {
      for (const RunPolar& p : solved_[c]) {
        for (const auto& [key, o] : p) {
          if (!o.ok()) continue;
          auto it = best.find(key);
          if (it == best.end() || o.equilibrium.motion.speed_ms > it->second.first) {
            best[key] = {o.equilibrium.motion.speed_ms, int(c)};
          }
        }
      }
    }
    const double from = has_beat ? wind->beat().twa_rad() : 0.0;
    const double to = has_run ? wind->run().twa_rad() : units::kPi;
    auto add = [&](double twa, double speed, int config) {
      wind->add_twa_rad(twa);
      wind->add_speed_ms(speed);
      wind->add_configuration(config);
    };
    if (has_beat) add(from, wind->beat().speed_ms(), wind->beat().configuration());
    for (const auto& [key, value] : best) {
      const double twa = Angle(key);
      // Every grid angle strictly between the optima (a grid angle a hair
      // past the beat optimum stays, or the step to the next one would
      // exceed the grid's).
      if (twa > from + 1e-9 && twa < to - 1e-9) add(twa, value.first, value.second);
    }
    if (has_run && to > from) add(to, wind->run().speed_ms(), wind->run().configuration());
  }

  const std::vector<Configuration>& configs_;
  const PolarOptions& options_;
  const double tws_;
  std::vector<std::vector<RunPolar>>& previous_;
  PolarSummary& summary_;
  std::vector<std::vector<RunPolar>> solved_;  // [configuration][run]
  std::map<std::tuple<size_t, size_t, long>, std::string> failure_;
};

}  // namespace

PolarOptions::PolarOptions()
    : twa_step_rad(Radians(2)),
      beat_min_rad(Radians(25)),
      // Up to 85 degrees, not 65: a boat that cannot point (a tender one
      // in 24 kt) has its beat VMG above 65 degrees, and without one
      // da-nmp cannot rate it. Where the best VMG lies below 65 degrees,
      // as on every boat able to beat, the wider range changes nothing.
      beat_max_rad(Radians(85)),
      run_min_rad(Radians(120)),
      run_max_rad(Radians(180)),
      coarse_step_rad(Radians(10)),
      competitive_margin(0.05),
      run_margin(0.01) {
  for (int kt = 2; kt <= 24; kt += 2) tws_ms.push_back(units::KnotsToMs(kt));
  for (double deg : {52.0, 60.0, 75.0, 90.0, 110.0, 120.0, 135.0, 150.0, 165.0, 180.0}) {
    fixed_twa_rad.push_back(Radians(deg));
  }
}

bool PolarOptions::IsValid(std::string* why) const {
  std::string problem;
  if (tws_ms.empty()) problem = "tws_ms is empty";
  for (size_t i = 0; i < tws_ms.size() && problem.empty(); ++i) {
    if (!(tws_ms[i] > 0) || (i > 0 && tws_ms[i] <= tws_ms[i - 1])) {
      problem = "tws_ms must be positive and increasing";
    }
  }
  if (problem.empty() && !(twa_step_rad > 0 && twa_step_rad <= Radians(2) + 1e-12)) {
    problem = "twa_step_rad must be in (0, 2 degrees]";
  }
  if (problem.empty() &&
      !(0 < beat_min_rad && beat_min_rad < beat_max_rad && beat_max_rad < run_min_rad &&
        run_min_rad < run_max_rad && run_max_rad <= units::kPi + 1e-12)) {
    problem = "VMG search ranges must be ordered within (0, 180] degrees";
  }
  for (double a : fixed_twa_rad) {
    if (problem.empty() && !(a > 0 && a <= units::kPi + 1e-12)) {
      problem = "fixed_twa_rad must be within (0, 180] degrees";
    }
  }
  if (problem.empty() && !(coarse_step_rad >= twa_step_rad && coarse_step_rad <= Radians(30))) {
    problem = "coarse_step_rad must be in [twa_step_rad, 30 degrees]";
  }
  if (problem.empty() && !(competitive_margin >= 0 && competitive_margin < 1)) {
    problem = "competitive_margin must be in [0, 1)";
  }
  if (problem.empty() && !(run_margin >= 0 && run_margin < 1)) {
    problem = "run_margin must be in [0, 1)";
  }
  if (problem.empty() && !optimizer.IsValid(&problem)) problem = "optimizer: " + problem;
  if (why) *why = problem;
  return problem.empty();
}

orc::v1::Polar SolvePolar(const std::vector<Configuration>& configurations,
                          const PolarOptions& options, PolarSummary* summary) {
  std::string why;
  if (!options.IsValid(&why)) throw InternalError("SolvePolar: " + why);
  for (const Configuration& c : configurations) {
    for (const Run& r : c.runs) {
      if (!r.model)
        throw InternalError("SolvePolar: configuration " + c.name + " has a run without a model");
    }
  }
  orc::v1::Polar polar;
  for (const Configuration& c : configurations) {
    auto* sc = polar.add_configurations();
    sc->set_name(c.name);
    sc->set_kind(c.kind);
    for (const Run& r : c.runs) sc->add_runs(r.name);
  }
  std::vector<std::vector<RunPolar>> previous;
  for (double tws : options.tws_ms) {
    *polar.add_winds() = WindSolver(configurations, options, tws, &previous, summary).Solve();
  }
  return polar;
}

}  // namespace orc::solver
