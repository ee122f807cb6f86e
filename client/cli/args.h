// The arguments of one foothold command as the command line gave them (command_line.h parses
// them): its positionals after the command's words, and every flag given with its values.
#ifndef FOOTHOLD_CLIENT_CLI_ARGS_H_
#define FOOTHOLD_CLIENT_CLI_ARGS_H_

#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "text/numbers.h"  // ParseNumber, ParseTuple: what the commands read their numbers with

namespace foothold::cli {

class Args {
 public:
  Args() = default;
  // `flags`: flag name (without "--") -> its values in order; a switch has one empty value.
  Args(std::vector<std::string> positionals, std::map<std::string, std::vector<std::string>> flags)
      : positionals_(std::move(positionals)), flags_(std::move(flags)) {}

  const std::vector<std::string>& positionals() const { return positionals_; }
  bool Has(const std::string& flag) const { return flags_.count(flag) > 0; }
  // The value of a flag given (the last when repeated).
  std::optional<std::string> Get(const std::string& flag) const;
  // Every value of a flag given more than once, in order.
  std::vector<std::string> GetAll(const std::string& flag) const;
  // A flag given that is not in `known` ("unknown option --goal"): a command whose variants take
  // different flags (plan on a kstep or a recovery map) checks the variant's own.
  absl::Status CheckKnown(const std::set<std::string>& known) const;

 private:
  std::vector<std::string> positionals_;
  std::map<std::string, std::vector<std::string>> flags_;
};

}  // namespace foothold::cli

#endif  // FOOTHOLD_CLIENT_CLI_ARGS_H_
