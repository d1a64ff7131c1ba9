// JSON for scripts: what the polar is, the grid of the fixed angles (null
// where a wind has no data), and per wind its optima and every point of its
// curve (with the sails set there when the source says).
#include <cstdio>

#include "lib/core/text.h"
#include "lib/core/units.h"
#include "lib/export/polar_formats.h"
#include "lib/export/polar_grid.h"

namespace orc::polars {
namespace {

using units::Degrees;
using units::MsToKnots;

// Speeds to 0.0001 kt and angles to 0.01 deg: finer than any source.
constexpr int kJsonSpeedDecimals = 4;
constexpr int kJsonAngleDecimals = 2;

std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string JsonSpeed(double ms) { return Trimmed(MsToKnots(ms), kJsonSpeedDecimals); }
std::string JsonAngle(double rad) { return Trimmed(Degrees(rad), kJsonAngleDecimals); }

// Appends {"twa": .., "speed": .., "vmg": ..}.
void AppendOptimum(std::string* out, const VmgPoint& o) {
  *out += "{\"twa\": ";
  *out += JsonAngle(o.twa_rad);
  *out += ", \"speed\": ";
  *out += JsonSpeed(o.speed_ms);
  *out += ", \"vmg\": ";
  *out += JsonSpeed(o.vmg_ms());
  *out += '}';
}

const char* SourceName(PolarSource s) {
  switch (s) {
    case PolarSource::kVelocityPrediction: return "velocity_prediction";
    case PolarSource::kRated: return "rated";
    case PolarSource::kCertificate: return "certificate";
    case PolarSource::kPublished: return "published_certificate";
  }
  return "?";
}

// Appends the rendered items, separated.
template <class T, class F>
void AppendList(std::string* out, const std::vector<T>& items, const F& render,
                const char* separator) {
  for (size_t i = 0; i < items.size(); ++i) {
    if (i) *out += separator;
    *out += render(items[i]);
  }
}

}  // namespace

std::string JsonPolar(const SailingPolar& polar, const std::vector<double>& angles_deg,
                      double efficiency) {
  const PolarGrid grid = GridOf(polar, {angles_deg, false});
  std::string out = "{\n  \"polar\": ";
  out += JsonString(polar.label);
  out += ",\n  \"source\": \"";
  out += SourceName(polar.source);
  out += "\",\n  \"description\": ";
  out += JsonString(polar.description);
  out += ",\n  \"efficiency\": ";
  out += FormatNumber(efficiency);  // as given: it is no measurement
  out +=
      ",\n  \"units\": {\"tws\": \"kt\", \"twa\": \"deg\", \"speed\": \"kt\", \"vmg\": \"kt\"},\n";
  out += "  \"tws\": [";
  AppendList(&out, grid.tws_ms, JsonSpeed, ", ");
  out += "],\n  \"twa\": [";
  AppendList(&out, grid.twa_rad, JsonAngle, ", ");
  out += "],\n  \"speed\": [\n";
  for (size_t r = 0; r < grid.cells.size(); ++r) {
    out += "    [";
    AppendList(
        &out, grid.cells[r],
        [](const GridCell& c) {
          return c.basis == Basis::kData ? JsonSpeed(c.speed_ms) : std::string("null");
        },
        ", ");
    out += r + 1 < grid.cells.size() ? "],\n" : "]\n";
  }
  out += "  ],\n  \"winds\": [\n";
  for (size_t i = 0; i < polar.winds.size(); ++i) {
    const WindCurve& w = polar.winds[i];
    out += "    {\"tws\": ";
    out += JsonSpeed(w.tws_ms());
    out += ",\n     \"beat\": ";
    AppendOptimum(&out, w.beat());
    out += ",\n     \"run\": ";
    AppendOptimum(&out, w.run());
    out += ",\n     \"points\": [\n";
    for (size_t k = 0; k < w.points().size(); ++k) {
      const SpeedPoint& p = w.points()[k];
      out += "       {\"twa\": ";
      out += JsonAngle(p.twa_rad);
      out += ", \"speed\": ";
      out += JsonSpeed(p.speed_ms);
      if (!p.sails.empty()) {
        out += ", \"sails\": ";
        out += JsonString(p.sails);
      }
      out += k + 1 < w.points().size() ? "},\n" : "}\n";
    }
    out += i + 1 < polar.winds.size() ? "     ]},\n" : "     ]}\n";
  }
  out += "  ]\n}\n";
  return out;
}

}  // namespace orc::polars
