#include "lib/fleet/page.h"

#include <cmath>
#include <cstdio>

#include "lib/certificate/html_escape.h"
#include "lib/core/text.h"

namespace orc::fleet {

using certificate::HtmlEscape;

std::string PageOpen(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
         HtmlEscape(title) +
         "</title>\n<style>\n"
         "body{font:14px/1.45 'DejaVu Sans',Arial,sans-serif;color:#222;margin:24px;"
         "max-width:1180px}\n"
         "h1{font-size:22px;margin:0 0 4px}"
         "h2{font-size:17px;margin:26px 0 8px;border-bottom:1px solid #ccd}\n"
         "p.meta{color:#555;margin:0 0 12px}\n"
         "table{border-collapse:collapse;margin:6px 0 14px}\n"
         "th,td{padding:3px 8px;border-bottom:1px solid #e3e6ea;text-align:right;"
         "white-space:nowrap}\n"
         "th{background:#f1f3f6;font-weight:600}td.l,th.l{text-align:left}\n"
         "td.ok{color:#1e7e34}td.warn{color:#b36b00}td.bad{color:#b02a1a;font-weight:600}\n"
         "td.na{color:#999}\n"
         ".plots{display:flex;flex-wrap:wrap;gap:10px}\n"
         ".plots svg{border:1px solid #e3e6ea;background:#fff}\n"
         ".wide{overflow-x:auto;max-width:100%}\n"
         "</style>\n</head>\n<body>\n";
}

std::string PageClose() { return "</body>\n</html>\n"; }

std::string Cell(double value, int decimals) {
  if (!std::isfinite(value)) return "<td class=\"na\">\u2013</td>";
  return "<td>" + FormatFixed(value, decimals) + "</td>";
}

std::string PercentCell(double percent, bool present) {
  if (!present || !std::isfinite(percent)) return "<td class=\"na\">\u2013</td>";
  const double a = std::fabs(percent);
  const char* cls = a < 1 ? "ok" : a < 3 ? "warn" : "bad";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%+.2f", std::fabs(percent) < 0.005 ? 0.0 : percent);
  return std::string("<td class=\"") + cls + "\">" + buf + "</td>";
}

std::string DistributionCells(const Distribution& d) {
  if (d.count == 0)
    return "<td class=\"na\">0</td><td class=\"na\">\u2013</td><td class=\"na\">\u2013</td><td "
           "class=\"na\">\u2013</td>";
  return "<td>" + std::to_string(d.count) + "</td><td>" + FormatFixed(d.median, 2) + "</td><td>" +
         FormatFixed(d.p90, 2) + "</td><td class=\"l\">" + FormatFixed(d.worst, 2) + " (" +
         HtmlEscape(d.worst_label) + ")</td>";
}

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void CsvLine::Separate() {
  if (!first_) line_ += ',';
  first_ = false;
}

CsvLine& CsvLine::Text(const std::string& field) {
  Separate();
  line_ += CsvField(field);
  return *this;
}

CsvLine& CsvLine::Number(double value, int decimals) {
  Separate();
  line_ += FormatFixed(value, decimals);
  return *this;
}

CsvLine& CsvLine::Blank() {
  Separate();
  return *this;
}

}  // namespace orc::fleet
