#include "lib/certificate/certificate_html.h"

#include "lib/certificate/certificate_view.h"
#include "lib/certificate/html_escape.h"
#include "lib/certificate/polar_svg.h"
#include "lib/certificate/righting_svg.h"

namespace orc::certificate {
namespace {

// On screen two sheets; printed, two A4 pages (the print rules at the end
// shrink type and plots to fit and keep every block on one page).
const char* kStyle = R"css(
@page { size: A4; margin: 9mm 10mm; }
* { box-sizing: border-box; -webkit-print-color-adjust: exact; print-color-adjust: exact; }
body { font-family: 'DejaVu Sans', 'Helvetica Neue', Arial, sans-serif; color: #1b1f24;
       margin: 0; background: #eef1f4; }
.page { max-width: 1120px; margin: 18px auto; background: #fff; padding: 26px 32px 20px;
        box-shadow: 0 1px 4px rgba(0,0,0,.15); }
header { display: flex; justify-content: space-between; align-items: flex-end;
         border-bottom: 3px solid #123b63; padding-bottom: 10px; margin-bottom: 12px; }
header .kind { font-size: 13px; letter-spacing: .12em; text-transform: uppercase; color: #123b63;
               font-weight: bold; }
header .family { font-weight: normal; color: #555; }
header h1 { font-size: 30px; margin: 4px 0 2px; }
header .sub { font-size: 15px; color: #444; }
header.cont h1 { font-size: 20px; }
header dl { padding: 0; font-size: 12.5px; }
header dd { font-weight: bold; color: #123b63; }
header .gph { text-align: right; font-size: 12.5px; color: #333; margin-top: 2px; }
header .gph b { font-size: 20px; color: #123b63; }
.notes { border: 1.5px solid #c98a00; background: #fff7e0; border-radius: 3px; padding: 6px 10px;
         margin-bottom: 12px; font-size: 12.5px; }
.notes b { color: #8a5a00; }
.notes ul { margin: 3px 0 0 18px; padding: 0; }
.about { border: 1px solid #9fb0c2; background: #f1f5f9; border-radius: 3px; padding: 6px 10px;
         margin-bottom: 12px; font-size: 12.5px; }
.grid3 { display: grid; grid-template-columns: 1fr 1fr 1fr; gap: 14px; margin-bottom: 12px; }
.grid3.wide { grid-template-columns: minmax(0, .7fr) minmax(0, 1fr) minmax(0, 1.5fr); }
.stack > * + * { margin-top: 12px; }
.box { border: 1px solid #c9d2dc; border-radius: 3px; break-inside: avoid; }
.box h2, section h2 { font-size: 12px; letter-spacing: .08em; text-transform: uppercase;
        background: #123b63; color: #fff; margin: 0; padding: 4px 9px; }
dl { display: grid; grid-template-columns: auto 1fr; margin: 0; padding: 5px 9px; font-size: 13px; }
dt { color: #555; padding: 1.5px 10px 1.5px 0; }
dd { margin: 0; padding: 1.5px 0; text-align: right; font-variant-numeric: tabular-nums;
     white-space: nowrap; }
.ratings dd { font-weight: bold; }
.box .note, section .note { font-size: 11.5px; color: #555; margin: 0; padding: 0 9px 6px; }
.box svg { display: block; width: 100%; height: auto; padding: 0 6px 4px; }
section { margin-bottom: 12px; break-inside: avoid; }
table { border-collapse: collapse; width: 100%; font-size: 13px; font-variant-numeric: tabular-nums; }
th { background: #e6ecf2; color: #123b63; font-weight: bold; padding: 3px 7px; text-align: right; }
th.t, td.t { text-align: left; white-space: nowrap; }
.box td.t + td.t { white-space: normal; }  /* a sail's type wraps before the blocks beside it do */
td { padding: 2.5px 7px; text-align: right; border-bottom: 1px solid #edf0f3; white-space: nowrap; }
tr.rule td { border-top: 1.5px solid #9fb0c2; }
tr.sub td { background: #e6ecf2 !important; color: #123b63; font-weight: bold; font-size: 12px;
            letter-spacing: .04em; text-transform: uppercase; padding-top: 4px; }
tbody tr:nth-child(even) td { background: #f8fafc; }
.two { display: grid; grid-template-columns: 1fr 1fr; gap: 14px; }
.plots { display: grid; grid-template-columns: 1fr 1fr; gap: 12px; align-items: start; }
.plots svg { width: 100%; height: auto; }
.polar-note { font-size: 11.5px; color: #555; margin: 4px 2px; }
footer { border-top: 1px solid #c9d2dc; padding-top: 6px; font-size: 11px; color: #555; }
@media print {
  body { background: #fff; }
  .page { max-width: none; margin: 0; padding: 0; box-shadow: none; break-after: page; }
  .page:last-child { break-after: auto; }
  header { padding-bottom: 5px; margin-bottom: 8px; border-bottom-width: 2px; }
  header .kind { font-size: 8.5pt; }
  header h1 { font-size: 19pt; margin: 1px 0; }
  header.cont h1 { font-size: 13pt; }
  header .sub { font-size: 9.5pt; }
  header dl, header .gph { font-size: 8pt; }
  header .gph b { font-size: 13pt; }
  .notes, .about { font-size: 8pt; padding: 3px 7px; margin-bottom: 8px; }
  .grid3, .two { gap: 8px; margin-bottom: 8px; }
  .stack > * + * { margin-top: 8px; }
  .box h2, section h2 { font-size: 7.5pt; padding: 2px 6px; }
  dl { font-size: 8pt; padding: 3px 6px; }
  dt, dd { padding: 0.6px 0; }
  dt { padding-right: 6px; }
  table { font-size: 8pt; }
  th { padding: 1.5px 4px; }
  td { padding: 1.2px 4px; }
  tr.sub td { font-size: 7.2pt; padding-top: 2px; }
  section { margin-bottom: 8px; }
  .box .note, section .note, .polar-note { font-size: 7pt; padding: 0 6px 3px; }
  .plots { gap: 6px; }
  .plots .polar svg { display: block; height: 98mm; width: auto; max-width: 100%; margin: 0 auto; }
  .plots .speed svg { display: block; height: 69mm; width: auto; max-width: 100%; margin: 0 auto; }
  .box svg { max-height: 34mm; }
  footer { font-size: 7pt; padding-top: 3px; }
  .split table { font-size: 7.3pt; }
  .split td { padding: 0.7px 4px; }
}
)css";

std::string Items(const std::vector<LabelledValue>& items) {
  std::string s = "<dl>";
  for (const auto& item : items) {
    s += "<dt>" + HtmlEscape(item.label) + "</dt><dd>" + HtmlEscape(item.value) + "</dd>";
  }
  return s + "</dl>";
}

std::string Note(const std::string& note) {
  return note.empty() ? "" : "<p class=\"note\">" + HtmlEscape(note) + "</p>";
}

std::string BlockHtml(const Block& b, const char* cls = "", const std::string& extra = "") {
  return std::string("<div class=\"box ") + cls + "\"><h2>" + HtmlEscape(b.title) + "</h2>" +
         (b.items.empty() ? "" : Items(b.items)) + extra + Note(b.note) + "</div>\n";
}

std::string Rows(const Table& t) {
  std::string s = "<table><thead><tr>";
  auto cell = [&](const char* tag, size_t i, const std::string& text) {
    return std::string("<") + tag + (i < t.text_columns ? " class=\"t\">" : ">") +
           HtmlEscape(text) + "</" + tag + ">";
  };
  for (size_t i = 0; i < t.header.size(); ++i) s += cell("th", i, t.header[i]);
  s += "</tr></thead><tbody>\n";
  for (size_t r = 0; r < t.rows.size(); ++r) {
    bool rule = false;
    for (const TableSection& section : t.sections) {
      if (section.row != r || r == 0) continue;
      rule = true;
      if (!section.title.empty()) {
        s += "<tr class=\"sub\"><td class=\"t\" colspan=\"" + std::to_string(t.header.size()) +
             "\">" + HtmlEscape(section.title) + "</td></tr>\n";
        rule = false;
      }
    }
    s += rule ? "<tr class=\"rule\">" : "<tr>";
    for (size_t i = 0; i < t.rows[r].size(); ++i) s += cell("td", i, t.rows[r][i]);
    s += "</tr>\n";
  }
  return s + "</tbody></table>";
}

std::string TableHtml(const Table& t) {
  return "<section><h2>" + HtmlEscape(t.title) + "</h2>" + Rows(t) + Note(t.note) + "</section>\n";
}

// A long table in side-by-side halves under one title (the national
// scoring options, up to 38 rows in ORC's feed).
std::string SplitTableHtml(const Table& t) {
  if (t.rows.size() <= 10) return TableHtml(t);
  const size_t half = (t.rows.size() + 1) / 2;
  Table left = t, right = t;
  left.rows.assign(t.rows.begin(), t.rows.begin() + long(half));
  right.rows.assign(t.rows.begin() + long(half), t.rows.end());
  return "<section class=\"split\"><h2>" + HtmlEscape(t.title) + "</h2><div class=\"two\">" +
         Rows(left) + Rows(right) + "</div>" + Note(t.note) + "</section>\n";
}

// A table in a box beside the blocks of a row.
std::string BoxedTable(const Table& t) {
  return "<div class=\"box\"><h2>" + HtmlEscape(t.title) + "</h2>" + Rows(t) + Note(t.note) +
         "</div>\n";
}

std::string Header(const CertificateView& v, const orc::v1::Certificate& c, bool first) {
  std::string s = std::string("<header") + (first ? "" : " class=\"cont\"") +
                  "><div><div class=\"kind\">" + HtmlEscape(v.title) +
                  " <span class=\"family\">\u00b7 " + HtmlEscape(v.family) + "</span></div><h1>" +
                  HtmlEscape(v.yacht) + "</h1><div class=\"sub\">" + HtmlEscape(v.subtitle) +
                  (first ? "" : "  \u00b7  page 2 of 2") + "</div></div><div>";
  s += Items(v.validity);
  s += "<div class=\"gph\">GPH <b>" + HtmlEscape(Decimals(c.scoring().gph_s_per_nm(), 1)) +
       "</b> s/NM</div></div></header>\n";
  return s;
}

}  // namespace

std::string CertificateHtml(const orc::v1::Certificate& certificate,
                            const orc::v1::RatingRules& rules) {
  const CertificateView v = ViewOf(certificate, rules);
  std::string s = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" +
                  HtmlEscape(v.yacht + " — " + v.title) + "</title>\n<style>" + kStyle +
                  "</style></head>\n<body>\n";

  s += "<div class=\"page\">\n" + Header(v, certificate, true);
  if (!v.notes.empty()) {
    s += "<div class=\"notes\"><b>Read before use</b><ul>";
    for (const std::string& n : v.notes) s += "<li>" + HtmlEscape(n) + "</li>";
    s += "</ul></div>\n";
  }
  if (!v.about.empty()) s += "<div class=\"about\">" + HtmlEscape(v.about) + "</div>\n";
  s += "<div class=\"grid3\">" + BlockHtml(v.identity) + BlockHtml(v.hull) +
       BlockHtml(v.stability, "", RightingArmSvg(v.righting, 320, 130)) + "</div>\n";
  s += "<div class=\"grid3 wide\">" + BlockHtml(v.rig) + "<div class=\"stack\">" +
       BlockHtml(v.propeller) + BlockHtml(v.ratings, "ratings") + "</div>" + BoxedTable(v.sails) +
       "</div>\n";
  s += TableHtml(v.velocities);
  if (!v.national.rows.empty()) s += SplitTableHtml(v.national);
  s += "</div>\n";

  s += "<div class=\"page\">\n" + Header(v, certificate, false);
  s += "<div class=\"two\">" + TableHtml(v.single_numbers) + TableHtml(v.triple_numbers) +
       "</div>\n";
  s += TableHtml(v.allowances);
  s += "<section><h2>Polar curves</h2><div class=\"plots\"><div class=\"polar\">" +
       PolarDiagramSvg(v.polar, 540, 560) + "</div><div class=\"speed\">" +
       SpeedAngleSvg(v.polar, 540, 380) + "</div></div><p class=\"polar-note\">" +
       HtmlEscape(v.polar_note) + "</p></section>\n";
  s += "<footer>" + HtmlEscape(v.source + ". " + v.units) + "</footer>\n";
  return s + "</div>\n</body></html>\n";
}

}  // namespace orc::certificate
