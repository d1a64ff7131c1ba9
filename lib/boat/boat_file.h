#pragma once

#include <string>

#include "lib/io/partners.h"
#include "proto/boat.pb.h"
#include "proto/rules.pb.h"

namespace orc::boat {

// A boat file read, validated and completed with its documented defaults.
struct LoadedBoat {
  orc::v1::Boat boat;  // boat.defaulted lists the defaults applied
  std::string sha256;  // of the file's bytes, for the reader's Provenance
};

// Reads boat.txtpb (also .json or .pb by extension), validates it
// (ValidateBoat) and applies the defaults that need no hull
// (ApplyBoatDefaults). Bad input throws InputError
// "boat.txtpb:LINE: field path: what is wrong — what was expected".
LoadedBoat ReadBoat(const std::string& path, const orc::v1::Rules& rules);

// The boat file read from path as a partner of the stage files read with it
// (io::CheckPartners, role "boat"): made from the offset file its identity
// names (offset_file, relative to the boat file's folder) when that file is
// there to digest, so that lpp can tell a hull.pb made from another boat's
// offsets.
io::Partner BoatPartner(const LoadedBoat& boat, const std::string& path);

}  // namespace orc::boat
