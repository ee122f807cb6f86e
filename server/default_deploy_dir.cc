#include "server/default_deploy_dir.h"

#include <filesystem>
#include <system_error>

namespace foothold::server {

std::string DefaultDeployDir() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error || exe.empty()) return "share/foothold";
  return (exe.parent_path().parent_path() / "share" / "foothold").string();
}

}  // namespace foothold::server
