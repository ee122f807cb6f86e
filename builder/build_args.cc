#include "builder/build_args.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <tuple>
#include <utility>

#include "text/numbers.h"
#include "text/quote.h"

namespace foothold::builder {
namespace {

// "I/N" with 0 <= I < N <= 1024.
absl::StatusOr<std::pair<int, int>> ParseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  int i = -1, n = -1;
  if (slash != std::string::npos) {
    const char* end = text.data() + text.size();
    auto a = std::from_chars(text.data(), text.data() + slash, i);
    auto b = std::from_chars(text.data() + slash + 1, end, n);
    if (a.ec != std::errc() || a.ptr != text.data() + slash || b.ec != std::errc() || b.ptr != end)
      i = n = -1;
  }
  if (i < 0 || n < 1 || i >= n || n > 1024) {
    return absl::InvalidArgumentError("--shard takes I/N with 0 <= I < N <= 1024, got '" + text +
                                      "'");
  }
  return std::pair{i, n};
}

const std::map<std::string, std::set<std::string>>& KindFlags() {
  static const std::map<std::string, std::set<std::string>> flags = {
      {"recovery",
       {"urdf", "contacts", "surface", "step", "coarsest-step", "seed", "build-limit",
        "stability-margin", "out", "name", "shard"}},
      {"merge", {"out"}},
      {"kstep", {"surface", "ds", "theta-max", "goal", "out", "name"}}};
  return flags;
}

// Fills the kind's parameters from the flags (given once each, except --build-limit).
absl::Status FillSpec(const std::multimap<std::string, std::string>& flags, BuildArgs& a) {
  auto one = [&](const char* f) { return flags.find(f)->second; };
  if (a.kind == "recovery") {
    v1::RecoveryParams* p = a.spec.mutable_recovery();
    if (flags.count("step")) {
      absl::StatusOr<double> v = ParseNumber("--step", one("step"));
      if (!v.ok()) return v.status();
      p->set_lattice_step(*v);
    }
    if (flags.count("coarsest-step")) {
      absl::StatusOr<double> v = ParseNumber("--coarsest-step", one("coarsest-step"));
      if (!v.ok()) return v.status();
      p->set_coarsest_step(*v);
    }
    if (flags.count("stability-margin")) {
      absl::StatusOr<double> v = ParseNumber("--stability-margin", one("stability-margin"));
      if (!v.ok()) return v.status();
      p->set_stability_margin(*v);
    }
    if (flags.count("seed")) {
      absl::StatusOr<std::uint64_t> seed =
          ParseInteger<std::uint64_t>("--seed", one("seed"), 0, UINT64_MAX);
      if (!seed.ok()) return seed.status();
      p->set_seed(*seed);
    }
    auto [lo, hi] = flags.equal_range("build-limit");
    for (auto it = lo; it != hi; ++it) {
      const std::size_t eq = it->second.find('=');
      if (eq == std::string::npos || eq == 0) {
        return absl::InvalidArgumentError("--build-limit takes JOINT=NM, got '" + it->second + "'");
      }
      absl::StatusOr<double> v =
          ParseNumber("--build-limit " + it->second.substr(0, eq), it->second.substr(eq + 1));
      if (!v.ok()) return v.status();
      (*p->mutable_build_limits())[it->second.substr(0, eq)] = *v;
    }
    return absl::OkStatus();
  }
  v1::KStepParams* k = a.spec.mutable_kstep();
  absl::StatusOr<double> ds = ParseNumber("--ds", one("ds"));
  if (!ds.ok()) return ds.status();
  k->set_ds(*ds);
  if (flags.count("theta-max")) {
    absl::StatusOr<double> t = ParseNumber("--theta-max", one("theta-max"));
    if (!t.ok()) return t.status();
    k->set_theta_max_deg(*t);
  }
  absl::StatusOr<std::vector<double>> goal = ParseTuple("--goal", one("goal"), 3);
  if (!goal.ok()) return goal.status();
  k->mutable_goal()->mutable_center()->set_x((*goal)[0]);
  k->mutable_goal()->mutable_center()->set_y((*goal)[1]);
  k->mutable_goal()->set_radius((*goal)[2]);
  return absl::OkStatus();
}

}  // namespace

const char kUsage[] =
    R"(usage: foothold-build recovery --urdf F.urdf --contacts F.json --surface F.json --out MAP.fhm
                        [--step M] [--coarsest-step M] [--seed N] [--build-limit JOINT=NM ...]
                        [--stability-margin M] [--name NAME] [--shard I/N]
       foothold-build merge SHARD.fhs ... --out MAP.fhm
       foothold-build kstep --surface F.json --ds D [--theta-max DEG] --goal X,Y,R --out MAP.fhm [--name NAME]

--shard I/N builds shard I (0 <= I < N) of a recovery map split N ways, and writes a build
shard (--out shard-I.fhs): the contact states are dealt to the shards, largest first to the
least loaded, so every shard of one build holds a fixed, disjoint set of states. `merge` checks
that the shards belong to one build (same inputs and parameters, the same N, every index once),
finishes the map and writes the artifact: the same map as a one-process build, byte for byte.

Builds a map without a daemon and writes it as a map artifact (`foothold maps import MAP.fhm`
loads it into any footholdd). Parameters are checked exactly as footholdd checks them; the same
inputs give the same map bytes as `foothold maps build`. Progress goes to stderr on a terminal
(--quiet: never). SIGTERM or SIGINT stops the build and writes nothing. Exit code 0 when
written, 1 when the build failed or was stopped, 2 for a bad command line or input file.
)";

namespace {

// CLI11's refusal as one line naming the flag: an unknown kind, flag or word; a flag left
// without its value ("--out: 1 required TEXT missing" in CLI11's words).
absl::Status CommandLineError(const CLI::App& app, const std::string& kind,
                              const std::string& first_word, const CLI::ParseError& e) {
  if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {
    if (kind.empty()) {
      return absl::InvalidArgumentError("unknown kind " + QuoteText(first_word) +
                                        ": recovery, kstep or merge (see --help)");
    }
    const std::vector<std::string> extras = app.remaining(true);
    // A flag rather than the word after it ("--shard 0/3": both are left over).
    auto flag = std::find_if(extras.begin(), extras.end(),
                             [](const std::string& a) { return a.rfind("--", 0) == 0; });
    const std::string first = flag != extras.end() ? *flag : extras.empty() ? "" : extras.front();
    if (first.rfind("--", 0) == 0) {
      return absl::InvalidArgumentError("unknown option " +
                                        QuoteText(first.substr(0, first.find('='))) + " for " +
                                        kind + " (see --help)");
    }
    return absl::InvalidArgumentError("unexpected argument " + QuoteText(first));
  }
  const std::string what = e.what();
  if (e.get_name() == "ArgumentMismatch" && what.find(" missing") != std::string::npos) {
    return absl::InvalidArgumentError(what.substr(0, what.find(": ")) + " needs a value");
  }
  return absl::InvalidArgumentError(what);
}

// The flags given to the kind's command, each once but --build-limit.
absl::StatusOr<std::multimap<std::string, std::string>> GivenFlags(
    const CLI::App& command, const std::set<std::string>& names) {
  std::multimap<std::string, std::string> flags;
  for (const std::string& flag : names) {
    const CLI::Option* option = command.get_option("--" + flag);
    if (flag != "build-limit" && option->count() > 1) {
      return absl::InvalidArgumentError("--" + flag + " is given twice");
    }
    for (const std::string& value : option->results()) flags.emplace(flag, value);
  }
  return flags;
}

}  // namespace

absl::StatusOr<BuildArgs> ParseBuildArgs(const std::vector<std::string>& args) {
  BuildArgs a;
  if (args.empty())
    return absl::InvalidArgumentError("give a kind: recovery, kstep or merge (see --help)");
  CLI::App app{"foothold-build"};
  app.set_help_flag();  // kUsage is the help
  app.add_flag("-h,--help", a.help);
  app.require_subcommand(0, 1);
  std::map<std::string, CLI::App*> commands;
  for (const auto& [kind, names] : KindFlags()) {
    CLI::App* command = app.add_subcommand(kind)->fallthrough();
    for (const std::string& flag : names) {
      command->add_option("--" + flag)->allow_extra_args(false)->take_all();
    }
    command->add_flag("--quiet", a.quiet);
    if (kind == "merge") command->add_option("shards", a.shard_paths);
    commands[kind] = command;
  }
  try {
    app.parse(std::vector<std::string>(args.rbegin(), args.rend()));  // CLI11 takes them reversed
  } catch (const CLI::ParseError& e) {
    if (a.help) return a;
    for (const auto& [kind, command] : commands) {
      if (command->parsed()) a.kind = kind;
    }
    return CommandLineError(app, a.kind, args.front(), e);
  }
  if (a.help) return a;
  for (const auto& [kind, command] : commands) {
    if (command->parsed()) a.kind = kind;
  }
  if (a.kind.empty()) {
    return absl::InvalidArgumentError("give a kind: recovery, kstep or merge (see --help)");
  }
  absl::StatusOr<std::multimap<std::string, std::string>> given =
      GivenFlags(*commands.at(a.kind), KindFlags().at(a.kind));
  if (!given.ok()) return given.status();
  const std::multimap<std::string, std::string>& flags = *given;
  const std::vector<std::string> required =
      a.kind == "recovery" ? std::vector<std::string>{"urdf", "contacts", "surface", "out"}
      : a.kind == "kstep"  ? std::vector<std::string>{"surface", "ds", "goal", "out"}
                           : std::vector<std::string>{"out"};
  for (const std::string& r : required) {
    if (!flags.count(r)) return absl::InvalidArgumentError("--" + r + " is required (see --help)");
  }
  auto get = [&](const char* f) { return flags.count(f) ? flags.find(f)->second : std::string(); };
  a.urdf_path = get("urdf");
  a.contacts_path = get("contacts");
  a.surface_path = get("surface");
  a.out_path = get("out");
  a.name = flags.count("name") ? get("name") : std::filesystem::path(a.out_path).stem().string();
  if (a.kind == "merge") {
    if (a.shard_paths.empty())
      return absl::InvalidArgumentError("merge needs the shard files (see --help)");
    return a;
  }
  if (flags.count("shard")) {
    absl::StatusOr<std::pair<int, int>> shard = ParseShard(get("shard"));
    if (!shard.ok()) return shard.status();
    std::tie(a.shard, a.num_shards) = *shard;
  }
  if (absl::Status st = FillSpec(flags, a); !st.ok()) return st;
  return a;
}

}  // namespace foothold::builder
