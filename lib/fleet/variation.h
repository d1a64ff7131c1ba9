#pragma once

#include <optional>
#include <string>
#include <vector>

#include "proto/boat.pb.h"
#include "proto/lpp.pb.h"

namespace orc::fleet {

// A change of one measurement asked for: FIELD=DELTA, DELTA in the
// measurement's unit (m, kg) or, with a trailing %, in percent of its value.
struct VariationSpec {
  std::string field;  // a name of Measurements(), any case
  double delta = 0;
  bool percent = false;
  std::string text;  // as written, for the messages
};

// Parses "P=0.1", "crew=+20", "E=-2%"; InputError naming the text and what
// was expected.
VariationSpec ParseVariation(const std::string& text);

// The variations rating-sensitivity makes when none are asked for: the rig
// (P, E, J, IG), the girths of the mainsails and headsails, the crew, the
// displacement and the draft, each by 2 % (crew 5 %). The sizes are our
// choice, not ORC's: big enough to stand above the solver's convergence,
// small enough to stay linear.
std::vector<VariationSpec> DefaultVariations();

// The base boat a variant is made from.
struct BaseBoat {
  orc::v1::Boat raw;        // the boat file as written (no defaults), to edit
  orc::v1::Boat defaulted;  // the same with the defaults that need no hull
  std::string off_bytes;    // boat.off
  std::string off_name;     // its path, for messages
  orc::v1::Lpp lpp;         // lpp's result for the base boat
};

// One variant boat: the files of its folder and the change made.
struct Variant {
  std::string measurement;  // the canonical name ("P", "main-girths", ...)
  std::string description;
  std::string unit;  // of base_value and delta
  double base_value = 0;
  double delta = 0;       // asked for, in unit
  orc::v1::Boat boat;     // the boat file to write
  std::string off_bytes;  // boat.off to write (the base's unless changed)
};

// Makes the variant a spec asks for; InputError when the field is unknown,
// the boat has no such measurement (no spinnaker for SHW), or the change
// leaves it at zero or below.
Variant MakeVariant(const VariationSpec& spec, const BaseBoat& base);

// The measurement's value as the stages used it, from a run's lpp.pb, for
// the measurements whose realised change lpp decides (displacement, draft);
// none for the others, whose change is the one written.
std::optional<double> MeasuredByLpp(const std::string& measurement, const orc::v1::Lpp& lpp);

// The names --vary takes, with what each changes, one per line.
std::string MeasurementsHelp();

}  // namespace orc::fleet
