#pragma once

#include <string>

#include "proto/boat.pb.h"

namespace orc::certificate {

// A calendar date of a certificate (issue, expiry).
struct Date {
  int year = 0, month = 0, day = 0;
};

// "YYYY-MM-DD", optionally followed by an ISO 8601 time ("T05:58:07.189Z",
// as ORC's feed writes its issue dates); false for anything else or for a
// day that is not in the calendar.
bool ParseIsoDate(const std::string& text, Date* date);

// "YYYY-MM-DD".
std::string IsoDate(const Date& date);

// As the certificate prints a date: "20 Jul 2026"; text that is not an ISO
// date is printed as it is.
std::string PrintedDate(const std::string& iso);

// "May 2023", "2023" (no month), "" (no year).
std::string PrintedYearMonth(const orc::v1::YearMonth& date);

}  // namespace orc::certificate
