// Parsing JSON typed by people (configuration files, batch lines): a failure says where
// ("at line 3, column 14: ...") and names NaN and Infinity, which people write and JSON cannot
// spell. The core's surface parser does the same on the server; the client keeps its own copy
// because it links only the proto.
#ifndef FOOTHOLD_CLIENT_CLI_JSON_TEXT_H_
#define FOOTHOLD_CLIENT_CLI_JSON_TEXT_H_

#include <string_view>

#include <nlohmann/json.hpp>

#include "absl/status/statusor.h"

namespace foothold::cli {

// The document, or INVALID_ARGUMENT with where and why it is not JSON (the message starts
// with "not valid JSON").
absl::StatusOr<nlohmann::json> ParseJsonText(std::string_view text);

}  // namespace foothold::cli

#endif  // FOOTHOLD_CLIENT_CLI_JSON_TEXT_H_
