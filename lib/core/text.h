#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace orc {

std::string_view Trim(std::string_view s);
std::vector<std::string_view> Split(std::string_view s, char separator);
// Splits at runs of blanks and tabs; no empty fields.
std::vector<std::string_view> SplitBlanks(std::string_view s);

// A finite decimal number as measuring machines write it: optional sign,
// digits with an optional decimal point (".5" and "5." are fine), an optional
// exponent with E or the Fortran D. Surrounding blanks are ignored. Anything
// else, including nan, inf, hex and empty fields, gives nullopt.
std::optional<double> ParseNumber(std::string_view field);
// A whole number, optionally written with a zero fraction ("3" or "3.0").
std::optional<long> ParseWhole(std::string_view field);

// The bytes of a file; InputError naming the file when it cannot be read.
std::string ReadFileBytes(const std::string& path);

// The lines of a text, without their line ends (LF, CRLF or lone CR).
std::vector<std::string_view> SplitLines(std::string_view text);

// A short printable rendering of a field for error messages: quoted,
// non-printable bytes as \xNN, cut to max_chars.
std::string Quote(std::string_view s, size_t max_chars = 40);

// Shortest decimal that reads back to the same double ("%.17g" trimmed).
std::string FormatNumber(double value);

// A field of a CSV row: as it is, or quoted (quotes doubled) when it holds
// a comma, a quote or a line end.
std::string CsvField(std::string_view s);

// A fixed number of decimals ("%.*f"), for tables and reports.
std::string FormatFixed(double value, int decimals);
// Appends one printf-formatted line (and its line end) to a report.
void AppendLine(std::string* out, const char* format, ...) __attribute__((format(printf, 2, 3)));

}  // namespace orc
