#include "lib/rating/rating_inputs.h"

#include "lib/boat/boat_file.h"
#include "lib/io/stage_file.h"
#include "lib/rules/stand_ins.h"

namespace orc::rating {

void RatingInputs::RecordIn(io::ProvenanceBuilder* provenance) const {
  provenance->Input("lpp", hull_sha256).Input("rig", rig_sha256).Input("boat", boat_sha256);
  provenance->StandIns(stand_ins);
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
  in.stand_ins = rules::StandInsIn(rules, {boat::kRulesRead});
  const auto& hull_listed = hull.provenance.stand_ins();
  const auto& rig_listed = in.rig.provenance().stand_ins();
  in.stand_ins.insert(in.stand_ins.end(), hull_listed.begin(), hull_listed.end());
  in.stand_ins.insert(in.stand_ins.end(), rig_listed.begin(), rig_listed.end());
  return in;
}

}  // namespace orc::rating
