#include "lib/fleet/report.h"

#include <cmath>
#include <limits>

#include "lib/certificate/html_escape.h"
#include "lib/core/text.h"
#include "lib/fleet/page.h"
#include "lib/fleet/svg_plot.h"

namespace orc::fleet {
namespace {

using certificate::HtmlEscape;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

FleetReport BuildReport(const FleetRun& run) {
  FleetReport r;
  r.out_dir = run.out_dir;
  r.fleet_dir = run.fleet_dir;
  const auto& quantities = Quantities();
  std::vector<std::vector<std::pair<double, std::string>>> labelled(quantities.size());
  std::vector<std::pair<double, std::string>> all_speeds;
  std::vector<std::vector<std::vector<std::pair<double, std::string>>>> cells;
  for (const BoatRun& b : run.boats) {
    BoatComparison c;
    c.name = b.name;
    c.problem = b.problem;
    c.has_computed = b.computed.has_value();
    c.has_published = b.published.has_value();
    const orc::v1::Certificate* any = c.has_computed    ? &*b.computed
                                      : c.has_published ? &*b.published
                                                        : nullptr;
    if (any) {
      c.yacht = any->identity().yacht_name();
      c.division = any->identity().division();
    }
    if (c.has_computed) {
      c.computed = NumbersOf(*b.computed);
      ++r.computed;
    }
    if (c.has_published) {
      c.published = NumbersOf(*b.published);
      ++r.published;
    }
    if (c.has_computed && c.has_published) {
      ++r.compared;
      for (size_t q = 0; q < quantities.size(); ++q) {
        const double d = PercentChange(quantities[q].of(c.computed), quantities[q].of(c.published));
        c.delta_percent.push_back(d);
        labelled[q].push_back({d, b.name});
      }
      const SpeedGrid published = SpeedsOf(*b.published), computed = SpeedsOf(*b.computed);
      const auto signed_deltas = SpeedDeltas(published, computed);
      WorstCell(published, signed_deltas, &c.worst_speed_percent, &c.worst_speed_at);
      if (r.courses.empty()) {
        r.courses = published.courses;
        r.wind_speed_kt = published.wind_speed_kt;
        cells.assign(r.courses.size(), std::vector<std::vector<std::pair<double, std::string>>>(
                                           r.wind_speed_kt.size()));
      }
      for (size_t k = 0; k < r.courses.size() && k < signed_deltas.size(); ++k) {
        for (size_t w = 0; w < r.wind_speed_kt.size() && w < signed_deltas[k].size(); ++w) {
          const double v = signed_deltas[k][w];
          if (!std::isfinite(v)) continue;
          cells[k][w].push_back({v, b.name});
          all_speeds.push_back({v, b.name + " " + CellName(published, k, w)});
          r.speed_deltas.push_back(v);
        }
      }
    }
    r.boats.push_back(std::move(c));
  }
  for (size_t q = 0; q < quantities.size(); ++q) {
    r.quantity.push_back(DistributionOf(labelled[q]));
    std::vector<double> values;
    for (const auto& [v, label] : labelled[q]) values.push_back(v);
    r.quantity_deltas.push_back(std::move(values));
  }
  r.speeds = DistributionOf(all_speeds);
  for (const auto& course : cells) {
    std::vector<Distribution> row;
    for (const auto& cell : course) row.push_back(DistributionOf(cell));
    r.speed_cells.push_back(std::move(row));
  }
  return r;
}

std::string ReportHtml(const FleetReport& r) {
  const auto& quantities = Quantities();
  std::string h = PageOpen("Fleet report: " + r.out_dir);
  h += "<h1>Fleet report</h1>\n<p class=\"meta\">Run " + HtmlEscape(r.out_dir) +
       (r.fleet_dir.empty() ? std::string() : ", fleet " + HtmlEscape(r.fleet_dir)) + ". " +
       std::to_string(r.boats.size()) + " boats, " + std::to_string(r.computed) +
       " with a computed certificate, " + std::to_string(r.published) + " with a published one, " +
       std::to_string(r.compared) + " compared.</p>\n";

  if (r.compared > 0) {
    h += "<h2>Computed against published</h2>\n<p>Differences in percent, computed minus published "
         "(for the speeds, computed boat speed against published over every course and wind speed "
         "of the time-allowance table); of their absolute values the median, the 90th percentile, "
         "and the worst with its boat.</p>\n<table>\n"
         "<tr><th class=\"l\">quantity</th><th>boats</th><th>median |&Delta;| %</th>"
         "<th>90th percentile %</th><th class=\"l\">worst % (boat)</th></tr>\n";
    for (size_t q = 0; q < quantities.size(); ++q) {
      h += "<tr><td class=\"l\">" + std::string(quantities[q].name) + "</td>" +
           DistributionCells(r.quantity[q]) + "</tr>\n";
    }
    h += "<tr><td class=\"l\">boat speeds (cells)</td>" + DistributionCells(r.speeds) +
         "</tr>\n</table>\n";
    h += "<div class=\"plots\">\n";
    for (size_t q = 0; q < quantities.size(); ++q) {
      h += HistogramSvg(r.quantity_deltas[q],
                        {std::string(quantities[q].name) + ": computed against published",
                         std::string(quantities[q].name) + " difference, %"});
    }
    h += HistogramSvg(r.speed_deltas,
                      {"Boat speeds: computed against published", "speed difference, %"});
    std::vector<ScatterPoint> gph;
    for (const auto& b : r.boats) {
      if (b.has_computed && b.has_published)
        gph.push_back({b.published.gph, b.computed.gph, b.name});
    }
    h += ScatterSvg(gph, {"GPH", "published GPH, s/NM", "computed GPH, s/NM"});
    h += "</div>\n";

    h += "<h2>Boat speeds by course and wind speed</h2>\n<p>Median |&Delta;| of boat speed, "
         "percent, over the compared boats (90th percentile on hover).</p>\n<table>\n"
         "<tr><th class=\"l\">course</th>";
    for (double w : r.wind_speed_kt) h += "<th>" + FormatNumber(w) + " kt</th>";
    h += "</tr>\n";
    for (size_t c = 0; c < r.courses.size(); ++c) {
      h += "<tr><td class=\"l\">" + HtmlEscape(r.courses[c]) + "</td>";
      for (const Distribution& d : r.speed_cells[c]) {
        if (d.count == 0) {
          h += "<td class=\"na\">\u2013</td>";
          continue;
        }
        const char* cls = d.median < 1 ? "ok" : d.median < 3 ? "warn" : "bad";
        h += std::string("<td class=\"") + cls + "\" title=\"90th percentile " +
             FormatFixed(d.p90, 2) + ", worst " + FormatFixed(d.worst, 2) + " (" +
             HtmlEscape(d.worst_label) + ")\">" + FormatFixed(d.median, 2) + "</td>";
      }
      h += "</tr>\n";
    }
    h += "</table>\n";
  } else if (r.computed > 0) {
    std::vector<double> gph;
    for (const auto& b : r.boats) {
      if (b.has_computed) gph.push_back(b.computed.gph);
    }
    h += "<h2>Ratings</h2>\n<p>No boat has a published certificate to compare with (boats made by "
         "orcfeed boats do).</p>\n<div class=\"plots\">\n" +
         HistogramSvg(gph, {"GPH of the fleet", "GPH, s/NM", 30, 0.0}) + "</div>\n";
  }

  h += "<h2 id=\"boats\">Every boat</h2>\n<div class=\"wide\"><table>\n"
       "<tr><th class=\"l\">boat</th><th class=\"l\">yacht</th><th>div</th>";
  for (const auto& q : quantities) {
    h += "<th>" + std::string(q.name) + "</th><th>published</th><th>&Delta; %</th>";
  }
  h += "<th>Offshore L/M/H</th><th>Inshore L/M/H</th><th class=\"l\">worst speed &Delta; %</th>"
       "<th class=\"l\">problem</th></tr>\n";
  for (const auto& b : r.boats) {
    h += "<tr><td class=\"l\">" + HtmlEscape(b.name) + "</td><td class=\"l\">" +
         HtmlEscape(b.yacht) + "</td><td>" + HtmlEscape(b.division) + "</td>";
    for (size_t q = 0; q < quantities.size(); ++q) {
      const int decimals = std::string(quantities[q].name) == "CDL" ? 3 : 1;
      h += b.has_computed ? Cell(quantities[q].of(b.computed), decimals) : Cell(kNaN, 0);
      h += b.has_published ? Cell(quantities[q].of(b.published), decimals) : Cell(kNaN, 0);
      h += PercentCell(b.delta_percent.empty() ? kNaN : b.delta_percent[q],
                       !b.delta_percent.empty());
    }
    for (const double* t : {b.computed.triple_offshore, b.computed.triple_inshore}) {
      h += b.has_computed ? "<td>" + FormatFixed(t[0], 1) + " / " + FormatFixed(t[1], 1) + " / " +
                                FormatFixed(t[2], 1) + "</td>"
                          : Cell(kNaN, 0);
    }
    h += b.worst_speed_at.empty() ? Cell(kNaN, 0)
                                  : "<td class=\"l\">" + FormatFixed(b.worst_speed_percent, 2) +
                                        " (" + HtmlEscape(b.worst_speed_at) + ")</td>";
    h += "<td class=\"l\">" + HtmlEscape(b.problem) + "</td></tr>\n";
  }
  h += "</table></div>\n";
  return h + PageClose();
}

std::string ReportCsv(const FleetReport& r) {
  const auto& quantities = Quantities();
  CsvLine header;
  header.Text("boat").Text("yacht").Text("division");
  for (const auto& q : quantities) {
    const std::string n = q.name;
    header.Text(n).Text(n + "_published").Text(n + "_delta_pct");
  }
  for (const char* h :
       {"offshore_low", "offshore_medium", "offshore_high", "inshore_low", "inshore_medium",
        "inshore_high", "worst_speed_delta_pct", "worst_speed_at", "problem"}) {
    header.Text(h);
  }
  std::string out = header.End();
  for (const auto& b : r.boats) {
    CsvLine line;
    auto num = [&](bool present, double v, int decimals) {
      present ? line.Number(v, decimals) : line.Blank();
    };
    line.Text(b.name).Text(b.yacht).Text(b.division);
    for (size_t q = 0; q < quantities.size(); ++q) {
      const int decimals = std::string(quantities[q].name) == "CDL" ? 4 : 2;
      num(b.has_computed, quantities[q].of(b.computed), decimals);
      num(b.has_published, quantities[q].of(b.published), decimals);
      num(!b.delta_percent.empty(), b.delta_percent.empty() ? 0 : b.delta_percent[q], 3);
    }
    for (const double* t : {b.computed.triple_offshore, b.computed.triple_inshore}) {
      for (int k = 0; k < 3; ++k) num(b.has_computed, t[k], 2);
    }
    num(!b.worst_speed_at.empty(), b.worst_speed_percent, 3);
    line.Text(b.worst_speed_at).Text(b.problem);
    out += line.End();
  }
  return out;
}

}  // namespace orc::fleet
