#pragma once

#include <string>

#include "lib/rig/hull_inputs.h"
#include "proto/boat.pb.h"
#include "proto/common.pb.h"
#include "proto/lpp.pb.h"

namespace orc::rig {

// The hull inputs of riganal, read from a stage file: lpp.pb (orc.v1.Lpp), or
// an orc.v1.RigHullInputs file (any of the three formats) for hulls without
// offsets. x_mizzen_m, the mizzen mast's distance from the stem (0 without a
// mizzen), locates HBIY on lpp's sheer profile. InputError naming the file
// for any other schema.
struct LoadedHullInputs {
  HullInputs hull;
  std::string sha256;              // of the file's bytes
  std::string schema;              // the schema read
  orc::v1::Provenance provenance;  // the file's own, for io::CheckPartners
};
LoadedHullInputs ReadHullInputs(const std::string& path, double x_mizzen_m = 0);

// The mizzen mast's distance from the stem (boat rig.mizzen.stem_to_mizzen_m),
// 0 without a mizzen: where HBIY is taken.
double MizzenMastX(const orc::v1::Boat& boat);

// The hull inputs of riganal from an lpp.pb already read (ReadHullInputs
// calls it): HBI at the mast, HBIY on the sheer profile at x_mizzen_m (0: no
// mizzen), LOA, LSM1, BMAX, the upright freeboard and side area of eq 5.28,
// RM at 25 degrees, CARM of eq 4.30 and the default crew weight, each from
// the lpp.pb field the ORC name says.
HullInputs HullInputsFromLpp(const orc::v1::Lpp& lpp, double x_mizzen_m = 0);

}  // namespace orc::rig
