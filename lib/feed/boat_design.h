#pragma once

#include <string>
#include <vector>

#include "lib/offsets/hullgen.h"
#include "proto/boat.pb.h"
#include "proto/certificate.pb.h"

namespace orc::feed {

// What a certificate publishes of the boat, that the synthesized boat is to
// reproduce through lpp and riganal (SI).
struct BoatTargets {
  double loa_m = 0;
  double imsl_m = 0;
  double max_beam_m = 0;
  double draft_m = 0;
  double displacement_kg = 0;    // measurement trim
  double wetted_surface_m2 = 0;  // hull and appendages, sailing trim
  double area_main_m2 = 0;
  double area_jib_m2 = 0;
  double area_symmetric_m2 = 0;   // 0: none
  double area_asymmetric_m2 = 0;  // 0: none
  // The certificate's stability index as an LPS, 0 where it has none: for
  // the fit table only, beside the LPS of the boat made (the stability is
  // the type's GM, TypicalGm, not fitted to it).
  double lps_rad = 0;
};

// A first design of the boat of a certificate: hullgen's options for the hull
// (LWL, displacement and wetted-surface targets still to be fitted against
// lpp) and the boat file with the rig, sails, crew, stability and identity.
struct BoatDesign {
  BoatTargets targets;
  offsets::HullgenOptions hull;
  orc::v1::Boat boat;  // without afloat freeboards: they come from the hull built
  // Guesses made where the certificate is silent, for the boat file's
  // header ("division not published: taken as Cruiser/Racer").
  std::vector<std::string> notes;
};

// The design, with the proportions of a yacht of the certificate's division,
// age and size (the stand-ins are documented in boat_design.cc). RecordError
// with the reason when the certificate cannot be represented: a multihull's
// beam, data the feed lacks (no LOA, IMS L, beam, draft, displacement, wetted
// surface or mainsail area), dimensions outside what hullgen builds.
BoatDesign DesignFromCertificate(const orc::v1::Certificate& certificate);

// The sail and rig measurements of the design that give these rated areas
// (measured mainsail area of eq 5.2's footnote, jib eq 5.8, spinnakers eq
// 5.12 and no larger than the default areas of eqs 5.13-5.18, which would
// replace them). Exposed for the tests.
void DesignRig(const BoatTargets& targets, orc::v1::Division division, int age_year,
               orc::v1::Boat* boat);

// GM of the type in measurement trim, m: the made boat's stability (a
// stand-in; boat_design.cc says how it was chosen): k B with k 0.36 on
// Cruiser/Racers, 0.38 on Racers, 0.30 on sportboats, times
// sqrt(draft / 0.55 B) within 0.8-1.25 (a deeper keel, a lower centre of
// gravity).
double TypicalGm(const BoatTargets& targets, orc::v1::Division division);

}  // namespace orc::feed
