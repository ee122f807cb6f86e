// Files the CLI writes (pictures): checked before any RPC so a bad path fails at once, and
// written whole or not at all (a temporary file beside it, renamed over it).
#ifndef FOOTHOLD_CLIENT_CLI_OUTPUT_FILE_H_
#define FOOTHOLD_CLIENT_CLI_OUTPUT_FILE_H_

#include <string>

#include "absl/status/status.h"

namespace foothold::cli {

// OK when `path` can be created or replaced: not empty, not a directory, in an existing
// writable directory. The message names `flag` and the path.
absl::Status CheckOutputFile(const std::string& flag, const std::string& path);

absl::Status WriteOutputFile(const std::string& flag, const std::string& path,
                             const std::string& content);

}  // namespace foothold::cli

#endif  // FOOTHOLD_CLIENT_CLI_OUTPUT_FILE_H_
