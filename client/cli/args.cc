#include "args.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "core/common/quote.h"

namespace foothold::cli {

absl::StatusOr<Args> Args::Parse(const std::vector<std::string>& argv,
                                 const std::set<std::string>& boolean_flags) {
  Args args;
  bool only_positionals = false;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (only_positionals || a == "-" || a.rfind("--", 0) != 0) {
      if (!only_positionals && a.size() > 1 && a[0] == '-' && a != "-" &&
          !(std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.')) {
        return absl::InvalidArgumentError("unknown option " + QuoteText(a) +
                                          " (options start with --)");
      }
      args.positionals_.push_back(a);
      continue;
    }
    if (a == "--") {
      only_positionals = true;
      continue;
    }
    std::string name = a.substr(2);
    std::string value;
    const auto eq = name.find('=');
    if (eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      if (boolean_flags.count(name)) {
        return absl::InvalidArgumentError("--" + name + " takes no value");
      }
    } else if (!boolean_flags.count(name)) {
      if (i + 1 >= argv.size()) {
        // Reported by CheckKnown, which knows the command's flags: an unknown last flag is a
        // typo ("unknown option"), not a flag missing its value.
        if (name.empty()) return absl::InvalidArgumentError("empty option name '--'");
        args.dangling_ = name;
        continue;
      }
      value = argv[++i];
    }
    if (name.empty()) return absl::InvalidArgumentError("empty option name '--'");
    args.flags_[name] = value;
    args.all_[name].push_back(value);
  }
  return args;
}

std::vector<std::string> Args::GetAll(const std::string& flag) const {
  auto it = all_.find(flag);
  return it == all_.end() ? std::vector<std::string>{} : it->second;
}

Args Args::Shifted(std::size_t n) const {
  Args out = *this;
  out.positionals_.erase(
      out.positionals_.begin(),
      out.positionals_.begin() + static_cast<long>(std::min(n, positionals_.size())));
  return out;
}

std::optional<std::string> Args::Get(const std::string& flag) const {
  auto it = flags_.find(flag);
  if (it == flags_.end()) return std::nullopt;
  return it->second;
}

namespace {

// "--name" as typed when it is a plain short word, else quoted bounded (it is user text).
std::string Flag(const std::string& name) {
  const bool plain = name.size() <= 40 && std::all_of(name.begin(), name.end(), [](char c) {
                       return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
                     });
  return plain ? "--" + name : QuoteText("--" + name);
}

}  // namespace

absl::Status Args::CheckKnown(const std::set<std::string>& known) const {
  // Flags that collect every value; any other given twice is a mistake (which one was meant?).
  static const std::set<std::string> kRepeatable = {"torque-limit", "build-limit"};
  for (const auto& [name, value] : flags_) {
    if (!known.count(name)) return absl::InvalidArgumentError("unknown option " + Flag(name));
    if (all_.at(name).size() > 1 && !kRepeatable.count(name)) {
      return absl::InvalidArgumentError("--" + name + " is given more than once");
    }
  }
  if (!dangling_.empty()) {
    return absl::InvalidArgumentError(known.count(dangling_) ? "--" + dangling_ + " needs a value"
                                                             : "unknown option " + Flag(dangling_));
  }
  return absl::OkStatus();
}

absl::StatusOr<double> ParseNumber(const std::string& what, const std::string& text) {
  if (text.empty()) return absl::InvalidArgumentError(what + " is empty");
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  // strtod also reads hexadecimal ("0x10" is 16): people mean decimal.
  if (end != text.c_str() + text.size() || std::isspace(static_cast<unsigned char>(text[0])) ||
      text.find_first_of("xX") != std::string::npos) {
    return absl::InvalidArgumentError(what + " must be a number, got " + QuoteText(text));
  }
  if (!std::isfinite(v) || (errno == ERANGE && std::abs(v) > 1.0)) {
    return absl::InvalidArgumentError(what + " must be a finite number, got " + QuoteText(text));
  }
  if (errno == ERANGE) {  // underflow: strtod gave 0 or a denormal
    return absl::InvalidArgumentError(what + " " + QuoteText(text) +
                                      " is too close to zero to be a double (below 2.2e-308)");
  }
  return v;
}

absl::StatusOr<std::vector<double>> ParseTuple(const std::string& what, const std::string& text,
                                               std::size_t n) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto comma = text.find(',', start);
    parts.push_back(
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (parts.size() != n) {
    static const char* kShapes[] = {"", "X", "X,Y", "X,Y,R"};
    return absl::InvalidArgumentError(what + " must be " + (n < 4 ? kShapes[n] : "numbers") + " (" +
                                      std::to_string(n) + " comma-separated numbers), got " +
                                      QuoteText(text));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) {
    absl::StatusOr<double> v = ParseNumber(what + " component " + std::to_string(i + 1), parts[i]);
    if (!v.ok()) return v.status();
    out.push_back(*v);
  }
  return out;
}

}  // namespace foothold::cli
