// The comparison page of polar-compare: one self-contained HTML file that
// reads on a phone (one column, tables scrolling sideways within their
// box) as on a desktop (cards side by side).
#include "lib/certificate/certificate_view.h"
#include "lib/certificate/html_escape.h"
#include "lib/core/units.h"
#include "lib/export/polar_compare.h"

namespace orc::polars {
namespace {

using certificate::Decimals;
using certificate::HtmlEscape;

const char* kStyle = R"css(
* { box-sizing: border-box; }
body { font-family: 'DejaVu Sans', 'Helvetica Neue', Arial, sans-serif; color: #1b1f24; margin: 0;
       background: #eef1f4; font-size: 15px; line-height: 1.35; }
main { max-width: 1180px; margin: 0 auto; padding: 12px; }
h1 { font-size: 22px; margin: 6px 2px 10px; color: #123b63; }
h2 { font-size: 13px; letter-spacing: .08em; text-transform: uppercase; background: #123b63;
     color: #fff; margin: 0; padding: 6px 10px; }
section, .card { background: #fff; border-radius: 4px; box-shadow: 0 1px 3px rgba(0,0,0,.15);
                 margin-bottom: 12px; overflow: hidden; }
.boats { list-style: none; margin: 0; padding: 6px 10px; }
.boats li { display: flex; gap: 10px; align-items: flex-start; padding: 5px 0; }
.boats svg { flex: none; margin-top: 4px; }
.boats b { display: block; }
.boats span { color: #555; font-size: 13px; }
.scroll { overflow-x: auto; -webkit-overflow-scrolling: touch; }
table { border-collapse: collapse; width: 100%; font-variant-numeric: tabular-nums; font-size: 14px; }
th { background: #e6ecf2; color: #123b63; padding: 5px 8px; text-align: right; white-space: nowrap; }
td { padding: 4px 8px; text-align: right; border-bottom: 1px solid #edf0f3; white-space: nowrap; }
th:first-child, td:first-child { text-align: left; position: sticky; left: 0; background: inherit; }
td:first-child, th:first-child { white-space: normal; min-width: 6em; }
td:first-child { background: #fff; }
th i { display: inline-block; width: 18px; height: 4px; vertical-align: middle; margin-right: 5px; }
small { color: #666; font-size: 12px; margin-left: 3px; }
.courses { display: grid; grid-template-columns: repeat(auto-fit, minmax(280px, 1fr)); gap: 0 12px; }
.courses h3 { font-size: 13px; margin: 8px 10px 4px; color: #123b63; }
.winds { display: grid; grid-template-columns: repeat(auto-fill, minmax(340px, 1fr)); gap: 12px; }
.card { margin: 0; }
.card svg { display: block; width: 100%; max-width: 330px; height: auto; margin: 4px auto; }
nav { margin: 4px 2px 12px; font-size: 15px; }
nav a { display: inline-block; padding: 4px 7px; margin: 2px 1px; background: #fff; border-radius: 4px;
        color: #123b63; text-decoration: none; box-shadow: 0 1px 2px rgba(0,0,0,.15); }
.note { font-size: 13px; color: #555; margin: 6px 10px 10px; }
@media (max-width: 420px) { main { padding: 6px; } .winds { grid-template-columns: 1fr; } td, th { padding: 4px 6px; } }
)css";

// A short line in a boat's colour and dash, for legends.
std::string Swatch(size_t i) {
  const std::string dash = BoatDash(i);
  return "<svg width=\"30\" height=\"10\" viewBox=\"0 0 30 10\" aria-hidden=\"true\">"
         "<line x1=\"1\" y1=\"5\" x2=\"29\" y2=\"5\" stroke=\"" +
         BoatColour(i) + "\" stroke-width=\"3\"" +
         (dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\"") + "/></svg>";
}

// Boats go by letter in the tables, so that they fit a phone's width.
std::string Key(size_t i) { return i < 26 ? std::string(1, char('A' + i)) : std::to_string(i + 1); }

std::string Header(const Comparison& c, const char* first) {
  std::string s = "<thead><tr><th>" + std::string(first) + "</th>";
  for (size_t i = 0; i < c.labels.size(); ++i) {
    s += "<th title=\"" + HtmlEscape(c.labels[i]) + "\"><i style=\"background:" + BoatColour(i) +
         "\"></i>" + Key(i) + "</th>";
  }
  return s + "</tr></thead>";
}

// A row: the first boat's value, the others' with their difference from it
// (a difference that rounds to zero is +0, never -0).
std::string TableRow(const SideBySide& r) {
  std::string s = "<tr><td>" + HtmlEscape(r.label) + "</td>";
  const std::optional<double> first = r.values.empty() ? std::nullopt : r.values[0];
  for (size_t i = 0; i < r.values.size(); ++i) {
    s += "<td>";
    if (r.values[i]) {
      s += Decimals(*r.values[i], r.decimals);
      if (i > 0 && first) {
        std::string text = Decimals(*r.values[i] - *first, r.decimals);
        if (text.find_first_not_of("-0.") == std::string::npos) text = Decimals(0, r.decimals);
        s += "<small>" + std::string(text[0] == '-' ? "" : "+") + text + "</small>";
      }
    } else {
      s += "\u2013";
    }
    s += "</td>";
  }
  return s + "</tr>\n";
}

std::string Table(const Comparison& c, const char* first, const std::vector<SideBySide>& rows) {
  std::string s = "<div class=\"scroll\"><table>" + Header(c, first) + "<tbody>\n";
  for (const SideBySide& r : rows) s += TableRow(r);
  return s + "</tbody></table></div>\n";
}

}  // namespace

std::string ComparisonHtml(const Comparison& c) {
  std::string title;
  for (size_t i = 0; i < c.labels.size(); ++i) title += (i ? " \u00b7 " : "") + c.labels[i];
  std::string s =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>Polars: " +
      HtmlEscape(title) + "</title>\n<style>" + kStyle +
      "</style></head>\n<body><main>\n<h1>Polar comparison</h1>\n";
  s += "<section><h2>Boats</h2><ul class=\"boats\">\n";
  for (size_t i = 0; i < c.labels.size(); ++i) {
    s += "<li>" + Swatch(i) + "<div><b>" + Key(i) + " \u00b7 " + HtmlEscape(c.labels[i]) +
         "</b><span>" + HtmlEscape(c.descriptions[i]) + "</span></div></li>\n";
  }
  s += "</ul><p class=\"note\">The tables name the boats by letter. Differences (small figures) "
       "are each boat's value less A's: a positive speed is faster, a positive time "
       "slower.</p></section>\n";

  s += "<section><h2>Single numbers, s/NM</h2>" + Table(c, "Time on Distance", c.single_numbers) +
       "</section>\n";
  if (!c.course_winds_kt.empty()) {
    s += "<section><h2>Selected courses, s/NM</h2><div class=\"courses\">\n";
    for (const auto& [name, rows] : c.courses) {
      s += "<div><h3>" + HtmlEscape(name) + "</h3>" + Table(c, "TWS", rows) + "</div>\n";
    }
    s += "</div><p class=\"note\">Time allowances: seconds per nautical mile of the course at each "
         "true wind speed (TA = 3600 / v in knots, 8.1.2); lower is faster.</p></section>\n";
  }

  s += "<nav>Polars at";
  for (const WindComparison& w : c.winds) {
    const std::string kt = Decimals(units::MsToKnots(w.tws_ms), 0);
    s += " <a href=\"#tws-" + kt + "\">" + kt + "</a>";
  }
  s += " kt</nav>\n<div class=\"winds\">\n";
  for (const WindComparison& w : c.winds) {
    const std::string kt = Decimals(units::MsToKnots(w.tws_ms), 0);
    s += "<div class=\"card\" id=\"tws-" + kt + "\"><h2>True wind " + kt + " kt</h2>" +
         OverlaySvg(w) + Table(c, "Boat speed, kt", w.speeds) + "</div>\n";
  }
  s += "</div>\n<p class=\"note\">Boat speed in knots at each true wind angle where the boat's "
       "source has one; dots on the curves mark the optimum beat and run angles.</p>\n";
  return s + "</main></body></html>\n";
}

}  // namespace orc::polars
