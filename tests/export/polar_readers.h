#pragma once

// Small readers of polar-export's formats of the tests' own, independent of
// its writers: what a routing program would read back.
#include <optional>
#include <string>
#include <vector>

namespace orc::testing {

// A grid as read: rows of angles by columns of wind speeds (knots,
// degrees); a missing cell is nullopt. Marked rows (the CSV's beat and run
// rows) by their label.
struct ReadGrid {
  std::vector<double> tws;
  std::vector<double> twa;
  std::vector<std::vector<std::optional<double>>> speed;  // [row][column]
  std::vector<std::pair<std::string, std::vector<double>>> marked;
  const std::vector<double>& Marked(const std::string& label) const;
};

// The CSV grid: "TWA/TWS,4,6,..." then labelled or angle rows.
ReadGrid ReadCsvGrid(const std::string& text);
// The semicolon grid: "twa/tws;4;6;..." then angle rows, every cell a number.
ReadGrid ReadSemicolonGrid(const std::string& text);

// Expedition: per line TWS then TWA/speed pairs; '!' lines are comments.
struct ReadLine {
  double tws = 0;
  std::vector<std::pair<double, double>> pairs;
};
std::vector<ReadLine> ReadExpedition(const std::string& text);

}  // namespace orc::testing
