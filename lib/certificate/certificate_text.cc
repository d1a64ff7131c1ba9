#include "lib/certificate/certificate_text.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "lib/certificate/certificate_view.h"

namespace orc::certificate {
namespace {

// Display width of UTF-8 text: one column per code point.
size_t Width(const std::string& s) {
  size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

std::string Pad(const std::string& s, size_t width, bool left) {
  const std::string fill(width > Width(s) ? width - Width(s) : 0, ' ');
  return left ? s + fill : fill + s;
}

std::string Heading(const std::string& title) {
  return "\n" + title + "\n" + std::string(Width(title), '-') + "\n";
}

std::string List(const std::string& title, const std::vector<LabelledValue>& items) {
  size_t w = 0;
  for (const auto& i : items) w = std::max(w, Width(i.label));
  std::string s = Heading(title);
  for (const auto& i : items) s += "  " + Pad(i.label, w, true) + "  " + i.value + "\n";
  return s;
}

// Long lines (notes) wrapped at 78 columns, continued under their indent.
std::string Wrapped(const std::string& text, const std::string& first, const std::string& rest) {
  std::string out, line = first;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    if (Width(line) + Width(word) > 78 && line.size() > rest.size()) {
      line.pop_back();  // the blank after the last word
      out += line + "\n";
      line = rest;
    }
    line += word + " ";
    start = end + 1;
  }
  return out + line.substr(0, line.size() - 1) + "\n";
}

std::string BlockText(const Block& b) {
  std::string s = List(b.title, b.items);
  if (!b.note.empty()) s += Wrapped(b.note, "  ", "  ");
  return s;
}

// GZ every 10 degrees of the curve's grid, five to a line.
std::string RightingText(const RightingCurve& c) {
  std::string s;
  int on_line = 0;
  for (size_t i = 0; i < c.heel_deg.size() && i < c.gz_m.size(); ++i) {
    const double heel = c.heel_deg[i];
    if (std::abs(heel - 10 * std::round(heel / 10)) > 1e-6) continue;
    s += on_line == 0 ? "  GZ " : "   ";
    s += Pad(Decimals(heel, 0) + "\u00b0", 4, false) + " " + Pad(Decimals(c.gz_m[i], 3), 6, false) +
         " m";
    if (++on_line == 5) {
      s += "\n";
      on_line = 0;
    }
  }
  return on_line ? s + "\n" : s;
}

std::string TableText(const Table& t) {
  std::vector<size_t> w(t.header.size(), 0);
  for (size_t i = 0; i < t.header.size(); ++i) w[i] = Width(t.header[i]);
  for (const auto& row : t.rows) {
    for (size_t i = 0; i < row.size() && i < w.size(); ++i) w[i] = std::max(w[i], Width(row[i]));
  }
  auto line = [&](const std::vector<std::string>& cells) {
    std::string s = " ";
    for (size_t i = 0; i < cells.size(); ++i) {
      s += i ? "   " : " ";
      s += Pad(cells[i], w[i], i < t.text_columns);
    }
    return s + "\n";
  };
  size_t total = 0;
  for (size_t x : w) total += x + 3;
  std::string s = Heading(t.title) + line(t.header);
  for (size_t r = 0; r < t.rows.size(); ++r) {
    for (const TableSection& section : t.sections) {
      if (section.row != r || r == 0) continue;
      s += section.title.empty() ? "  " + std::string(total - 1, '.') + "\n"
                                 : "  " + section.title + ":\n";
    }
    s += line(t.rows[r]);
  }
  if (!t.note.empty()) s += Wrapped(t.note, "  ", "  ");
  return s;
}

}  // namespace

std::string CertificateText(const orc::v1::Certificate& certificate,
                            const orc::v1::RatingRules& rules) {
  const CertificateView v = ViewOf(certificate, rules);
  std::string s = v.title + "  \u00b7  " + v.family + "\n\n" + v.yacht + "\n" + v.subtitle + "\n";
  s += List("Certificate", v.validity);
  if (!v.notes.empty()) {
    s += Heading("Read before use");
    for (const std::string& n : v.notes) s += Wrapped(n, "  * ", "    ");
  }
  if (!v.about.empty()) {
    s += "\n";
    s += Wrapped(v.about, "", "");
  }
  s +=
      BlockText(v.identity) + BlockText(v.hull) + BlockText(v.stability) + RightingText(v.righting);
  s += BlockText(v.rig) + BlockText(v.propeller) + TableText(v.sails) + BlockText(v.ratings);
  s += TableText(v.velocities);
  if (!v.national.rows.empty()) s += TableText(v.national);
  s += TableText(v.single_numbers) + TableText(v.triple_numbers) + TableText(v.allowances);
  // The plots need the HTML page; their source and markers are said here too.
  s += Heading("Polar curves") + Wrapped("Drawn on the HTML page. " + v.polar_note, "  ", "  ");
  s += "\n";
  s += Wrapped(v.source + ". " + v.units, "", "");
  return s;
}

}  // namespace orc::certificate
