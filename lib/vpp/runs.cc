#include "lib/vpp/runs.h"

#include "lib/core/error.h"

namespace orc::vpp {

std::vector<VppRun> RunsOf(const orc::v1::Boat& boat, const orc::v1::Lpp& lpp,
                           const std::string& lpp_path) {
  const bool canting = boat.movable_ballast().has_canting_keel();
  const bool tanks = boat.movable_ballast().water_ballast_size() > 0;
  bool boards = false;
  for (const orc::v1::Board& b : boat.appendages().boards()) boards |= b.retractable();
  if (!canting && !tanks && !boards) return {{"", {false, false}, RightingMoment::Curve::kSailing}};

  const bool ballast = canting || tanks;
  if (ballast && lpp.stability().movable_ballast().curve_size() == 0) {
    throw InputError(lpp_path +
                     ": stability.movable_ballast.curve: empty — expected the ballasted "
                     "righting-arm curve of 4.4.1 for a boat with movable ballast");
  }
  const auto base = RightingMoment::Curve::kSailing;
  const auto moved = ballast ? RightingMoment::Curve::kBallastToWindward : base;
  std::string first = canting ? "keel on centreline" : tanks ? "tanks empty" : "";
  std::string second = canting ? "keel canted" : tanks ? "windward tank full" : "";
  if (boards) {
    first += std::string(first.empty() ? "" : ", ") + "boards up";
    second += std::string(second.empty() ? "" : ", ") + "boards down";
  }
  if (canting && tanks) {
    first += ", tanks empty";
    second += ", windward tank full";
  }
  return {{first, {false, false}, base}, {second, {canting, boards}, moved}};
}

}  // namespace orc::vpp
