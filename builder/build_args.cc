#include "builder/build_args.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <tuple>
#include <utility>

namespace foothold::builder {
namespace {

absl::StatusOr<double> Number(const std::string& flag, const std::string& text) {
  double v = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(v)) {
    return absl::InvalidArgumentError(flag + " must be a finite number, got '" + text + "'");
  }
  return v;
}

absl::StatusOr<std::vector<double>> Tuple(const std::string& flag, const std::string& text,
                                          std::size_t n) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    absl::StatusOr<double> v = Number(flag, text.substr(start, comma - start));
    if (!v.ok()) return v.status();
    out.push_back(*v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (out.size() != n) {
    return absl::InvalidArgumentError(flag + " takes " + std::to_string(n) +
                                      " comma-separated numbers, got '" + text + "'");
  }
  return out;
}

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
       {"urdf", "contacts", "surface", "step", "seed", "build-limit", "stability-margin", "out",
        "name", "shard"}},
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
      absl::StatusOr<double> v = Number("--step", one("step"));
      if (!v.ok()) return v.status();
      p->set_lattice_step(*v);
    }
    if (flags.count("stability-margin")) {
      absl::StatusOr<double> v = Number("--stability-margin", one("stability-margin"));
      if (!v.ok()) return v.status();
      p->set_stability_margin(*v);
    }
    if (flags.count("seed")) {
      const std::string s = one("seed");
      std::uint64_t seed = 0;
      auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), seed);
      if (s.empty() || ec != std::errc() || ptr != s.data() + s.size()) {
        return absl::InvalidArgumentError("--seed must be a whole number >= 0, got '" + s + "'");
      }
      p->set_seed(seed);
    }
    auto [lo, hi] = flags.equal_range("build-limit");
    for (auto it = lo; it != hi; ++it) {
      const std::size_t eq = it->second.find('=');
      if (eq == std::string::npos || eq == 0) {
        return absl::InvalidArgumentError("--build-limit takes JOINT=NM, got '" + it->second + "'");
      }
      absl::StatusOr<double> v =
          Number("--build-limit " + it->second.substr(0, eq), it->second.substr(eq + 1));
      if (!v.ok()) return v.status();
      (*p->mutable_build_limits())[it->second.substr(0, eq)] = *v;
    }
    return absl::OkStatus();
  }
  v1::KStepParams* k = a.spec.mutable_kstep();
  absl::StatusOr<double> ds = Number("--ds", one("ds"));
  if (!ds.ok()) return ds.status();
  k->set_ds(*ds);
  if (flags.count("theta-max")) {
    absl::StatusOr<double> t = Number("--theta-max", one("theta-max"));
    if (!t.ok()) return t.status();
    k->set_theta_max_deg(*t);
  }
  absl::StatusOr<std::vector<double>> goal = Tuple("--goal", one("goal"), 3);
  if (!goal.ok()) return goal.status();
  k->mutable_goal()->mutable_center()->set_x((*goal)[0]);
  k->mutable_goal()->mutable_center()->set_y((*goal)[1]);
  k->mutable_goal()->set_radius((*goal)[2]);
  return absl::OkStatus();
}

}  // namespace

const char kUsage[] =
    R"(usage: foothold-build recovery --urdf F.urdf --contacts F.json --surface F.json --out MAP.fhm
                        [--step M] [--seed N] [--build-limit JOINT=NM ...] [--stability-margin M] [--name NAME]
                        [--shard I/N]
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

absl::StatusOr<BuildArgs> ParseBuildArgs(const std::vector<std::string>& args) {
  BuildArgs a;
  if (args.empty())
    return absl::InvalidArgumentError("give a kind: recovery, kstep or merge (see --help)");
  if (args[0] == "--help" || args[0] == "-h") {
    a.help = true;
    return a;
  }
  a.kind = args[0];
  auto kind = KindFlags().find(a.kind);
  if (kind == KindFlags().end()) {
    return absl::InvalidArgumentError("unknown kind '" + a.kind +
                                      "': recovery, kstep or merge (see --help)");
  }
  std::multimap<std::string, std::string> flags;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--help" || args[i] == "-h") {
      a.help = true;
      return a;
    }
    if (args[i] == "--quiet") {
      a.quiet = true;
      continue;
    }
    if (args[i].rfind("--", 0) != 0) {
      if (a.kind != "merge")
        return absl::InvalidArgumentError("unexpected argument '" + args[i] + "'");
      a.shard_paths.push_back(args[i]);
      continue;
    }
    const std::string flag = args[i].substr(2);
    if (!kind->second.count(flag)) {
      return absl::InvalidArgumentError("unknown option '--" + flag + "' for " + a.kind +
                                        " (see --help)");
    }
    if (i + 1 >= args.size()) return absl::InvalidArgumentError("--" + flag + " needs a value");
    if (flag != "build-limit" && flags.count(flag)) {
      return absl::InvalidArgumentError("--" + flag + " is given twice");
    }
    flags.emplace(flag, args[++i]);
  }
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
