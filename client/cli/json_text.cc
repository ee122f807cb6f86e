#include "json_text.h"
#include "core/common/quote.h"

#include <set>
#include <string>
#include <vector>

namespace foothold::cli {
namespace {

// nlohmann's message after its "[json.exception.*] " tag, from " at line" when it has one.
std::string Reason(const nlohmann::json::exception& e) {
  std::string what = e.what();
  if (const std::size_t at = what.find(" at line "); at != std::string::npos) return what.substr(at + 1);
  if (const std::size_t tag = what.find("] "); tag != std::string::npos) return what.substr(tag + 2);
  return what;
}

bool NearNonFinite(std::string_view text, std::size_t byte) {
  for (std::string_view word : {"NaN", "nan", "Infinity", "inf"}) {
    const std::size_t from = byte >= word.size() ? byte - word.size() + 1 : 0;
    if (text.substr(from, 2 * word.size()).find(word) != std::string_view::npos) return true;
  }
  return false;
}

struct DuplicateKey {
  std::string key;
};

}  // namespace

absl::StatusOr<nlohmann::json> ParseJsonText(std::string_view text) {
  std::vector<std::set<std::string>> keys;  // per open object
  auto once = [&keys](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    if (event == Event::object_start) keys.emplace_back();
    if (event == Event::object_end) keys.pop_back();
    if (event == Event::key && !keys.back().insert(parsed.get<std::string>()).second) {
      throw DuplicateKey{parsed.get<std::string>()};
    }
    return true;
  };
  try {
    return nlohmann::json::parse(text.begin(), text.end(), once);
  } catch (const DuplicateKey& d) {
    return absl::InvalidArgumentError("ambiguous JSON: the key " + QuoteText(d.key) +
                                      " appears twice in one object (give it once)");
  } catch (const nlohmann::json::parse_error& e) {
    std::string message = "not valid JSON: " + Reason(e);
    if (NearNonFinite(text, e.byte > 0 ? e.byte - 1 : 0)) {
      message += " (NaN and Infinity are not JSON numbers: give finite values)";
    }
    return absl::InvalidArgumentError(message);
  } catch (const nlohmann::json::exception& e) {
    return absl::InvalidArgumentError("not valid JSON: " + Reason(e));
  }
}

}  // namespace foothold::cli
