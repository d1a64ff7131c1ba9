#include "lib/vpp/report.h"

#include <cstdarg>
#include <cstdio>

#include "lib/core/text.h"
#include "lib/core/units.h"

namespace orc::vpp {
namespace {

using units::Degrees;
using units::MsToKnots;

constexpr auto Line = AppendLine;

std::string ConfigurationName(const orc::v1::Polar& polar, int index) {
  return index >= 0 && index < polar.configurations_size() ? polar.configurations(index).name()
                                                           : "?";
}

}  // namespace

std::string PolarReport(const orc::v1::Polar& polar) {
  std::string out;
  Line(&out, "Velocity prediction: %d sail configurations, %d wind speeds",
       polar.configurations_size(), polar.winds_size());
  for (const auto& c : polar.configurations()) {
    std::string runs;
    for (const std::string& r : c.runs()) {
      if (!r.empty()) runs += (runs.empty() ? " (runs: " : "; ") + r;
    }
    Line(&out, "  %s%s%s", c.name().c_str(), runs.c_str(), runs.empty() ? "" : ")");
  }
  for (const auto& wind : polar.winds()) {
    Line(&out, "");
    Line(&out, "TWS %.1f kt", MsToKnots(wind.tws_ms()));
    if (wind.has_beat()) {
      Line(&out, "  beat: TWA %.1f deg, %.2f kt, VMG %.3f kt, %s", Degrees(wind.beat().twa_rad()),
           MsToKnots(wind.beat().speed_ms()), MsToKnots(wind.beat().vmg_ms()),
           ConfigurationName(polar, wind.beat().configuration()).c_str());
    }
    if (wind.has_run()) {
      Line(&out, "  run:  TWA %.1f deg, %.2f kt, VMG %.3f kt, %s", Degrees(wind.run().twa_rad()),
           MsToKnots(wind.run().speed_ms()), MsToKnots(wind.run().vmg_ms()),
           ConfigurationName(polar, wind.run().configuration()).c_str());
    }
    for (const auto& cp : wind.configurations()) {
      if (cp.points().empty()) continue;
      const auto& config = polar.configurations(cp.configuration());
      Line(&out, "  %s", config.name().c_str());
      Line(&out,
           "    %5s %6s %5s %5s %5s %5s %5s %5s %5s %7s %7s | %6s %6s %6s %6s %6s %6s %6s %6s%s",
           "TWA", "Vs", "heel", "leew", "flat", "reef", "crew", "AWA", "AWS", "thrust", "side",
           "Rf hul", "Rf app", "Rr hul", "Rr app", "Ri", "Raw", "other", "total",
           config.runs_size() > 1 ? "  run" : "");
      Line(&out, "    %5s %6s %5s %5s %5s %5s %5s %5s %5s %7s %7s | %6s", "deg", "kt", "deg", "deg",
           "", "", "m", "deg", "kt", "N", "N", "N");
      for (const auto& p : cp.points()) {
        const auto& d = p.drag();
        const double other = d.total_n() - d.viscous_hull_n() - d.viscous_appendages_n() -
                             d.residuary_hull_n() - d.residuary_appendages_n() - d.induced_n() -
                             d.added_waves_n();
        const std::string run = config.runs_size() > 1 && p.run() < config.runs_size()
                                    ? "  " + config.runs(p.run())
                                    : "";
        // Foils (3.5): the lift coefficient they work at, and flying.
        char foil[32] = "";
        if (p.foil_cl() != 0 || p.flying()) {
          std::snprintf(foil, sizeof(foil), "  CL %.3f%s", p.foil_cl(),
                        p.flying() ? " flying" : "");
        }
        Line(&out,
             "    %5.1f %6.3f %5.1f %5.1f %5.3f %5.3f %5.2f %5.1f %5.2f %7.0f %7.0f | %6.0f %6.0f "
             "%6.0f "
             "%6.0f %6.0f %6.0f %6.0f %6.0f%s%s%s",
             Degrees(p.twa_rad()), MsToKnots(p.speed_ms()), Degrees(p.heel_rad()),
             Degrees(p.leeway_rad()), p.flat(), p.reef(), p.crew_arm_m(), Degrees(p.awa_rad()),
             MsToKnots(p.aws_ms()), p.thrust_n(), p.side_force_n(), d.viscous_hull_n(),
             d.viscous_appendages_n(), d.residuary_hull_n(), d.residuary_appendages_n(),
             d.induced_n(), d.added_waves_n(), other, d.total_n(), foil, run.c_str(),
             p.converged() ? "" : "  NOT CONVERGED");
      }
    }
  }
  return out;
}

}  // namespace orc::vpp
