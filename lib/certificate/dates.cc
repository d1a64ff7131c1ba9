#include "lib/certificate/dates.h"

#include <cstdio>

namespace orc::certificate {
namespace {

const char* kMonths[] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun",
                         "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};

int DaysIn(int year, int month) {
  static const int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  return month == 2 && leap ? 29 : kDays[month - 1];
}

bool Digits(const std::string& s, size_t from, size_t n, int* value) {
  if (s.size() < from + n) return false;
  *value = 0;
  for (size_t i = from; i < from + n; ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
    *value = *value * 10 + (s[i] - '0');
  }
  return true;
}

}  // namespace

bool ParseIsoDate(const std::string& text, Date* date) {
  Date d;
  if (!Digits(text, 0, 4, &d.year) || text.size() < 10 || text[4] != '-' || text[7] != '-' ||
      !Digits(text, 5, 2, &d.month) || !Digits(text, 8, 2, &d.day)) {
    return false;
  }
  if (text.size() > 10 && text[10] != 'T') return false;
  if (d.year < 1900 || d.month < 1 || d.month > 12 || d.day < 1 ||
      d.day > DaysIn(d.year, d.month)) {
    return false;
  }
  *date = d;
  return true;
}

std::string IsoDate(const Date& date) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "%04d-%02d-%02d", date.year, date.month, date.day);
  return buf;
}

std::string PrintedDate(const std::string& iso) {
  Date d;
  if (!ParseIsoDate(iso, &d)) return iso;
  return std::to_string(d.day) + " " + kMonths[d.month - 1] + " " + std::to_string(d.year);
}

std::string PrintedYearMonth(const orc::v1::YearMonth& date) {
  if (!date.has_year() || date.year() <= 0) return "";
  if (!date.has_month() || date.month() < 1 || date.month() > 12)
    return std::to_string(date.year());
  return std::string(kMonths[date.month() - 1]) + " " + std::to_string(date.year());
}

}  // namespace orc::certificate
