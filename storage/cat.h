// Cat(...): string concatenation for error messages. Debian's Abseil is built with its own
// absl::string_view (not std::string_view), so absl::StrCat does not take std::string_view.
#ifndef FOOTHOLD_STORAGE_CAT_H_
#define FOOTHOLD_STORAGE_CAT_H_

#include <string>
#include <string_view>
#include <type_traits>

#include "absl/strings/string_view.h"

namespace foothold::storage {

namespace cat_internal {
inline void Append(std::string& out, std::string_view s) { out.append(s); }
inline void Append(std::string& out, const char* s) { out.append(s); }
inline void Append(std::string& out, const std::string& s) { out.append(s); }
inline void Append(std::string& out, absl::string_view s) { out.append(s.data(), s.size()); }
template <typename T, typename = std::enable_if_t<std::is_arithmetic_v<T>>>
void Append(std::string& out, T value) {
  out.append(std::to_string(value));
}
}  // namespace cat_internal

template <typename... Args>
std::string Cat(const Args&... args) {
  std::string out;
  (cat_internal::Append(out, args), ...);
  return out;
}

}  // namespace foothold::storage

#endif  // FOOTHOLD_STORAGE_CAT_H_
