#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lib/export/sailing_polar.h"

namespace orc::polars {

// The files a polar is written to (docs/polar-formats.md shows each).
enum class PolarFormat {
  kCsv,         // TWA rows by TWS columns, the beat and run rows marked (.csv)
  kExpedition,  // a line per TWS: TWS, then TWA and speed pairs, tab-separated (.txt)
  kGrid,        // "twa/tws;6;8;..." semicolon grid of OpenCPN and qtVlm (.pol, .csv)
  kJson,        // everything, for scripts (.json)
};

struct ExportOptions {
  PolarFormat format = PolarFormat::kCsv;
  // Every speed is multiplied by this: navigators sail to a share of the
  // polar (0.9 for a cruising crew, a foul bottom). In (0, 1.5]: the upper
  // bound is ours, a guard against a typo (15 for 0.15), not a rule.
  double efficiency = 1;
  // The fixed angles of the rows, degrees, increasing within (0, 180]. The
  // beat and run optima are added to them in every format.
  std::vector<double> angles_deg;

  ExportOptions();
  bool IsValid(std::string* why) const;
};

// "csv", "expedition", "opencpn" or "qtvlm" (the same grid), "json".
std::optional<PolarFormat> FormatNamed(std::string_view name);
const char* FormatName(PolarFormat format);

// The format of an output: the one named (format_name, may be empty) or
// else the one the file name's extension says (.csv, .txt, .pol, .json).
// InputError when the name is unknown or the extension does not fit it.
PolarFormat FormatForOutput(const std::string& path, const std::string& format_name);

// The polar in a format, speeds scaled by the efficiency. Same polar and
// options, same bytes.
std::string ExportPolar(const SailingPolar& polar, const ExportOptions& options);

}  // namespace orc::polars
