#pragma once

#include <array>
#include <vector>

#include "lib/core/interpolation.h"
#include "proto/rules_hydro.pb.h"

// The neural-network residuary resistance of the canoe body (6.3.2,
// Appendix B) and its share in the canoe-body RR (6.3, Figure 6.7).

namespace orc::hydro {

// The fourteen inputs of Table 6.2, in the order of Appendix B.
enum NetworkInput {
  kInFn,
  kInLvr,
  kInLvr4,
  kInLvr6,
  kInBtr,
  kInLsm1RatioXya,
  kInLsm4RatioXya,
  kInLsm1RatioXyb,
  kInLsm4RatioXyb,
  kInXMaxSection,
  kInLcb,
  kInLcf,
  kInCwpa,
  kInCm,
  kNetworkInputs
};
using NetworkInputs = std::array<double, kNetworkInputs>;

class RrNetwork {
 public:
  explicit RrNetwork(const orc::v1::HydroRrNetworkRules& rules);

  // Rr / W: the mean output of the networks times Fn^2 (ERRATA), the inputs
  // held in the ranges of Table 6.2 (CWPA's upper end rising with Fn); below
  // Fn 0.18 linear between zero and the value at 0.18. Never negative.
  double RrPerWeight(const NetworkInputs& inputs) const;

  // The network's share of the canoe-body RR at this Fn and LVR (LSM1): 0.5,
  // falling linearly to 0 between the two lines of Figure 6.7.
  double Share(double fn, double lvr) const;

 private:
  static constexpr int kMaxWidth = 32;
  struct Layer {
    bool tanh = true;
    int inputs = 0, outputs = 0;
    std::vector<double> weights, biases;
  };
  struct Network {
    std::array<int, kNetworkInputs> column{};  // column of each NetworkInput
    std::array<double, kNetworkInputs> min{}, range{};
    double output_min = 0, output_range = 0;
    std::vector<Layer> layers;
  };
  double Output(const Network& net, const NetworkInputs& x) const;
  double MeanOutput(const NetworkInputs& x) const;

  std::vector<Network> networks_;
  std::array<double, kNetworkInputs> low_{}, high_{};
  double cwpa_max_low_ = 0, cwpa_max_high_ = 0, cwpa_fn_low_ = 0, cwpa_fn_high_ = 0;
  double fn_min_ = 0, share_ = 0;
  Table1D blend_start_, blend_end_;
};

}  // namespace orc::hydro
