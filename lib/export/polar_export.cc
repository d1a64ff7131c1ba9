#include "lib/export/polar_export.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/export/polar_formats.h"
#include "lib/export/polar_grid.h"

namespace orc::polars {
namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// The extensions each format may be written under; the first is the one a
// bare file name chooses it by.
std::vector<std::string> ExtensionsOf(PolarFormat format) {
  switch (format) {
    case PolarFormat::kCsv: return {".csv"};
    case PolarFormat::kExpedition: return {".txt"};
    case PolarFormat::kGrid: return {".pol", ".csv", ".txt"};
    case PolarFormat::kJson: return {".json"};
  }
  return {};
}

SailingPolar Scaled(const SailingPolar& polar, double factor) {
  if (factor == 1) return polar;
  SailingPolar out = polar;
  out.winds.clear();
  for (const WindCurve& w : polar.winds) out.winds.push_back(w.Scaled(factor));
  return out;
}

}  // namespace

std::string Trimmed(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, value);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

ExportOptions::ExportOptions() : angles_deg(DefaultAngles()) {}

bool ExportOptions::IsValid(std::string* why) const {
  std::string problem;
  if (!(efficiency > 0 && efficiency <= 1.5)) {
    problem =
        "efficiency " + FormatNumber(efficiency) + " — expected a factor in (0, 1.5], e.g. 0.9";
  } else {
    GridOptions{angles_deg, false}.IsValid(&problem);  // also refuses no angles
  }
  if (why) *why = problem;
  return problem.empty();
}

std::optional<PolarFormat> FormatNamed(std::string_view name) {
  const std::string n = Lower(std::string(name));
  if (n == "csv") return PolarFormat::kCsv;
  if (n == "expedition") return PolarFormat::kExpedition;
  if (n == "opencpn" || n == "qtvlm") return PolarFormat::kGrid;
  if (n == "json") return PolarFormat::kJson;
  return std::nullopt;
}

const char* FormatName(PolarFormat format) {
  switch (format) {
    case PolarFormat::kCsv: return "csv";
    case PolarFormat::kExpedition: return "expedition";
    case PolarFormat::kGrid: return "opencpn";
    case PolarFormat::kJson: return "json";
  }
  return "?";
}

PolarFormat FormatForOutput(const std::string& path, const std::string& format_name) {
  const std::string ext = Lower(std::filesystem::path(path).extension().string());
  const PolarFormat all[] = {PolarFormat::kCsv, PolarFormat::kExpedition, PolarFormat::kGrid,
                             PolarFormat::kJson};
  if (format_name.empty()) {
    for (PolarFormat f : all) {
      if (ExtensionsOf(f).front() == ext) return f;
    }
    throw InputError("-o " + path +
                     ": the file name does not say the format — expected .csv (CSV grid), .txt "
                     "(Expedition), .pol (OpenCPN/qtVlm grid) or .json, or --format");
  }
  const std::optional<PolarFormat> f = FormatNamed(format_name);
  if (!f) {
    throw InputError("--format " + Quote(format_name) +
                     ": unknown — expected csv, expedition, opencpn, qtvlm or json");
  }
  const std::vector<std::string> exts = ExtensionsOf(*f);
  if (std::find(exts.begin(), exts.end(), ext) == exts.end()) {
    std::string list;
    for (const std::string& e : exts) list += (list.empty() ? "" : " or ") + e;
    throw InputError("-o " + path + ": a " + format_name +
                     " polar is written here, so the file name must end in " + list);
  }
  return *f;
}

std::string ExportPolar(const SailingPolar& polar, const ExportOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("polar-export options: " + why);
  const SailingPolar scaled = Scaled(polar, options.efficiency);
  switch (options.format) {
    case PolarFormat::kCsv: return CsvPolar(scaled, options.angles_deg);
    case PolarFormat::kExpedition: {
      std::string heading = polar.label + ": " + polar.description + "; boat speed in knots";
      if (options.efficiency != 1) heading += " x " + FormatNumber(options.efficiency);
      return ExpeditionPolar(scaled, options.angles_deg, heading);
    }
    case PolarFormat::kGrid: return GridPolar(scaled, options.angles_deg);
    case PolarFormat::kJson: return JsonPolar(scaled, options.angles_deg, options.efficiency);
  }
  throw InternalError("unknown polar format");
}

}  // namespace orc::polars
