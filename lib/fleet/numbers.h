#pragma once

#include <string>
#include <vector>

#include "proto/certificate.pb.h"

namespace orc::fleet {

// The single numbers a fleet is compared by, of one certificate (s/NM; CDL
// in m). Zero where the certificate has none.
struct RatingNumbers {
  double gph = 0;
  double cdl = 0;
  double ilcwa = 0;                       // Windward/Leeward ToD
  double aphd = 0;                        // All Purpose ToD
  double osn = 0;                         // Coastal/Long Distance ToD
  double triple_offshore[3] = {0, 0, 0};  // low, medium, high ToD
  double triple_inshore[3] = {0, 0, 0};
};
RatingNumbers NumbersOf(const orc::v1::Certificate& certificate);

// The quantities of a report, in its column order: name, unit and accessor.
struct Quantity {
  const char* name;  // "GPH", "ILCWA", ...
  const char* unit;
  double (*of)(const RatingNumbers&);
};
const std::vector<Quantity>& Quantities();  // GPH, ILCWA, APHD, OSN, CDL

// Boat speeds of a certificate's time allowances, knots (3600 / s per NM):
// per course (beat VMG, each fixed true wind angle, run VMG) and per wind
// speed.
struct SpeedGrid {
  std::vector<double> wind_speed_kt;
  std::vector<std::string> courses;     // "beat", "52°", ..., "run"
  std::vector<std::vector<double>> kt;  // [course][wind]; 0 where absent
};
SpeedGrid SpeedsOf(const orc::v1::Certificate& certificate);

// The speed differences of two certificates, b
// against a in percent, [course][wind] on a's grid (NaN where either lacks
// the cell).
std::vector<std::vector<double>> SpeedDeltas(const SpeedGrid& a, const SpeedGrid& b);
// The largest of them and where it is.
void WorstCell(const SpeedGrid& grid, const std::vector<std::vector<double>>& deltas, double* worst,
               std::string* where);

// "12 kt, 90°": a cell of the grid.
std::string CellName(const SpeedGrid& grid, size_t course, size_t wind);

// Relative difference in percent, (a / b - 1) x 100; 0 unless both positive.
double PercentChange(double a, double b);

}  // namespace orc::fleet
