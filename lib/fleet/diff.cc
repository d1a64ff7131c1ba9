#include "lib/fleet/diff.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "lib/certificate/html_escape.h"
#include "lib/core/text.h"
#include "lib/fleet/page.h"
#include "lib/fleet/svg_plot.h"

namespace orc::fleet {
namespace {

using certificate::HtmlEscape;

// Ranks by GPH within each division, 1 the lowest GPH (the fastest boat);
// ties by name.
void Rank(std::vector<BoatChange>* boats, bool b_run) {
  std::map<std::string, std::vector<BoatChange*>> divisions;
  for (auto& c : *boats) {
    if (c.in_a && c.in_b) divisions[c.division].push_back(&c);
  }
  for (auto& [division, list] : divisions) {
    std::stable_sort(list.begin(), list.end(), [&](const BoatChange* x, const BoatChange* y) {
      const double gx = b_run ? x->b.gph : x->a.gph, gy = b_run ? y->b.gph : y->a.gph;
      return gx < gy;
    });
    for (size_t i = 0; i < list.size(); ++i)
      (b_run ? list[i]->rank_b : list[i]->rank_a) = int(i) + 1;
  }
}

bool Changed(const BoatChange& c) {
  return std::any_of(c.change.begin(), c.change.end(), [](double v) { return v != 0; }) ||
         c.worst_speed_percent != 0;
}

}  // namespace

FleetDiff BuildDiff(const FleetRun& a, const FleetRun& b) {
  FleetDiff d;
  d.a_dir = a.out_dir;
  d.b_dir = b.out_dir;
  std::map<std::string, std::pair<const BoatRun*, const BoatRun*>> boats;
  for (const auto& x : a.boats) boats[x.name].first = &x;
  for (const auto& x : b.boats) boats[x.name].second = &x;
  const auto& quantities = Quantities();
  for (const auto& [name, runs] : boats) {
    BoatChange c;
    c.name = name;
    const BoatRun *ra = runs.first, *rb = runs.second;
    c.in_a = ra && ra->computed;
    c.in_b = rb && rb->computed;
    const orc::v1::Certificate* any = c.in_b ? &*rb->computed : c.in_a ? &*ra->computed : nullptr;
    if (any) {
      c.yacht = any->identity().yacht_name();
      c.division = any->identity().division();
    }
    if (c.in_a) c.a = NumbersOf(*ra->computed);
    if (c.in_b) c.b = NumbersOf(*rb->computed);
    if (c.in_a && c.in_b) {
      for (const auto& q : quantities) {
        c.change.push_back(q.of(c.b) - q.of(c.a));
        c.change_percent.push_back(PercentChange(q.of(c.b), q.of(c.a)));
      }
      const SpeedGrid grid = SpeedsOf(*ra->computed);
      WorstCell(grid, SpeedDeltas(grid, SpeedsOf(*rb->computed)), &c.worst_speed_percent,
                &c.worst_speed_at);
    }
    d.boats.push_back(std::move(c));
  }
  Rank(&d.boats, false);
  Rank(&d.boats, true);
  std::vector<std::vector<std::pair<double, std::string>>> labelled(quantities.size());
  std::vector<std::pair<double, std::string>> speeds;
  for (const auto& c : d.boats) {
    if (!(c.in_a && c.in_b)) continue;
    ++d.in_both;
    d.changed += Changed(c);
    d.rank_changes += c.rank_a != c.rank_b;
    for (size_t q = 0; q < quantities.size(); ++q)
      labelled[q].push_back({c.change_percent[q], c.name});
    speeds.push_back({c.worst_speed_percent, c.name + " " + c.worst_speed_at});
  }
  for (size_t q = 0; q < quantities.size(); ++q) {
    d.quantity.push_back(DistributionOf(labelled[q]));
    std::vector<double> values;
    for (const auto& [v, label] : labelled[q]) values.push_back(v);
    d.quantity_changes.push_back(std::move(values));
  }
  d.speeds = DistributionOf(speeds);
  return d;
}

std::string DiffHtml(const FleetDiff& d) {
  const auto& quantities = Quantities();
  std::string h = PageOpen("Fleet diff: " + d.a_dir + " to " + d.b_dir);
  int only_a = 0, only_b = 0;
  for (const auto& c : d.boats) {
    only_a += c.in_a && !c.in_b;
    only_b += c.in_b && !c.in_a;
  }
  h += "<h1>Fleet diff</h1>\n<p class=\"meta\">A " + HtmlEscape(d.a_dir) + ", B " +
       HtmlEscape(d.b_dir) + ". " + std::to_string(d.in_both) + " boats rated in both runs, " +
       std::to_string(d.changed) + " of them changed, " + std::to_string(d.rank_changes) +
       " with another rank in their division; " + std::to_string(only_a) + " rated only in A, " +
       std::to_string(only_b) + " only in B.</p>\n";
  h += "<h2>How much the fleet moved</h2>\n<p>Change B against A in percent of A; of the absolute "
       "values the median, the 90th percentile and the largest with its boat.</p>\n<table>\n"
       "<tr><th class=\"l\">quantity</th><th>boats</th><th>median |&Delta;| %</th>"
       "<th>90th percentile %</th><th class=\"l\">largest % (boat)</th></tr>\n";
  for (size_t q = 0; q < quantities.size(); ++q) {
    h += "<tr><td class=\"l\">" + std::string(quantities[q].name) + "</td>" +
         DistributionCells(d.quantity[q]) + "</tr>\n";
  }
  h += "<tr><td class=\"l\">largest boat speed change</td>" + DistributionCells(d.speeds) +
       "</tr>\n</table>\n";
  h += "<div class=\"plots\">\n" +
       HistogramSvg(d.quantity_changes[0], {"GPH change, B against A", "GPH change, %"}) +
       HistogramSvg(d.quantity_changes[1], {"ILCWA change, B against A", "ILCWA change, %"}) +
       "</div>\n";

  h += "<h2 id=\"ranks\">Ranks in the division</h2>\n";
  if (d.rank_changes == 0) {
    h += "<p>No boat changed rank (by GPH) in its division.</p>\n";
  } else {
    h += "<table>\n<tr><th class=\"l\">boat</th><th class=\"l\">yacht</th><th>division</th>"
         "<th>rank A</th><th>rank B</th><th>GPH A</th><th>GPH B</th></tr>\n";
    // By division, then by the new rank.
    std::vector<const BoatChange*> moved;
    for (const auto& c : d.boats) {
      if (c.in_a && c.in_b && c.rank_a != c.rank_b) moved.push_back(&c);
    }
    std::stable_sort(moved.begin(), moved.end(), [](const BoatChange* x, const BoatChange* y) {
      return x->division != y->division ? x->division < y->division : x->rank_b < y->rank_b;
    });
    for (const BoatChange* m : moved) {
      const BoatChange& c = *m;
      h += "<tr><td class=\"l\">" + HtmlEscape(c.name) + "</td><td class=\"l\">" +
           HtmlEscape(c.yacht) + "</td><td>" + HtmlEscape(c.division) + "</td><td>" +
           std::to_string(c.rank_a) + "</td><td>" + std::to_string(c.rank_b) + "</td>" +
           Cell(c.a.gph, 1) + Cell(c.b.gph, 1) + "</tr>\n";
    }
    h += "</table>\n";
  }

  h += "<h2 id=\"boats\">Boats that changed</h2>\n<div class=\"wide\"><table>\n"
       "<tr><th class=\"l\">boat</th><th class=\"l\">yacht</th><th>div</th>";
  for (const auto& q : quantities)
    h += "<th>" + std::string(q.name) + " A</th><th>B</th><th>&Delta; %</th>";
  h += "<th class=\"l\">largest speed &Delta; %</th></tr>\n";
  for (const auto& c : d.boats) {
    if (c.in_a && c.in_b && !Changed(c)) continue;
    h += "<tr><td class=\"l\">" + HtmlEscape(c.name) + "</td><td class=\"l\">" +
         HtmlEscape(c.yacht) + "</td><td>" + HtmlEscape(c.division) + "</td>";
    for (size_t q = 0; q < quantities.size(); ++q) {
      const int decimals = std::string(quantities[q].name) == "CDL" ? 3 : 1;
      h += c.in_a ? Cell(quantities[q].of(c.a), decimals)
                  : Cell(std::numeric_limits<double>::quiet_NaN(), 0);
      h += c.in_b ? Cell(quantities[q].of(c.b), decimals)
                  : Cell(std::numeric_limits<double>::quiet_NaN(), 0);
      h += PercentCell(c.change_percent.empty() ? 0 : c.change_percent[q],
                       !c.change_percent.empty());
    }
    h += c.in_a && c.in_b ? "<td class=\"l\">" + FormatFixed(c.worst_speed_percent, 2) + " (" +
                                HtmlEscape(c.worst_speed_at) + ")</td>"
                          : std::string("<td class=\"l\">") +
                                (c.in_a ? "rated only in A" : "rated only in B") + "</td>";
    h += "</tr>\n";
  }
  h += "</table></div>\n";
  return h + PageClose();
}

std::string DiffCsv(const FleetDiff& d) {
  const auto& quantities = Quantities();
  CsvLine header;
  header.Text("boat").Text("yacht").Text("division").Text("in_a").Text("in_b");
  for (const auto& q : quantities) {
    const std::string n = q.name;
    header.Text(n + "_a").Text(n + "_b").Text(n + "_change").Text(n + "_change_pct");
  }
  header.Text("worst_speed_change_pct").Text("worst_speed_at").Text("rank_a").Text("rank_b");
  std::string out = header.End();
  for (const auto& c : d.boats) {
    const bool both = c.in_a && c.in_b;
    CsvLine line;
    auto num = [&](bool present, double v, int decimals) {
      present ? line.Number(v, decimals) : line.Blank();
    };
    line.Text(c.name)
        .Text(c.yacht)
        .Text(c.division)
        .Text(c.in_a ? "1" : "0")
        .Text(c.in_b ? "1" : "0");
    for (size_t q = 0; q < quantities.size(); ++q) {
      const int decimals = std::string(quantities[q].name) == "CDL" ? 4 : 2;
      num(c.in_a, quantities[q].of(c.a), decimals);
      num(c.in_b, quantities[q].of(c.b), decimals);
      num(both, both ? c.change[q] : 0, decimals);
      num(both, both ? c.change_percent[q] : 0, 3);
    }
    num(both, c.worst_speed_percent, 3);
    line.Text(c.worst_speed_at);
    num(both, c.rank_a, 0);
    num(both, c.rank_b, 0);
    out += line.End();
  }
  return out;
}

}  // namespace orc::fleet
