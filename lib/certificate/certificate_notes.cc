#include "lib/certificate/certificate_notes.h"

#include <algorithm>

namespace orc::certificate {

std::vector<std::string> CertificateNotes(const CertifyInput& input, const orc::v1::Rated& rated) {
  std::vector<std::string> notes;
  auto add = [&](const std::string& note) {
    if (std::find(notes.begin(), notes.end(), note) == notes.end()) notes.push_back(note);
  };
  const std::string& tool = rated.polar_tool();
  if (tool.empty()) {
    add("Not a rating of this boat unless its velocity prediction came from vpp-solve: rated.pb "
        "does not record which tool wrote the prediction.");
  } else if (tool != kRatingVpp) {
    add("Not a rating of this boat: the velocity prediction was written by " + tool +
        ", not by vpp-solve.");
  }
  if (!input.hull_from_lpp) {
    add("Hull quantities from a RatingHullInputs file, not from lpp: the hull and stability "
        "measurements are not shown.");
  }
  for (const std::string& w : rated.provenance().warnings()) add("Warning, rated.pb: " + w);
  for (const std::string& w : rated.polar_warnings()) add("Warning, velocity prediction: " + w);
  for (const std::string& w : input.input_warnings) add("Warning, " + w);
  return notes;
}

}  // namespace orc::certificate
