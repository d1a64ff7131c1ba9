// Each format read back by the tests' own reader gives the polar it was
// written from, within the format's rounding: 0.05 deg and 0.005 kt in the
// text formats, 0.005 deg and 0.00005 kt in JSON (plus 1e-9 for binary
// fractions).
#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include <cmath>

#include "lib/core/error.h"
#include "lib/core/units.h"
#include "lib/export/polar_export.h"
#include "lib/export/polar_grid.h"
#include "tests/export/polar_readers.h"
#include "tests/export/test_polars.h"

namespace orc::polars {
namespace {

using units::Degrees;
using units::MsToKnots;
using units::Radians;

constexpr double kAngle = 0.05 + 1e-9, kSpeed = 0.005 + 1e-9;

std::vector<SailingPolar> Sources() {
  return {testing::SyntheticVpp(), SailingPolarOf(testing::SyntheticCertificate(), "cert.pb"),
          SailingPolarOf(testing::PublishedCertificate(), "feed.pb")};
}

std::string Export(const SailingPolar& p, PolarFormat f, double efficiency = 1) {
  ExportOptions o;
  o.format = f;
  o.efficiency = efficiency;
  return ExportPolar(p, o);
}

void ExpectSameColumns(const std::vector<double>& read, const PolarGrid& g) {
  ASSERT_EQ(read.size(), g.tws_ms.size());
  for (size_t i = 0; i < read.size(); ++i) EXPECT_NEAR(read[i], MsToKnots(g.tws_ms[i]), kSpeed);
}

TEST(PolarFormats, CsvReadsBack) {
  for (const SailingPolar& p : Sources()) {
    const testing::ReadGrid read = testing::ReadCsvGrid(Export(p, PolarFormat::kCsv));
    const PolarGrid g = GridOf(p, {DefaultAngles(), false});
    ExpectSameColumns(read.tws, g);
    ASSERT_EQ(read.twa.size(), g.twa_rad.size()) << p.label;
    for (size_t r = 0; r < g.twa_rad.size(); ++r) {
      EXPECT_NEAR(read.twa[r], Degrees(g.twa_rad[r]), kAngle);
      for (size_t c = 0; c < g.tws_ms.size(); ++c) {
        const GridCell& cell = g.cells[r][c];
        if (cell.basis == Basis::kData) {
          ASSERT_TRUE(read.speed[r][c].has_value()) << p.label << " " << read.twa[r];
          EXPECT_NEAR(*read.speed[r][c], MsToKnots(cell.speed_ms), kSpeed);
        } else {
          EXPECT_FALSE(read.speed[r][c].has_value()) << p.label << " " << read.twa[r];
        }
      }
    }
    for (size_t c = 0; c < p.winds.size(); ++c) {
      const WindCurve& w = p.winds[c];
      EXPECT_NEAR(read.Marked("Beat angle")[c], Degrees(w.beat().twa_rad), kAngle);
      EXPECT_NEAR(read.Marked("Beat speed")[c], MsToKnots(w.beat().speed_ms), kSpeed);
      EXPECT_NEAR(read.Marked("Beat VMG")[c], MsToKnots(w.beat().vmg_ms()), kSpeed);
      EXPECT_NEAR(read.Marked("Gybe angle")[c], Degrees(w.run().twa_rad), kAngle);
      EXPECT_NEAR(read.Marked("Run speed")[c], MsToKnots(w.run().speed_ms), kSpeed);
      EXPECT_NEAR(read.Marked("Run VMG")[c], MsToKnots(w.run().vmg_ms()), kSpeed);
    }
  }
}

TEST(PolarFormats, ExpeditionReadsBack) {
  for (const SailingPolar& p : Sources()) {
    const std::string text = Export(p, PolarFormat::kExpedition);
    EXPECT_EQ(text.rfind("!Expedition polar - " + p.label + ": ", 0), 0u);
    const std::vector<testing::ReadLine> lines = testing::ReadExpedition(text);
    ASSERT_EQ(lines.size(), p.winds.size());
    for (size_t k = 0; k < lines.size(); ++k) {
      const WindCurve& w = p.winds[k];
      const testing::ReadLine& l = lines[k];
      EXPECT_NEAR(l.tws, MsToKnots(w.tws_ms()), kSpeed);
      ASSERT_GE(l.pairs.size(), 3u);
      EXPECT_EQ(l.pairs[0], std::make_pair(0.0, 0.0));
      bool beat = false, run = false;
      for (size_t i = 1; i < l.pairs.size(); ++i) {
        const auto [twa, kt] = l.pairs[i];
        EXPECT_GT(twa, l.pairs[i - 1].first);
        const SpeedSample s = w.Speed(Radians(twa));
        EXPECT_EQ(s.basis, Basis::kData) << twa;
        bool optimum = false;
        for (auto [o, found] : {std::pair{w.beat(), &beat}, {w.run(), &run}}) {
          if (std::abs(twa - Degrees(o.twa_rad)) < kAngle) {
            *found = optimum = true;
            EXPECT_NEAR(kt, MsToKnots(o.speed_ms), kSpeed);
          }
        }
        // A fixed angle is printed exactly, so its speed is the curve's there.
        if (!optimum) {
          EXPECT_NEAR(kt, MsToKnots(s.speed_ms), kSpeed) << twa;
        }
      }
      EXPECT_TRUE(beat) << "no beat point at " << MsToKnots(w.tws_ms()) << " kt";
      EXPECT_TRUE(run) << "no run point at " << MsToKnots(w.tws_ms()) << " kt";
      // A certificate has no speeds upwind of its beat angle: the beat comes first.
      if (p.source != PolarSource::kVelocityPrediction) {
        EXPECT_NEAR(l.pairs[1].first, Degrees(w.beat().twa_rad), kAngle);
      }
    }
  }
}

TEST(PolarFormats, SemicolonGridReadsBackWithEveryCell) {
  for (const SailingPolar& p : Sources()) {
    const std::string text = Export(p, PolarFormat::kGrid);
    const testing::ReadGrid read = testing::ReadSemicolonGrid(text);
    const PolarGrid g = GridOf(p, {DefaultAngles(), true});
    ExpectSameColumns(read.tws, g);
    ASSERT_EQ(read.twa.size(), g.twa_rad.size());
    for (size_t r = 0; r < g.twa_rad.size(); ++r) {
      EXPECT_NEAR(read.twa[r], Degrees(g.twa_rad[r]), kAngle);
      if (r) {
        EXPECT_GT(read.twa[r], read.twa[r - 1]);
      }
      for (size_t c = 0; c < g.tws_ms.size(); ++c) {
        EXPECT_NEAR(*read.speed[r][c], MsToKnots(g.cells[r][c].speed_ms), kSpeed);
      }
    }
    EXPECT_EQ(text.find('#'), std::string::npos);
    EXPECT_EQ(text.find("nan"), std::string::npos);
  }
}

const google::protobuf::Value& Field(const google::protobuf::Struct& s, const std::string& name) {
  auto it = s.fields().find(name);
  if (it == s.fields().end()) throw std::runtime_error("no field " + name);
  return it->second;
}
double Num(const google::protobuf::Struct& s, const std::string& name) {
  return Field(s, name).number_value();
}

TEST(PolarFormats, JsonReadsBack) {
  constexpr double kJsonAngle = 0.005 + 1e-9, kJsonSpeed = 0.00005 + 1e-9;
  for (const SailingPolar& p : Sources()) {
    google::protobuf::Struct json;
    ASSERT_TRUE(
        google::protobuf::util::JsonStringToMessage(Export(p, PolarFormat::kJson, 0.9), &json)
            .ok());
    EXPECT_EQ(Field(json, "polar").string_value(), p.label);
    EXPECT_EQ(Num(json, "efficiency"), 0.9);
    const PolarGrid g = GridOf(p, {DefaultAngles(), false});
    const auto& tws = Field(json, "tws").list_value();
    const auto& twa = Field(json, "twa").list_value();
    const auto& speed = Field(json, "speed").list_value();
    ASSERT_EQ(tws.values_size(), int(g.tws_ms.size()));
    ASSERT_EQ(twa.values_size(), int(g.twa_rad.size()));
    for (size_t r = 0; r < g.twa_rad.size(); ++r) {
      EXPECT_NEAR(twa.values(r).number_value(), Degrees(g.twa_rad[r]), kJsonAngle);
      const auto& row = speed.values(r).list_value();
      for (size_t c = 0; c < g.tws_ms.size(); ++c) {
        const GridCell& cell = g.cells[r][c];
        if (cell.basis == Basis::kData) {
          EXPECT_NEAR(row.values(c).number_value(), 0.9 * MsToKnots(cell.speed_ms), kJsonSpeed);
        } else {
          EXPECT_TRUE(row.values(c).has_null_value());
        }
      }
    }
    const auto& winds = Field(json, "winds").list_value();
    ASSERT_EQ(winds.values_size(), int(p.winds.size()));
    for (size_t k = 0; k < p.winds.size(); ++k) {
      const WindCurve& w = p.winds[k];
      const auto& wind = winds.values(k).struct_value();
      const auto& beat = Field(wind, "beat").struct_value();
      EXPECT_NEAR(Num(beat, "twa"), Degrees(w.beat().twa_rad), kJsonAngle);
      EXPECT_NEAR(Num(beat, "vmg"), 0.9 * MsToKnots(w.beat().vmg_ms()), kJsonSpeed);
      const auto& points = Field(wind, "points").list_value();
      ASSERT_EQ(points.values_size(), int(w.points().size()));
      const auto& last = points.values(points.values_size() - 1).struct_value();
      EXPECT_NEAR(Num(last, "speed"), 0.9 * MsToKnots(w.points().back().speed_ms), kJsonSpeed);
    }
  }
}

// The efficiency scales every speed and no angle.
TEST(PolarFormats, EfficiencyScalesSpeedsOnly) {
  const SailingPolar p = SailingPolarOf(testing::SyntheticCertificate(), "cert.pb");
  const std::vector<testing::ReadLine> full =
      testing::ReadExpedition(Export(p, PolarFormat::kExpedition));
  const std::string text = Export(p, PolarFormat::kExpedition, 0.85);
  EXPECT_NE(text.find("boat speed in knots x 0.85"), std::string::npos);
  const std::vector<testing::ReadLine> scaled = testing::ReadExpedition(text);
  ASSERT_EQ(full.size(), scaled.size());
  for (size_t k = 0; k < full.size(); ++k) {
    ASSERT_EQ(full[k].pairs.size(), scaled[k].pairs.size());
    for (size_t i = 0; i < full[k].pairs.size(); ++i) {
      EXPECT_EQ(full[k].pairs[i].first, scaled[k].pairs[i].first);
      // Both printed to 0.01: 0.005 each, the full one scaled.
      EXPECT_NEAR(scaled[k].pairs[i].second, 0.85 * full[k].pairs[i].second, kSpeed * 1.85);
    }
  }
  const testing::ReadGrid grid = testing::ReadCsvGrid(Export(p, PolarFormat::kCsv, 0.85));
  EXPECT_NEAR(grid.Marked("Beat VMG")[3], 0.85 * MsToKnots(p.winds[3].beat().vmg_ms()), kSpeed);
  EXPECT_NEAR(grid.Marked("Beat angle")[3], Degrees(p.winds[3].beat().twa_rad), kAngle);
}

TEST(PolarFormats, SameInputSameBytes) {
  const SailingPolar p = testing::SyntheticVpp();
  for (PolarFormat f :
       {PolarFormat::kCsv, PolarFormat::kExpedition, PolarFormat::kGrid, PolarFormat::kJson}) {
    EXPECT_EQ(Export(p, f), Export(testing::SyntheticVpp(), f)) << FormatName(f);
  }
}

TEST(PolarFormats, TheFileNameOrTheOptionChoosesTheFormat) {
  EXPECT_EQ(FormatForOutput("a/b.csv", ""), PolarFormat::kCsv);
  EXPECT_EQ(FormatForOutput("b.TXT", ""), PolarFormat::kExpedition);
  EXPECT_EQ(FormatForOutput("b.pol", ""), PolarFormat::kGrid);
  EXPECT_EQ(FormatForOutput("b.json", ""), PolarFormat::kJson);
  EXPECT_EQ(FormatForOutput("b.csv", "qtvlm"), PolarFormat::kGrid);
  EXPECT_EQ(FormatForOutput("b.txt", "Expedition"), PolarFormat::kExpedition);
  try {
    FormatForOutput("b.json", "expedition");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(
        e.what(),
        "-o b.json: a expedition polar is written here, so the file name must end in .txt");
  }
  EXPECT_THROW(FormatForOutput("b.pb", ""), InputError);
  EXPECT_THROW(FormatForOutput("b.csv", "excel"), InputError);
}

TEST(PolarFormats, OptionsAreChecked) {
  ExportOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why));
  o.efficiency = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "efficiency 0 — expected a factor in (0, 1.5], e.g. 0.9");
  o.efficiency = 0.9;
  o.angles_deg = {90, 45};
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_THROW(ExportPolar(testing::SyntheticVpp(), o), InputError);
}

}  // namespace
}  // namespace orc::polars
