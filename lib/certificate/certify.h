#pragma once

#include <string>
#include <vector>

#include "lib/rating/time_allowances.h"
#include "proto/certificate.pb.h"
#include "proto/rated.pb.h"
#include "proto/rules_rating.pb.h"

namespace orc::certificate {

// What certify needs besides the rated polar: the certificate's identity
// and data block, from the boat file, lpp.pb and rig.pb
// (lib/certificate/certify_input.h fills it from those files; tests fill it
// directly).
struct CertifyInput {
  // boat.txtpb identity.
  std::string yacht_name;
  std::string sail_no;
  std::string nat_auth;  // national authority, e.g. "GER"
  std::string class_name;
  std::string designer;
  std::string builder;
  std::string owner;
  std::string club;
  std::string cert_type;  // "INTL" or "CLUB"
  std::string division;   // "C" (Cruiser/Racer), "R" (Racer), "S" (sportboat)
  int age_year = 0;
  int age_month = 0;  // 0 when not known
  orc::v1::YearMonth series_date, measurement_date;
  std::string offset_file, measurer;
  // The data block, SI: LOA and draft (lpp, hull), IMS L, displacements and
  // wetted surface (lpp: measurement and sailing trim), maximum beam (lpp),
  // crew weight (boat or its default), stability index (lpp; 0 when not
  // computed), rated sail areas (rig).
  double loa_m = 0;
  double imsl_m = 0;
  double draft_m = 0;
  double max_beam_m = 0;
  double displacement_kg = 0;
  double sailing_displacement_kg = 0;
  double crew_weight_kg = 0;
  double wetted_surface_m2 = 0;
  double stability_index = 0;
  double area_main_m2 = 0;
  double area_jib_m2 = 0;
  double area_symmetric_m2 = 0;
  double area_asymmetric_m2 = 0;
  bool crew_weight_declared = false;  // else crew_weight_kg is the default of eq 4.1
  double default_crew_weight_kg = 0;

  // The measurements behind the rating as printed (hull and stability only
  // when the hull quantities came from lpp.pb).
  orc::v1::CertificateMeasurements measurements;
  bool hull_from_lpp = true;
  // Warnings recorded in the input files, each after its file's role
  // ("lpp.pb: ..."); printed on the certificate's face.
  std::vector<std::string> input_warnings;

  // "" when usable; else "field: what — expected".
  std::string Problem() const;
};

struct CertifyOptions {
  // The certificate's reference, which race files name (RefNo). Default:
  // the sail number without blanks, else the yacht name's letters and digits.
  std::string ref_no;
  // The issue date, YYYY-MM-DD (no clock is read: the same inputs give the
  // same certificate). Default: none.
  std::string issue_date;
  // The last day of validity, YYYY-MM-DD, not before the issue date.
  // Default: 31 December of the rating year.
  std::string valid_until;
  // Step, degrees, of the polar curves kept for the plots.
  double plot_step_deg = 1;

  bool IsValid(std::string* why) const;
};

// The certificate (chapter 8) of a rated polar: Table 8.2 from the
// continuous polar of each table wind (beat and run VMG with their angles,
// the fixed angles as best VMC, the straight-line angles, CR as the average
// over course angles), WL and OC, the single and triple numbers, GPH (with
// the winds of the polar beyond the table), CDL, and the polar curves for
// the plots, the rated velocities, the measurements of the input, and the
// notes for the certificate's face (a prediction not written by vpp-solve,
// hull data not from lpp, every warning of the inputs). Every value is
// computed from unrounded internals and then rounded as ORC publishes
// (rules.rounding; ToT from the unrounded ToD). The rated polar is checked
// first (CheckRated; InputError naming rated_path).
orc::v1::Certificate RunCertify(const CertifyOptions& options, const CertifyInput& input,
                                const orc::v1::Rated& rated, const orc::v1::RatingRules& rules,
                                const std::string& rated_path);

// What RunCertify computes from a rated polar before it rounds: the
// continuous polar of each certificate wind, Table 8.2 and the single
// numbers with GPH and CDL. For comparisons of small changes, which the
// publication rounding would hide. The rated polar must have been checked.
struct RatedCourses {
  std::vector<rating::WindCurve> curves;
  orc::v1::TimeAllowances table;
  orc::v1::Scoring scoring;
};
RatedCourses UnroundedCourses(const orc::v1::Rated& rated, const orc::v1::RatingRules& rules,
                              double imsl_m);

// The default RefNo of CertifyOptions.
std::string DefaultRefNo(const CertifyInput& input);

}  // namespace orc::certificate
