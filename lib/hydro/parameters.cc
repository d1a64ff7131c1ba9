#include "lib/hydro/parameters.h"

#include <cmath>

#include "lib/core/text.h"

namespace orc::hydro {
namespace {

// Collects the first problem; later checks are skipped once one is found.
class Problems {
 public:
  bool ok() const { return first_.empty(); }
  const std::string& first() const { return first_; }

  void Fail(const std::string& field, const std::string& what) {
    if (ok()) first_ = field + ": " + what;
  }
  void Finite(const std::string& field, double v) {
    if (!std::isfinite(v)) Fail(field, "not a finite number");
  }
  void Positive(const std::string& field, double v) {
    Finite(field, v);
    if (ok() && !(v > 0)) Fail(field, FormatNumber(v) + " — expected a positive value");
  }
  void NonNegative(const std::string& field, double v) {
    Finite(field, v);
    if (ok() && v < 0) Fail(field, FormatNumber(v) + " — expected zero or more");
  }
  void Ascending(const std::string& field, const std::vector<double>& xs) {
    for (size_t i = 0; i < xs.size(); ++i) {
      Finite(field + "[" + std::to_string(i) + "]", xs[i]);
      if (ok() && i > 0 && !(xs[i] > xs[i - 1])) {
        Fail(field + "[" + std::to_string(i) + "]",
             FormatNumber(xs[i]) + " — expected more than the value before it");
      }
    }
  }

 private:
  std::string first_;
};

void CheckStrip(Problems& pr, const std::string& at, const AppendageStrip& s) {
  pr.NonNegative(at + ".area_m2", s.area_m2);
  pr.NonNegative(at + ".chord_m", s.chord_m);
  pr.NonNegative(at + ".thickness_chord", s.thickness_chord);
  pr.NonNegative(at + ".volume_m3", s.volume_m3);
  pr.Finite(at + ".depth_m", s.depth_m);
  if (pr.ok() && s.area_m2 > 0 && !(s.chord_m > 0)) {
    pr.Fail(at + ".chord_m", "0 on a strip with wetted area — expected its chord");
  }
}

void CheckCondition(Problems& pr, const std::string& at, const HullCondition& c,
                    const HydroParameters& p, const HullCondition& first) {
  pr.Positive(at + ".canoe_volume_m3", c.canoe_volume_m3);
  pr.Positive(at + ".lsm1_m", c.lsm1_m);
  pr.Positive(at + ".rrlsm4_m", c.rrlsm4_m);
  pr.Positive(at + ".rrlsm6_m", c.rrlsm6_m);
  pr.Positive(at + ".btr", c.btr);
  pr.Positive(at + ".beam_m", c.beam_m);
  pr.Positive(at + ".wetted_area_m2", c.wetted_area_m2);
  for (double v : {c.lsm1_ratio_xya, c.lsm4_ratio_xya, c.lsm1_ratio_xyb, c.lsm4_ratio_xyb,
                   c.x_max_section, c.lcb_fraction, c.lcf_fraction, c.cwpa, c.cm}) {
    pr.Finite(at + " network input", v);
  }
  pr.NonNegative(at + ".canoe_lateral_area_m2", c.canoe_lateral_area_m2);
  pr.NonNegative(at + ".canoe_effective_draft_m", c.canoe_effective_draft_m);
  pr.Finite(at + ".hull_yaw_asymmetry_rad", c.hull_yaw_asymmetry_rad);
  pr.Positive(at + ".effective_draft_m", c.effective_draft_m);
  pr.Finite(at + ".keel_root_depth_m", c.keel_root_depth_m);
  pr.NonNegative(at + ".canard_root_depth_m", c.canard_root_depth_m);
  pr.NonNegative(at + ".max_draft_m", c.max_draft_m);
  if (pr.ok() && c.appendages.size() != p.appendages.size()) {
    pr.Fail(at + ".appendages", std::to_string(c.appendages.size()) + " appendages — expected " +
                                    std::to_string(p.appendages.size()) +
                                    " (one per HydroParameters::appendages)");
  }
  for (size_t a = 0; pr.ok() && a < c.appendages.size(); ++a) {
    const std::string aat = at + ".appendages[" + std::to_string(a) + "]";
    const AppendageCondition& ac = c.appendages[a];
    pr.NonNegative(aat + ".lift_area_m2", ac.lift_area_m2);
    if (pr.ok() && ac.strips.size() != first.appendages[a].strips.size()) {
      pr.Fail(aat + ".strips", std::to_string(ac.strips.size()) + " strips — expected " +
                                   std::to_string(first.appendages[a].strips.size()) +
                                   " as in every condition");
    }
    for (size_t s = 0; pr.ok() && s < ac.strips.size(); ++s) {
      CheckStrip(pr, aat + ".strips[" + std::to_string(s) + "]", ac.strips[s]);
    }
  }
}

void CheckPropeller(Problems& pr, const PropellerData& pd) {
  if (pd.installation == PropellerInstallation::kNone ||
      pd.installation == PropellerInstallation::kTractor) {
    return;
  }
  if (pd.blades < 2) {
    pr.Fail("propeller.blades", std::to_string(pd.blades) + " — expected 2 or more");
  }
  for (auto [name, v] : {std::pair{"prd_m", pd.prd_m},
                         {"phd_m", pd.phd_m},
                         {"phl_m", pd.phl_m},
                         {"psd_m", pd.psd_m},
                         {"esl_m", pd.esl_m},
                         {"psa_rad", pd.psa_rad},
                         {"st1_m", pd.st1_m},
                         {"st2_m", pd.st2_m},
                         {"st4_m", pd.st4_m},
                         {"st5_m", pd.st5_m},
                         {"apt_m", pd.apt_m},
                         {"aph_m", pd.aph_m},
                         {"apb_m", pd.apb_m},
                         {"skeg_area_m2", pd.skeg_area_m2}}) {
    pr.NonNegative(std::string("propeller.") + name, v);
  }
}

void CheckTransom(Problems& pr, const TransomData& t) {
  if (!t.present) return;
  pr.Finite("transom.lower_edge_height_m", t.lower_edge_height_m);
  pr.Finite("transom.profile_height_m", t.profile_height_m);
  pr.NonNegative("transom.overhang_m", t.overhang_m);
  pr.NonNegative("transom.overhang_per_rise", t.overhang_per_rise);
  pr.Positive("transom.ams1_m2", t.ams1_m2);
  pr.Ascending("transom.area_height_m", t.area_height_m);
  if (pr.ok() && (t.area_height_m.size() < 2 || t.area_height_m.size() != t.area_m2.size())) {
    pr.Fail("transom.area_m2", std::to_string(t.area_m2.size()) + " areas for " +
                                   std::to_string(t.area_height_m.size()) +
                                   " heights — expected one per height, at least two");
  }
  for (size_t i = 0; pr.ok() && i < t.area_m2.size(); ++i) {
    pr.NonNegative("transom.area_m2[" + std::to_string(i) + "]", t.area_m2[i]);
  }
  pr.NonNegative("transom.crew_mass_kg", t.crew_mass_kg);
  pr.Positive("transom.gml_m", t.gml_m);
  pr.NonNegative("transom.lcf_to_transom_m", t.lcf_to_transom_m);
}

}  // namespace

std::string ParametersProblem(const HydroParameters& p) {
  Problems pr;
  if (p.heel_rad.empty()) pr.Fail("heel_rad", "empty — expected the heel angles of the conditions");
  pr.Ascending("heel_rad", p.heel_rad);
  if (pr.ok() && p.heel_rad.front() != 0) {
    pr.Fail("heel_rad[0]", FormatNumber(p.heel_rad.front()) + " — expected 0 (upright)");
  }
  if (pr.ok() && (p.buoyancy_fraction.empty() || p.buoyancy_fraction.front() != 1)) {
    pr.Fail("buoyancy_fraction", "expected 1 first (the hull at its sailing displacement)");
  }
  for (size_t v = 1; pr.ok() && v < p.buoyancy_fraction.size(); ++v) {
    const double f = p.buoyancy_fraction[v];
    if (!(f > 0 && f < p.buoyancy_fraction[v - 1])) {
      pr.Fail("buoyancy_fraction[" + std::to_string(v) + "]",
              FormatNumber(f) + " — expected a positive value below the one before it");
    }
  }
  const size_t nh = p.heel_rad.size(), nv = p.buoyancy_fraction.size();
  if (pr.ok() && p.conditions.size() != nh * nv) {
    pr.Fail("conditions", std::to_string(p.conditions.size()) + " conditions — expected " +
                              std::to_string(nh * nv) + " (heel angles x buoyancy fractions)");
  }
  for (size_t v = 0; pr.ok() && v < nv; ++v) {
    for (size_t h = 0; pr.ok() && h < nh; ++h) {
      const std::string at = "conditions[" + std::to_string(v * nh + h) + "]";
      const HullCondition& c = p.conditions[v * nh + h];
      if (c.heel_rad != p.heel_rad[h] || c.buoyancy_fraction != p.buoyancy_fraction[v]) {
        pr.Fail(at, "at heel " + FormatNumber(c.heel_rad) + " rad, fraction " +
                        FormatNumber(c.buoyancy_fraction) + " — expected heel_rad[" +
                        std::to_string(h) + "] and buoyancy_fraction[" + std::to_string(v) + "]");
      }
      CheckCondition(pr, at, c, p, p.conditions.front());
    }
  }
  if (pr.ok() && !p.flying.empty() && p.flying.size() != nh) {
    pr.Fail("flying", std::to_string(p.flying.size()) + " conditions — expected " +
                          std::to_string(nh) + " (one per heel angle) or none");
  }
  for (size_t h = 0; pr.ok() && h < p.flying.size(); ++h) {
    const std::string at = "flying[" + std::to_string(h) + "]";
    if (p.flying[h].heel_rad != p.heel_rad[h]) {
      pr.Fail(at, "at heel " + FormatNumber(p.flying[h].heel_rad) + " rad — expected heel_rad[" +
                      std::to_string(h) + "]");
    }
    CheckCondition(pr, at, p.flying[h], p, p.conditions.front());
  }
  pr.Positive("displacement_kg", p.displacement_kg);
  pr.NonNegative("canard.span_m", p.canard.span_m);
  pr.Finite("canard.angle_rad", p.canard.angle_rad);
  pr.NonNegative("centreboard.ecm_m", p.centreboard.ecm_m);
  pr.NonNegative("centreboard.cbtc_m", p.centreboard.cbtc_m);
  pr.NonNegative("centreboard.cbmc_m", p.centreboard.cbmc_m);
  pr.NonNegative("centreboard.cbrc_m", p.centreboard.cbrc_m);
  CheckPropeller(pr, p.propeller);
  CheckTransom(pr, p.transom);
  for (size_t f = 0; pr.ok() && f < p.foils.size(); ++f) {
    const FoilGeometry& foil = p.foils[f];
    const std::string at = "foils[" + std::to_string(f) + "]";
    pr.Positive(at + ".area_m2", foil.area_m2);
    pr.Positive(at + ".span_m", foil.span_m);
    pr.Finite(at + ".centre_y_m", foil.centre_y_m);
    pr.Finite(at + ".centre_z_m", foil.centre_z_m);
    const double norm = std::hypot(foil.normal_y, foil.normal_z);
    if (pr.ok() && !(std::fabs(norm - 1) < 1e-6)) {
      pr.Fail(at + ".normal", "length " + FormatNumber(norm) + " — expected a unit vector");
    }
  }
  const GyradiusInputs& g = p.gyradius;
  for (auto [name, v] : {std::pair{"mast_rigging_kg", g.mast_rigging_kg},
                         {"default_mast_rigging_kg", g.default_mast_rigging_kg},
                         {"sail_area_m2", g.sail_area_m2},
                         {"anchor_chain_kg", g.anchor_chain_kg},
                         {"loa_m", g.loa_m}}) {
    pr.NonNegative(std::string("gyradius.") + name, v);
  }
  for (auto [name, v] : {std::pair{"mast_rigging_vcg_m", g.mast_rigging_vcg_m},
                         {"default_mast_rigging_vcg_m", g.default_mast_rigging_vcg_m},
                         {"hbi_m", g.hbi_m},
                         {"anchor_chain_x_m", g.anchor_chain_x_m},
                         {"lcg_x_m", g.lcg_x_m}}) {
    pr.Finite(std::string("gyradius.") + name, v);
  }
  return pr.first();
}

}  // namespace orc::hydro
