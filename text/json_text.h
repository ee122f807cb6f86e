// Parsing JSON that people write (surfaces, contact sidecars): a failure says where ("at line
// 3, column 14: ..."), names NaN and Infinity, which people write and JSON cannot spell, and
// refuses a key given twice in one object, whose first value nlohmann would drop without a
// word. Header-only: the CLI uses it too (client/cli/json_text.h), and links only the proto.
#ifndef FOOTHOLD_TEXT_JSON_TEXT_H_
#define FOOTHOLD_TEXT_JSON_TEXT_H_

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "text/quote.h"

namespace foothold {
namespace json_text_internal {

struct DuplicateKey {
  std::string key;
};

// nlohmann's "last read: '<token>'" holds the whole token it stopped in (a string of a
// megabyte, say): that token is cut like any user text (QuoteText's length).
inline std::string BoundLastRead(std::string what) {
  static constexpr std::string_view kLastRead = "last read: '";
  const std::size_t from = what.find(kLastRead);
  if (from == std::string::npos) return what;
  const std::size_t begin = from + kLastRead.size();
  // The token may hold quotes, even "'; expected", itself: its end is the last one.
  const std::size_t end = what.rfind("'; expected");
  const std::size_t stop = end != std::string::npos && end >= begin ? end : what.rfind('\'');
  if (stop == std::string::npos || stop < begin || stop - begin <= kQuoteMaxChars) return what;
  const std::string_view token = std::string_view(what).substr(begin, stop - begin);
  std::size_t cut = 0;
  for (std::size_t shown = 0; cut < token.size() && shown < kQuoteMaxChars; ++shown) {
    const std::size_t n = quote_internal::Utf8Length(token, cut);
    cut += n == 0 ? 1 : n;
  }
  std::string bounded = what.substr(0, begin) + std::string(token.substr(0, cut)) + "...' (" +
                        std::to_string(token.size()) + " bytes)";
  return bounded + what.substr(stop + 1);
}

// nlohmann's message after its "[json.exception.*] " tag, from " at line" when it has one.
// Bounded whatever the token held (a message of nlohmann's own is far shorter).
inline std::string Reason(const nlohmann::json::exception& e) {
  std::string what = BoundLastRead(e.what());
  if (const std::size_t at = what.find(" at line "); at != std::string::npos) {
    what = what.substr(at + 1);
  } else if (const std::size_t tag = what.find("] "); tag != std::string::npos) {
    what = what.substr(tag + 2);
  }
  return BoundMessage(what, 512);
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

#endif  // FOOTHOLD_TEXT_JSON_TEXT_H_
