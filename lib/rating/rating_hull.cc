#include "lib/rating/rating_hull.h"

#include <cmath>
#include <memory>

#include "lib/core/error.h"
#include "lib/core/sha256.h"
#include "lib/core/text.h"
#include "lib/io/stage_file.h"
#include "proto/lpp.pb.h"
#include "proto/rated.pb.h"

namespace orc::rating {

namespace {

RatingHull FromInputs(const orc::v1::RatingHullInputs& in) {
  RatingHull h;
  h.loa_m = in.loa_m();
  h.imsl_m = in.imsl_m();
  h.draft_m = in.draft_m();
  h.max_beam_m = in.max_beam_m();
  h.displacement_kg = in.displacement_kg();
  h.sailing_displacement_kg = in.sailing_displacement_kg();
  h.sailing_volume_m3 = in.sailing_volume_m3();
  h.wetted_surface_m2 = in.wetted_surface_m2();
  h.stability_index = in.stability_index();
  h.default_crew_weight_kg = in.default_crew_weight_kg();
  return h;
}

// IMS L and the DA volume and wetted surface in sailing trim (3.6.1: the
// boat as raced); draft and displacement as measured. WSS is hull and
// appendages: the feed's WSS (25.5 m2 for a 10.7 m cruiser-racer) is that
// sum, not the canoe body alone (about 20 m2), and the DA check against
// the feed uses it (tests/rating/da_feed_test.cc). lpp computes no
// stability index.
RatingHull FromLpp(const orc::v1::Lpp& lpp) {
  RatingHull h;
  h.loa_m = lpp.hull().loa_m();
  h.imsl_m = lpp.sailing_trim().lengths().imsl_m();
  h.draft_m = lpp.measurement_trim().tmax_m();
  h.max_beam_m = lpp.hull().bmax_m();
  h.displacement_kg = lpp.measurement_trim().displacement_kg();
  h.sailing_displacement_kg = lpp.sailing_trim().displacement_kg();
  h.sailing_volume_m3 = lpp.sailing_trim().volume_m3();
  h.wetted_surface_m2 =
      lpp.sailing_trim().wetted_area_canoe_m2() + lpp.sailing_trim().wetted_area_appendages_m2();
  h.default_crew_weight_kg = lpp.sailing_trim_weights().crew_default_kg();
  return h;
}

}  // namespace

LoadedRatingHull ReadRatingHull(const std::string& path) {
  LoadedRatingHull loaded;
  std::unique_ptr<google::protobuf::Message> file =
      io::ReadStageOf(path, {orc::v1::Lpp::descriptor(), orc::v1::RatingHullInputs::descriptor()});
  loaded.sha256 = Sha256Hex(ReadFileBytes(path));
  loaded.provenance = io::ProvenanceOf(*file);
  if (dynamic_cast<const orc::v1::Lpp*>(file.get()) != nullptr) {
    loaded.lpp.reset(static_cast<const orc::v1::Lpp*>(file.release()));
    loaded.hull = FromLpp(*loaded.lpp);
  } else if (const auto* in = dynamic_cast<const orc::v1::RatingHullInputs*>(file.get())) {
    loaded.hull = FromInputs(*in);
  } else {
    Check(false, "ReadStageOf returned " + std::string(file->GetDescriptor()->full_name()));
  }
  const RatingHull& h = loaded.hull;
  const std::pair<const char*, double> positive[] = {
      {"loa_m", h.loa_m},
      {"imsl_m", h.imsl_m},
      {"draft_m", h.draft_m},
      {"max_beam_m", h.max_beam_m},
      {"displacement_kg", h.displacement_kg},
      {"sailing_displacement_kg", h.sailing_displacement_kg},
      {"sailing_volume_m3", h.sailing_volume_m3},
      {"wetted_surface_m2", h.wetted_surface_m2}};
  for (const auto& [name, value] : positive) {
    if (!(value > 0) || !std::isfinite(value)) {
      throw InputError(
          path, 0,
          std::string(name) + ": " + FormatNumber(value) + " — expected a positive quantity (SI)");
    }
  }
  for (const auto& [name, value] :
       {std::pair{"stability_index", h.stability_index},
        std::pair{"default_crew_weight_kg", h.default_crew_weight_kg}}) {
    if (!(value >= 0) || !std::isfinite(value)) {
      throw InputError(path, 0,
                       std::string(name) + ": " + FormatNumber(value) + " — expected >= 0");
    }
  }
  return loaded;
}

}  // namespace orc::rating
