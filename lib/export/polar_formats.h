#pragma once

// The writers of each format, over a polar already scaled by the efficiency
// (polar_export.h chooses one). Knots and degrees from here on.
#include <string>
#include <vector>

#include "lib/export/sailing_polar.h"

namespace orc::polars {

// A number with a fixed count of decimals, trailing zeros and a bare point
// dropped ("52", "43.1", "6.25"); "-0" printed as "0".
std::string Trimmed(double value, int decimals);

// Angles to 0.1 deg, speeds to 0.01 kt in the text formats.
inline constexpr int kAngleDecimals = 1;
inline constexpr int kSpeedDecimals = 2;

std::string CsvPolar(const SailingPolar& polar, const std::vector<double>& angles_deg);
std::string ExpeditionPolar(const SailingPolar& polar, const std::vector<double>& angles_deg,
                            const std::string& heading);
std::string GridPolar(const SailingPolar& polar, const std::vector<double>& angles_deg);
std::string JsonPolar(const SailingPolar& polar, const std::vector<double>& angles_deg,
                      double efficiency);

}  // namespace orc::polars
