// ORC's feed in JSON: {"rms": [ {record}, ... ], "Countries": [...],
// "ScoringOptions": [...]}, parsed with protobuf's own JSON support
// (google.protobuf.Struct).
#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/feed/feed_reader.h"
#include "lib/rating/allowance_table.h"

namespace orc::feed {
namespace {

namespace pb = google::protobuf;
using orc::v1::Certificate;

// Lines (1-based) where the elements of the top-level "rms" array start:
// the Struct parser keeps no positions, so a light scan of the text finds them.
std::vector<int> RmsRecordLines(std::string_view text) {
  std::vector<int> lines;
  std::string stack, last_string, key;
  bool in_string = false, escaped = false;
  int line = 1;
  size_t rms_depth = 0;  // stack size inside the rms array, 0 outside it
  for (char c : text) {
    if (c == '\n') ++line;
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      } else if (stack.size() == 1) {
        last_string += c;
      }
      continue;
    }
    switch (c) {
      case '"':
        in_string = true;
        if (stack.size() == 1) last_string.clear();
        break;
      case ':':
        if (stack.size() == 1) key = last_string;
        break;
      case '{':
      case '[':
        if (c == '{' && rms_depth != 0 && stack.size() == rms_depth) lines.push_back(line);
        stack.push_back(c);
        if (c == '[' && stack.size() == 2 && key == "rms") rms_depth = 2;
        break;
      case '}':
      case ']':
        if (!stack.empty()) stack.pop_back();
        if (rms_depth != 0 && stack.size() < rms_depth) rms_depth = 0;
        break;
      default: break;
    }
  }
  return lines;
}

FeedValue ValueOf(const pb::Value* v) {
  FeedValue out;
  if (v == nullptr) return out;
  switch (v->kind_case()) {
    case pb::Value::kNullValue: out.kind = FeedValue::Kind::kNull; break;
    case pb::Value::kNumberValue:
      out.kind = FeedValue::Kind::kNumber;
      out.number = v->number_value();
      break;
    case pb::Value::kStringValue:
      out.kind = FeedValue::Kind::kText;
      out.text = v->string_value();
      break;
    default: out.kind = FeedValue::Kind::kOther; break;
  }
  return out;
}

const pb::Value* Field(const pb::Struct& s, std::string_view name) {
  auto it = s.fields().find(std::string(name));
  return it == s.fields().end() ? nullptr : &it->second;
}

std::vector<double> Numbers(const pb::Struct& allowances, const std::string& name) {
  const pb::Value* v = Field(allowances, name);
  if (v == nullptr || v->kind_case() != pb::Value::kListValue) {
    throw RecordError("field Allowances." + name + ": " + DescribeValue(ValueOf(v)) +
                      " — expected an array of numbers, one per wind speed");
  }
  std::vector<double> out;
  for (int i = 0; i < v->list_value().values_size(); ++i) {
    out.push_back(RequireNumber(ValueOf(&v->list_value().values(i)),
                                "Allowances." + name + "[" + std::to_string(i) + "]"));
  }
  return out;
}

void ExpectSame(const std::vector<double>& got, const pb::RepeatedField<double>& expected,
                const std::string& field, const char* what) {
  bool same = got.size() == size_t(expected.size());
  for (size_t i = 0; same && i < got.size(); ++i) same = std::abs(got[i] - expected[int(i)]) < 1e-9;
  if (!same) {
    std::string list;
    for (double e : expected) list += (list.empty() ? "" : ", ") + FormatNumber(e);
    throw RecordError("field Allowances." + field + ": not the rules' " + what + " — expected [" +
                      list + "]");
  }
}

void ReadAllowances(const pb::Struct& record, const orc::v1::RatingRules& rules, Certificate* c) {
  const pb::Value* v = Field(record, "Allowances");
  if (v == nullptr || v->kind_case() != pb::Value::kStructValue) {
    throw RecordError("field Allowances: " + DescribeValue(ValueOf(v)) +
                      " — expected the object of time allowances");
  }
  const pb::Struct& a = v->struct_value();
  ExpectSame(Numbers(a, "WindSpeeds"), rules.certificate_wind_speeds_kt(), "WindSpeeds",
             "wind speeds");
  ExpectSame(Numbers(a, "WindAngles"), rules.fixed_angles_deg(), "WindAngles", "fixed angles");
  const size_t n = size_t(rules.certificate_wind_speeds_kt_size());
  orc::v1::TimeAllowances* t = c->mutable_allowances();
  t->mutable_wind_speed_kt()->CopyFrom(rules.certificate_wind_speeds_kt());
  SetRow(Numbers(a, "BeatAngle"), n, "Allowances.BeatAngle", t->mutable_beat_angle_deg());
  SetRow(Numbers(a, "GybeAngle"), n, "Allowances.GybeAngle", t->mutable_gybe_angle_deg());
  for (const char* name : {"Beat", "Run", "WL", "CR", "OC"}) {
    SetRow(Numbers(a, name), n, std::string("Allowances.") + name,
           rating::MutableRow(t, *rating::ParseColumn(name)));
  }
  for (double angle : rules.fixed_angles_deg()) {
    auto* row = t->add_fixed_angles();
    row->set_twa_deg(angle);
    const std::string name = rating::NameWithNumber("R", angle);
    SetRow(Numbers(a, name), n, "Allowances." + name, row->mutable_s_per_nm());
  }
  for (double angle : rules.straight_line_angles_deg()) {
    const std::string name = rating::NameWithNumber("DW", angle);
    if (Field(a, name) == nullptr) continue;  // older feeds lack them
    auto* row = t->add_straight_line();
    row->set_twa_deg(angle);
    SetRow(Numbers(a, name), n, "Allowances." + name, row->mutable_s_per_nm());
  }
}

struct OptionInfo {
  std::string kind, name;
};

std::map<std::string, OptionInfo> ScoringOptions(const pb::Struct& root) {
  std::map<std::string, OptionInfo> options;
  const pb::Value* list = Field(root, "ScoringOptions");
  if (list == nullptr || list->kind_case() != pb::Value::kListValue) return options;
  for (const pb::Value& o : list->list_value().values()) {
    if (o.kind_case() != pb::Value::kStructValue) continue;
    FeedValue field = ValueOf(Field(o.struct_value(), "Fieldname"));
    if (field.kind != FeedValue::Kind::kText || options.count(field.text)) continue;
    options[field.text] = {ValueOf(Field(o.struct_value(), "Kind")).text,
                           ValueOf(Field(o.struct_value(), "Name")).text};
  }
  return options;
}

Certificate ReadRecord(const pb::Struct& record, const orc::v1::RatingRules& rules,
                       const std::map<std::string, OptionInfo>& options) {
  const pb::Value* metric_value = Field(record, "metric");
  if (metric_value != nullptr &&
      !(metric_value->kind_case() == pb::Value::kBoolValue && metric_value->bool_value())) {
    throw RecordError(
        "field metric: not true — expected a metric record (lengths in m, "
        "areas in m2, masses in kg)");
  }
  Certificate c;
  c.set_source(orc::v1::CERTIFICATE_SOURCE_ORC_FEED);
  FillScalars(
      FeedFormat::kJson, [&](std::string_view name) { return ValueOf(Field(record, name)); }, &c);
  ReadAllowances(record, rules, &c);
  // Every other numeric field is a national scoring option, kept in name order.
  std::vector<std::string> names;
  for (const auto& [name, value] : record.fields()) {
    if (value.kind_case() == pb::Value::kNumberValue && !IsKnownField(FeedFormat::kJson, name)) {
      names.push_back(name);
    }
  }
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    auto* score = c.add_national_scores();
    score->set_field(name);
    score->set_value(RequireNumber(ValueOf(Field(record, name)), name));
    auto it = options.find(name);
    score->set_kind(it != options.end() ? it->second.kind : KindFromName(name));
    if (it != options.end()) score->set_name(it->second.name);
  }
  return c;
}

}  // namespace

FeedContents ReadJsonFeed(const io::LoadedFile& file, const orc::v1::RatingRules& rules) {
  pb::Struct root;
  pb::util::JsonParseOptions parse_options;
  auto status = pb::util::JsonStringToMessage(file.bytes, &root, parse_options);
  if (!status.ok()) {
    throw InputError(file.path, 0,
                     "not JSON (" + Quote(std::string(status.message()), 120) +
                         ") — expected ORC's rating-data feed, an object with an rms array");
  }
  const pb::Value* rms = Field(root, "rms");
  if (rms == nullptr || rms->kind_case() != pb::Value::kListValue) {
    throw InputError(file.path, 1,
                     "no rms array — expected ORC's rating-data feed (an object "
                     "whose rms array holds one object per certificate)");
  }
  std::vector<int> lines = RmsRecordLines(file.bytes);
  const auto options = ScoringOptions(root);
  FeedContents contents;
  const auto& records = rms->list_value().values();
  for (int i = 0; i < records.size(); ++i) {
    const int line = size_t(i) < lines.size() ? lines[size_t(i)] : 0;
    std::string ref_no;
    try {
      if (records[i].kind_case() != pb::Value::kStructValue) {
        throw RecordError("is " + DescribeValue(ValueOf(&records[i])) + " — expected an object");
      }
      FeedValue ref = ValueOf(Field(records[i].struct_value(), "RefNo"));
      if (ref.kind == FeedValue::Kind::kText) ref_no = ref.text;
      Certificate c = ReadRecord(records[i].struct_value(), rules, options);
      CheckFeedCertificate(c);
      contents.certificates.push_back({std::move(c), file.path, line});
    } catch (const RecordError& e) {
      contents.bad.push_back({file.path, line, ref_no, e.what()});
    }
  }
  return contents;
}

}  // namespace orc::feed
