#pragma once

// Unit conversions at the edges of the program. Inside, everything is SI
// (m, kg, N, s, rad); these are the only places other units appear.
namespace orc::units {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kFoot = 0.3048;             // m per international foot
inline constexpr double kKnot = 1852.0 / 3600.0;    // m/s per knot (exact)
inline constexpr double kNauticalMile = 1852.0;     // m
inline constexpr double kGravity = 9.81;            // m/s^2, as the ORC text uses
inline constexpr double kSeaWaterDensity = 1025.0;  // kg/m^3, ORC standard sea water

inline constexpr double Radians(double degrees) { return degrees * kPi / 180.0; }
inline constexpr double Degrees(double radians) { return radians * 180.0 / kPi; }
inline constexpr double KnotsToMs(double knots) { return knots * kKnot; }
inline constexpr double MsToKnots(double ms) { return ms / kKnot; }
inline constexpr double FeetToMetres(double feet) { return feet * kFoot; }
inline constexpr double MetresToFeet(double metres) { return metres / kFoot; }

}  // namespace orc::units
