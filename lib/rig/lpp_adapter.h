#pragma once

#include <string>
#include <vector>

#include "lib/rig/hull_inputs.h"

namespace orc::rig {

// The hull inputs of riganal, read from a stage file: lpp.pb (orc.v1.Lpp), or
// an orc.v1.RigHullInputs file (any of the three formats) for hulls without
// offsets. x_mizzen_m, the mizzen mast's distance from the stem (0 without a
// mizzen), locates HBIY on lpp's sheer profile. InputError naming the file
// for any other schema.
struct LoadedHullInputs {
  HullInputs hull;
  std::string sha256;  // of the file's bytes
  std::string schema;  // the schema read
  std::vector<std::string> stand_ins;  // those the file's Provenance lists
};
LoadedHullInputs ReadHullInputs(const std::string& path, double x_mizzen_m = 0);

}  // namespace orc::rig
