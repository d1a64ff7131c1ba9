#pragma once

#include <vector>

#include "lib/core/interpolation.h"
#include "proto/rules_hydro.pb.h"

// Added resistance in waves of 6.8 (eqs 6.66-6.73) with the wave-energy
// baselines of Figure 6.14.

namespace orc::hydro {

// What eq 6.66 needs at the sailing heel.
struct WavesInputs {
  double speed_ms = 0;
  double tws_kt = 0;
  double twa_rad = 0;
  double length_m = 0;  // L = 0.3194 (2 LSM1 + LSM4), eq 6.67
  double beam_m = 0;    // B
  double btr = 0;       // B / Tc
  double gyradius = 0;  // GYR, eq 6.77
};

class WavesModel {
 public:
  WavesModel(const orc::v1::HydroWavesRules& rules, double water_density_kgm3);

  // RAW (N), never negative; zero with the wind abaft the beam, where eq
  // 6.73 turns negative.
  double AddedResistance(const WavesInputs& in) const;
  // f(Vt): the baselines interpolated linearly in length (ft), the end
  // baselines outside them.
  double WaveEnergy(double tws_kt, double length_ft) const;

 private:
  orc::v1::HydroWavesRules rules_;
  double rho_ = 0;
  std::vector<double> lengths_ft_;
  std::vector<Table1D> baselines_;
};

}  // namespace orc::hydro
