#include "lib/hydro/rr_network.h"

#include <gtest/gtest.h>

#include "lib/core/error.h"
#include "lib/hydro/rr_surfaces.h"
#include "lib/rules/rules.h"

namespace orc::hydro {
namespace {

const orc::v1::HydroRrNetworkRules& NetworkRules() {
  return rules::DefaultRules().rules.hydro().rr_network();
}

// A typical cruiser-racer (the ERRATA's reference case): LVR 5.5, BTR 4.5,
// mid-range LSM ratios.
NetworkInputs Typical(double fn) {
  return {fn, 5.5, 5.72, 5.61, 4.5, 0.0075, 0.011, 0.0063, 0.009, 0.55, 0.535, 0.56, 0.69, 0.70};
}

// Expected values are the worksheet scripts/worksheets/rr_network.py's forward
// pass (plain loops over the rules file's weights, which are Appendix B's
// with the lost weight 0 at position 2 of row 4; Table 6.2's ranges as
// printed): they agree to rounding, 1e-12 relative.
constexpr double kRel = 1e-12;

TEST(RrNetwork, ForwardPassByHand) {
  const RrNetwork net(NetworkRules());
  // Output 0.1133766 = Rr / (W Fn^2), times 0.4^2.
  // source: scripts/worksheets/rr_network.py:92 typical_fn040
  EXPECT_NEAR(net.RrPerWeight(Typical(0.40)), 0.0181402636785343, 0.0181 * kRel);
}

TEST(RrNetwork, InputsHeldInTable62Ranges) {
  const RrNetwork net(NetworkRules());
  NetworkInputs outside = Typical(0.40);
  outside[kInLvr] = 10;    // -> 9.0
  outside[kInBtr] = 2.0;   // -> 3.1
  outside[kInLcb] = 0.45;  // -> 0.49
  outside[kInCm] = 0.90;   // -> 0.82
  NetworkInputs held = outside;
  held[kInLvr] = 9.0;
  held[kInBtr] = 3.1;
  held[kInLcb] = 0.49;
  held[kInCm] = 0.82;
  EXPECT_EQ(net.RrPerWeight(outside), net.RrPerWeight(held));
  // source: scripts/worksheets/rr_network.py:94 held_fn040
  EXPECT_NEAR(net.RrPerWeight(held), 0.0294321459536809, 0.0294 * kRel);
}

TEST(RrNetwork, CwpaUpperEndRisesWithFn) {
  const RrNetwork net(NetworkRules());
  // CWPA 0.76: held at 0.725 below Fn 0.34, at 0.7475 at Fn 0.35 (halfway
  // to 0.77 at 0.36), free at Fn 0.40 (upper end 0.77).
  const double expected[][2] = {
      {0.30, 0.00343308099076836},  // source: scripts/worksheets/rr_network.py:96 cwpa076_fn030
      {0.35, 0.00883087752256243},  // source: scripts/worksheets/rr_network.py:97 cwpa076_fn035
      {0.40, 0.0229229233265376},   // source: scripts/worksheets/rr_network.py:98 cwpa076_fn040
  };
  for (const auto& [fn, rr] : expected) {
    NetworkInputs x = Typical(fn);
    x[kInCwpa] = 0.76;
    EXPECT_NEAR(net.RrPerWeight(x), rr, rr * kRel) << "Fn " << fn;
  }
  NetworkInputs low = Typical(0.40);
  low[kInCwpa] = 0.55;  // below 0.61: held there
  NetworkInputs at = Typical(0.40);
  at[kInCwpa] = 0.61;
  EXPECT_EQ(net.RrPerWeight(low), net.RrPerWeight(at));
}

TEST(RrNetwork, LinearToZeroBelowFn018) {
  const RrNetwork net(NetworkRules());
  const double at018 = net.RrPerWeight(Typical(0.18));
  // source: scripts/worksheets/rr_network.py:99 typical_fn018
  EXPECT_NEAR(at018, 0.000515633409842339, 0.0005 * kRel);
  EXPECT_NEAR(net.RrPerWeight(Typical(0.09)), 0.5 * at018, 1e-15);
  EXPECT_EQ(net.RrPerWeight(Typical(0.0)), 0.0);
}

// The network at the text's 50:50 share (6.3.2); the rules file holds 0
// until the three networks are known (its stand-in).
orc::v1::HydroRrNetworkRules TextShare() {
  orc::v1::HydroRrNetworkRules r = NetworkRules();
  r.set_network_share(0.5);
  return r;
}

TEST(RrNetwork, ShareBetweenTheLinesOfFigure67) {
  const RrNetwork net(TextShare());
  // LVR 5.5: red line Fn 0.58, blue line 0.68 (stand-in).
  EXPECT_DOUBLE_EQ(net.Share(0.50, 5.5), 0.5);
  EXPECT_NEAR(net.Share(0.63, 5.5), 0.25, 1e-12);
  EXPECT_EQ(net.Share(0.70, 5.5), 0.0);
  // LVR 5.15, halfway between 4.8 and 5.5: lines at 0.54 and 0.64.
  EXPECT_NEAR(net.Share(0.59, 5.15), 0.25, 1e-12);
  // Held beyond the end points.
  EXPECT_DOUBLE_EQ(net.Share(0.80, 12.0), net.Share(0.80, 7.5));
  // The rules file's share: the 2013 surfaces alone.
  EXPECT_EQ(RrNetwork(NetworkRules()).Share(0.30, 5.5), 0.0);
}

// ERRATA: on the reference case the network tracks Rr / (W Fn^2) of the 2013
// surfaces within about 10-35 % over Fn 0.3-0.6 (0.68 at Fn 0.40 is the
// largest departure with the restored weight), and not Rr / W.
TEST(RrNetwork, TracksTheSurfacesOverFn2) {
  const RrNetwork net(NetworkRules());
  const RrSurfaces surfaces(rules::DefaultRules().rules.hydro().rr_surfaces());
  for (size_t k = 0; k < surfaces.fn().size(); ++k) {
    const double fn = surfaces.fn()[k];
    if (fn < 0.3 - 1e-9 || fn > 0.6 + 1e-9) continue;
    const double ratio = net.RrPerWeight(Typical(fn)) / surfaces.RrPerWeight(k, 5.5, 4.5);
    EXPECT_GT(ratio, 0.60) << "Fn " << fn;
    EXPECT_LT(ratio, 1.40) << "Fn " << fn;
  }
}

TEST(RrNetwork, RejectsAMisshapenNetwork) {
  orc::v1::HydroRrNetworkRules bad = NetworkRules();
  bad.mutable_networks(0)->mutable_layers(1)->mutable_weights()->RemoveLast();
  EXPECT_THROW(RrNetwork{bad}, InputError);
  bad = NetworkRules();
  bad.mutable_networks(0)->set_inputs(3, "LVR5");
  EXPECT_THROW(RrNetwork{bad}, InputError);
}

}  // namespace
}  // namespace orc::hydro
