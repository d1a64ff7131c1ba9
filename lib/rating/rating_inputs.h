#pragma once

#include <memory>
#include <string>

#include "lib/io/partners.h"
#include "lib/io/provenance.h"
#include "lib/rating/rating_hull.h"
#include "proto/boat.pb.h"
#include "proto/rig.pb.h"
#include "proto/rules.pb.h"

namespace orc::rating {

// The files da-nmp and certify both read beside their main input: the hull
// quantities (lpp.pb), the rig analysis (rig.pb) and the boat file, read,
// validated (the boat file with its defaults applied) and digested.
struct RatingInputs {
  RatingHull hull;
  std::shared_ptr<const orc::v1::Lpp> lpp;  // null when the hull file is not lpp.pb
  orc::v1::RigAnalysis rig;
  orc::v1::Boat boat;
  std::string hull_sha256, rig_sha256, boat_sha256;
  // The three files as partners of the stage's main input (roles lpp, rig,
  // boat), for io::CheckPartners.
  std::vector<io::Partner> partners;

  // Records the three files in a Provenance (roles lpp, rig, boat).
  void RecordIn(io::ProvenanceBuilder* provenance) const;
};

RatingInputs ReadRatingInputs(const std::string& hull_path, const std::string& rig_path,
                              const std::string& boat_path, const orc::v1::Rules& rules);

}  // namespace orc::rating
