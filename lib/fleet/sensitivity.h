#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "lib/fleet/variation.h"

namespace orc::fleet {

// The ratings whose change is reported, in this order: GPH, ILCWA
// (Windward/Leeward ToD), APHD (All purpose ToD), OSN (Coastal/Long
// distance ToD), all s/NM.
inline constexpr int kRatings = 4;
extern const std::array<const char*, kRatings> kRatingNames;

struct SensitivityOptions {
  std::string boat_dir;  // boat.off and boat.txtpb
  // The changes to make; empty: DefaultVariations().
  std::vector<VariationSpec> variations;
  std::string makefile;  // Makefile.fleet
  std::string bin_dir;   // the stage binaries it runs
  std::string rules;     // rules file for every stage; empty: the Makefile's default
  // Where the temporary fleet (fleet/ with one folder per variant, out/ with
  // their stage files) lives. Empty: a new temporary folder, removed at the
  // end. A folder given is kept, and a rerun there redoes only the variants
  // whose files changed.
  std::string work_dir;
  int jobs = 1;  // make -j
  // Told each step (the base run, the variants' run); may be empty.
  std::function<void(const std::string&)> progress;
  bool IsValid(std::string* why) const;
};

// One variant's effect on the ratings.
struct SensitivityRow {
  std::string measurement, description, unit;
  double base_value = 0;
  double delta = 0;  // as realised: lpp's for displacement and draft, else as written
  bool ok = false;
  std::string failure;                         // when !ok: the stage that failed and its message
  std::array<double, kRatings> rating{};       // the variant's, s/NM
  std::array<double, kRatings> change{};       // variant less base, s/NM
  std::array<double, kRatings> per_unit{};     // s/NM per m or kg
  std::array<double, kRatings> per_percent{};  // s/NM per 1 % of base_value
};

struct SensitivityResult {
  std::string boat;  // name and sail number
  std::string boat_dir;
  std::array<double, kRatings> base{};  // the base boat's ratings
  std::vector<SensitivityRow> rows;     // by |GPH per %|, largest first; failures last
  int failed = 0;
};

// Builds the temporary fleet (the base boat and one folder per variant),
// runs Makefile.fleet on it (the base first: the variants need its lpp.pb,
// then every variant; each variant's hull.pb is the base's when its offsets
// are) and reads the certificates. InputError when the options or the boat
// folder are bad or the base boat fails; a variant that fails is a row with
// its failure.
SensitivityResult RunSensitivity(const SensitivityOptions& options);

// The report: one HTML page (readable on a phone) or CSV rows.
std::string SensitivityHtml(const SensitivityResult& result);
std::string SensitivityCsv(const SensitivityResult& result);

}  // namespace orc::fleet
