#include "lib/offsets/off_parser.h"

#include <cmath>
#include <optional>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/core/units.h"

namespace orc::offsets {
namespace {

using orc::v1::Hull;
using orc::v1::OffsetPoint;
using orc::v1::Station;

// A field's 1-based first and last column in the fixed-column layout.
struct Columns {
  int first;
  int last;
};

// Fixed columns of Appendix A. NST is printed as columns 6-8 but is right-
// aligned in the first field, so the whole field (1-8) is read.
constexpr Columns kLine1[] = {{1, 9}, {11, 20}, {22, 26}, {28, 31}, {33, 39}, {41, 64}, {66, 70}};
constexpr Columns kLine23[] = {{1, 8}, {10, 16}, {18, 24}, {26, 32}};
constexpr Columns kLine4[] = {{1, 8}, {10, 16}, {18, 24}, {26, 32}};
constexpr Columns kStation[] = {{1, 10}, {12, 14}, {16, 18}, {20, 22}, {24, 27}};
constexpr Columns kPoint[] = {{1, 10}, {11, 21}, {23, 25}};

// Lengths are kept to the nanometre, so that a file's decimals print back as
// written (1193.89 mm is 1.19389 m, not 1.1938900000000001).
double Metres(double value, double scale) { return std::round(value * scale * 1e9) / 1e9; }

std::string Cut(std::string_view line, Columns c) {
  if (int(line.size()) < c.first) return "";
  return std::string(Trim(line.substr(size_t(c.first - 1), size_t(c.last - c.first + 1))));
}

// The fields of a numeric record of at most N fields, the last N - required
// optional: comma-separated when the line has commas; otherwise
// blank-separated when that gives an acceptable count, else the fixed columns.
template <size_t N>
std::vector<std::string> Fields(std::string_view line, const Columns (&columns)[N],
                                size_t required = N) {
  std::vector<std::string> out;
  if (line.find(',') != std::string_view::npos) {
    for (std::string_view f : Split(line, ',')) out.emplace_back(Trim(f));
    // A trailing comma leaves an empty last field that is not data.
    if (out.size() > 1 && out.back().empty()) out.pop_back();
    return out;
  }
  auto blanks = SplitBlanks(line);
  if (blanks.size() >= required && blanks.size() <= N) {
    for (std::string_view f : blanks) out.emplace_back(f);
    return out;
  }
  for (const Columns& c : columns) out.push_back(Cut(line, c));
  while (!out.empty() && out.back().empty()) out.pop_back();
  return out;
}

bool LooksNumeric(const std::vector<std::string>& fields) {
  if (fields.empty()) return false;
  for (const auto& f : fields) {
    if (!ParseNumber(f)) return false;
  }
  return true;
}

// A point record is three numbers, the last a point code 0-16.
bool LooksLikePoint(const std::vector<std::string>& fields) {
  if (fields.size() != 3 || !LooksNumeric(fields)) return false;
  auto code = ParseWhole(fields[2]);
  return code && *code >= 0 && *code <= 16;
}

// A station record is four or five numbers: X, NPT, SID, SCD[, sta#].
bool LooksLikeStation(const std::vector<std::string>& fields) {
  return (fields.size() == 4 || fields.size() == 5) && LooksNumeric(fields);
}

bool ValidUtf8(std::string_view s) {
  for (size_t i = 0; i < s.size();) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    size_t extra = c < 0x80           ? 0
                   : (c >> 5) == 0x6  ? 1
                   : (c >> 4) == 0xe  ? 2
                   : (c >> 3) == 0x1e ? 3
                                      : 9;
    if (extra == 9 || i + extra >= s.size() + (extra == 0)) return false;
    for (size_t k = 1; k <= extra; ++k) {
      if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) return false;
    }
    i += extra + 1;
  }
  return true;
}

// Header text from old machines may be Latin-1; protobuf strings are UTF-8.
std::string ToUtf8(std::string_view s) {
  if (ValidUtf8(s)) return std::string(s);
  std::string out;
  for (unsigned char c : s) {
    if (c < 0x80) {
      out.push_back(char(c));
    } else {
      out.push_back(char(0xc0 | (c >> 6)));
      out.push_back(char(0x80 | (c & 0x3f)));
    }
  }
  return out;
}

class Parser {
 public:
  Parser(std::string_view bytes, const std::string& name, std::vector<std::string>* warnings)
      : name_(name), warnings_(warnings) {
    if (bytes.empty())
      Fail(0, "file is empty — expected an ORC offset file (4 header lines, then stations)");
    lines_ = SplitLines(bytes);
    while (!lines_.empty() && Trim(lines_.back()).empty()) lines_.pop_back();
    if (lines_.empty())
      Fail(1, "file has only blank lines — expected 4 header lines, then stations");
    CheckBytes();
  }

  Hull Parse() {
    Hull hull;
    ParseLine1(hull.mutable_header());
    ParseLines23(hull.mutable_header());
    ParseLine4(hull.mutable_header());
    for (int s = 0; s < hull.header().nst(); ++s) ParseStation(s, &hull);
    ParseTrailer(&hull);
    CheckWhole(hull);
    return hull;
  }

 private:
  [[noreturn]] void Fail(int line, const std::string& what) const {
    throw InputError(name_, line, what);
  }
  void Warn(int line, const std::string& what) {
    if (warnings_) warnings_->push_back(name_ + ":" + std::to_string(line) + ": " + what);
  }

  // Line numbers are 1-based; next_ is the index of the next unread line.
  int LineNumber() const { return int(next_) + 1; }
  bool AtEnd() const { return next_ >= lines_.size(); }

  // Control bytes and NULs mark a binary file; bytes above 0x7f are allowed
  // only in the free-text first line (class names from old machines).
  void CheckBytes() const {
    for (size_t l = 0; l < lines_.size(); ++l) {
      std::string_view line = lines_[l];
      for (size_t c = 0; c < line.size(); ++c) {
        unsigned char b = static_cast<unsigned char>(line[c]);
        bool control = b < 0x20 && b != '\t' && b != '\f';
        bool high = b >= 0x7f && l > 0;
        if (control || high) {
          char hex[8];
          std::snprintf(hex, sizeof(hex), "0x%02x", b);
          Fail(int(l) + 1, std::string("byte ") + hex + " at column " + std::to_string(c + 1) +
                               " — an offset file is ASCII text; is this a binary file?");
        }
      }
    }
  }

  std::string_view Take(const char* expected) {
    if (AtEnd()) {
      Fail(int(lines_.size()), std::string("file ends early — expected ") + expected);
    }
    return lines_[next_++];
  }

  double Number(const std::vector<std::string>& f, size_t i, int line, const char* what) const {
    if (i >= f.size() || f[i].empty()) Fail(line, std::string("missing ") + what);
    auto v = ParseNumber(f[i]);
    if (!v) Fail(line, std::string(what) + " is not a finite number (" + Quote(f[i]) + ")");
    return *v;
  }

  long Whole(const std::vector<std::string>& f, size_t i, int line, const char* what) const {
    if (i >= f.size() || f[i].empty()) Fail(line, std::string("missing ") + what);
    auto v = ParseWhole(f[i]);
    if (!v) Fail(line, std::string(what) + " is not a whole number (" + Quote(f[i]) + ")");
    return *v;
  }

  void ParseLine1(orc::v1::OffsetHeader* header) {
    const int line = LineNumber();
    std::string_view text =
        Take("header line 1 (HH:MM:SS, DD/MM/YY, MEAS#, MACH, FILE, CLASS, 1MYY)");
    std::vector<std::string> f;
    if (text.find(',') != std::string_view::npos) {
      auto parts = Split(text, ',');
      if (parts.size() > 7) {
        // A comma inside the class name: fields 6..n-1 are the class.
        std::string_view first = parts[5], last = parts[parts.size() - 2];
        parts[5] = std::string_view(first.data(), size_t(last.data() + last.size() - first.data()));
        parts.erase(parts.begin() + 6, parts.end() - 1);
      }
      for (std::string_view part : parts) f.emplace_back(Trim(part));
    } else {
      for (const Columns& c : kLine1) f.push_back(Cut(text, c));
    }
    if (f.size() < 4) {
      Fail(line, "header line 1 has " + std::to_string(f.size()) +
                     " fields — expected HH:MM:SS, DD/MM/YY, MEAS#, MACH, FILE, CLASS, 1MYY");
    }
    f.resize(7);
    header->set_time(ToUtf8(f[0]));
    header->set_date(ToUtf8(f[1]));
    header->set_measurer(ToUtf8(f[2]));
    auto mach = ParseWhole(f[3]);
    if (!mach) {
      Fail(line, "machine code MACH is not a whole number (" + Quote(f[3]) +
                     ") — expected an integer, <= 0 for ft*100, > 0 for mm");
    }
    header->set_machine_code(int(*mach));
    header->set_units(*mach <= 0 ? orc::v1::OFFSET_UNITS_FEET_HUNDREDTHS
                                 : orc::v1::OFFSET_UNITS_MILLIMETRES);
    header->set_file_name(ToUtf8(f[4]));
    header->set_class_name(ToUtf8(f[5]));
    header->set_age_date(ToUtf8(f[6]));
    DecodeAgeDate(f[6], line, header);
  }

  // 1MYY: month and two-digit year, a leading 1 for 2000 and later
  // ("10523" is May 2023, "598" May 1998); 0 or blank means not given.
  void DecodeAgeDate(const std::string& field, int line, orc::v1::OffsetHeader* header) {
    if (field.empty()) return;
    auto value = ParseWhole(field);
    if (!value || *value < 0 || *value > 11299) {
      Warn(line, "age date 1MYY " + Quote(field) + " is not a date — ignored");
      return;
    }
    if (*value == 0) return;
    long v = *value;
    int century = v >= 10000 ? 2000 : 1900;
    int month = int((v % 10000) / 100);
    int year = century + int(v % 100);
    if (month < 1 || month > 12) {
      Warn(line,
           "age date 1MYY " + Quote(field) + " has month " + std::to_string(month) + " — ignored");
      return;
    }
    header->set_age_year(year);
    header->set_age_month(month);
  }

  // Header lengths are in metres (feet for ft*100 files); the station body in
  // mm (ft*100).
  double HeaderScale(const orc::v1::OffsetHeader& h) const {
    return h.units() == orc::v1::OFFSET_UNITS_MILLIMETRES ? 1.0 : units::kFoot;
  }
  double BodyScale(const orc::v1::OffsetHeader& h) const {
    return h.units() == orc::v1::OFFSET_UNITS_MILLIMETRES ? 0.001 : units::kFoot / 100.0;
  }

  void ParseLines23(orc::v1::OffsetHeader* header) {
    const int line2 = LineNumber();
    auto f2 = Fields(Take("header line 2 (forward freeboard station: SFFPs, FFPVs, SFFPp, FFPVp)"),
                     kLine23);
    const int line3 = LineNumber();
    auto f3 =
        Fields(Take("header line 3 (aft freeboard station: SAFPs, FAPVs, SAFPp, FAPVp)"), kLine23);
    for (auto* f : {&f2, &f3}) {
      if (f->size() != 4) {
        Fail(f == &f2 ? line2 : line3, "header line " + std::to_string(f == &f2 ? 2 : 3) + " has " +
                                           std::to_string(f->size()) +
                                           " fields — expected 4 numbers");
      }
    }
    double a[4], b[4];
    for (size_t i = 0; i < 4; ++i) {
      a[i] = Number(f2, i, line2, "header line 2 field");
      b[i] = Number(f3, i, line3, "header line 3 field");
    }
    if (a[0] < 0) {
      // US option: line 2 field 1 negative (-99), measurements in ft*100.
      if (header->units() != orc::v1::OFFSET_UNITS_FEET_HUNDREDTHS) {
        Warn(line2, "US header option (line 2 field 1 = " + FormatNumber(a[0]) +
                        ") with machine code " + std::to_string(header->machine_code()) +
                        " > 0 — the US option means ft*100, which is used");
        header->set_units(orc::v1::OFFSET_UNITS_FEET_HUNDREDTHS);
      }
      auto* us = header->mutable_us();
      us->set_fflap_m(Metres(a[1], units::kFoot));
      us->set_falap_m(Metres(a[2], units::kFoot));
      us->set_fgolap_m(Metres(a[3], units::kFoot));
      us->set_lbglap_m(Metres(b[0], units::kFoot));
      us->set_klepfg(b[1]);
      return;
    }
    // The metric form, line 2 the forward freeboard station and line 3 the
    // aft one, starboard then port: Appendix A's garbled labels read this way
    // and the Sysser 1 file (../shared/data/hulls/sysser01) is written so.
    for (size_t i : {0, 2}) {
      for (auto [value, line] : {std::pair{a[i], line2}, std::pair{b[i], line3}}) {
        if (value < 0) {
          Fail(line, "freeboard station distance " + FormatNumber(value) +
                         " is negative — expected the distance from the stem, >= 0");
        }
      }
    }
    const double k = HeaderScale(*header);
    auto* m = header->mutable_metric();
    m->set_sffp_starboard_m(Metres(a[0], k));
    m->set_ffpv_starboard_m(Metres(a[1], k));
    m->set_sffp_port_m(Metres(a[2], k));
    m->set_ffpv_port_m(Metres(a[3], k));
    m->set_safp_starboard_m(Metres(b[0], k));
    m->set_fapv_starboard_m(Metres(b[1], k));
    m->set_safp_port_m(Metres(b[2], k));
    m->set_fapv_port_m(Metres(b[3], k));
  }

  void ParseLine4(orc::v1::OffsetHeader* header) {
    const int line = LineNumber();
    auto f = Fields(Take("header line 4 (NST, LOA, SFJ, SFBI)"), kLine4, 2);
    if (f.size() < 2 || f.size() > 4) {
      Fail(line, "header line 4 has " + std::to_string(f.size()) +
                     " fields — expected NST, LOA, SFJ, SFBI");
    }
    long nst = Whole(f, 0, line, "number of stations NST");
    if (nst < 1 || nst > kMaxStations) {
      Fail(line, "number of stations NST is " + std::to_string(nst) + " — expected 1 to " +
                     std::to_string(kMaxStations));
    }
    const double k = HeaderScale(*header);
    double loa = Number(f, 1, line, "LOA");
    double sfj = f.size() > 2 ? Number(f, 2, line, "SFJ") : 0.0;
    double sfbi = f.size() > 3 ? Number(f, 3, line, "SFBI") : 0.0;
    // Header lengths are metres (feet): a value in mm would mean a ship.
    const double kMaxLoa = header->units() == orc::v1::OFFSET_UNITS_MILLIMETRES ? 100.0 : 330.0;
    if (loa < 0 || loa > kMaxLoa) {
      Fail(line, "LOA " + FormatNumber(loa) + " is out of range — expected header lengths in " +
                     (k == 1.0 ? "metres" : "feet") + ", 0 to " + FormatNumber(kMaxLoa));
    }
    if (sfj < 0 || sfbi < 0) {
      Fail(line, "SFJ/SFBI " + FormatNumber(sfj < 0 ? sfj : sfbi) +
                     " is negative — expected a distance from the stem, >= 0");
    }
    header->set_nst(int(nst));
    header->set_loa_m(Metres(loa, k));
    header->set_sfj_m(Metres(sfj, k));
    header->set_sfbi_m(Metres(sfbi, k));
  }

  void ParseStation(int index, Hull* hull) {
    const auto& header = hull->header();
    const int line = LineNumber();
    const std::string which =
        "station " + std::to_string(index + 1) + " of " + std::to_string(header.nst());
    if (AtEnd()) {
      Fail(int(lines_.size()), "file ends after " + std::to_string(index) +
                                   " stations — header line 4 declares NST " +
                                   std::to_string(header.nst()));
    }
    auto f = Fields(Take("a station"), kStation, 4);
    if (!LooksLikeStation(f)) {
      if (LooksLikePoint(f) && index > 0) {
        const Station& prev = hull->stations(index - 1);
        Fail(line, "station " + std::to_string(index) + " (line " +
                       std::to_string(prev.source_line()) + ") declares " +
                       std::to_string(prev.points_size()) +
                       " points but has more: this line is a point (Z,Y,PTC) — expected " + which +
                       " (X,NPT,SID,SCD,sta#)");
      }
      Fail(line, "not a station record (" + Quote(lines_[size_t(line - 1)]) + ") — expected " +
                     which + " as X,NPT,SID,SCD,sta# (header line 4 declares NST " +
                     std::to_string(header.nst()) + ")");
    }
    Station* st = hull->add_stations();
    st->set_source_line(line);
    double x = Number(f, 0, line, "station X");
    long npt = Whole(f, 1, line, "number of points NPT");
    long sid = Whole(f, 2, line, "side code SID");
    long scd = Whole(f, 3, line, "station code SCD");
    long num = f.size() > 4 ? Whole(f, 4, line, "station number sta#") : 0;
    if (x < 0)
      Fail(line, "station X " + FormatNumber(x) + " is negative — expected X >= 0 from the stem");
    const double k = BodyScale(header);
    if (index > 0 && Metres(x, k) < hull->stations(index - 1).x_m()) {
      Fail(line, "station X " + FormatNumber(x) + " is less than the previous station's (line " +
                     std::to_string(hull->stations(index - 1).source_line()) +
                     ") — expected stations in increasing X, bow to stern");
    }
    if (npt < 1 || npt > kMaxPointsPerStation) {
      Fail(line, "number of points NPT is " + std::to_string(npt) + " — expected 1 to " +
                     std::to_string(kMaxPointsPerStation));
    }
    if (sid < 1 || sid > 3) {
      Fail(line, "side code SID is " + std::to_string(sid) +
                     " — expected 1 (port), 2 (starboard) or 3 (both)");
    }
    if (scd < 0 || scd > 4) {
      Fail(line, "station code SCD is " + std::to_string(scd) +
                     " — expected 0, 1 (forward freeboard), 2 (aft freeboard), 3 (shaft exit) or "
                     "4 (propeller hub)");
    }
    st->set_x_m(Metres(x, k));
    st->set_side(static_cast<orc::v1::StationSide>(sid));
    st->set_code(static_cast<orc::v1::StationCode>(scd));
    st->set_number(int(num));

    int sheer = -1;
    for (long p = 0; p < npt; ++p) {
      const int pline = LineNumber();
      const std::string point_name =
          "point " + std::to_string(p + 1) + " of " + std::to_string(npt);
      if (AtEnd()) {
        Fail(int(lines_.size()), "file ends in " + which + " (line " + std::to_string(line) +
                                     ") after " + std::to_string(p) + " points — it declares " +
                                     std::to_string(npt));
      }
      auto pf = Fields(Take("a point"), kPoint);
      if (!LooksLikePoint(pf)) {
        if (LooksLikeStation(pf)) {
          Fail(pline, which + " (line " + std::to_string(line) + ") declares " +
                          std::to_string(npt) + " points but has " + std::to_string(p) +
                          ": this line is a station record — expected " + point_name +
                          " (Z,Y,PTC)");
        }
        if (pf.size() == 3) {
          Number(pf, 0, pline, "point Z");
          Number(pf, 1, pline, "point Y");
          long code = Whole(pf, 2, pline, "point code PTC");
          Fail(pline, "point code PTC is " + std::to_string(code) + " — expected 0 to 16");
        }
        Fail(pline, "not a point record (" + Quote(lines_[size_t(pline - 1)]) + ") — expected " +
                        point_name + " of " + which + " as Z,Y,PTC");
      }
      OffsetPoint* pt = st->add_points();
      double z = Number(pf, 0, pline, "point Z");
      double y = Number(pf, 1, pline, "point Y");
      int code = int(*ParseWhole(pf[2]));
      pt->set_z_m(Metres(z, k));
      pt->set_y_m(Metres(y, k));
      pt->set_code(code);
      if (y < 0 && (code == 1 || code == 4)) {
        Fail(pline, std::string(code == 1 ? "sheer point" : "wing width point") +
                        " has negative Y (" + FormatNumber(y) +
                        ") — negative Y is only for poke-throughs");
      }
      if (code == 1) {
        if (sheer >= 0) {
          Fail(pline, which + " has a second sheer point (code 1; the first is point " +
                          std::to_string(sheer + 1) + ") — expected at most one");
        }
        sheer = int(p);
      }
    }
    // A poke-through is a gap bounded by the points above and below.
    const int first_line = line + 1, last_line = line + int(npt);
    if (IsPokeThroughCode(st->points(0).code()) && npt > 1) {
      Fail(first_line, "the bottom point of " + which + " is a poke-through (code " +
                           std::to_string(st->points(0).code()) +
                           ") — a poke-through needs a point below and above it");
    }
    if (sheer < 0) {
      const OffsetPoint& top = st->points(int(npt) - 1);
      if (IsPokeThroughCode(top.code()) || top.y_m() < 0) {
        Fail(last_line,
             which +
                 " has no sheer: no point is coded 1 and its top point is a "
                 "poke-through — expected a sheer point (code 1) or a hull point on top");
      }
      sheer = int(npt) - 1;
    }
    st->set_sheer_index(sheer);
  }

  // After the stations: the double-rudder line when the first line holds 7 or
  // 8 numbers (r_yoff, r_xoff, r_span, r_chordroot, r_chordtip,
  // r_thicknessroot, r_thicknesstip, angle), then free trailer lines kept as
  // metadata. Its lengths are header lengths (m, or ft); angle in degrees.
  void ParseTrailer(Hull* hull) {
    if (AtEnd()) return;
    const int line = LineNumber();
    auto f = Fields(lines_[next_], kPoint);
    if (LooksLikePoint(f)) {
      const Station& last = hull->stations(hull->stations_size() - 1);
      Fail(line, "station " + std::to_string(hull->stations_size()) + " (line " +
                     std::to_string(last.source_line()) + ") declares " +
                     std::to_string(last.points_size()) +
                     " points but has more: this line is a point (Z,Y,PTC)");
    }
    if (LooksLikeStation(f)) {
      Fail(line, "a station record after the last of the NST " +
                     std::to_string(hull->header().nst()) +
                     " stations declared in header line 4 — expected NST to count every station");
    }
    if ((f.size() == 7 || f.size() == 8) && LooksNumeric(f)) {
      hull->set_has_double_rudder_line(true);
      double v[8] = {0, 0, 0, 0, 0, 0, 0, 0};
      for (size_t i = 0; i < f.size(); ++i) v[i] = *ParseNumber(f[i]);
      if (v[0] != 0) ParseDoubleRudder(v, line, hull);
      ++next_;
    }
    for (; next_ < lines_.size(); ++next_) hull->add_trailer_lines(std::string(lines_[next_]));
  }

  void ParseDoubleRudder(const double (&v)[8], int line, Hull* hull) {
    const double k = HeaderScale(hull->header());
    const double loa = hull->header().loa_m();
    for (int i = 1; i < 7; ++i) {
      if (v[i] < 0 || (loa > 0 && v[i] * k > loa)) {
        static const char* names[] = {"r_yoff",        "r_xoff",     "r_span",
                                      "r_chordroot",   "r_chordtip", "r_thicknessroot",
                                      "r_thicknesstip"};
        Fail(line, std::string("double rudder ") + names[i] + " " + FormatNumber(v[i]) +
                       " is out of range — expected a length in " + (k == 1.0 ? "metres" : "feet") +
                       " between 0 and LOA");
      }
    }
    if (v[2] <= 0 || v[3] <= 0) {
      Fail(line, "double rudder with Y offset " + FormatNumber(v[0]) +
                     " has no span or root chord — expected r_span > 0 and r_chordroot > 0");
    }
    if (std::fabs(v[7]) >= 90) {
      Fail(line, "double rudder angle " + FormatNumber(v[7]) +
                     " — expected a lateral inclination in degrees, below 90");
    }
    auto* r = hull->mutable_double_rudder();
    r->set_y_offset_m(Metres(v[0], k));
    r->set_x_offset_m(Metres(v[1], k));
    r->set_span_m(Metres(v[2], k));
    r->set_chord_root_m(Metres(v[3], k));
    r->set_chord_tip_m(Metres(v[4], k));
    r->set_thickness_root_m(Metres(v[5], k));
    r->set_thickness_tip_m(Metres(v[6], k));
    r->set_angle_rad(units::Radians(v[7]));
  }

  void CheckWhole(const Hull& hull) {
    bool forward = false, aft = false;
    double x_max = 0;
    for (const Station& s : hull.stations()) {
      forward |= s.code() == orc::v1::STATION_CODE_FORWARD_FREEBOARD;
      aft |= s.code() == orc::v1::STATION_CODE_AFT_FREEBOARD;
      x_max = std::max(x_max, s.x_m());
    }
    if (!forward || !aft) {
      Warn(4, std::string("no station is coded as ") + (!forward ? "forward" : "aft") +
                  " freeboard station (SCD " + (!forward ? "1" : "2") +
                  ") — the freeboard positions of header lines 2-3 will be used");
    }
    const double loa = hull.header().loa_m();
    if (loa > 0 && std::fabs(x_max - loa) > 0.02 * loa + 0.05) {
      Warn(4, "LOA " + FormatNumber(loa) + " m differs from the last station's X " +
                  FormatNumber(x_max) + " m by more than 2 %");
    }
  }

  std::string name_;
  std::vector<std::string>* warnings_;
  std::vector<std::string_view> lines_;
  size_t next_ = 0;
};

}  // namespace

bool IsPokeThroughCode(int code) { return code == 2 || (code >= 8 && code <= 11); }

orc::v1::Hull ParseOffsetFile(std::string_view bytes, const std::string& name,
                              std::vector<std::string>* warnings) {
  return Parser(bytes, name, warnings).Parse();
}

}  // namespace orc::offsets
