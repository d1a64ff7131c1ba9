#include "lib/scoring/results_render.h"

#include <cstdio>
#include <vector>

#include "lib/certificate/html_escape.h"
#include "lib/core/text.h"
#include "lib/scoring/elapsed_time.h"

namespace orc::scoring {
namespace {

using certificate::HtmlEscape;
using orc::v1::Result;

bool Finished(const Result& r) { return r.status() == orc::v1::ENTRY_STATUS_FINISHED; }
bool Pcs(const orc::v1::Results& results) { return !results.scratch_ref_no().empty(); }

std::string Fixed(double value, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, value);
  return buf;
}

// The cells of one row, as the text and HTML tables show them.
std::vector<std::string> Cells(const orc::v1::Results& results, const Result& r) {
  const bool pcs = Pcs(results);
  const bool tot = results.coefficient_name() == "ToT";
  std::vector<std::string> cells = {
      Finished(r) ? std::to_string(r.place()) + (r.tied() ? "=" : "") : "-",
      r.sail_no(),
      r.yacht_name(),
      r.ref_no(),
      Finished(r) ? FormatHms(r.elapsed_s()) : r.note(),
      Finished(r) ? FormatHms(r.corrected_s()) : "",
      Finished(r) || !pcs ? Fixed(r.coefficient(), tot ? 4 : 1) : "",
  };
  if (pcs) {
    cells.push_back(Finished(r) ? Fixed(r.implied_wind_kt(), 2) + (r.implied_wind_held() ? "*" : "")
                                : "");
  }
  cells.push_back(FormatNumber(r.points()));
  return cells;
}

std::vector<std::string> Header(const orc::v1::Results& results) {
  std::vector<std::string> h = {
      "Place", "Sail", "Yacht", "RefNo", "Elapsed", "Corrected", results.coefficient_name()};
  if (Pcs(results)) h.push_back("Implied wind kt");
  h.push_back("Points");
  return h;
}

}  // namespace

std::string ResultsText(const orc::v1::Results& results) {
  std::vector<std::vector<std::string>> table = {Header(results)};
  for (const auto& r : results.results()) table.push_back(Cells(results, r));
  std::vector<size_t> width(table[0].size(), 0);
  for (const auto& row : table) {
    for (size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  }
  std::string out = results.race_name() + "\n" + results.method() + "\n\n";
  for (const auto& row : table) {
    std::string line;
    for (size_t i = 0; i < row.size(); ++i) {
      const bool left = i == 1 || i == 2 || i == 3;
      std::string pad(width[i] - row[i].size(), ' ');
      line += (i ? "  " : "") + (left ? row[i] + pad : pad + row[i]);
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  for (const auto& r : results.results()) {
    if (Finished(r) && !r.note().empty())
      out += "\n" + r.yacht_name() + " (" + r.ref_no() + "): " + r.note();
  }
  bool held = false;
  for (const auto& r : results.results()) held = held || r.implied_wind_held();
  if (held) out += "\n* implied wind held at the end of the range";
  for (const auto& n : results.notes()) out += "\n" + n;
  return out + "\n";
}

std::string ResultsCsv(const orc::v1::Results& results) {
  std::string out =
      "place,points,tied,sail_no,yacht_name,ref_no,status,elapsed_s,corrected_s,coefficient,"
      "implied_wind_kt,implied_wind_held,note\n";
  for (const auto& r : results.results()) {
    const char* status = Finished(r) ? "finished" : r.note().c_str();
    out += std::to_string(r.place()) + "," + FormatNumber(r.points()) + "," +
           (r.tied() ? "1" : "0") + "," + CsvField(r.sail_no()) + "," + CsvField(r.yacht_name()) +
           "," + CsvField(r.ref_no()) + "," + status + "," +
           (Finished(r) ? Fixed(r.elapsed_s(), 1) + "," + Fixed(r.corrected_s(), 1) : ",") + "," +
           FormatNumber(r.coefficient()) + "," +
           (Pcs(results) && Finished(r) ? Fixed(r.implied_wind_kt(), 3) : "") + "," +
           (r.implied_wind_held() ? "1" : "0") + "," + CsvField(Finished(r) ? r.note() : "") + "\n";
  }
  return out;
}

std::string ResultsHtml(const orc::v1::Results& results) {
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" +
      HtmlEscape(results.race_name()) +
      "</title>\n<style>body{font-family:'DejaVu Sans',Arial,sans-serif;margin:2em;color:#111}"
      "table{border-collapse:collapse}th,td{padding:.25em .7em;border-bottom:1px solid #ccc}"
      "th{background:#123b63;color:#fff;text-align:left}td.n{text-align:right;"
      "font-variant-numeric:tabular-nums}p.m{color:#444}</style></head><body>\n<h1>" +
      HtmlEscape(results.race_name()) + "</h1>\n<p class=\"m\">" + HtmlEscape(results.method()) +
      "</p>\n<table>\n<tr>";
  for (const auto& h : Header(results)) out += "<th>" + HtmlEscape(h) + "</th>";
  out += "</tr>\n";
  for (const auto& r : results.results()) {
    const auto cells = Cells(results, r);
    out += "<tr>";
    for (size_t i = 0; i < cells.size(); ++i) {
      const bool text = i == 1 || i == 2 || i == 3;
      out += std::string(text ? "<td>" : "<td class=\"n\">") + HtmlEscape(cells[i]) + "</td>";
    }
    out += "</tr>\n";
  }
  out += "</table>\n";
  for (const auto& r : results.results()) {
    if (Finished(r) && !r.note().empty()) {
      out += "<p>" + HtmlEscape(r.yacht_name() + " (" + r.ref_no() + "): " + r.note()) + "</p>\n";
    }
  }
  for (const auto& n : results.notes()) out += "<p>" + HtmlEscape(n) + "</p>\n";
  return out + "</body></html>\n";
}

}  // namespace orc::scoring
