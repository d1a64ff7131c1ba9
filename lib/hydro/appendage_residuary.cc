#include "lib/hydro/appendage_residuary.h"

#include <algorithm>

#include "lib/hydro/rules_tables.h"

namespace orc::hydro {

AppendageResiduary::AppendageResiduary(const orc::v1::HydroAppendageResiduaryRules& rules)
    : rules_(rules),
      keel_(RulesTable(rules.fn(), rules.keel(), "appendage_residuary.keel")),
      bulb_(RulesTable(rules.fn(), rules.bulb(), "appendage_residuary.bulb")) {
  RulesCheck(rules.bulb_chord_ratio_high() > rules.bulb_chord_ratio_low(),
             "appendage_residuary.bulb_chord_ratio_high", "expected above bulb_chord_ratio_low");
  RulesCheck(rules.chord_zero_lsm1() > rules.chord_full_lsm1(),
             "appendage_residuary.chord_zero_lsm1", "expected above chord_full_lsm1");
}

bool AppendageResiduary::IsLongKeel(std::span<const AppendageStrip> strips, double lsm1_m) const {
  return std::any_of(strips.begin(), strips.end(), [&](const AppendageStrip& s) {
    return s.chord_m > rules_.long_keel_lsm1() * lsm1_m;
  });
}

double AppendageResiduary::Attenuation(bool bulb, double depth_m, double lsm1_m) const {
  const double standard =
      (bulb ? rules_.bulb_standard_depth_lsm1() : rules_.keel_standard_depth_lsm1()) * lsm1_m;
  return std::max(1 - rules_.depth_attenuation() * (depth_m - standard) / lsm1_m, 0.0);
}

double AppendageResiduary::Line(bool bulb, double fn, double depth_m, double lsm1_m) const {
  return (bulb ? bulb_(fn) : keel_(fn)) * Attenuation(bulb, depth_m, lsm1_m);
}

double AppendageResiduary::KeelRr(std::span<const AppendageStrip> strips, double fn, double lsm1_m,
                                  double rho_g) const {
  const size_t n = strips.size();
  if (n == 0 || IsLongKeel(strips, lsm1_m)) return 0;
  const double keel_line = keel_(fn), bulb_line = bulb_(fn);
  double mid_chord = 0;
  for (size_t i = 1; i + 1 < n; ++i) mid_chord += strips[i].chord_m / double(n - 2);
  double rr = 0;
  for (size_t i = 0; i < n; ++i) {
    const AppendageStrip& s = strips[i];
    double bulb_share = 0;
    if (n == 1 && s.bulb) {
      bulb_share = 1;  // a bulb entered by its dimensions (twin keels, 4.2.6)
    } else if (i == 0 && n >= 2 && strips[1].chord_m > 0) {
      const double ratio = s.chord_m / strips[1].chord_m;
      bulb_share = std::clamp((ratio - rules_.bulb_chord_ratio_low()) /
                                  (rules_.bulb_chord_ratio_high() - rules_.bulb_chord_ratio_low()),
                              0.0, 1.0);
    } else if (i + 1 == n && n >= 3 && s.chord_m > rules_.top_strip_bulb_ratio() * mid_chord) {
      bulb_share = 1;  // 2011: high-volume keel strakes on the bulb line
    }
    // The 2011 long-chord reduction is read as applying to the keel line
    // only: on bulbs (0.2-0.3 LSM1 long on any modern keel) it would remove
    // the bulb line that 6.3.3 keeps.
    const double reduction =
        std::clamp((rules_.chord_zero_lsm1() * lsm1_m - s.chord_m) /
                       ((rules_.chord_zero_lsm1() - rules_.chord_full_lsm1()) * lsm1_m),
                   0.0, 1.0);
    const double line =
        (1 - bulb_share) * reduction * keel_line * Attenuation(false, s.depth_m, lsm1_m) +
        bulb_share * bulb_line * Attenuation(true, s.depth_m, lsm1_m);
    rr += rho_g * s.volume_m3 * fn * fn * line;
  }
  return rr;
}

}  // namespace orc::hydro
