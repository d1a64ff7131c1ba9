#pragma once

#include <string>
#include <vector>

#include "lib/io/text_input.h"
#include "proto/certificate.pb.h"
#include "proto/race.pb.h"
#include "proto/results.pb.h"
#include "proto/rules_rating.pb.h"

namespace orc::scoring {

// A certificate given to score and the file it came from.
struct RaceCertificate {
  orc::v1::Certificate certificate;
  std::string path;
};

// Checks a race against the certificates before scoring: InputError
// "race.txtpb:LINE: field: what — expected" for an entry naming no given
// certificate, a negative or unreadable elapsed time, a finisher without a
// time, a course leg with no angle, a method lacking what it needs
// (distance, wind speed, triple range), a single number some certificate
// lacks; "cert.pb: ..." for two certificates of one RefNo.
void CheckRace(const io::TextInput& input, const orc::v1::Race& race,
               const std::vector<RaceCertificate>& certificates, const orc::v1::RatingRules& rules);

// Corrected times and places of a checked race (8.2.1-8.2.3, or
// performance-curve scoring):
// - Time on Distance: CT = ET - (ToD - lowest ToD of the entries) x distance
//   (eq 8.1-8.2), ToD the course's single number or its allowance at the
//   given wind;
// - Time on Time: CT = ToT x ET (eq 8.3), ToT = 600 / that ToD, or the named
//   single number;
// - triple number: CT = ToT(range) x ET (eq 8.4), inshore on a
//   Windward/Leeward course, offshore otherwise;
// - performance curve: each boat's implied wind w solves A_boat(w) x
//   distance = ET on its course curve, within the rules' range (held at
//   its ends, and said so); CT = ET x A_scratch(w) / A_boat(w), which is
//   A_scratch(w) x distance inside the range and keeps the order outside it.
// Places by corrected time rounded to the second (equal: tied, the next
// place skipped); boats that did not finish come last with entries + 1
// points (low point).
orc::v1::Results RunScore(const orc::v1::RatingRules& rules, const orc::v1::Race& race,
                          const std::vector<RaceCertificate>& certificates);

// The course length: distance_nm, or the sum of a constructed course's legs.
double CourseDistance(const orc::v1::Course& course);

}  // namespace orc::scoring
