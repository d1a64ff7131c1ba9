#include "lib/hydro/rr_surfaces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <stdexcept>

#include "lib/core/text.h"
#include "lib/core/units.h"
#include "lib/rules/rules.h"
#include "tests/hydro/test_rules.h"
#include "tests/support/test_data.h"

namespace orc::hydro {
namespace {

// One block of the CSV: Fn, the BTR header, and LVR rows.
struct CsvBlock {
  double fn = 0;
  std::vector<double> btr, lvr;
  std::vector<std::vector<double>> rr;
};

// A number of the CSV; the file is written with CRLF line ends, which
// SplitLines removes.
double Number(std::string_view field) {
  const std::optional<double> v = ParseNumber(field);
  if (!v) throw std::runtime_error("not a number in the CSV: " + Quote(field));
  return *v;
}

std::vector<CsvBlock> ReadCsv(const std::string& path) {
  const std::string text = ReadFileBytes(path);
  const std::vector<std::string_view> lines = SplitLines(text);
  std::vector<CsvBlock> blocks;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find("RRmult") == std::string::npos) continue;
    CsvBlock b;
    // "RRmult(lvr_i,btr_j)",Fn=,0.125,,,...: the Froude number follows "Fn=".
    b.fn = Number(Split(lines[i].substr(lines[i].find("Fn=,") + 4), ',')[0]);
    const auto head = Split(lines[i + 1], ',');
    for (size_t j = 1; j < head.size(); ++j) {
      if (!Trim(head[j]).empty()) b.btr.push_back(Number(head[j]));
    }
    for (size_t k = 0; k < 41; ++k) {
      const auto row = Split(lines[i + 2 + k], ',');
      b.lvr.push_back(Number(row[0]));
      std::vector<double> values;
      for (size_t j = 1; j <= b.btr.size(); ++j) values.push_back(Number(row[j]));
      b.rr.push_back(values);
    }
    blocks.push_back(b);
  }
  return blocks;
}

// The rules data carry the 2013 CSV: every one of the 24 x 41 x 41 values
// is reproduced at its grid point (to a few ulps: x 0.001 against / 1000).
TEST(RrSurfaces, ReproduceTheCsvAtEveryGridPoint) {
  SHARED_OR_SKIP(csv, "data/orc-rules/rr-surfaces-2013.csv");
  const std::vector<CsvBlock> blocks = ReadCsv(csv);
  ASSERT_EQ(blocks.size(), 24u);
  const RrSurfaces surfaces(Hydro().rr_surfaces());
  ASSERT_EQ(surfaces.fn().size(), 24u);
  int checked = 0;
  for (size_t k = 0; k < blocks.size(); ++k) {
    EXPECT_EQ(surfaces.fn()[k], blocks[k].fn);
    for (size_t i = 0; i < blocks[k].lvr.size(); ++i) {
      for (size_t j = 0; j < blocks[k].btr.size(); ++j) {
        EXPECT_DOUBLE_EQ(surfaces.RrPerWeight(k, blocks[k].lvr[i], blocks[k].btr[j]),
                         blocks[k].rr[i][j] / 1000)
            << "Fn " << blocks[k].fn << " LVR " << blocks[k].lvr[i] << " BTR " << blocks[k].btr[j];
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 24 * 41 * 41);
}

TEST(RrSurfaces, BilinearBetweenAndClampedOutside) {
  const RrSurfaces s(Hydro().rr_surfaces());
  // Fn 0.4 (k = 11), between LVR 5.40 and 5.55 at BTR 4.45: the mean.
  const double a = s.RrPerWeight(11, 5.40, 4.45), b = s.RrPerWeight(11, 5.55, 4.45);
  EXPECT_NEAR(s.RrPerWeight(11, 5.475, 4.45), 0.5 * (a + b), 1e-15);
  EXPECT_NEAR(a, 0.0270888, 1e-12);  // CSV: 27.0888
  // Outside the ranges the closest point (6.3.1).
  EXPECT_EQ(s.RrPerWeight(11, 12.0, 20.0), s.RrPerWeight(11, 9.0, 9.0));
  EXPECT_EQ(s.RrPerWeight(11, 1.0, 1.0), s.RrPerWeight(11, 3.0, 2.5));
}

TEST(CompositeLength, Table61) {
  const CompositeLength l(Hydro().composite_length());
  // L1 = 9, L4 = 11, L6 = 10: the table's mixtures and linear between.
  EXPECT_DOUBLE_EQ(l.Length(0.125, 9, 11, 10), 9);
  EXPECT_DOUBLE_EQ(l.Length(0.2, 9, 11, 10), 0.6 * 9 + 0.4 * 10);
  EXPECT_DOUBLE_EQ(l.Length(0.3, 9, 11, 10), 10);
  EXPECT_DOUBLE_EQ(l.Length(0.35, 9, 11, 10), 0.5 * 11 + 0.5 * 10);
  EXPECT_DOUBLE_EQ(l.Length(0.4, 9, 11, 10), 11);
  EXPECT_DOUBLE_EQ(l.Length(0.45, 9, 11, 10), 0.15 * 9 + 0.85 * 11);
  EXPECT_DOUBLE_EQ(l.Length(0.6, 9, 11, 10), 0.3 * 9 + 0.7 * 11);
  EXPECT_DOUBLE_EQ(l.Length(0.9, 9, 11, 10), 0.3 * 9 + 0.7 * 11);  // held above 0.7
  EXPECT_NEAR(l.Length(0.375, 9, 11, 10), 0.75 * 11 + 0.25 * 10, 1e-12);
}

// At each surface speed Fn sqrt(g L) the curve gives the surface's value
// at the dynamic LVR.
TEST(RrCurve, PassesThroughTheSurfacePoints) {
  const RrSurfaces s(Hydro().rr_surfaces());
  const CompositeLength l(Hydro().composite_length());
  const double l1 = 9.45, l4 = 10.05, l6 = 9.70, vol = 9.183, btr = 3.6;
  const RrCurve curve(s, l, l1, l4, l6, vol, btr, 1.0);
  for (size_t k = 0; k < s.fn().size(); ++k) {
    const double fn = s.fn()[k];
    const double len = l.Length(fn, l1, l4, l6);
    const double v = fn * std::sqrt(units::kGravity * len);
    EXPECT_NEAR(curve.RrPerWeight(v), s.RrPerWeight(k, len / std::cbrt(vol), btr), 1e-12)
        << "Fn " << fn;
  }
  // Below the first point a power law to zero; monotone over the range.
  EXPECT_EQ(curve.RrPerWeight(0), 0);
  double previous = 0;
  for (double v = 0.05; v < 8; v += 0.05) {
    const double rr = curve.RrPerWeight(v);
    EXPECT_GE(rr, previous * (1 - 1e-3)) << "V " << v;  // the spline dips 0.03 % at most
    previous = rr;
  }
}

TEST(RrCurve, ShorterMaterialLengthRaisesTheResistance) {
  const RrSurfaces s(Hydro().rr_surfaces());
  const CompositeLength l(Hydro().composite_length());
  const RrCurve carbon(s, l, 9.45, 10.05, 9.70, 9.183, 3.6, 1.0);
  const RrCurve solid(s, l, 9.45, 10.05, 9.70, 9.183, 3.6, 0.985);
  for (double v : {3.0, 4.0, 5.0}) EXPECT_GT(solid.RrPerWeight(v), carbon.RrPerWeight(v));
}

// Sysser 1 (LWL 10 m, 9.183 m^3, LVR about 4.5, BTR 3.6): the bare-hull
// residuary resistance of the Delft series parent is about 0.4 % of the
// weight at Fn 0.30, 2 % at 0.40 and 6 % at 0.50 (Fn on LWL). The bands
// are wide (a factor about 2) because the surfaces use the dynamic length,
// not LWL, and the 2013 edition stands in for 2026.
TEST(RrCurve, SysserOneIsPlausible) {
  const RrSurfaces s(Hydro().rr_surfaces());
  const CompositeLength l(Hydro().composite_length());
  const RrCurve curve(s, l, 9.45, 10.05, 9.70, 9.183, 3.6, 1.0);
  auto at = [&](double fn) { return curve.RrPerWeight(fn * std::sqrt(units::kGravity * 10.0)); };
  EXPECT_GT(at(0.30), 0.002);
  EXPECT_LT(at(0.30), 0.008);
  EXPECT_GT(at(0.40), 0.010);
  EXPECT_LT(at(0.40), 0.040);
  EXPECT_GT(at(0.50), 0.030);
  EXPECT_LT(at(0.50), 0.120);
}

}  // namespace
}  // namespace orc::hydro
