#include "lib/rating/rating_inputs.h"

#include "lib/boat/boat_file.h"
#include "lib/io/stage_file.h"

namespace orc::rating {

void RatingInputs::RecordIn(io::ProvenanceBuilder* provenance) const {
  provenance->Input("lpp", hull_sha256).Input("rig", rig_sha256).Input("boat", boat_sha256);
}

RatingInputs ReadRatingInputs(const std::string& hull_path, const std::string& rig_path,
                              const std::string& boat_path, const orc::v1::Rules& rules) {
  RatingInputs in;
  LoadedRatingHull hull = ReadRatingHull(hull_path);
  in.hull = hull.hull;
  in.lpp = std::move(hull.lpp);
  in.hull_sha256 = hull.sha256;
  in.rig_sha256 = io::ReadStageFile(rig_path, &in.rig);
  boat::LoadedBoat boat = boat::ReadBoat(boat_path, rules);
  in.partners = {io::StagePartner("lpp", hull_path, hull.sha256, hull.provenance),
                 io::StagePartner("rig", rig_path, in.rig_sha256, in.rig.provenance()),
                 boat::BoatPartner(boat, boat_path)};
  in.boat = std::move(boat.boat);
  in.boat_sha256 = boat.sha256;
  return in;
}

}  // namespace orc::rating
