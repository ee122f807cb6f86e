// The foothold command line (CLI11): global flags anywhere, a command of one or two words
// ("health", "maps show"), then its positionals and flags in any order (`--flag value` or
// `--flag=value`; `--` ends the flags). Refusals are one line that names the flag or command.
#ifndef FOOTHOLD_CLIENT_CLI_COMMAND_LINE_H_
#define FOOTHOLD_CLIENT_CLI_COMMAND_LINE_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "args.h"

namespace foothold::cli {

struct CommandLine {
  std::string command;  // "maps show"; empty when none was given
  // The command's positionals (its words stripped off) and every flag given, global ones too.
  Args args;
  bool help = false;  // --help anywhere
};

// `argv` without the program name. INVALID_ARGUMENT: "unknown command 'maps frob'", "unknown
// option --bogus", "--start needs a value", "--timeout is given more than once".
absl::StatusOr<CommandLine> ParseCommandLine(const std::vector<std::string>& argv);

}  // namespace foothold::cli

#endif  // FOOTHOLD_CLIENT_CLI_COMMAND_LINE_H_
