#include "lib/boat/boat_file.h"

#include <filesystem>

#include "lib/boat/defaults.h"
#include "lib/boat/validate.h"
#include "lib/core/sha256.h"
#include "lib/core/text.h"
#include "lib/io/text_input.h"

namespace orc::boat {

LoadedBoat ReadBoat(const std::string& path, const orc::v1::Rules& rules) {
  LoadedBoat loaded;
  const io::TextInput input(path, &loaded.boat);
  ValidateBoat(loaded.boat, input);
  ApplyBoatDefaults(rules.rig(), &loaded.boat);
  loaded.sha256 = input.sha256();
  return loaded;
}

io::Partner BoatPartner(const LoadedBoat& boat, const std::string& path) {
  io::Partner partner{"boat", path, boat.sha256, {}, ""};
  const std::string& named = boat.boat.identity().offset_file();
  if (named.empty()) return partner;
  const std::filesystem::path offsets = std::filesystem::path(path).parent_path() / named;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(offsets, ec)) return partner;  // nothing to compare
  orc::v1::InputDigest digest;
  digest.set_role("offsets");
  digest.set_sha256(Sha256Hex(ReadFileBytes(offsets.string())));
  partner.made_from.push_back(digest);
  return partner;
}

}  // namespace orc::boat
