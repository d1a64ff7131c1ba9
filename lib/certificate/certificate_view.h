#pragma once

#include <string>
#include <vector>

#include "proto/certificate.pb.h"
#include "proto/rules_rating.pb.h"

namespace orc::certificate {

// What a certificate shows, laid out once for the HTML and the text forms:
// labelled values and tables of formatted cells.
struct LabelledValue {
  std::string label;
  std::string value;
};

// A titled list of values, with a line under it: where values came from,
// or what the certificate's source does not publish.
struct Block {
  std::string title;
  std::vector<LabelledValue> items;
  std::string note;
};

// A group of rows starting at a row, under a sub-heading ("" for a rule only).
struct TableSection {
  size_t row = 0;
  std::string title;
};

struct Table {
  std::string title;
  std::vector<std::string> header;             // first cell is the row label's column
  std::vector<std::vector<std::string>> rows;  // first cell is the row label
  std::vector<TableSection> sections;
  std::string note;         // under the table; "" for none
  size_t text_columns = 1;  // leading columns of text, aligned left
};

// One curve of a polar plot: speed (kt) against true wind angle (deg), and
// the beat and run optima marked on it.
struct PlotCurve {
  double wind_speed_kt = 0;
  std::vector<double> twa_deg, speed_kt;
  double beat_twa_deg = 0, beat_speed_kt = 0;
  double gybe_twa_deg = 0, gybe_speed_kt = 0;
};

// The righting arm curve of the stability block (empty when not known).
struct RightingCurve {
  std::vector<double> heel_deg, gz_m;
  double lps_deg = 0;
};

// The two pages of the certificate. Page 1: the boat and its measurements
// with the rated velocities; page 2: the ratings, the time allowances and
// the polar curves.
struct CertificateView {
  std::string title;                    // "ORC Club Certificate 2026"
  std::string family;                   // "Full crew", "Double handed", ...
  std::string yacht;                    // yacht name
  std::string subtitle;                 // sail number, class
  std::vector<LabelledValue> validity;  // reference, certificate no., issued, valid until
  // Printed before anything else: a prediction not from vpp-solve, hull
  // data not from lpp, input warnings.
  std::vector<std::string> notes;
  std::string about;  // an imported certificate: what the feed publishes and lacks
  Block identity, hull, stability, rig, propeller, ratings;
  RightingCurve righting;
  Table sails;
  Table velocities;      // Table 8.1
  Table single_numbers;  // Table 8.3
  Table triple_numbers;
  Table allowances;  // Table 8.2 with the selected courses
  Table national;    // the national authority's scoring options (feed); no rows when none
  std::vector<PlotCurve> polar;
  std::string polar_note;  // where the plotted curves come from
  std::string source;      // who computed it
  std::string units;       // how allowances, ToT and the fixed angles are computed
};

// Lays out a certificate. A certificate from certify carries its
// measurements, velocities and polar curves; one from the feed shows what
// the feed publishes, says what it does not, and draws its curves on the
// continuous polar through its published points (lib/rating).
CertificateView ViewOf(const orc::v1::Certificate& certificate, const orc::v1::RatingRules& rules);

// Numbers as a certificate prints them: fixed decimals, "-" for none.
std::string Decimals(double value, int decimals);

}  // namespace orc::certificate
