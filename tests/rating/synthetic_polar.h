#pragma once

#include <algorithm>
#include <cmath>

#include "lib/core/units.h"
#include "proto/polar.pb.h"

namespace orc::testing {

// A smooth, plausible velocity prediction for tests: boat speed
// V(w) g(twa, w) knots with V = 8 tanh(w / 9) (a 10 m cruiser-racer's
// hull-speed limit), g rising from zero near 22-32 deg (wider in light
// air, which widens the beat angle) to 1 on a reach, a little more on a
// broad reach in strong wind, and falling downwind (less so in strong
// wind, which deepens the gybe angle). Winds 2, 4, ..., 24 kt; the
// best-of-configurations grid every 2 deg from 30 to 180 deg (configuration
// 0 upwind of 100 deg, 1 beyond); beat and run optima by golden-section
// search on the exact function.
inline double SyntheticSpeedKt(double tws_kt, double twa_deg) {
  const double v = 8 * std::tanh(tws_kt / 9);
  const double light = std::exp(-tws_kt / 6);
  const double up = 1 - std::exp(-(twa_deg - 22 - 10 * light) / (8 + 6 * light));
  const double s = std::sin(units::Radians(std::clamp(twa_deg - 60, 0.0, 120.0) * 1.5));
  const double reach = 1 + 0.08 * (tws_kt / 24) * s * s;
  const double x = std::max(0.0, (twa_deg - 100) / 80);
  const double down = 1 - 0.3 * std::sqrt(10 / std::max(tws_kt, 2.0)) * x * x;
  return v * std::max(up, 0.0) * down * reach;
}

inline orc::v1::VmgOptimum SyntheticOptimum(double tws_kt, double lo_deg, double hi_deg,
                                            bool upwind) {
  auto vmg = [&](double a) {
    return SyntheticSpeedKt(tws_kt, a) * std::cos(units::Radians(a)) * (upwind ? 1 : -1);
  };
  const double g = (std::sqrt(5.0) - 1) / 2;
  double a = lo_deg, b = hi_deg;
  for (int i = 0; i < 200; ++i) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    (vmg(c) > vmg(d) ? b : a) = vmg(c) > vmg(d) ? d : c;
  }
  const double best = vmg(hi_deg) >= vmg(0.5 * (a + b)) ? hi_deg : 0.5 * (a + b);
  orc::v1::VmgOptimum o;
  o.set_twa_rad(units::Radians(best));
  o.set_speed_ms(units::KnotsToMs(SyntheticSpeedKt(tws_kt, best)));
  o.set_vmg_ms(units::KnotsToMs(vmg(best)));
  o.set_configuration(upwind ? 0 : 1);
  return o;
}

inline orc::v1::Polar SyntheticPolar(double speed_factor = 1.0) {
  orc::v1::Polar polar;
  polar.mutable_provenance()->set_schema("orc.v1.Polar");
  polar.mutable_provenance()->set_schema_major(1);
  polar.mutable_provenance()->set_tool("test");
  auto* up = polar.add_configurations();
  up->set_name("main + genoa");
  up->set_kind(orc::v1::SAIL_SET_KIND_UPWIND);
  auto* down = polar.add_configurations();
  down->set_name("main + symmetric spinnaker");
  down->set_kind(orc::v1::SAIL_SET_KIND_SYMMETRIC_SPINNAKER);
  for (double w = 2; w <= 24; w += 2) {
    auto* wind = polar.add_winds();
    wind->set_tws_ms(units::KnotsToMs(w));
    // As vpp-solve writes it: each configuration's points on its grid, the
    // optima, and the best polar from the beat to the run optimum only.
    for (int c = 0; c < 2; ++c) {
      auto* points = wind->add_configurations();
      points->set_configuration(c);
      for (double a = c == 0 ? 30 : 90; a <= (c == 0 ? 100 : 180); a += 2) {
        auto* p = points->add_points();
        p->set_twa_rad(units::Radians(a));
        p->set_speed_ms(speed_factor * units::KnotsToMs(SyntheticSpeedKt(w, a)));
        p->set_converged(true);
      }
    }
    *wind->mutable_beat() = SyntheticOptimum(w, 30, 80, true);
    *wind->mutable_run() = SyntheticOptimum(w, 110, 180, false);
    wind->mutable_beat()->set_speed_ms(speed_factor * wind->beat().speed_ms());
    wind->mutable_run()->set_speed_ms(speed_factor * wind->run().speed_ms());
    auto add = [&](double a_rad, double v_ms, int c) {
      wind->add_twa_rad(a_rad);
      wind->add_speed_ms(v_ms);
      wind->add_configuration(c);
    };
    add(wind->beat().twa_rad(), wind->beat().speed_ms(), 0);
    for (double a = 30; a <= 180; a += 2) {
      const double r = units::Radians(a);
      if (r > wind->beat().twa_rad() + 1e-9 && r < wind->run().twa_rad() - 1e-9) {
        add(r, speed_factor * units::KnotsToMs(SyntheticSpeedKt(w, a)), a < 100 ? 0 : 1);
      }
    }
    if (wind->run().twa_rad() > wind->twa_rad(wind->twa_rad_size() - 1)) {
      add(wind->run().twa_rad(), wind->run().speed_ms(), 1);
    }
  }
  return polar;
}

}  // namespace orc::testing
