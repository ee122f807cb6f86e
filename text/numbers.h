// Numbers typed by people on a command line or in a settings file: the whole text, decimal, and
// finite, or INVALID_ARGUMENT whose message starts with `what` (the flag or key) and quotes the
// text bounded (text/quote.h). Both command lines (the CLI, footholdd, foothold-build) use these.
#ifndef FOOTHOLD_TEXT_NUMBERS_H_
#define FOOTHOLD_TEXT_NUMBERS_H_

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "absl/status/statusor.h"
#include "text/quote.h"

namespace foothold {

// A finite number, the whole text ("1e3", "-2.5"): not hexadecimal ("0x10", which strtod reads
// as 16: people mean decimal), not padded, not NaN or Infinity, not below a double's range.
inline absl::StatusOr<double> ParseNumber(std::string_view what, std::string_view text) {
  const std::string name(what);
  if (text.empty()) return absl::InvalidArgumentError(name + " is empty");
  const std::string s(text);  // strtod needs the terminating NUL
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || std::isspace(static_cast<unsigned char>(s[0])) ||
      s.find_first_of("xX") != std::string::npos) {
    return absl::InvalidArgumentError(name + " must be a number, got " + QuoteText(s));
  }
  if (!std::isfinite(v) || (errno == ERANGE && std::abs(v) > 1.0)) {
    return absl::InvalidArgumentError(name + " must be a finite number, got " + QuoteText(s));
  }
  if (errno == ERANGE) {  // underflow: strtod gave 0 or a denormal
    return absl::InvalidArgumentError(name + " " + QuoteText(s) +
                                      " is too close to zero to be a double (below 2.2e-308)");
  }
  return v;
}

// A whole number in [min, max], the whole text in decimal digits (a leading '-' for a signed T).
template <typename T>
absl::StatusOr<T> ParseInteger(std::string_view what, std::string_view text, T min, T max) {
  T v{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end || v < min || v > max) {
    return absl::InvalidArgumentError(std::string(what) + " must be a whole number in [" +
                                      std::to_string(min) + ", " + std::to_string(max) + "], got " +
                                      QuoteText(text));
  }
  return v;
}

// A finite number (ParseNumber) in [min, max].
inline absl::StatusOr<double> ParseNumberIn(std::string_view what, std::string_view text,
                                            double min, double max) {
  absl::StatusOr<double> v = ParseNumber(what, text);
  if (v.ok() && (*v < min || *v > max)) {
    char range[64];
    std::snprintf(range, sizeof range, "[%g, %g]", min, max);
    return absl::InvalidArgumentError(std::string(what) + " must be a number in " + range +
                                      ", got " + QuoteText(text));
  }
  return v;
}

// Exactly `n` comma-separated finite numbers ("X,Y", "X,Y,R"); a bad one is named by its place.
inline absl::StatusOr<std::vector<double>> ParseTuple(std::string_view what, std::string_view text,
                                                      std::size_t n) {
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const std::size_t comma = text.find(',', start);
    parts.push_back(text.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  const std::string name(what);
  if (parts.size() != n) {
    static const char* kShapes[] = {"", "X", "X,Y", "X,Y,R"};
    return absl::InvalidArgumentError(name + " must be " + (n < 4 ? kShapes[n] : "numbers") + " (" +
                                      std::to_string(n) + " comma-separated numbers), got " +
                                      QuoteText(text));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) {
    absl::StatusOr<double> v = ParseNumber(name + " component " + std::to_string(i + 1), parts[i]);
    if (!v.ok()) return v.status();
    out.push_back(*v);
  }
  return out;
}

}  // namespace foothold

#endif  // FOOTHOLD_TEXT_NUMBERS_H_
