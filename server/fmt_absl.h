// Lets fmt/spdlog print absl::string_view (Debian's Abseil has its own string_view type,
// which is what absl::Status::message() returns).
#ifndef FOOTHOLD_SERVER_FMT_ABSL_H_
#define FOOTHOLD_SERVER_FMT_ABSL_H_

#include <fmt/format.h>

#include "absl/strings/string_view.h"

template <>
struct fmt::formatter<absl::string_view> : fmt::formatter<fmt::string_view> {
  template <typename FormatContext>
  auto format(absl::string_view s, FormatContext& ctx) const {
    return fmt::formatter<fmt::string_view>::format(fmt::string_view(s.data(), s.size()), ctx);
  }
};

#endif  // FOOTHOLD_SERVER_FMT_ABSL_H_
