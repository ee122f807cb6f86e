// Checks on text and files before they go on the wire: protobuf strings must be UTF-8 (it
// rejects anything else with an unhelpful error), and a path must name a readable file.
#ifndef FOOTHOLD_CLIENT_CLI_TEXT_H_
#define FOOTHOLD_CLIENT_CLI_TEXT_H_

#include <string>
#include <string_view>

#include "absl/status/status.h"

namespace foothold::cli {

bool IsUtf8(std::string_view text);

// A path in a message: quoted (core/common/quote.h), up to kMaxPathChars characters of it.
inline constexpr std::size_t kMaxPathChars = 200;
std::string QuotePath(const std::string& path);

// OK if `path` is a regular file (or something readable like a pipe) we can open; otherwise
// NotFound / InvalidArgument naming the path ("... is a directory").
absl::Status CheckInputFile(const std::string& path);

}  // namespace foothold::cli

#endif  // FOOTHOLD_CLIENT_CLI_TEXT_H_
