// Command-line arguments of the foothold CLI: positionals and --flags in any order
// (`--flag value` or `--flag=value`), plus strict number and tuple parsing.
#ifndef FOOTHOLD_CLIENT_CLI_ARGS_H_
#define FOOTHOLD_CLIENT_CLI_ARGS_H_

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace foothold::cli {

class Args {
 public:
  // `boolean_flags` take no value.
  static absl::StatusOr<Args> Parse(const std::vector<std::string>& argv,
                                    const std::set<std::string>& boolean_flags);

  const std::vector<std::string>& positionals() const { return positionals_; }
  // The same arguments without the first `n` positionals (the command's words).
  Args Shifted(std::size_t n) const;
  bool Has(const std::string& flag) const { return flags_.count(flag) > 0; }
  std::optional<std::string> Get(const std::string& flag) const;
  // Every value of a flag given more than once, in order (Get gives the last).
  std::vector<std::string> GetAll(const std::string& flag) const;
  // Flags given that are not in `known`: each command calls this to reject typos. It also
  // reports a last flag left without its value.
  absl::Status CheckKnown(const std::set<std::string>& known) const;

 private:
  std::string dangling_;  // a last --flag with no value after it
  std::vector<std::string> positionals_;
  std::map<std::string, std::string> flags_;
  std::map<std::string, std::vector<std::string>> all_;
};

// A finite number, the whole text ("1e3", "-2.5"); the message names `what`.
absl::StatusOr<double> ParseNumber(const std::string& what, const std::string& text);
// Exactly `n` comma-separated finite numbers ("X,Y", "X,Y,R").
absl::StatusOr<std::vector<double>> ParseTuple(const std::string& what, const std::string& text,
                                               std::size_t n);

}  // namespace foothold::cli

#endif  // FOOTHOLD_CLIENT_CLI_ARGS_H_
