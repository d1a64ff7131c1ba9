#include "lib/feed/feed_record.h"

#include <cmath>
#include <cstdio>

#include "lib/core/text.h"

namespace orc::feed {
namespace {

using orc::v1::Certificate;

enum class Type { kText, kWhole, kNumber };
enum class Need { kRequired, kOptional };

// One scalar of the feed: its JSON and CSV names (nullptr when that form
// lacks it), its type, and where it goes in the certificate.
struct Scalar {
  const char* json;
  const char* csv;
  Type type;
  Need need;
  void (*set_text)(Certificate&, const std::string&);
  void (*set_number)(Certificate&, double);
};

// "DD MM YYYY HH:MM:SS" (the CSV's issue date) as ISO 8601; other text as is.
std::string IsoDate(const std::string& text) {
  int d, m, y, hh, mm, ss;
  char tail;
  if (std::sscanf(text.c_str(), "%2d %2d %4d %2d:%2d:%2d%c", &d, &m, &y, &hh, &mm, &ss, &tail) ==
      6) {
    char iso[32];
    std::snprintf(iso, sizeof(iso), "%04d-%02d-%02dT%02d:%02d:%02d", y, m, d, hh, mm, ss);
    return iso;
  }
  return text;
}

#define TEXT(json, csv, need, field)                                                        \
  {                                                                                         \
    json, csv, Type::kText, Need::need,                                                     \
        [](Certificate& c, const std::string& v) { c.mutable_identity()->set_##field(v); }, \
        nullptr                                                                             \
  }
#define WHOLE(json, csv, need, field)                                               \
  {                                                                                 \
    json, csv, Type::kWhole, Need::need, nullptr,                                   \
        [](Certificate& c, double v) { c.mutable_identity()->set_##field(int(v)); } \
  }
#define DATA(json, csv, need, field)                                       \
  {                                                                        \
    json, csv, Type::kNumber, Need::need, nullptr,                         \
        [](Certificate& c, double v) { c.mutable_data()->set_##field(v); } \
  }
#define SCORE(json, csv, path)                                         \
  {                                                                    \
    json, csv, Type::kNumber, Need::kRequired, nullptr,                \
        [](Certificate& c, double v) { c.mutable_scoring()->path(v); } \
  }

const Scalar kScalars[] = {
    TEXT("RefNo", "ReferenceNo", kRequired, ref_no),
    TEXT("CertNo", "CERTN.", kOptional, cert_no),
    TEXT("NatAuth", "NAT", kOptional, nat_auth),
    TEXT("BIN", "FILE_ID", kOptional, bin),
    TEXT("SailNo", "SAILNUMB", kOptional, sail_no),
    TEXT("YachtName", "NAME", kOptional, yacht_name),
    TEXT("Class", "TYPE", kOptional, class_name),
    TEXT("Builder", "BUILDER", kOptional, builder),
    TEXT("Designer", "DESIGNER", kOptional, designer),
    TEXT("Club", "CLUB", kOptional, club),
    TEXT(nullptr, "OWNER", kOptional, owner),
    WHOLE("Age_Year", "YEAR", kRequired, age_year),
    {"IssueDate", "DD_MM_yyYY HH:MM:SS", Type::kText, Need::kOptional,
     [](Certificate& c, const std::string& v) { c.mutable_identity()->set_issue_date(IsoDate(v)); },
     nullptr},
    // ORC's CSV has these two headers swapped: its "Family" column holds
    // CLUB/INTL and its "C_Type" column ORC (FIN.csv against FIN.json).
    TEXT("C_Type", "Family", kOptional, cert_type),
    TEXT("Family", "C_Type", kOptional, family),
    TEXT("Division", "D", kOptional, division),
    WHOLE(nullptr, "VPPYEAR", kOptional, vpp_year),

    DATA("LOA", "LOA", kRequired, loa_m),
    DATA("IMSL", "IMSL", kRequired, imsl_m),
    DATA("Draft", "DRAFT", kRequired, draft_m),
    DATA("MB", "BMAX", kRequired, max_beam_m),
    DATA("Dspl_Measurement", "DSPL", kRequired, displacement_kg),
    DATA("Dspl_Sailing", "DSPS", kRequired, sailing_displacement_kg),
    DATA("CrewWT", "CREW", kRequired, crew_weight_kg),
    DATA("WSS", "WSS", kRequired, wetted_surface_m2),
    DATA("Stability_Index", "INDEX", kOptional, stability_index),
    DATA("Area_Main", "MAIN", kOptional, area_main_m2),
    DATA("Area_Jib", "GENOA", kOptional, area_jib_m2),
    DATA("Area_Sym", "SYM", kOptional, area_symmetric_m2),
    DATA("Area_Asym", "ASYM", kOptional, area_asymmetric_m2),
    DATA("Dynamic_Allowance", "DA", kRequired, dynamic_allowance_percent),

    SCORE("GPH", "GPH", set_gph_s_per_nm),
    SCORE("APHD", "APHTOD", mutable_all_purpose()->set_tod_s_per_nm),
    SCORE("APHT", "APHTOT", mutable_all_purpose()->set_tot),
    SCORE("ILCWA", "ILCGA", mutable_windward_leeward()->set_tod_s_per_nm),
    SCORE("TMF_Inshore", "TMF", mutable_windward_leeward()->set_tot),
    SCORE("OSN", "OSN", mutable_coastal()->set_tod_s_per_nm),
    SCORE("TMF_Offshore", "TMF-OF", mutable_coastal()->set_tot),
    SCORE("Pred_Up_TOD", "PREUPD", mutable_predominantly_upwind()->set_tod_s_per_nm),
    SCORE("Pred_Up_TOT", "PREUPT", mutable_predominantly_upwind()->set_tot),
    SCORE("Pred_Down_TOD", "PREDND", mutable_predominantly_downwind()->set_tod_s_per_nm),
    SCORE("Pred_Down_TOT", "PREDNT", mutable_predominantly_downwind()->set_tot),
    SCORE("TND_Offshore_Low", "OTDLOW", mutable_triple_offshore()->mutable_low()->set_tod_s_per_nm),
    SCORE("TND_Offshore_Medium", "OTDMED",
          mutable_triple_offshore()->mutable_medium()->set_tod_s_per_nm),
    SCORE("TND_Offshore_High", "OTDHIG",
          mutable_triple_offshore()->mutable_high()->set_tod_s_per_nm),
    SCORE("TN_Offshore_Low", "OTNLOW", mutable_triple_offshore()->mutable_low()->set_tot),
    SCORE("TN_Offshore_Medium", "OTNMED", mutable_triple_offshore()->mutable_medium()->set_tot),
    SCORE("TN_Offshore_High", "OTNHIG", mutable_triple_offshore()->mutable_high()->set_tot),
    SCORE("TND_Inshore_Low", "ITDLOW", mutable_triple_inshore()->mutable_low()->set_tod_s_per_nm),
    SCORE("TND_Inshore_Medium", "ITDMED",
          mutable_triple_inshore()->mutable_medium()->set_tod_s_per_nm),
    SCORE("TND_Inshore_High", "ITDHIG", mutable_triple_inshore()->mutable_high()->set_tod_s_per_nm),
    SCORE("TN_Inshore_Low", "ITNLOW", mutable_triple_inshore()->mutable_low()->set_tot),
    SCORE("TN_Inshore_Medium", "ITNMED", mutable_triple_inshore()->mutable_medium()->set_tot),
    SCORE("TN_Inshore_High", "ITNHIG", mutable_triple_inshore()->mutable_high()->set_tot),
    SCORE("CDL", "CDL", set_cdl_m),
};

#undef TEXT
#undef WHOLE
#undef DATA
#undef SCORE

const char* NameIn(const Scalar& s, FeedFormat format) {
  return format == FeedFormat::kJson ? s.json : s.csv;
}

}  // namespace

std::string DescribeValue(const FeedValue& value) {
  switch (value.kind) {
    case FeedValue::Kind::kAbsent: return "missing";
    case FeedValue::Kind::kNull: return "null";
    case FeedValue::Kind::kNumber: return FormatNumber(value.number);
    case FeedValue::Kind::kText: return Quote(value.text);
    case FeedValue::Kind::kOther: return "not a number or text";
  }
  return "?";
}

FeedValue CsvNumber(const std::string& text) {
  FeedValue value;
  value.text = text;
  auto number = ParseNumber(text);
  value.kind = number ? FeedValue::Kind::kNumber : FeedValue::Kind::kText;
  value.number = number.value_or(0);
  return value;
}

double RequireNumber(const FeedValue& value, std::string_view name) {
  if (value.kind == FeedValue::Kind::kNumber && std::isfinite(value.number)) return value.number;
  throw RecordError("field " + std::string(name) + ": " + DescribeValue(value) +
                    " — expected a number");
}

void FillScalars(FeedFormat format, const Lookup& lookup, Certificate* certificate) {
  for (const Scalar& s : kScalars) {
    const char* name = NameIn(s, format);
    if (name == nullptr) continue;
    FeedValue value = lookup(name);
    const bool empty = value.kind == FeedValue::Kind::kAbsent ||
                       value.kind == FeedValue::Kind::kNull ||
                       (value.kind == FeedValue::Kind::kText && Trim(value.text).empty());
    if (empty) {
      if (s.need == Need::kRequired) {
        throw RecordError(
            "field " + std::string(name) + ": " +
            (value.kind == FeedValue::Kind::kText ? std::string("empty") : DescribeValue(value)) +
            " — expected " + (s.type == Type::kText ? "text" : "a number"));
      }
      continue;
    }
    if (s.type == Type::kText) {
      // The CSV writes every field as text; a JSON text field may hold a number.
      if (value.kind == FeedValue::Kind::kNumber) {
        value.text = FormatNumber(value.number);
      } else if (value.kind != FeedValue::Kind::kText) {
        throw RecordError("field " + std::string(name) + ": " + DescribeValue(value) +
                          " — expected text");
      }
      s.set_text(*certificate, std::string(Trim(value.text)));  // Division " " is no division
      continue;
    }
    if (format == FeedFormat::kCsv && value.kind == FeedValue::Kind::kText) {
      value = CsvNumber(value.text);
    }
    const double number = RequireNumber(value, name);
    if (s.type == Type::kWhole && number != std::floor(number)) {
      throw RecordError("field " + std::string(name) + ": " + FormatNumber(number) +
                        " — expected a whole number");
    }
    s.set_number(*certificate, number);
  }
}

bool IsKnownField(FeedFormat format, std::string_view name) {
  for (const Scalar& s : kScalars) {
    const char* n = NameIn(s, format);
    if (n != nullptr && name == n) return true;
  }
  return false;
}

}  // namespace orc::feed
