// Parsing JSON typed by people (configuration files, batch lines): a failure says where
// ("at line 3, column 14: ..."), names NaN and Infinity, which people write and JSON cannot
// spell, and refuses a key given twice in one object (nlohmann would keep the last without a
// word). The same code as the server's inputs (core/common/json_text.h, header-only).
#ifndef FOOTHOLD_CLIENT_CLI_JSON_TEXT_H_
#define FOOTHOLD_CLIENT_CLI_JSON_TEXT_H_

#include <nlohmann/json.hpp>
#include <string_view>

#include "absl/status/statusor.h"

namespace foothold::cli {

// The document, or INVALID_ARGUMENT with a message that reads after "<what> is ": "not valid
// JSON: at line ..." or "ambiguous JSON: the key \"k\" appears twice in one object".
absl::StatusOr<nlohmann::json> ParseJsonText(std::string_view text);

}  // namespace foothold::cli

#endif  // FOOTHOLD_CLIENT_CLI_JSON_TEXT_H_
