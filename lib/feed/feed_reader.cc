#include "lib/feed/feed_reader.h"

#include <cmath>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/rating/allowance_table.h"

namespace orc::feed {
namespace {

bool EndsWith(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::string BadRecord::Describe() const {
  return source + ":" + std::to_string(line) + ": record" +
         (ref_no.empty() ? std::string() : " RefNo " + ref_no) + ": " + message;
}

void SetRow(const std::vector<double>& values, size_t wind_count, const std::string& field,
            google::protobuf::RepeatedField<double>* row) {
  if (values.size() != wind_count) {
    throw RecordError("field " + field + ": " + std::to_string(values.size()) +
                      " values — expected one per wind speed (" + std::to_string(wind_count) + ")");
  }
  row->Assign(values.begin(), values.end());
}

std::string KindFromName(const std::string& field) {
  if (EndsWith(field, "_TOD")) return "TOD";
  if (EndsWith(field, "_TOT")) return "TOT";
  return "";
}

void CheckFeedCertificate(const orc::v1::Certificate& c) {
  const std::string& ref = c.identity().ref_no();
  for (char ch : ref) {
    bool ok = (ch >= '0' && ch <= '9') || (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') ||
              ch == '-' || ch == '_';
    if (!ok) {
      throw RecordError("field RefNo: " + Quote(ref) +
                        " — expected letters, digits, '-' and '_' only (it names the file)");
    }
  }
  if (!(c.data().loa_m() > 0)) throw RecordError("field LOA: not positive — expected metres");
  if (!(c.data().imsl_m() > 0)) throw RecordError("field IMSL: not positive — expected metres");
  const std::string table = rating::TableProblem(c.allowances());
  if (!table.empty()) throw RecordError("field " + table);
  const auto& s = c.scoring();
  for (double v : {s.all_purpose().tod_s_per_nm(), s.windward_leeward().tod_s_per_nm(),
                   s.coastal().tod_s_per_nm(), s.gph_s_per_nm()}) {
    if (!(v > 0)) throw RecordError("a published ToD or GPH is not positive — expected s/NM");
  }
}

FeedContents ReadFeedFile(const io::LoadedFile& file, const orc::v1::RatingRules& rules) {
  if (EndsWith(file.path, ".json")) return ReadJsonFeed(file, rules);
  if (EndsWith(file.path, ".csv")) return ReadCsvFeed(file, rules);
  throw InputError(file.path, 0, "unknown feed extension — expected .json or .csv");
}

}  // namespace orc::feed
