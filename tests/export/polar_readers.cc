#include "tests/export/polar_readers.h"

#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace orc::testing {
namespace {

std::vector<std::string> Fields(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, separator)) fields.push_back(field);
  if (!line.empty() && line.back() == separator) fields.push_back("");
  return fields;
}

double Number(const std::string& field) {
  size_t used = 0;
  const double v = std::stod(field, &used);
  if (used != field.size() || !std::isfinite(v)) throw std::runtime_error("not a number: " + field);
  return v;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

ReadGrid ReadSeparated(const std::string& text, char separator, const std::string& corner,
                       bool labels) {
  ReadGrid grid;
  const std::vector<std::string> lines = Lines(text);
  if (lines.empty()) throw std::runtime_error("empty grid");
  const std::vector<std::string> header = Fields(lines[0], separator);
  if (header.empty() || header[0] != corner) throw std::runtime_error("header is not " + corner);
  for (size_t i = 1; i < header.size(); ++i) grid.tws.push_back(Number(header[i]));
  for (size_t l = 1; l < lines.size(); ++l) {
    const std::vector<std::string> f = Fields(lines[l], separator);
    if (f.size() != header.size()) throw std::runtime_error("row of another width: " + lines[l]);
    const bool is_angle = !f[0].empty() && (std::isdigit(static_cast<unsigned char>(f[0][0])) != 0);
    if (!is_angle) {
      if (!labels) throw std::runtime_error("labelled row in a grid without labels: " + lines[l]);
      std::vector<double> values;
      for (size_t i = 1; i < f.size(); ++i) values.push_back(Number(f[i]));
      grid.marked.emplace_back(f[0], values);
      continue;
    }
    grid.twa.push_back(Number(f[0]));
    std::vector<std::optional<double>> row;
    for (size_t i = 1; i < f.size(); ++i) {
      if (f[i].empty()) {
        row.push_back(std::nullopt);
      } else {
        row.push_back(Number(f[i]));
      }
    }
    grid.speed.push_back(row);
  }
  return grid;
}

}  // namespace

const std::vector<double>& ReadGrid::Marked(const std::string& label) const {
  for (const auto& [name, values] : marked) {
    if (name == label) return values;
  }
  throw std::runtime_error("no row " + label);
}

ReadGrid ReadCsvGrid(const std::string& text) { return ReadSeparated(text, ',', "TWA/TWS", true); }

ReadGrid ReadSemicolonGrid(const std::string& text) {
  ReadGrid grid = ReadSeparated(text, ';', "twa/tws", false);
  for (const auto& row : grid.speed) {
    for (const auto& cell : row) {
      if (!cell) throw std::runtime_error("an empty cell in the semicolon grid");
    }
  }
  return grid;
}

std::vector<ReadLine> ReadExpedition(const std::string& text) {
  std::vector<ReadLine> out;
  for (const std::string& line : Lines(text)) {
    if (line.empty() || line[0] == '!') continue;
    const std::vector<std::string> f = Fields(line, '\t');
    if (f.size() % 2 != 1) throw std::runtime_error("odd count of pair fields: " + line);
    ReadLine read;
    read.tws = Number(f[0]);
    for (size_t i = 1; i + 1 < f.size(); i += 2)
      read.pairs.emplace_back(Number(f[i]), Number(f[i + 1]));
    out.push_back(read);
  }
  return out;
}

}  // namespace orc::testing
