#include "lib/feed/boats.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <tuple>

#include "lib/boat/boat_file.h"
#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/core/units.h"
#include "lib/core/version.h"
#include "lib/feed/import.h"
#include "lib/io/atomic_file.h"
#include "lib/io/stage_file.h"
#include "lib/lpp/boat_inputs.h"
#include "lib/lpp/lpp.h"
#include "lib/offsets/off_parser.h"
#include "lib/offsets/off_writer.h"
#include "lib/rig/lpp_adapter.h"
#include "lib/rig/riganal.h"
#include "lib/rig/sail_inventory.h"

namespace orc::feed {
namespace {

namespace fs = std::filesystem;

std::string BaseName(const std::string& path) { return fs::path(path).filename().string(); }

double Relative(double achieved, double target) { return target > 0 ? achieved / target - 1 : 0; }

// lpp computing only what the fit reads: the upright trims do not depend on
// the heel and volume tables, and a 5 degree righting-arm curve finds the
// LPS to about a degree.
lpp::LppOptions FitLppOptions() {
  lpp::LppOptions o;
  o.heel_table_rad = {0};
  o.rm_curve_step_rad = units::Radians(5);
  o.volume_rows = 2;
  return o;
}

struct Measured {
  BoatTargets values;
  orc::v1::Lpp lpp;
  std::vector<std::string> warnings;  // lpp's and riganal's on the boat as written
  double mdl_max_m = 0;               // eq 5.31: a larger mast section adds to the mainsail girths
};

// The boat file as written: the design, its freeboards on the hull built,
// where it came from, and a header saying so.
std::string BoatText(const orc::v1::Boat& boat, const MadeBoat& made, const std::string& name) {
  std::string text =
      "# " + name + ": derived from ORC certificate RefNo " + made.ref_no + " of " +
      BaseName(made.source) + " (line " + std::to_string(made.line) +
      ") by orcfeed boats.\n"
      "# Not measured: the hull (boat.off) is hullgen's and the rig and sails are\n"
      "# chosen so that lpp and riganal reproduce the certificate's published data\n"
      "# (published.pb beside this file). Field meanings: pipelines/example-boat.txtpb.\n";
  for (const std::string& note : made.notes) text += "# Note: " + note + "\n";
  return text + io::Serialize(boat, io::Format::kText);
}

Measured Measure(const orc::v1::Hull& hull, const std::string& boat_path,
                 const rules::LoadedRules& rules, const lpp::LppOptions& options) {
  const boat::LoadedBoat loaded = boat::ReadBoat(boat_path, rules.rules);
  const lpp::SailAreas areas = rig::InventoryAreasOf(loaded.boat, rules.rules.rig());
  const lpp::LppInputs inputs =
      lpp::InputsFromBoat(loaded.boat, areas, boat_path, rules.rules.lpp());
  Measured m;
  lpp::LppResult lpp_result = lpp::RunLpp(hull, "boat.off", inputs, options, rules.rules.lpp());
  m.lpp = std::move(lpp_result.lpp);
  m.warnings = std::move(lpp_result.warnings);
  BoatTargets& v = m.values;
  v.loa_m = m.lpp.hull().loa_m();
  v.max_beam_m = m.lpp.hull().bmax_m();
  v.imsl_m = m.lpp.sailing_trim().lengths().imsl_m();
  v.draft_m = m.lpp.measurement_trim().tmax_m();
  v.displacement_kg = m.lpp.measurement_trim().displacement_kg();
  v.wetted_surface_m2 = m.lpp.sailing_trim().wetted_area_canoe_m2() +
                        m.lpp.sailing_trim().wetted_area_appendages_m2();
  v.lps_rad = m.lpp.stability().lps_rad();
  const rig::RiganalResult r = rig::RunRiganal(rig::RiganalOptions(), loaded.boat,
                                               rig::HullInputsFromLpp(m.lpp), rules.rules.rig());
  m.mdl_max_m = r.rig.mainsail().mdl_max_m();
  m.warnings.insert(m.warnings.end(), r.warnings.begin(), r.warnings.end());
  const auto& rated = r.rig.rated_areas();
  v.area_main_m2 = rated.main_measured_m2() > 0 ? rated.main_measured_m2() : rated.main_m2();
  v.area_jib_m2 = rated.jib_m2();
  v.area_symmetric_m2 = rated.symmetric_m2();
  v.area_asymmetric_m2 = rated.asymmetric_m2();
  return m;
}

void WriteWorkFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out.flush()) throw InputError(path, 0, "cannot write the fit's boat file");
}

bool SameBytes(const std::string& path, const std::string& bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  const std::string old((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return old == bytes;
}

}  // namespace

bool BoatsOptions::IsValid(std::string* why) const {
  std::string problem;
  if (limit < 0) problem = "--limit " + std::to_string(limit) + " — expected 0 (no limit) or more";
  if (max_iterations < 1 || max_iterations > 50) {
    problem = "max iterations " + std::to_string(max_iterations) + " — expected 1 to 50";
  }
  if (jobs < 1 || jobs > 256) problem = "--jobs " + std::to_string(jobs) + " — expected 1 to 256";
  for (double t : {length_tolerance, displacement_tolerance, wetted_surface_tolerance}) {
    if (!(t > 0 && t < 0.1)) problem = "fit tolerance " + FormatNumber(t) + " — expected 0 to 0.1";
  }
  if (why) *why = problem;
  return problem.empty();
}

MadeBoat MakeBoat(const FeedCertificate& c, const BoatsOptions& options,
                  const rules::LoadedRules& rules, const std::string& work_dir) {
  MadeBoat made;
  made.ref_no = c.certificate.identity().ref_no();
  made.source = c.source;
  made.line = c.line;
  made.published = c.certificate;
  BoatDesign design = DesignFromCertificate(c.certificate);
  made.target = design.targets;
  made.notes = design.notes;
  const BoatTargets& t = design.targets;

  orc::v1::Boat& boat = design.boat;
  auto* from = boat.mutable_derived_from();
  from->set_feed_file(BaseName(c.source));
  for (const auto& in : c.certificate.provenance().inputs()) {
    if (in.role() == "feed") from->set_feed_sha256(in.sha256());
  }
  from->set_line(c.line);
  from->set_ref_no(made.ref_no);
  from->set_tool(std::string("orcfeed boats ") + kVersion);

  const std::string boat_path = work_dir + "/" + made.ref_no + ".boat.txtpb";
  const lpp::LppOptions lpp_options = FitLppOptions();
  // The bow's share of the overhangs: plumb bows on modern boats.
  const int age = boat.identity().age_date().year();
  const double bow_fraction = age >= 2005 ? 0.3 : age >= 1990 ? 0.45 : 0.55;

  offsets::HullgenOptions hull_options = design.hull;
  const offsets::HullgenOptions typical = hull_options.Resolve();
  // The fitted quantities: a length parameter (LWL up to LOA; beyond it,
  // fuller ends and an immersed transom lengthen IMS L further), hullgen's
  // displacement and wetted-surface targets, and a scale on the keel's
  // chords for wetted surfaces the canoe body alone cannot reach.
  double length = hull_options.lwl_m;
  double displacement = t.displacement_kg;
  double wetted = 0.96 * t.wetted_surface_m2;  // below the DWL; the sailing trim floats deeper
  double keel_scale = 1.0;
  double prev_length = 0, prev_imsl = 0;
  std::string hull_note;
  Measured m;
  for (made.iterations = 1;; ++made.iterations) {
    offsets::HullgenOptions o = hull_options;
    const double beyond = std::max(0.0, length / t.loa_m - 1);  // 0 to 0.15
    o.lwl_m = std::min(length, t.loa_m);
    o.bow_overhang_m = bow_fraction * (t.loa_m - o.lwl_m);
    o.keel_line_exponent = std::max(0.8, typical.keel_line_exponent - 5 * beyond);
    o.transom_immersion_m = std::min(0.4, 3 * beyond) * o.canoe_draft_m;
    o.displacement_kg = displacement;
    o.wetted_surface_m2 = wetted;
    if (o.keel != offsets::KeelType::kNone) {
      o.keel_root_chord_m = std::min(0.45 * o.lwl_m, keel_scale * *typical.keel_root_chord_m);
      o.keel_tip_chord_m =
          *o.keel_root_chord_m * (*typical.keel_tip_chord_m / *typical.keel_root_chord_m);
      o.keel_x_m.reset();
    }
    std::string why;
    if (!o.IsValid(&why)) throw RecordError("hullgen cannot build it: " + why);
    offsets::HullgenResult built;
    try {
      built = offsets::GenerateHull(o);
    } catch (const InputError& e) {
      throw RecordError(e.what());
    }
    hull_note = built.target_note;
    hull_options.canoe_draft_m = built.canoe_draft_m;  // the next search starts there
    made.offsets = offsets::WriteOffsetFile(built.hull);
    const orc::v1::Hull hull = offsets::ParseOffsetFile(made.offsets, "boat.off", nullptr);
    auto* afloat = boat.mutable_afloat();
    afloat->set_ffm_m(std::round(built.freeboard_forward_m * 1e4) / 1e4);
    afloat->set_fam_m(std::round(built.freeboard_aft_m * 1e4) / 1e4);
    made.boat_text = BoatText(boat, made, boat.identity().name());
    WriteWorkFile(boat_path, made.boat_text);
    try {
      m = Measure(hull, boat_path, rules, lpp_options);
    } catch (const InputError& e) {
      throw RecordError(std::string("lpp or riganal rejects the synthesized boat: ") + e.what());
    }
    const BoatTargets& a = m.values;
    const double e_l = Relative(a.imsl_m, t.imsl_m),
                 e_d = Relative(a.displacement_kg, t.displacement_kg),
                 e_w = Relative(a.wetted_surface_m2, t.wetted_surface_m2);
    // A mast section beyond eq 5.31's limit would enlarge the rated
    // mainsail: keep it just inside (the limit grows with RM@25, so it is
    // known only once lpp has floated the boat).
    auto* rig = boat.mutable_rig();
    const double mdl_limit = std::floor(0.97 * m.mdl_max_m * 1000) / 1000;
    const bool mast_fits = rig->mdl1_m() <= m.mdl_max_m;
    if (!mast_fits && made.iterations < options.max_iterations) {
      const double scale = mdl_limit / rig->mdl1_m();
      rig->set_mdl1_m(mdl_limit);
      rig->set_mdt1_m(std::round(rig->mdt1_m() * scale * 1000) / 1000);
      rig->set_mdl2_m(std::round(rig->mdl2_m() * scale * 1000) / 1000);
      rig->set_mdt2_m(std::round(rig->mdt2_m() * scale * 1000) / 1000);
    }
    const bool done = mast_fits && std::fabs(e_l) < options.length_tolerance &&
                      std::fabs(e_d) < options.displacement_tolerance &&
                      std::fabs(e_w) < options.wetted_surface_tolerance;
    if (done || made.iterations >= options.max_iterations) break;
    // IMS L grows with the length parameter a little less than one for
    // one: a secant once two fits are known, within 60 % to 115 % of LOA.
    double slope = 0.9;
    if (prev_length > 0 && std::fabs(length - prev_length) > 1e-6) {
      slope = std::clamp((a.imsl_m - prev_imsl) / (length - prev_length), 0.2, 2.0);
    }
    prev_length = length;
    prev_imsl = a.imsl_m;
    length = std::clamp(length + (t.imsl_m - a.imsl_m) / slope, 0.6 * t.loa_m, 1.15 * t.loa_m);
    displacement *= t.displacement_kg / a.displacement_kg;
    if (hull_note.empty()) {
      wetted *= t.wetted_surface_m2 / a.wetted_surface_m2;
    } else {
      // The canoe body is at the end of its range: the keel makes up the
      // difference (its wetted surface is about twice its lateral area).
      const double appendages = m.lpp.sailing_trim().wetted_area_appendages_m2();
      const double keel_share = std::max(0.5 * appendages, 0.05 * t.wetted_surface_m2);
      keel_scale = std::clamp(
          keel_scale * (1 + (t.wetted_surface_m2 - a.wetted_surface_m2) / keel_share), 0.4, 3.0);
    }
  }
  std::remove(boat_path.c_str());
  made.achieved = m.values;
  if (!hull_note.empty()) made.notes.push_back("hullgen: " + hull_note);
  for (std::string w : m.warnings) {
    const size_t at = w.find(boat_path);  // the fit's own copy of the file: name it as written
    if (at != std::string::npos) w.replace(at, boat_path.size(), "boat.txtpb");
    made.notes.push_back("warning: " + w);
  }
  const bool warned = !m.warnings.empty();
  if (made.iterations >= options.max_iterations) {
    made.notes.push_back(
        "fit stopped after " + std::to_string(made.iterations) + " hulls: IMS L " +
        FormatNumber(std::round(1e4 * Relative(made.achieved.imsl_m, t.imsl_m)) / 100) +
        " %, displacement " +
        FormatNumber(std::round(1e4 * Relative(made.achieved.displacement_kg, t.displacement_kg)) /
                     100) +
        " %, wetted surface " +
        FormatNumber(
            std::round(1e4 * Relative(made.achieved.wetted_surface_m2, t.wetted_surface_m2)) /
            100) +
        " % off the certificate");
    made.boat_text = BoatText(boat, made, boat.identity().name());
  } else if (!hull_note.empty() || warned) {
    made.boat_text = BoatText(boat, made, boat.identity().name());
  }
  return made;
}

BoatsResult RunBoats(const std::vector<std::string>& feeds, const BoatsOptions& options,
                     const rules::LoadedRules& rules, const std::string& work_dir) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("orcfeed boats: " + why);
  ImportResult imported = RunImport(feeds, rules);
  BoatsResult result;
  result.left_out = std::move(imported.bad);

  // The selection, in feed order.
  std::vector<const FeedCertificate*> chosen;
  const std::set<std::string> wanted(options.ref_nos.begin(), options.ref_nos.end());
  std::set<std::string> found;
  for (const FeedCertificate& c : imported.certificates) {
    const std::string& ref = c.certificate.identity().ref_no();
    if (!wanted.empty() && !wanted.count(ref)) continue;
    if (options.limit > 0 && int(chosen.size()) >= options.limit) break;
    chosen.push_back(&c);
    found.insert(ref);
  }
  for (const std::string& ref : options.ref_nos) {
    if (!found.count(ref) && (options.limit == 0 || int(chosen.size()) < options.limit)) {
      result.left_out.push_back({"--ref", 0, ref, "no certificate of this RefNo in the feeds"});
    }
  }

  // Fitted in parallel; each certificate's result lands in its own slot, so
  // the order and the bytes do not depend on the number of jobs.
  struct Slot {
    std::optional<MadeBoat> boat;
    std::string reason;
  };
  std::vector<Slot> slots(chosen.size());
  std::atomic<size_t> next{0};
  size_t done = 0;
  std::mutex progress_lock;
  auto work = [&]() {
    for (size_t i = next++; i < chosen.size(); i = next++) {
      struct Report {
        ~Report() {
          if (!options.progress) return;
          std::lock_guard<std::mutex> hold(lock);
          options.progress(++done, total);
        }
        const BoatsOptions& options;
        std::mutex& lock;
        size_t& done;
        size_t total;
      } report{options, progress_lock, done, chosen.size()};
      try {
        slots[i].boat = MakeBoat(*chosen[i], options, rules, work_dir);
      } catch (const RecordError& e) {
        slots[i].reason = e.what();
      } catch (const InputError& e) {
        slots[i].reason = e.what();
      } catch (const InternalError& e) {
        slots[i].reason = std::string("internal error (a defect to report): ") + e.what();
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < std::min<int>(options.jobs, int(chosen.size())); ++j)
    threads.emplace_back(work);
  work();
  for (auto& th : threads) th.join();
  for (size_t i = 0; i < chosen.size(); ++i) {
    if (slots[i].boat) {
      result.boats.push_back(std::move(*slots[i].boat));
    } else {
      result.left_out.push_back({chosen[i]->source, chosen[i]->line,
                                 chosen[i]->certificate.identity().ref_no(),
                                 "cannot be represented: " + slots[i].reason});
    }
  }
  return result;
}

std::string FitTable(const std::vector<MadeBoat>& boats) {
  std::string out =
      "ref_no,feed,line,iterations,"
      "loa_m,loa_fit_m,imsl_m,imsl_fit_m,mb_m,mb_fit_m,draft_m,draft_fit_m,"
      "displacement_kg,displacement_fit_kg,wss_m2,wss_fit_m2,"
      "main_m2,main_fit_m2,jib_m2,jib_fit_m2,sym_m2,sym_fit_m2,asym_m2,asym_fit_m2,"
      "lps_deg,lps_fit_deg\n";
  for (const MadeBoat& b : boats) {
    const BoatTargets &t = b.target, &a = b.achieved;
    out += b.ref_no + "," + BaseName(b.source) + "," + std::to_string(b.line) + "," +
           std::to_string(b.iterations);
    for (auto [target, achieved, decimals] :
         {std::tuple{t.loa_m, a.loa_m, 4},
          {t.imsl_m, a.imsl_m, 4},
          {t.max_beam_m, a.max_beam_m, 4},
          {t.draft_m, a.draft_m, 4},
          {t.displacement_kg, a.displacement_kg, 1},
          {t.wetted_surface_m2, a.wetted_surface_m2, 3},
          {t.area_main_m2, a.area_main_m2, 3},
          {t.area_jib_m2, a.area_jib_m2, 3},
          {t.area_symmetric_m2, a.area_symmetric_m2, 3},
          {t.area_asymmetric_m2, a.area_asymmetric_m2, 3},
          {units::Degrees(t.lps_rad), units::Degrees(a.lps_rad), 1}}) {
      for (double v : {target, achieved}) {
        out += ',';
        out += FormatFixed(v, decimals);
      }
    }
    out += "\n";
  }
  return out;
}

void WriteFleet(const BoatsResult& result, const std::string& fleet_dir) {
  fs::create_directories(fleet_dir);
  for (const MadeBoat& b : result.boats) {
    const std::vector<std::pair<std::string, std::string>> files = {
        {"boat.off", b.offsets},
        {"boat.txtpb", b.boat_text},
        {"published.pb", io::Serialize(b.published, io::Format::kBinary)}};
    const fs::path folder = fs::path(fleet_dir) / b.ref_no;
    if (!fs::exists(folder)) {
      // Written beside, then renamed: the folder appears with all its files.
      const fs::path temp = fs::path(fleet_dir) / ("." + b.ref_no + ".new");
      fs::remove_all(temp);
      fs::create_directories(temp);
      for (const auto& [name, bytes] : files) io::WriteFileAtomic((temp / name).string(), bytes);
      fs::rename(temp, folder);
      continue;
    }
    for (const auto& [name, bytes] : files) {
      const std::string path = (folder / name).string();
      if (!SameBytes(path, bytes)) io::WriteFileAtomic(path, bytes);
    }
  }
  const std::string table = FitTable(result.boats);
  if (!SameBytes(fleet_dir + "/boats.csv", table))
    io::WriteFileAtomic(fleet_dir + "/boats.csv", table);
  std::string left;
  for (const BadRecord& b : result.left_out) left += b.Describe() + "\n";
  const std::string left_path = fleet_dir + "/left-out.txt";
  if (left.empty()) {
    fs::remove(left_path);
  } else if (!SameBytes(left_path, left)) {
    io::WriteFileAtomic(left_path, left);
  }
}

}  // namespace orc::feed
