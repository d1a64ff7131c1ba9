#include "lib/hydro/rr_network.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "lib/hydro/rules_tables.h"

namespace orc::hydro {
namespace {

constexpr std::array<const char*, kNetworkInputs> kNames = {"FN",           "LVR",
                                                            "LVR4",         "LVR6",
                                                            "BTR",          "LSM1RATIOXYA",
                                                            "LSM4RATIOXYA", "LSM1RATIOXYB",
                                                            "LSM4RATIOXYB", "X_MAX_SECT_AREA",
                                                            "LCB",          "LCF",
                                                            "CWPA",         "CM"};

int InputIndex(const std::string& name) {
  for (int i = 0; i < kNetworkInputs; ++i) {
    if (name == kNames[i]) return i;
  }
  return -1;
}

}  // namespace

RrNetwork::RrNetwork(const orc::v1::HydroRrNetworkRules& rules)
    : cwpa_max_low_(rules.cwpa_max_low()),
      cwpa_max_high_(rules.cwpa_max_high()),
      cwpa_fn_low_(rules.cwpa_fn_low()),
      cwpa_fn_high_(rules.cwpa_fn_high()),
      fn_min_(rules.fn_min()),
      share_(rules.network_share()),
      blend_start_(
          RulesTable(rules.blend_lvr(), rules.blend_start_fn(), "rr_network.blend_start_fn")),
      blend_end_(RulesTable(rules.blend_lvr(), rules.blend_end_fn(), "rr_network.blend_end_fn")) {
  RulesCheck(rules.networks_size() > 0, "rr_network.networks", "expected at least one network");
  RulesCheck(fn_min_ > 0, "rr_network.fn_min", "expected a positive Froude number");
  RulesCheck(cwpa_fn_high_ > cwpa_fn_low_, "rr_network.cwpa_fn_high", "expected above cwpa_fn_low");
  RulesCheck(rules.cwpa_min() < cwpa_max_low_ && cwpa_max_low_ <= cwpa_max_high_,
             "rr_network.cwpa_min", "expected cwpa_min < cwpa_max_low <= cwpa_max_high");
  for (int k = 0; k < rules.blend_lvr_size(); ++k) {
    RulesCheck(rules.blend_end_fn(k) > rules.blend_start_fn(k), "rr_network.blend_end_fn",
               "expected above blend_start_fn at every LVR");
  }
  for (int i = 0; i < kNetworkInputs; ++i) {
    low_[i] = -std::numeric_limits<double>::infinity();
    high_[i] = std::numeric_limits<double>::infinity();
  }
  low_[kInCwpa] = rules.cwpa_min();
  for (const auto& range : rules.input_ranges()) {
    const int i = InputIndex(range.name());
    RulesCheck(i >= 0 && i != kInFn && i != kInCwpa, "rr_network.input_ranges",
               "\"" + range.name() + "\" — expected a fixed-range input of Table 6.2");
    RulesCheck(range.max() > range.min(), "rr_network.input_ranges", range.name() + ": max <= min");
    low_[i] = range.min();
    high_[i] = range.max();
  }
  for (int n = 0; n < rules.networks_size(); ++n) {
    const auto& src = rules.networks(n);
    const std::string field = "rr_network.networks[" + std::to_string(n) + "]";
    RulesCheck(src.inputs_size() == kNetworkInputs && src.input_min_size() == kNetworkInputs &&
                   src.input_range_size() == kNetworkInputs,
               field, "expected the 14 inputs of Table 6.2 with their minima and ranges");
    Network net;
    std::array<bool, kNetworkInputs> seen{};
    for (int c = 0; c < kNetworkInputs; ++c) {
      const int i = InputIndex(src.inputs(c));
      RulesCheck(i >= 0 && !seen[i], field + ".inputs",
                 "\"" + src.inputs(c) + "\" unknown or repeated");
      seen[i] = true;
      net.column[i] = c;
      net.min[i] = src.input_min(c);
      net.range[i] = src.input_range(c);
      RulesCheck(net.range[i] > 0, field + ".input_range", "expected positive ranges");
    }
    net.output_min = src.output_min();
    net.output_range = src.output_range();
    int width = kNetworkInputs;
    for (int l = 0; l < src.layers_size(); ++l) {
      const auto& s = src.layers(l);
      const std::string lf = field + ".layers[" + std::to_string(l) + "]";
      RulesCheck(s.activation() == "tanh" || s.activation() == "linear", lf + ".activation",
                 "\"" + s.activation() + "\" — expected tanh or linear");
      RulesCheck(s.inputs() == width && s.outputs() > 0 && s.outputs() <= kMaxWidth, lf,
                 "layer of " + std::to_string(s.inputs()) + " inputs and " +
                     std::to_string(s.outputs()) + " outputs — expected " + std::to_string(width) +
                     " inputs and at most " + std::to_string(kMaxWidth) + " outputs");
      RulesCheck(s.weights_size() == s.inputs() * s.outputs() && s.biases_size() == s.outputs(), lf,
                 std::to_string(s.weights_size()) + " weights and " +
                     std::to_string(s.biases_size()) +
                     " biases — expected inputs x outputs and outputs");
      net.layers.push_back({s.activation() == "tanh", s.inputs(), s.outputs(),
                            std::vector<double>(s.weights().begin(), s.weights().end()),
                            std::vector<double>(s.biases().begin(), s.biases().end())});
      width = s.outputs();
    }
    RulesCheck(!net.layers.empty() && width == 1, field + ".layers", "expected one output");
    networks_.push_back(std::move(net));
  }
}

double RrNetwork::Output(const Network& net, const NetworkInputs& x) const {
  std::array<double, kMaxWidth> a{}, b{};
  for (int i = 0; i < kNetworkInputs; ++i) a[net.column[i]] = (x[i] - net.min[i]) / net.range[i];
  for (const Layer& layer : net.layers) {
    const double* w = layer.weights.data();
    for (int o = 0; o < layer.outputs; ++o, w += layer.inputs) {
      double sum = layer.biases[o];
      for (int i = 0; i < layer.inputs; ++i) sum += w[i] * a[i];
      b[o] = layer.tanh ? std::tanh(sum) : sum;
    }
    std::swap(a, b);
  }
  return a[0] * net.output_range + net.output_min;
}

double RrNetwork::MeanOutput(const NetworkInputs& x) const {
  double sum = 0;
  for (const Network& net : networks_) sum += Output(net, x);
  return sum / double(networks_.size());
}

double RrNetwork::RrPerWeight(const NetworkInputs& inputs) const {
  NetworkInputs x = inputs;
  const double fn = std::max(x[kInFn], 0.0);
  x[kInFn] = std::max(fn, fn_min_);
  const double t = std::clamp((x[kInFn] - cwpa_fn_low_) / (cwpa_fn_high_ - cwpa_fn_low_), 0.0, 1.0);
  const double cwpa_max = cwpa_max_low_ + t * (cwpa_max_high_ - cwpa_max_low_);
  x[kInCwpa] = std::clamp(x[kInCwpa], low_[kInCwpa], cwpa_max);
  for (int i = 0; i < kNetworkInputs; ++i) {
    if (i != kInFn && i != kInCwpa) x[i] = std::clamp(x[i], low_[i], high_[i]);
  }
  const double rr = std::max(MeanOutput(x), 0.0) * x[kInFn] * x[kInFn];
  return fn < fn_min_ ? rr * fn / fn_min_ : rr;
}

double RrNetwork::Share(double fn, double lvr) const {
  const double start = blend_start_(lvr), end = blend_end_(lvr);
  return share_ * std::clamp((end - fn) / (end - start), 0.0, 1.0);
}

}  // namespace orc::hydro
