// ORC's feed in CSV: one row per certificate under legacy headers, addressed
// by name: UP<tws> Beat, UA<tws> BeatAngle, D<tws> Run, DA<tws> GybeAngle,
// R<twa><tws> the fixed angles, WL/CR/OC<tws> the courses. The CSV has no
// straight-line (DW) rows and writes 0.0 or an empty field where the JSON
// has null.
#include <map>
#include <set>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/feed/csv.h"
#include "lib/feed/feed_reader.h"
#include "lib/rating/allowance_table.h"

namespace orc::feed {
namespace {

using orc::v1::Certificate;

// Columns of the CSV that are not certificate data.
const std::set<std::string> kIgnored = {"ADRS1", "ADRS2"};

struct AllowanceColumns {
  std::string prefix;  // CSV header before the wind speed
  std::string field;   // the row it fills, by feed name
};

// The allowance rows in CSV, by header prefix; angles come from the rules.
std::vector<AllowanceColumns> Columns(const orc::v1::RatingRules& rules) {
  std::vector<AllowanceColumns> columns = {{"UP", "Beat"},      {"UA", "BeatAngle"}, {"D", "Run"},
                                           {"DA", "GybeAngle"}, {"WL", "WL"},        {"CR", "CR"},
                                           {"OC", "OC"}};
  for (double a : rules.fixed_angles_deg()) {
    columns.push_back({rating::NameWithNumber("R", a), rating::NameWithNumber("R", a)});
  }
  return columns;
}

class Header {
 public:
  Header(const CsvRow& row, const std::string& path) {
    for (size_t i = 0; i < row.fields.size(); ++i) {
      const std::string name(Trim(row.fields[i]));
      if (!index_.emplace(name, i).second) {
        throw InputError(
            path, row.line,
            "CSV header " + Quote(name) + " appears twice — expected unique column names");
      }
      names_.push_back(name);
    }
  }
  std::optional<size_t> Find(const std::string& name) const {
    auto it = index_.find(name);
    if (it == index_.end()) return std::nullopt;
    return it->second;
  }
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::map<std::string, size_t> index_;
  std::vector<std::string> names_;
};

Certificate ReadRow(const CsvRow& row, const Header& header, const orc::v1::RatingRules& rules,
                    const std::set<std::string>& allowance_headers) {
  auto lookup = [&](std::string_view name) {
    FeedValue v;
    if (auto i = header.Find(std::string(name))) {
      v.kind = FeedValue::Kind::kText;
      v.text = std::string(Trim(row.fields[*i]));
    }
    return v;
  };
  auto number = [&](const std::string& name) {
    FeedValue v = lookup(name);
    return RequireNumber(v.kind == FeedValue::Kind::kText ? CsvNumber(v.text) : v, name);
  };
  Certificate c;
  c.set_source(orc::v1::CERTIFICATE_SOURCE_ORC_FEED);
  FillScalars(FeedFormat::kCsv, lookup, &c);

  const size_t n = size_t(rules.certificate_wind_speeds_kt_size());
  orc::v1::TimeAllowances* t = c.mutable_allowances();
  t->mutable_wind_speed_kt()->CopyFrom(rules.certificate_wind_speeds_kt());
  for (double a : rules.fixed_angles_deg()) t->add_fixed_angles()->set_twa_deg(a);
  for (const AllowanceColumns& col : Columns(rules)) {
    std::vector<double> values;
    for (double tws : rules.certificate_wind_speeds_kt()) {
      values.push_back(number(rating::NameWithNumber(col.prefix, tws)));
    }
    google::protobuf::RepeatedField<double>* target =
        col.field == "BeatAngle"   ? t->mutable_beat_angle_deg()
        : col.field == "GybeAngle" ? t->mutable_gybe_angle_deg()
                                   : rating::MutableRow(t, *rating::ParseColumn(col.field));
    SetRow(values, n, col.field, target);
  }
  // Every other numeric column is a national or legacy scoring field.
  for (size_t i = 0; i < header.names().size(); ++i) {
    const std::string& name = header.names()[i];
    if (IsKnownField(FeedFormat::kCsv, name) || allowance_headers.count(name) ||
        kIgnored.count(name)) {
      continue;
    }
    FeedValue v = CsvNumber(std::string(Trim(row.fields[i])));
    if (v.kind != FeedValue::Kind::kNumber) continue;
    auto* score = c.add_national_scores();
    score->set_field(name);
    score->set_value(v.number);
    score->set_kind(KindFromName(name));
  }
  return c;
}

}  // namespace

FeedContents ReadCsvFeed(const io::LoadedFile& file, const orc::v1::RatingRules& rules) {
  std::vector<CsvRow> rows = ParseCsv(file.bytes, file.path);
  if (rows.empty()) throw InputError(file.path, 1, "empty CSV — expected a header row and records");
  const Header header(rows[0], file.path);
  std::set<std::string> allowance_headers;
  for (const AllowanceColumns& col : Columns(rules)) {
    for (double tws : rules.certificate_wind_speeds_kt()) {
      allowance_headers.insert(rating::NameWithNumber(col.prefix, tws));
    }
  }
  for (const std::string& name : allowance_headers) {
    if (!header.Find(name)) {
      throw InputError(file.path, rows[0].line,
                       "no column " + Quote(name) +
                           " — expected ORC's CSV feed with the allowance columns of every wind "
                           "speed and angle of the rules");
    }
  }
  if (!header.Find("ReferenceNo")) {
    throw InputError(file.path, rows[0].line,
                     "no column \"ReferenceNo\" — expected ORC's CSV feed");
  }
  FeedContents contents;
  for (size_t r = 1; r < rows.size(); ++r) {
    const CsvRow& row = rows[r];
    std::string ref_no;
    try {
      if (row.fields.size() != header.names().size()) {
        throw RecordError(std::to_string(row.fields.size()) + " fields — expected " +
                          std::to_string(header.names().size()) + ", one per header column");
      }
      ref_no = std::string(Trim(row.fields[*header.Find("ReferenceNo")]));
      Certificate c = ReadRow(row, header, rules, allowance_headers);
      CheckFeedCertificate(c);
      contents.certificates.push_back({std::move(c), file.path, row.line});
    } catch (const RecordError& e) {
      contents.bad.push_back({file.path, row.line, ref_no, e.what()});
    }
  }
  return contents;
}

}  // namespace orc::feed
