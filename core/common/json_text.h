// Parsing JSON that people write (surfaces, contact sidecars): a failure says where ("at line
// 3, column 14: ..."), names NaN and Infinity, which people write and JSON cannot spell, and
// refuses a key given twice in one object, whose first value nlohmann would drop without a
// word. The CLI keeps its own copy (client/cli/json_text.h) because it links only the proto.
#ifndef FOOTHOLD_CORE_COMMON_JSON_TEXT_H_
#define FOOTHOLD_CORE_COMMON_JSON_TEXT_H_

#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "absl/status/statusor.h"
#include "core/common/quote.h"

namespace foothold {
namespace json_text_internal {

struct DuplicateKey {
  std::string key;
};

// nlohmann's message after its "[json.exception.*] " tag, from " at line" when it has one.
inline std::string Reason(const nlohmann::json::exception& e) {
  std::string what = e.what();
  if (const std::size_t at = what.find(" at line "); at != std::string::npos) return what.substr(at + 1);
  if (const std::size_t tag = what.find("] "); tag != std::string::npos) return what.substr(tag + 2);
  return what;
}

inline bool NearNonFinite(std::string_view text, std::size_t byte) {
  for (std::string_view word : {"NaN", "nan", "Infinity", "inf"}) {
    const std::size_t from = byte >= word.size() ? byte - word.size() + 1 : 0;
    if (text.substr(from, 2 * word.size()).find(word) != std::string_view::npos) return true;
  }
  return false;
}

}  // namespace json_text_internal

// The document, or INVALID_ARGUMENT with a message that reads after "<what> is ": "not valid
// JSON: at line ..." or "ambiguous JSON: the key \"k\" appears twice in one object".
inline absl::StatusOr<nlohmann::json> ParseJsonText(std::string_view text) {
  namespace internal = json_text_internal;
  std::vector<std::set<std::string>> keys;  // per open object
  auto once = [&keys](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    if (event == Event::object_start) keys.emplace_back();
    if (event == Event::object_end) keys.pop_back();
    if (event == Event::key && !keys.back().insert(parsed.get<std::string>()).second) {
      throw internal::DuplicateKey{parsed.get<std::string>()};
    }
    return true;
  };
  try {
    return nlohmann::json::parse(text.begin(), text.end(), once);
  } catch (const internal::DuplicateKey& d) {
    return absl::InvalidArgumentError("ambiguous JSON: the key " + QuoteText(d.key) +
                                      " appears twice in one object (give it once)");
  } catch (const nlohmann::json::parse_error& e) {
    std::string message = "not valid JSON: " + internal::Reason(e);
    if (internal::NearNonFinite(text, e.byte > 0 ? e.byte - 1 : 0)) {
      message += " (NaN and Infinity are not JSON numbers: give finite values)";
    }
    return absl::InvalidArgumentError(message);
  } catch (const nlohmann::json::exception& e) {  // out_of_range: a number no double holds (1e400)
    return absl::InvalidArgumentError("not valid JSON: " + internal::Reason(e));
  }
}

}  // namespace foothold

#endif  // FOOTHOLD_CORE_COMMON_JSON_TEXT_H_
