#pragma once

#include <memory>
#include <string>
#include <vector>

#include "proto/common.pb.h"
#include "proto/lpp.pb.h"

namespace orc::rating {

// What da-nmp and certify take from the hull (lpp.pb), SI.
struct RatingHull {
  double loa_m = 0;
  double imsl_m = 0;  // IMS L
  double draft_m = 0;
  double max_beam_m = 0;
  double displacement_kg = 0;  // measurement trim
  double sailing_displacement_kg = 0;
  double sailing_volume_m3 = 0;  // DA ratios (3.6.1)
  double wetted_surface_m2 = 0;  // hull and appendages, sailing trim
  double stability_index = 0;
  double default_crew_weight_kg = 0;  // eq 4.1
};

struct LoadedRatingHull {
  RatingHull hull;
  std::string sha256;              // of the file's bytes
  orc::v1::Provenance provenance;  // the file's own, for io::CheckPartners
  // The whole file when it is lpp.pb (the certificate prints more of it);
  // null for a RatingHullInputs file.
  std::shared_ptr<const orc::v1::Lpp> lpp;
};

// Reads lpp.pb (orc.v1.Lpp) or an orc.v1.RatingHullInputs file (for a
// polar rated on a given hull without lpp; tests), in any of the three
// formats. InputError naming the file for another schema or for a quantity
// that is not positive (the stability index and default crew weight may be 0).
LoadedRatingHull ReadRatingHull(const std::string& path);

}  // namespace orc::rating
