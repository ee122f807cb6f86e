#include "command_line.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <map>
#include <memory>
#include <set>

#include "text/quote.h"

namespace foothold::cli {
namespace {

// The flags a command accepts: the union over its variants (`plan` on each kind of map, `maps
// build` of each kind); a variant refuses the others' itself (Args::CheckKnown).
struct CommandFlags {
  const char* command;
  std::vector<const char*> values;    // take one value each
  std::vector<const char*> switches;  // take none
};

const std::vector<CommandFlags>& Commands() {
  static const std::vector<CommandFlags> commands = {
      {"health", {}, {}},
      {"surfaces add", {"name"}, {}},
      {"surfaces list", {}, {}},
      {"robots add", {"contacts"}, {}},
      {"robots list", {}, {}},
      {"maps build",
       {"kind", "surface", "name", "ds", "theta-max", "goal", "robot", "step", "coarsest-step",
        "seed", "build-limit", "stability-margin", "speed-bins", "speed-min", "speed-max", "dv-max",
        "gravity"},
       {"detach"}},
      {"maps list", {}, {}},
      {"maps show", {}, {}},
      {"maps delete", {}, {}},
      {"maps cancel", {}, {}},
      {"maps export", {"file"}, {}},
      {"maps import", {"name"}, {}},
      {"maps render", {"svg", "html"}, {}},
      {"plan",
       {"map", "start", "direction", "velocity", "goal", "torque-limit", "resolution",
        "upright-tolerance", "stability-margin", "settle-tolerance", "svg", "html"},
       {"simulate", "grow", "no-grow"}},
      {"simulate", {"map", "plan", "svg", "html"}, {}},
      {"plan-batch", {"map"}, {}},
  };
  return commands;
}

const CommandFlags kGlobal = {
    "", {"server", "timeout", "token", "tls-ca", "load-balancing"}, {"json", "help"}};
// Flags that collect every value; any other given twice is a mistake (which one was meant?).
const std::set<std::string> kRepeatable = {"torque-limit", "build-limit"};

// "--name" as typed when it is a plain short word, else quoted bounded (it is user text).
std::string Flag(const std::string& dashed) {
  const bool plain = dashed.size() <= 42 && std::all_of(dashed.begin(), dashed.end(), [](char c) {
                       return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
                     });
  return plain ? dashed : QuoteText(dashed);
}

// An argument CLI11 did not take: a flag no command here knows, or words that name no command.
// `extras` in command-line order.
absl::Status Unexpected(const std::vector<std::string>& extras, const std::string& group) {
  for (const std::string& a : extras) {
    if (a.rfind("--", 0) == 0) {
      return absl::InvalidArgumentError("unknown option " + Flag(a.substr(0, a.find('='))));
    }
    if (a.size() > 1 && a[0] == '-') {
      return absl::InvalidArgumentError("unknown option " + QuoteText(a) +
                                        " (options start with --)");
    }
  }
  std::string words = group;
  for (std::size_t i = 0; i < extras.size() && i < (group.empty() ? 2u : 1u); ++i) {
    words += (words.empty() ? "" : " ") + extras[i];
  }
  return absl::InvalidArgumentError("unknown command " + QuoteText(words) +
                                    " (see foothold --help)");
}

// CLI11 says "--start: 1 required TEXT missing" for a flag left without its value.
absl::Status Refusal(const CLI::ParseError& e) {
  const std::string what = e.what();
  if (e.get_name() == "ArgumentMismatch" && what.find(" missing") != std::string::npos) {
    return absl::InvalidArgumentError(what.substr(0, what.find(": ")) + " needs a value");
  }
  return absl::InvalidArgumentError(BoundMessage(what));
}

// CLI11's leftovers sorted as they stood on the command line.
std::vector<std::string> InArgvOrder(std::vector<std::string> extras,
                                     const std::vector<std::string>& argv) {
  auto place = [&argv](const std::string& a) {
    return std::find(argv.begin(), argv.end(), a) - argv.begin();
  };
  std::stable_sort(extras.begin(), extras.end(),
                   [&](const std::string& a, const std::string& b) { return place(a) < place(b); });
  return extras;
}

class Parser {
 public:
  Parser() {
    root_.set_help_flag();  // --help is ours: it prints the whole usage (main.cc)
    root_.require_subcommand(0, 1);
    Declare(root_, kGlobal);
    for (const CommandFlags& c : Commands()) {
      const std::string words = c.command;
      const std::size_t space = words.find(' ');
      CLI::App* parent = &root_;
      if (space != std::string::npos) {
        CLI::App*& group = groups_[words.substr(0, space)];
        if (group == nullptr) {
          group = root_.add_subcommand(words.substr(0, space));
          group->fallthrough()->require_subcommand(0, 1);
        }
        parent = group;
      }
      CLI::App* leaf =
          parent->add_subcommand(words.substr(space == std::string::npos ? 0 : space + 1));
      leaf->fallthrough();
      leaf->add_option("positionals", positionals_[c.command]);
      Declare(*leaf, c);
      leaves_[c.command] = {leaf, &c};
    }
  }

  absl::StatusOr<CommandLine> Parse(const std::vector<std::string>& argv) {
    try {
      root_.parse(
          std::vector<std::string>(argv.rbegin(), argv.rend()));  // CLI11 takes them reversed
    } catch (const CLI::ExtrasError&) {
      if (HelpGiven()) return CommandLine{.help = true};
      return Unexpected(InArgvOrder(root_.remaining(true), argv), ParsedGroup());
    } catch (const CLI::ParseError& e) {
      if (HelpGiven()) return CommandLine{.help = true};
      return Refusal(e);
    }
    CommandLine line;
    line.help = HelpGiven();
    std::map<std::string, std::vector<std::string>> flags;
    if (absl::Status st = Collect(root_, kGlobal, flags); !st.ok()) return st;
    for (const auto& [command, leaf] : leaves_) {
      if (!leaf.first->parsed()) continue;
      line.command = command;
      if (absl::Status st = Collect(*leaf.first, *leaf.second, flags); !st.ok()) return st;
    }
    if (line.command.empty() && !line.help && !ParsedGroup().empty()) {
      return absl::InvalidArgumentError("unknown command " + QuoteText(ParsedGroup()) +
                                        " (see foothold --help)");
    }
    line.args = Args(line.command.empty() ? std::vector<std::string>{} : positionals_[line.command],
                     std::move(flags));
    return line;
  }

 private:
  static void Declare(CLI::App& app, const CommandFlags& c) {
    for (const char* v : c.values) {
      // One value per occurrence (`--start -1,2 NAME` leaves NAME alone), every occurrence kept.
      app.add_option(std::string("--") + v)->allow_extra_args(false)->take_all();
    }
    for (const char* s : c.switches) app.add_flag(std::string("--") + s);
  }

  // The flags of `c` that were given, into `flags`; a flag given twice that does not collect
  // its values is refused.
  static absl::Status Collect(const CLI::App& app, const CommandFlags& c,
                              std::map<std::string, std::vector<std::string>>& flags) {
    auto given = [&](const char* name, bool takes_value) -> absl::Status {
      const CLI::Option* opt = app.get_option(std::string("--") + name);
      if (opt->count() == 0) return absl::OkStatus();
      if (opt->count() > 1 && !kRepeatable.count(name)) {
        return absl::InvalidArgumentError(std::string("--") + name + " is given more than once");
      }
      flags[name] = takes_value ? opt->results() : std::vector<std::string>{""};
      return absl::OkStatus();
    };
    for (const char* v : c.values) {
      if (absl::Status st = given(v, true); !st.ok()) return st;
    }
    for (const char* s : c.switches) {
      if (absl::Status st = given(s, false); !st.ok()) return st;
    }
    return absl::OkStatus();
  }

  bool HelpGiven() const { return root_.get_option("--help")->count() > 0; }

  // "maps" when `foothold maps ...` chose no command of the group.
  std::string ParsedGroup() const {
    for (const auto& [name, group] : groups_) {
      if (group->parsed()) return name;
    }
    return "";
  }

  CLI::App root_{"foothold"};
  std::map<std::string, CLI::App*> groups_;
  std::map<std::string, std::pair<CLI::App*, const CommandFlags*>> leaves_;
  std::map<std::string, std::vector<std::string>> positionals_;
};

}  // namespace

absl::StatusOr<CommandLine> ParseCommandLine(const std::vector<std::string>& argv) {
  return Parser().Parse(argv);
}

}  // namespace foothold::cli
