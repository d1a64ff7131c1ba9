#include "lib/fleet/sensitivity.h"

#include <stdlib.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>

#include "lib/boat/boat_file.h"
#include "lib/certificate/certify.h"
#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/fleet/fleet_make.h"
#include "lib/io/atomic_file.h"
#include "lib/io/stage_file.h"
#include "lib/rules/rules.h"
#include "proto/rated.pb.h"

namespace orc::fleet {

const std::array<const char*, kRatings> kRatingNames = {"GPH", "ILCWA", "APHD", "OSN"};

namespace {

namespace fs = std::filesystem;

// Unrounded, as certify computes them before publication: the rounding to
// 0.1 s/NM would hide the effect of a small change.
std::array<double, kRatings> RatingsOf(const fs::path& rated_path,
                                       const orc::v1::RatingRules& rules) {
  const auto rated = io::ReadStage<orc::v1::Rated>(rated_path.string());
  // IMS L enters only CDL (eq 8.5), which is not reported: 0 for it.
  const orc::v1::Scoring s = certificate::UnroundedCourses(rated, rules, 0).scoring;
  return {s.gph_s_per_nm(), s.windward_leeward().tod_s_per_nm(), s.all_purpose().tod_s_per_nm(),
          s.coastal().tod_s_per_nm()};
}

// Writes a file only when its bytes change, so that make reruns only what
// a changed file feeds. Returns whether it wrote.
bool WriteIfChanged(const fs::path& path, const std::string& bytes) {
  if (fs::exists(path) && ReadFileBytes(path.string()) == bytes) return false;
  fs::create_directories(path.parent_path());
  io::WriteFileAtomic(path.string(), bytes);
  return true;
}

// The work folder: given (kept) or temporary (removed when done).
class WorkDir {
 public:
  explicit WorkDir(const std::string& given) {
    if (!given.empty()) {
      path_ = fs::absolute(given);
      fs::create_directories(path_);
      return;
    }
    std::string pattern = (fs::temp_directory_path() / "rating-sensitivity.XXXXXX").string();
    if (!mkdtemp(pattern.data())) {
      throw InputError(pattern + ": cannot create a temporary folder (" + std::strerror(errno) +
                       ") — expected a writable temporary directory, or --work FOLDER");
    }
    path_ = pattern;
    temporary_ = true;
  }
  ~WorkDir() {
    std::error_code ignored;
    if (temporary_) fs::remove_all(path_, ignored);
  }
  WorkDir(const WorkDir&) = delete;
  WorkDir& operator=(const WorkDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
  bool temporary_ = false;
};

// A folder name make and the shell take as they are.
std::string FolderName(size_t index, const std::string& measurement) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "v%02zu-", index + 1);
  std::string name = buf;
  for (char c : measurement) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return name;
}

BaseBoat ReadBase(const SensitivityOptions& options, const orc::v1::Rules& rules,
                  const fs::path& lpp_path) {
  const fs::path dir = options.boat_dir;
  const fs::path boat_path = dir / "boat.txtpb", off_path = dir / "boat.off";
  BaseBoat base;
  const io::LoadedFile file = io::LoadFile(boat_path.string());
  io::CheckHumanInput(file, io::Format::kText, *orc::v1::Boat::descriptor());
  io::ParseAs(file, io::Format::kText, &base.raw);
  base.defaulted = boat::ReadBoat(boat_path.string(), rules).boat;
  base.off_bytes = ReadFileBytes(off_path.string());
  base.off_name = off_path.string();
  base.lpp = io::ReadStage<orc::v1::Lpp>(lpp_path.string());
  return base;
}

}  // namespace

bool SensitivityOptions::IsValid(std::string* why) const {
  std::string problem;
  if (boat_dir.empty()) {
    problem = "no boat folder — expected a folder with boat.off and boat.txtpb";
  } else if (!fs::is_directory(boat_dir)) {
    problem = boat_dir + ": not a folder — expected a folder with boat.off and boat.txtpb";
  } else {
    for (const char* name : {"boat.off", "boat.txtpb"}) {
      if (problem.empty() && !fs::is_regular_file(fs::path(boat_dir) / name)) {
        problem = (fs::path(boat_dir) / name).string() + ": missing — expected the boat's " + name;
      }
    }
  }
  if (problem.empty() && !fs::is_regular_file(makefile)) {
    problem = makefile + ": no Makefile.fleet there — expected the pipeline's Makefile.fleet";
  }
  if (problem.empty() && !fs::is_directory(bin_dir))
    problem = bin_dir + ": no folder of stage binaries";
  if (problem.empty() && !(jobs >= 1 && jobs <= 256))
    problem = "jobs " + std::to_string(jobs) + " — expected 1 to 256";
  if (why) *why = problem;
  return problem.empty();
}

SensitivityResult RunSensitivity(const SensitivityOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("rating-sensitivity: " + why);
  const rules::LoadedRules rules = rules::RulesFromOption(options.rules);
  const std::vector<VariationSpec> specs =
      options.variations.empty() ? DefaultVariations() : options.variations;
  auto tell = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };

  WorkDir work(options.work_dir);
  const fs::path fleet = work.path() / "fleet", out = work.path() / "out";
  FleetMake make{fs::absolute(options.makefile).string(),
                 fleet.string(),
                 out.string(),
                 fs::absolute(options.bin_dir).string(),
                 options.rules.empty() ? "" : fs::absolute(options.rules).string(),
                 options.jobs};
  const fs::path log = work.path() / "make.log";

  // The base boat, as it is.
  const fs::path boat_dir = options.boat_dir;
  WriteIfChanged(fleet / "base" / "boat.off", ReadFileBytes((boat_dir / "boat.off").string()));
  WriteIfChanged(fleet / "base" / "boat.txtpb", ReadFileBytes((boat_dir / "boat.txtpb").string()));
  tell("the base boat through the pipeline");
  MakeTargets(make, {(out / "base" / "cert.pb").string()}, log.string());
  if (!fs::exists(out / "base" / "cert.pb")) {
    throw InputError("rating-sensitivity: the boat of " + options.boat_dir +
                     " has no certificate: " + FailureOf(make, "base", log.string()));
  }
  const BaseBoat base = ReadBase(options, rules.rules, out / "base" / "lpp.pb");

  SensitivityResult result;
  result.boat =
      base.raw.identity().name() +
      (base.raw.identity().sail_number().empty() ? "" : " " + base.raw.identity().sail_number());
  result.boat_dir = options.boat_dir;
  result.base = RatingsOf(out / "base" / "rated.pb", rules.rules.rating());

  // The variants: made first, so that a bad --vary stops before any run.
  std::vector<Variant> variants;
  for (const VariationSpec& spec : specs) variants.push_back(MakeVariant(spec, base));
  std::vector<std::string> folders, targets;
  for (size_t i = 0; i < variants.size(); ++i) {
    const std::string name = FolderName(i, variants[i].measurement);
    folders.push_back(name);
    targets.push_back((out / name / "cert.pb").string());
    const bool new_offsets = WriteIfChanged(fleet / name / "boat.off", variants[i].off_bytes);
    WriteIfChanged(fleet / name / "boat.txtpb", io::Serialize(variants[i].boat, io::Format::kText));
    // Offsets as the base's: its hull.pb, made after them, saves off2hull.
    if (variants[i].off_bytes == base.off_bytes &&
        (new_offsets || !fs::exists(out / name / "hull.pb"))) {
      fs::create_directories(out / name);
      io::WriteFileAtomic((out / name / "hull.pb").string(),
                          ReadFileBytes((out / "base" / "hull.pb").string()));
    }
  }
  tell(std::to_string(variants.size()) + " variants through the pipeline");
  MakeTargets(make, targets, log.string());

  for (size_t i = 0; i < variants.size(); ++i) {
    const Variant& v = variants[i];
    SensitivityRow row;
    row.measurement = v.measurement;
    row.description = v.description;
    row.unit = v.unit;
    row.base_value = v.base_value;
    row.delta = v.delta;
    const fs::path cert = out / folders[i] / "cert.pb";
    if (!fs::exists(cert)) {
      row.failure = FailureOf(make, folders[i], log.string());
    } else {
      const std::optional<double> before = MeasuredByLpp(v.measurement, base.lpp);
      if (before) {
        const auto lpp = io::ReadStage<orc::v1::Lpp>((out / folders[i] / "lpp.pb").string());
        row.base_value = *before;
        row.delta = *MeasuredByLpp(v.measurement, lpp) - *before;
      }
      if (!(std::abs(row.delta) > 1e-9 * std::max(1.0, row.base_value))) {
        row.failure = "lpp found no change of " + v.measurement;
      } else {
        row.ok = true;
        row.rating = RatingsOf(out / folders[i] / "rated.pb", rules.rules.rating());
        for (int r = 0; r < kRatings; ++r) {
          row.change[r] = row.rating[r] - result.base[r];
          row.per_unit[r] = row.change[r] / row.delta;
          row.per_percent[r] = row.per_unit[r] * row.base_value / 100;
        }
      }
    }
    if (!row.ok) ++result.failed;
    result.rows.push_back(row);
  }
  std::stable_sort(result.rows.begin(), result.rows.end(),
                   [](const SensitivityRow& a, const SensitivityRow& b) {
                     if (a.ok != b.ok) return a.ok;
                     return std::abs(a.per_percent[0]) > std::abs(b.per_percent[0]);
                   });
  return result;
}

}  // namespace orc::fleet
