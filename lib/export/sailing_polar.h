#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "lib/core/interpolation.h"
#include "proto/certificate.pb.h"
#include "proto/polar.pb.h"
#include "proto/rated.pb.h"
#include "proto/rules_rating.pb.h"

// Polars where sailors use them: one boat's speeds by true wind speed and
// angle, read alike from a velocity prediction (polar.pb), a rated polar
// (rated.pb) or a certificate (cert.pb from certify or from ORC's feed).
// Namespace orc::polars: "export" is a C++ keyword.
namespace orc::polars {

// A boat speed at a true wind angle, with the sails set there when the
// source says (polar.pb only).
struct SpeedPoint {
  double twa_rad = 0;
  double speed_ms = 0;
  std::string sails;
};

// Whether two wind speeds in knots are one: tables hold whole or half knots,
// so a difference of 1e-6 kt is only the round-off of a conversion.
inline bool SameWindKt(double a_kt, double b_kt) { return std::abs(a_kt - b_kt) < 1e-6; }

// A velocity-made-good optimum: the angle and the boat speed there.
struct VmgPoint {
  double twa_rad = 0;
  double speed_ms = 0;
  double vmg_ms() const;  // speed x |cos twa|
};

// What a speed at an angle is based on.
enum class Basis {
  kData,       // on the source's curve, between its first and last angle
  kEstimated,  // outside it (see WindCurve::Speed)
};

struct SpeedSample {
  double speed_ms = 0;
  Basis basis = Basis::kData;
};

// One true wind speed: the source's points in strictly increasing angle, the
// beat and run optima among them.
class WindCurve {
 public:
  // points: strictly increasing angles in (0, pi], positive finite speeds;
  // points within 0.1 deg of an optimum give way to it.
  WindCurve(double tws_ms, std::vector<SpeedPoint> points, VmgPoint beat, VmgPoint run);

  double tws_ms() const { return tws_ms_; }
  const std::vector<SpeedPoint>& points() const { return points_; }
  const VmgPoint& beat() const { return beat_; }
  const VmgPoint& run() const { return run_; }
  double first_twa_rad() const { return points_.front().twa_rad; }
  double last_twa_rad() const { return points_.back().twa_rad; }

  // The speed at an angle in [0, pi]. Between the first and last point, the
  // natural cubic spline through the points, held to no better VMG than the
  // optimum on its side of the beam (the published optima are maxima, a
  // spline between sparse points may bulge past them). Outside them an
  // estimate of ours (no source gives one) that never beats the optimum
  // either: upwind of the first point its VMG falls from the first point's
  // with zero slope there to nothing at 0 deg (a quadratic in angle);
  // downwind of the last it keeps the last point's VMG.
  SpeedSample Speed(double twa_rad) const;

  // The same curve with every speed multiplied by factor.
  WindCurve Scaled(double factor) const;

 private:
  double tws_ms_;
  std::vector<SpeedPoint> points_;
  VmgPoint beat_, run_;
  CubicSpline spline_;
};

// Where a polar comes from.
enum class PolarSource {
  kVelocityPrediction,  // polar.pb: the VPP's best speeds, before DA, NMP and RS
  kRated,               // rated.pb: after DA, NMP and RS
  kCertificate,         // cert.pb from certify: the certificate's rated polar
  kPublished,           // cert.pb from orcfeed import: ORC's published allowances
};

struct SailingPolar {
  std::string label;  // the yacht's name and sail number, or the folder's name
  PolarSource source = PolarSource::kVelocityPrediction;
  std::string description;       // one line: what the speeds are and where they are from
  std::vector<WindCurve> winds;  // increasing wind speed
  // Table 8.2 at the certificate's wind speeds: the certificate's own, or
  // computed from the polar with the rules' courses (polar.pb, rated.pb;
  // empty when the polar lacks one of those wind speeds).
  orc::v1::TimeAllowances allowances;
  // The single numbers of a certificate, or those the table gives (no GPH
  // or CDL for polar.pb; GPH for rated.pb).
  orc::v1::Scoring scoring;
};

// The polars of each kind of source. path names the file in messages.
SailingPolar SailingPolarOf(const orc::v1::Polar& polar, const orc::v1::RatingRules& rules,
                            const std::string& path);
SailingPolar SailingPolarOf(const orc::v1::Rated& rated, const orc::v1::RatingRules& rules,
                            const std::string& path);
// A certificate from certify uses its rated polar curves; one from the feed
// its published points (beat and gybe angle, the fixed angles between them,
// the straight-line angles beyond the gybe angle).
SailingPolar SailingPolarOf(const orc::v1::Certificate& certificate, const std::string& path);

// Reads cert.pb, rated.pb or polar.pb (any stage-file format), taking the
// kind from its schema; InputError for another stage file or a polar that
// cannot be read as one (naming the file, the wind and the value).
SailingPolar ReadSailingPolar(const std::string& path, const orc::v1::RatingRules& rules);

}  // namespace orc::polars
