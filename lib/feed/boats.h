#pragma once

#include <functional>
#include <string>
#include <vector>

#include "lib/feed/boat_design.h"
#include "lib/feed/feed_reader.h"
#include "lib/rules/rules.h"

namespace orc::feed {

// How orcfeed boats works.
struct BoatsOptions {
  std::vector<std::string> ref_nos;  // only these RefNos (empty: every certificate)
  int limit = 0;                     // at most this many boats, in feed order (0: no limit)
  int max_iterations = 10;           // hull fits against lpp per boat
  int jobs = 1;                      // certificates fitted in parallel
  // Relative tolerances at which the fit stops: IMS L and displacement
  // 0.2 %, wetted surface 0.5 % (the acceptance is 1 %, 1 % and 3 %).
  double length_tolerance = 0.002;
  double displacement_tolerance = 0.002;
  double wetted_surface_tolerance = 0.005;
  // Called after each certificate with the number done and the total (from
  // the worker threads, one call at a time); empty: no progress reports.
  std::function<void(size_t done, size_t total)> progress;

  bool IsValid(std::string* why) const;
};

// A boat made from a certificate: the three files of its folder, and how
// near lpp and riganal come to the certificate.
struct MadeBoat {
  std::string ref_no;
  std::string source;  // the feed file
  int line = 0;
  std::string offsets;             // boat.off
  std::string boat_text;           // boat.txtpb
  orc::v1::Certificate published;  // published.pb: the certificate as imported
  BoatTargets target;              // published
  // lpp (sailing-trim IMS L and wetted surface, measurement-trim
  // displacement and draft, the hull's LOA and maximum beam) and riganal's
  // rated areas, on the files as written.
  BoatTargets achieved;
  int iterations = 0;
  std::vector<std::string> notes;  // guesses and targets out of reach
};

struct BoatsResult {
  std::vector<MadeBoat> boats;  // in feed order
  // Records the feeds could not give and certificates that cannot be
  // represented, each with the reason.
  std::vector<BadRecord> left_out;
};

// One certificate to a boat: the design of boat_design.h, then hullgen's
// LWL, displacement and wetted-surface targets corrected until lpp's IMS L,
// displacement and wetted surface meet the certificate's (a secant on LWL,
// ratios on the others). work_dir holds the boat file lpp reads while
// fitting. RecordError with the reason when the certificate cannot be
// represented. Deterministic.
MadeBoat MakeBoat(const FeedCertificate& certificate, const BoatsOptions& options,
                  const rules::LoadedRules& rules, const std::string& work_dir);

// Every selected certificate of the feeds (read as orcfeed import reads
// them: bad records and duplicate RefNos are left out with the reason).
// InputError when a file is not a feed or nothing at all can be read.
BoatsResult RunBoats(const std::vector<std::string>& feeds, const BoatsOptions& options,
                     const rules::LoadedRules& rules, const std::string& work_dir);

// Writes FLEET/<RefNo>/ for every boat (boat.off, boat.txtpb, published.pb),
// FLEET/boats.csv (published against achieved, one line a boat) and
// FLEET/left-out.txt. A new boat folder appears whole (written beside it,
// then renamed); in an existing one only the files whose bytes change are
// replaced, so that a make over the fleet reruns only what changed.
void WriteFleet(const BoatsResult& result, const std::string& fleet_dir);

// FLEET/boats.csv. Its lps_deg is the certificate's stability index (0
// where it has none), lps_fit_deg the made boat's LPS: a comparison only,
// the stability is not fitted to it (TypicalGm).
std::string FitTable(const std::vector<MadeBoat>& boats);

}  // namespace orc::feed
