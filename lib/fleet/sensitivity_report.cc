// The report of rating-sensitivity: a page that reads on a phone (the
// table scrolls sideways under its first column) and CSV for spreadsheets.
#include <cmath>
#include <cstdio>

#include "lib/certificate/certificate_view.h"
#include "lib/certificate/html_escape.h"
#include "lib/core/text.h"
#include "lib/fleet/sensitivity.h"

namespace orc::fleet {
namespace {

using certificate::Decimals;
using certificate::HtmlEscape;

// Three significant figures: per-unit effects run from 0.001 s/NM per kg
// to tens of s/NM per m. A rounded zero has no sign.
std::string Figures(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g", v);
  std::string s = buf;
  if (s == "-0") s = "0";
  return (v > 0 && s != "0" ? "+" : "") + s;
}

std::string Signed(double v, int decimals) {
  std::string s = Decimals(v, decimals);
  if (s.find_first_not_of("-0.") == std::string::npos) return Decimals(0, decimals);
  return (v > 0 ? "+" : "") + s;
}

// The value of a measurement in its unit: lengths to the millimetre,
// weights to the kilogram.
std::string ValueText(double v, const std::string& unit) {
  return Decimals(v, unit == "kg" ? 0 : 3);
}

std::string Csv(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

const char* kStyle = R"css(
* { box-sizing: border-box; }
body { font-family: 'DejaVu Sans', 'Helvetica Neue', Arial, sans-serif; color: #1b1f24; margin: 0;
       background: #eef1f4; font-size: 15px; line-height: 1.35; }
main { max-width: 1180px; margin: 0 auto; padding: 12px; }
h1 { font-size: 22px; margin: 6px 2px 4px; color: #123b63; }
.sub { margin: 0 2px 10px; color: #555; }
h2 { font-size: 13px; letter-spacing: .08em; text-transform: uppercase; background: #123b63;
     color: #fff; margin: 0; padding: 6px 10px; }
section { background: #fff; border-radius: 4px; box-shadow: 0 1px 3px rgba(0,0,0,.15);
          margin-bottom: 12px; overflow: hidden; }
.scroll { overflow-x: auto; -webkit-overflow-scrolling: touch; }
table { border-collapse: collapse; width: 100%; font-variant-numeric: tabular-nums; font-size: 14px; }
th { background: #e6ecf2; color: #123b63; padding: 5px 8px; text-align: right; white-space: nowrap; }
td { padding: 4px 8px; text-align: right; border-bottom: 1px solid #edf0f3; white-space: nowrap; }
th:first-child, td:first-child { text-align: left; position: sticky; left: 0; }
td:first-child { background: #fff; white-space: normal; min-width: 9em; max-width: 16em; }
td:first-child small { display: block; color: #666; font-size: 12px; }
th.r { border-left: 2px solid #fff; }
td.r { border-left: 2px solid #edf0f3; }
.faster { color: #1c6b2e; }
.slower { color: #b03a06; }
.fail { color: #b03a06; text-align: left; white-space: normal; }
.note { font-size: 13px; color: #555; margin: 6px 10px 10px; }
@media (max-width: 480px) { main { padding: 6px; } td, th { padding: 4px 4px; } table { font-size: 13px; } .v { display: none; }
  td:first-child { min-width: 6.5em; } th.r, td.r { border-left-width: 1px; } }
)css";

}  // namespace

std::string SensitivityHtml(const SensitivityResult& r) {
  std::string s =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<title>Rating sensitivity: " +
      HtmlEscape(r.boat) + "</title>\n<style>" + kStyle +
      "</style></head>\n<body><main>\n<h1>Rating sensitivity</h1>\n<p class=\"sub\">" +
      HtmlEscape(r.boat) + " \u00b7 " + HtmlEscape(r.boat_dir) + "</p>\n";

  s += "<section><h2>The boat as measured, s/NM</h2>"
       "<div class=\"scroll\"><table><thead><tr><th></th>";
  for (const char* name : kRatingNames) s += std::string("<th>") + name + "</th>";
  s += "</tr></thead><tbody><tr><td>Base</td>";
  for (double v : r.base) s += "<td>" + Decimals(v, 1) + "</td>";
  s += "</tr></tbody></table></div></section>\n";

  // Per 1 % first (what an owner compares), then per metre or kilogram.
  for (const bool per_percent : {true, false}) {
    s += std::string("<section><h2>") +
         (per_percent ? "Change of rating per 1 % of the measurement, s/NM"
                      : "Change of rating per metre or kilogram, s/NM") +
         "</h2><div class=\"scroll\"><table><thead><tr><th>Measurement</th>"
         "<th class=\"v\">Value</th><th>Change</th>";
    for (const char* name : kRatingNames) s += std::string("<th class=\"r\">") + name + "</th>";
    s += "</tr></thead><tbody>\n";
    for (const SensitivityRow& row : r.rows) {
      s += "<tr><td>" + HtmlEscape(row.measurement) + "<small>" + HtmlEscape(row.description) +
           "</small></td><td class=\"v\">" + ValueText(row.base_value, row.unit) + " " +
           HtmlEscape(row.unit) + "</td><td>" + Signed(row.delta, row.unit == "kg" ? 1 : 3) +
           "</td>";
      if (!row.ok) {
        s += "<td class=\"fail\" colspan=\"" + std::to_string(kRatings) +
             "\">failed: " + HtmlEscape(row.failure) + "</td></tr>\n";
        continue;
      }
      for (int k = 0; k < kRatings; ++k) {
        const std::string text =
            per_percent ? Signed(row.per_percent[k], 2) : Figures(row.per_unit[k]) + "/" + row.unit;
        const char* cls = text[0] == '-' ? " faster" : text[0] == '+' ? " slower" : "";
        s += std::string("<td class=\"r") + cls + "\">" + text + "</td>";
      }
      s += "</tr>\n";
    }
    s += "</tbody></table></div>\n";
    if (per_percent) {
      s += "<p class=\"note\">Each row is the boat rerun through the pipeline with one "
           "measurement changed by the amount shown; the effect is the change of the rating "
           "divided by it. Negative (green): the boat rates faster, fewer seconds per mile; "
           "positive: slower. Sorted by the effect on GPH. Ratings unrounded (the certificate "
           "rounds to 0.1 s/NM). Displacement is changed through the freeboards and the "
           "inclining readings, draft through the keel in the offsets; their change is the one "
           "lpp finds. Effects of a few hundredths are within the velocity prediction's "
           "convergence.</p>";
    }
    s += "</section>\n";
  }
  return s + "</main></body></html>\n";
}

std::string SensitivityCsv(const SensitivityResult& r) {
  std::string s = "measurement,unit,base_value,delta,status";
  for (const char* name : kRatingNames) {
    for (const char* column : {"_s_per_nm", "_change", "_per_unit", "_per_percent"}) {
      s += ',';
      s += name;
      s += column;
    }
  }
  s += "\nbase,,,,ok";
  for (double v : r.base) {
    s += ',';
    s += Csv(v);
    s += ",,,";
  }
  s += "\n";
  for (const SensitivityRow& row : r.rows) {
    s += CsvField(row.measurement) + "," + row.unit + "," + Csv(row.base_value) + "," +
         Csv(row.delta) + "," + (row.ok ? std::string("ok") : CsvField("failed: " + row.failure));
    for (int k = 0; k < kRatings; ++k) {
      if (row.ok) {
        for (double v : {row.rating[k], row.change[k], row.per_unit[k], row.per_percent[k]}) {
          s += ',';
          s += Csv(v);
        }
      } else {
        s += ",,,,";
      }
    }
    s += "\n";
  }
  return s;
}

}  // namespace orc::fleet
