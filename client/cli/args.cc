#include "args.h"

namespace foothold::cli {

std::optional<std::string> Args::Get(const std::string& flag) const {
  auto it = flags_.find(flag);
  if (it == flags_.end() || it->second.empty()) return std::nullopt;
  return it->second.back();
}

std::vector<std::string> Args::GetAll(const std::string& flag) const {
  auto it = flags_.find(flag);
  return it == flags_.end() ? std::vector<std::string>{} : it->second;
}

absl::Status Args::CheckKnown(const std::set<std::string>& known) const {
  for (const auto& [name, values] : flags_) {
    if (!known.count(name)) return absl::InvalidArgumentError("unknown option --" + name);
  }
  return absl::OkStatus();
}

}  // namespace foothold::cli
