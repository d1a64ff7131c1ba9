#pragma once

#include <string>

#include "lib/fleet/stats.h"

namespace orc::fleet {

// The HTML frame shared by the fleet pages: one self-contained file (inline
// CSS and SVG, no script), deterministic bytes.
std::string PageOpen(const std::string& title);
std::string PageClose();

// A number with this many decimals, or an en dash when absent (not finite).
std::string Cell(double value, int decimals);
// A signed percentage ("+1.23", "-0.40"), coloured by its size.
std::string PercentCell(double percent, bool present = true);
// "median / p90 / worst (label)" cells of a distribution of percentages.
std::string DistributionCells(const Distribution& d);

// A field of a CSV line, quoted when it needs to be.
std::string CsvField(const std::string& text);

// A CSV line built field by field (text fields quoted when they need to be).
class CsvLine {
 public:
  CsvLine& Text(const std::string& field);
  CsvLine& Number(double value, int decimals);  // FormatFixed
  CsvLine& Blank();
  // The line, ended by a newline.
  std::string End() const { return line_ + "\n"; }

 private:
  void Separate();
  std::string line_;
  bool first_ = true;
};

}  // namespace orc::fleet
