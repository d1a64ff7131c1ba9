#include "lib/offsets/off_parser.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/core/units.h"
#include "lib/offsets/off_writer.h"
#include "tests/support/test_data.h"

namespace orc::offsets {
namespace {

using orc::v1::Hull;

std::string Fixture(const std::string& name) {
  return ReadFileBytes(orc::testing::FixturePath(name));
}

Hull Parse(const std::string& text, std::vector<std::string>* warnings = nullptr) {
  std::vector<std::string> ignored;
  return ParseOffsetFile(text, "boat.off", warnings ? warnings : &ignored);
}

// The message of the InputError that parsing text throws ("" when it parses).
std::string ErrorOf(const std::string& text) {
  try {
    Parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Replaces the 1-based line n of text.
std::string WithLine(const std::string& text, int n, const std::string& line) {
  auto lines = SplitLines(text);
  std::string out;
  for (int i = 0; i < int(lines.size()); ++i) {
    out += (i + 1 == n ? line : std::string(lines[size_t(i)])) + "\n";
  }
  return out;
}

std::string WithoutLine(const std::string& text, int n) {
  auto lines = SplitLines(text);
  std::string out;
  for (int i = 0; i < int(lines.size()); ++i) {
    if (i + 1 != n) out += std::string(lines[size_t(i)]) + "\n";
  }
  return out;
}

std::string InsertLine(const std::string& text, int after, const std::string& line) {
  auto lines = SplitLines(text);
  std::string out;
  for (int i = 0; i < int(lines.size()); ++i) {
    out += std::string(lines[size_t(i)]) + "\n";
    if (i + 1 == after) out += line + "\n";
  }
  return out;
}

// Lengths in the files have 0.01 mm (or 0.0001 ft) resolution; SI values are
// kept to the nanometre, so comparisons hold to 1e-9 m.
constexpr double kTol = 1e-9;

TEST(OffParser, MetricHeaderAndEveryStationField) {
  std::vector<std::string> warnings;
  Hull hull = Parse(Fixture("small_metric.off"), &warnings);
  const auto& h = hull.header();
  EXPECT_EQ(h.time(), "10:20:30");
  EXPECT_EQ(h.date(), "15/06/19");
  EXPECT_EQ(h.measurer(), "123");
  EXPECT_EQ(h.machine_code(), 1);
  EXPECT_EQ(h.units(), orc::v1::OFFSET_UNITS_MILLIMETRES);
  EXPECT_EQ(h.file_name(), "SMALL01");
  EXPECT_EQ(h.class_name(), "Test class, with comma");  // a comma inside CLASS
  EXPECT_EQ(h.age_date(), "10619");
  EXPECT_EQ(h.age_year(), 2019);
  EXPECT_EQ(h.age_month(), 6);
  ASSERT_TRUE(h.has_metric());
  EXPECT_NEAR(h.metric().sffp_starboard_m(), 0.5, kTol);
  EXPECT_NEAR(h.metric().sffp_port_m(), 0.5, kTol);
  EXPECT_NEAR(h.metric().safp_starboard_m(), 5.5, kTol);
  EXPECT_NEAR(h.metric().fapv_starboard_m(), 0.1, kTol);
  EXPECT_EQ(h.nst(), 4);
  EXPECT_NEAR(h.loa_m(), 5.6, kTol);
  EXPECT_NEAR(h.sfj_m(), 1.25, kTol);
  EXPECT_NEAR(h.sfbi_m(), 3.75, kTol);

  ASSERT_EQ(hull.stations_size(), 4);
  const auto& s0 = hull.stations(0);
  EXPECT_EQ(s0.points_size(), 2);
  EXPECT_EQ(s0.side(), orc::v1::STATION_SIDE_STARBOARD);
  EXPECT_EQ(s0.sheer_index(), 1);
  EXPECT_EQ(s0.source_line(), 5);
  // Port and starboard stations at the same X are kept apart, in file order.
  EXPECT_NEAR(hull.stations(1).x_m(), 0.5, kTol);
  EXPECT_NEAR(hull.stations(2).x_m(), 0.5, kTol);
  EXPECT_EQ(hull.stations(1).side(), orc::v1::STATION_SIDE_PORT);
  EXPECT_EQ(hull.stations(2).side(), orc::v1::STATION_SIDE_STARBOARD);
  EXPECT_EQ(hull.stations(1).code(), orc::v1::STATION_CODE_FORWARD_FREEBOARD);
  EXPECT_NEAR(hull.stations(2).points(3).y_m(), 0.655, kTol);

  const auto& keel = hull.stations(3);
  EXPECT_EQ(keel.side(), orc::v1::STATION_SIDE_BOTH);
  EXPECT_EQ(keel.code(), orc::v1::STATION_CODE_AFT_FREEBOARD);
  EXPECT_EQ(keel.number(), 4);
  ASSERT_EQ(keel.points_size(), 8);
  EXPECT_NEAR(keel.points(0).z_m(), -1.5, kTol);
  EXPECT_NEAR(keel.points(3).y_m(), -0.1, kTol);  // the poke-through, kept as written
  EXPECT_EQ(keel.points(3).code(), 2);
  EXPECT_EQ(keel.points(6).code(), 12);  // clipping control kept
  EXPECT_EQ(keel.sheer_index(), 7);      // no point coded 1: the top point is the sheer

  EXPECT_TRUE(hull.has_double_rudder_line());
  EXPECT_FALSE(hull.has_double_rudder());  // Y offset 0: a single rudder
  ASSERT_EQ(hull.trailer_lines_size(), 1);
  EXPECT_EQ(hull.trailer_lines(0), " free trailer text, kept as metadata");
  EXPECT_TRUE(warnings.empty()) << warnings.front();
}

TEST(OffParser, UsOptionIsFeetHundredths) {
  std::vector<std::string> warnings;
  Hull hull = Parse(Fixture("small_us.off"), &warnings);
  const auto& h = hull.header();
  EXPECT_EQ(h.units(), orc::v1::OFFSET_UNITS_FEET_HUNDREDTHS);
  ASSERT_TRUE(h.has_us());
  EXPECT_NEAR(h.us().fflap_m(), 3.1 * units::kFoot, kTol);
  EXPECT_NEAR(h.us().falap_m(), 2.2 * units::kFoot, kTol);
  EXPECT_NEAR(h.us().fgolap_m(), 1.0 * units::kFoot, kTol);
  EXPECT_NEAR(h.us().lbglap_m(), 25.0 * units::kFoot, kTol);
  EXPECT_EQ(h.us().klepfg(), 4.0);
  EXPECT_NEAR(h.loa_m(), 32 * units::kFoot, kTol);  // header lengths in feet
  EXPECT_EQ(h.age_year(), 1998);
  EXPECT_EQ(h.age_month(), 5);
  // Body in hundredths of a foot.
  EXPECT_NEAR(hull.stations(0).x_m(), 1.5 * units::kFoot, kTol);
  EXPECT_NEAR(hull.stations(1).points(1).y_m(), 0.8 * units::kFoot, kTol);
  EXPECT_EQ(hull.stations(1).code(), orc::v1::STATION_CODE_PROPELLER_HUB);
  EXPECT_EQ(hull.stations(1).points(1).code(), 3);
  // No freeboard station codes, and a LOA 2.3 ft longer than the stations.
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("freeboard station"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("differs from the last station"), std::string::npos) << warnings[1];
}

TEST(OffParser, MachineCodeZeroOrLessIsImperial) {
  std::string text = WithLine(Fixture("small_metric.off"), 1,
                              " 10:20:30, 15/06/19,  123,   0,SMALL01,Test class,10619");
  Hull hull = Parse(text);
  EXPECT_EQ(hull.header().units(), orc::v1::OFFSET_UNITS_FEET_HUNDREDTHS);
  EXPECT_NEAR(hull.stations(1).x_m(), 5.0 * units::kFoot, kTol);
  EXPECT_NEAR(hull.header().loa_m(), 5.6 * units::kFoot, kTol);
}

TEST(OffParser, FixedColumnsWithoutCommas) {
  Hull hull = Parse(Fixture("fixed_columns.off"));
  EXPECT_EQ(hull.header().time(), "00:00:00");
  EXPECT_EQ(hull.header().date(), "01/01/26");
  EXPECT_EQ(hull.header().file_name(), "FIXED");
  EXPECT_EQ(hull.header().class_name(), "Fixed columns");
  EXPECT_EQ(hull.header().age_year(), 2026);
  EXPECT_NEAR(hull.header().loa_m(), 10.0, kTol);
  ASSERT_EQ(hull.stations_size(), 2);
  // Z (columns 1-10) and Y (11-21) written without a blank between them.
  EXPECT_NEAR(hull.stations(0).points(1).z_m(), -0.1, kTol);
  EXPECT_NEAR(hull.stations(0).points(1).y_m(), 0.8, kTol);
  EXPECT_EQ(hull.stations(1).sheer_index(), 1);
}

TEST(OffParser, DoubleRudderLine) {
  Hull hull = Parse(Fixture("double_rudder.off"));
  ASSERT_TRUE(hull.has_double_rudder());
  const auto& r = hull.double_rudder();
  EXPECT_NEAR(r.y_offset_m(), 0.6, kTol);
  EXPECT_NEAR(r.x_offset_m(), 8.5, kTol);
  EXPECT_NEAR(r.span_m(), 1.2, kTol);
  EXPECT_NEAR(r.chord_root_m(), 0.45, kTol);
  EXPECT_NEAR(r.chord_tip_m(), 0.3, kTol);
  EXPECT_NEAR(r.thickness_root_m(), 0.054, kTol);
  EXPECT_NEAR(r.thickness_tip_m(), 0.036, kTol);
  EXPECT_NEAR(r.angle_rad(), units::Radians(12), 1e-12);
  EXPECT_EQ(hull.trailer_lines_size(), 0);
}

TEST(OffParser, CrlfAndBlankTrailingLinesChangeNothing) {
  const std::string lf = Fixture("small_metric.off");
  std::string crlf;
  for (char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  crlf += "\r\n   \r\n\r\n";
  EXPECT_EQ(Parse(crlf).SerializeAsString(), Parse(lf).SerializeAsString());
}

TEST(OffParser, WriterRoundTripsEveryFixture) {
  for (const char* name :
       {"small_metric.off", "small_us.off", "fixed_columns.off", "double_rudder.off"}) {
    Hull first = Parse(Fixture(name));
    Hull second = Parse(WriteOffsetFile(first));
    for (auto* h : {&first, &second}) {
      for (auto& s : *h->mutable_stations()) s.clear_source_line();
    }
    // The writer normalizes US line 3 spares and writes the double-rudder
    // line with all eight fields; everything else comes back exactly.
    EXPECT_EQ(first.SerializeAsString(), second.SerializeAsString()) << name;
  }
}

TEST(OffParser, Sysser1RealHull) {
  SHARED_OR_SKIP(path, "data/hulls/sysser01/SYSSER01_fullscale.off");
  std::vector<std::string> warnings;
  Hull hull = ParseOffsetFile(ReadFileBytes(path), path, &warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(hull.header().nst(), 41);
  ASSERT_EQ(hull.stations_size(), 41);
  EXPECT_NEAR(hull.header().loa_m(), 13.35, kTol);
  EXPECT_EQ(hull.stations(2).code(), orc::v1::STATION_CODE_FORWARD_FREEBOARD);
  EXPECT_NEAR(hull.stations(2).x_m(), 0.6675, kTol);
  EXPECT_EQ(hull.stations(39).code(), orc::v1::STATION_CODE_AFT_FREEBOARD);
  // source: SYSSER01_fullscale.off:1034, station 40 at X 13016.25 mm.
  EXPECT_NEAR(hull.stations(39).x_m(), 13.01625, kTol);
  for (const auto& s : hull.stations()) {
    // The flat deck plane at Z 1193.89 mm carries every sheer point.
    EXPECT_NEAR(s.points(s.sheer_index()).z_m(), 1.19389, kTol) << s.source_line();
    EXPECT_EQ(s.points(s.sheer_index()).code(), 1);
    if (s.number() > 1) {
      EXPECT_EQ(s.points_size(), 26);
    }
  }
  EXPECT_EQ(hull.trailer_lines_size(), 4);
}

struct BadCase {
  const char* what;
  std::string text;
  std::string location;  // "boat.off:N:" or "boat.off:"
  std::string phrase;
};

std::vector<BadCase> BadCases() {
  const std::string good = Fixture("small_metric.off");
  std::vector<BadCase> cases = {
      {"empty file", "", "boat.off:", "file is empty"},
      {"only blank lines", "\n  \n\n", "boat.off:1:", "only blank lines"},
      {"missing header lines", " 10:20:30, 15/06/19,  123,   1,SMALL01,Test,10619\n",
       "boat.off:1:", "expected header line 2"},
      {"header line 4 missing", WithoutLine(good, 4),
       "boat.off:4:", "header line 4 has 5 fields — expected NST, LOA, SFJ, SFBI"},
      {"MACH not a number", WithLine(good, 1, " 10:20:30, 15/06/19,  123,  x1,SMALL01,T,10619"),
       "boat.off:1:", "machine code MACH"},
      {"line 2 short", WithLine(good, 2, "   0.500,  0.000,  0.500"),
       "boat.off:2:", "expected 4 numbers"},
      {"NST zero", WithLine(good, 4, "       0,  6.000,  1.250,  3.750"),
       "boat.off:4:", "NST is 0"},
      {"NST 181", WithLine(good, 4, "     181,  6.000,  1.250,  3.750"),
       "boat.off:4:", "NST is 181 — expected 1 to 180"},
      {"LOA in mm", WithLine(good, 4, "       4, 6000.0,  1.250,  3.750"),
       "boat.off:4:", "expected header lengths in metres"},
      {"NST larger than the stations", WithLine(good, 4, "       5,  6.000,  1.250,  3.750"),
       "boat.off:27:",
       "expected station 5 of 5 as X,NPT,SID,SCD,sta# (header line 4 declares NST 5)"},
      {"file ends in the stations",
       WithLine(WithoutLine(WithoutLine(good, 28), 27), 4, "       5,  6.000,  1.250,  3.750"),
       "boat.off:26:", "file ends after 4 stations — header line 4 declares NST 5"},
      {"a station beyond NST", WithLine(good, 4, "       3,  6.000,  1.250,  3.750"),
       "boat.off:18:", "after the last of the NST 3 stations"},
      {"too few points", WithLine(good, 8, "    500.00,  5,  1,  1,   2"),
       "boat.off:13:", "declares 5 points but has 4"},
      {"too many points", WithLine(good, 8, "    500.00,  3,  1,  1,   2"),
       "boat.off:12:", "declares 3 points but has more"},
      {"too many points in the last station", InsertLine(good, 26, "    760.00,    500.00,  0"),
       "boat.off:27:", "declares 8 points but has more"},
      {"non-numeric Z", WithLine(good, 10, "      0.0a,    400.00,  0"),
       "boat.off:10:", "point Z is not a finite number (\"0.0a\")"},
      {"NaN Y", WithLine(good, 10, "      0.00,       nan,  0"),
       "boat.off:10:", "point Y is not a finite number"},
      {"infinite Z", WithLine(good, 10, "       inf,    400.00,  0"),
       "boat.off:10:", "point Z is not a finite number"},
      {"negative X", WithLine(good, 5, "     -1.00,  2,  3,  0,   1"),
       "boat.off:5:", "station X -1 is negative"},
      {"decreasing X", WithLine(good, 13, "    400.00,  4,  2,  1,   3"),
       "boat.off:13:", "less than the previous station's (line 8)"},
      {"NPT zero", WithLine(good, 5, "      0.00,  0,  3,  0,   1"), "boat.off:5:", "NPT is 0"},
      {"NPT 181", WithLine(good, 5, "      0.00,181,  3,  0,   1"),
       "boat.off:5:", "NPT is 181 — expected 1 to 180"},
      {"side code 4", WithLine(good, 5, "      0.00,  2,  4,  0,   1"),
       "boat.off:5:", "side code SID is 4"},
      {"station code 5", WithLine(good, 5, "      0.00,  2,  3,  5,   1"),
       "boat.off:5:", "station code SCD is 5"},
      {"point code 17", WithLine(good, 10, "      0.00,    400.00, 17"),
       "boat.off:10:", "point code PTC is 17 — expected 0 to 16"},
      {"NUL byte", WithLine(good, 9, std::string("   -300.00,\0     0.00,  0", 26)),
       "boat.off:9:", "byte 0x00"},
      {"high byte after line 1", WithLine(good, 9, "   -300.00,   \xff  0.00,  0"),
       "boat.off:9:", "byte 0xff"},
      {"no sheer", WithLine(good, 26, "    750.00,   -100.00,  2"), "boat.off:26:", "has no sheer"},
      {"two sheer points", WithLine(good, 10, "      0.00,    400.00,  1"),
       "boat.off:12:", "second sheer point"},
      {"negative Y on the sheer", WithLine(good, 12, "    800.00,   -650.00,  1"),
       "boat.off:12:", "sheer point has negative Y"},
      {"poke-through at the bottom", WithLine(good, 19, "  -1500.00,   -100.00,  9"),
       "boat.off:19:", "bottom point of station 4 of 4 is a poke-through"},
      {"station record garbled", WithLine(good, 8, "    500.00,  4"),
       "boat.off:8:", "not a station record"},
      {"double rudder without span",
       WithLine(good, 27, "  0.600,  5.000,  0.000,  0.400,  0.300,  0.050,  0.030"),
       "boat.off:27:", "no span or root chord"},
  };
  return cases;
}

TEST(OffParser, EveryDefectGetsFileLineAndWhatWasExpected) {
  for (const BadCase& c : BadCases()) {
    const std::string message = ErrorOf(c.text);
    EXPECT_EQ(message.rfind(c.location, 0), 0u) << c.what << ": " << message;
    EXPECT_NE(message.find(c.phrase), std::string::npos) << c.what << ": " << message;
  }
}

TEST(OffParser, LimitsOfTheFormat) {
  // 180 stations of 180 points is the largest file the format allows.
  auto file = [](int stations, int points) {
    std::string text =
        " 00:00:00, 01/01/26,    0,   1,BIG    ,Big                     ,    0\n"
        "   1.000,  0.000,  1.000,  0.000\n   9.000,  0.000,  9.000,  0.000\n";
    char buf[128];
    std::snprintf(buf, sizeof(buf), "%8d, 18.000,  0.000,  0.000\n", stations);
    text += buf;
    for (int s = 0; s < stations; ++s) {
      std::snprintf(buf, sizeof(buf), "%10.2f,%3d,  3,  0,%4d\n", 100.0 * s, points, s + 1);
      text += buf;
      for (int p = 0; p < points; ++p) {
        std::snprintf(buf, sizeof(buf), "%10.2f,%10.2f,%3d\n", -500.0 + 10.0 * p, 5.0 * p,
                      p + 1 == points ? 1 : 0);
        text += buf;
      }
    }
    return text;
  };
  Hull big = Parse(file(180, 180));
  EXPECT_EQ(big.stations_size(), 180);
  EXPECT_EQ(big.stations(179).points_size(), 180);
  EXPECT_NE(ErrorOf(file(181, 3)).find("NST is 181"), std::string::npos);
  EXPECT_NE(ErrorOf(file(2, 181)).find("NPT is 181"), std::string::npos);
}

// Any bytes give a Hull or an InputError naming the file: never a crash, a
// hang or another exception. Mutations of a valid file reach deep into the
// parser; pure noise tests the front door.
TEST(OffParser, FuzzedInputNeverCrashes) {
  const std::string good = Fixture("small_metric.off");
  std::mt19937 rng(20261212);
  int parsed = 0, rejected = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string text = good;
    const int edits = 1 + int(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      size_t at = rng() % text.size();
      switch (rng() % 4) {
        case 0: text[at] = char(rng() % 256); break;
        case 1: text.erase(at, 1 + rng() % 12); break;
        case 2: text.insert(at, std::string(1 + rng() % 3, "0123456789-.,\n "[rng() % 15])); break;
        default: text.insert(at, text.substr(rng() % text.size(), 1 + rng() % 40)); break;
      }
      if (text.empty()) text.push_back('x');
    }
    try {
      Parse(text);
      ++parsed;
    } catch (const InputError& e) {
      ASSERT_EQ(std::string(e.what()).rfind("boat.off:", 0), 0u) << e.what();
      ++rejected;
    }
  }
  for (int i = 0; i < 500; ++i) {
    std::string noise(rng() % 2000, '\0');
    for (char& c : noise) c = char(rng() % 256);
    EXPECT_THROW(Parse(noise), InputError);
  }
  EXPECT_GT(parsed, 0);
  EXPECT_GT(rejected, 0);
}

}  // namespace
}  // namespace orc::offsets
