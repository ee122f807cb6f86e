#include "server/validate.h"

#include <fmt/format.h>

#include <cctype>
#include <cmath>

#include "text/quote.h"

namespace foothold::server {

std::string Quote(std::string_view value) { return QuoteText(value); }

absl::Status ValidateName(std::string_view field, std::string_view value) {
  if (value.empty()) return absl::InvalidArgumentError(fmt::format("{} is empty", field));
  bool ok = value.size() <= 128 && value.front() != '.' && value.front() != '-';
  for (char c : value) {
    ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-');
  }
  if (!ok) {
    return absl::InvalidArgumentError(fmt::format(
        "{} must be 1-128 letters, digits, '.', '_' or '-' (not starting with '.' or '-'), "
        "got {}",
        field, Quote(value)));
  }
  return absl::OkStatus();
}

absl::Status ValidateFinite(std::string_view field, double value) {
  if (!std::isfinite(value)) {
    return absl::InvalidArgumentError(
        fmt::format("{} must be a finite number, got {}", field, value));
  }
  return absl::OkStatus();
}

absl::Status ValidateVec2(std::string_view field, const v1::Vec2& v) {
  absl::Status x = ValidateFinite(fmt::format("{}.x", field), v.x());
  if (!x.ok()) return x;
  return ValidateFinite(fmt::format("{}.y", field), v.y());
}

}  // namespace foothold::server
