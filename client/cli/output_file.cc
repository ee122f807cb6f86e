#include "output_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "text.h"

namespace foothold::cli {
namespace fs = std::filesystem;

absl::Status CheckOutputFile(const std::string& flag, const std::string& path) {
  const std::string what = "cannot write " + flag + " " + QuotePath(path);
  if (path.empty()) return absl::InvalidArgumentError(flag + " needs a file name");
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (fs::is_directory(status)) return absl::InvalidArgumentError(what + ": it is a directory");
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    return absl::InvalidArgumentError(what + ": not a regular file");
  }
  fs::path parent = fs::path(path).parent_path();
  if (parent.empty()) parent = ".";
  const fs::file_status dir = fs::status(parent, ec);
  if (!fs::exists(dir))
    return absl::NotFoundError(what + ": no directory " + QuotePath(parent.string()));
  if (!fs::is_directory(dir)) {
    return absl::InvalidArgumentError(what + ": " + QuotePath(parent.string()) +
                                      " is not a directory");
  }
  if (::access(parent.c_str(), W_OK | X_OK) != 0) {
    return absl::PermissionDeniedError(what + ": " + std::strerror(errno));
  }
  return absl::OkStatus();
}

absl::Status WriteOutputFile(const std::string& flag, const std::string& given,
                             const std::string& content) {
  if (absl::Status ok = CheckOutputFile(flag, given); !ok.ok()) return ok;
  // Through a symbolic link to the file it names (which need not exist yet): renaming onto the
  // link would replace it.
  fs::path target = given;
  std::error_code link_ec;
  for (int hops = 0; hops < 8; ++hops) {
    std::error_code missing;  // a target that does not exist yet is fine
    if (fs::symlink_status(target, missing).type() != fs::file_type::symlink) break;
    const fs::path next = fs::read_symlink(target, link_ec);
    if (link_ec)
      return absl::PermissionDeniedError("cannot write " + flag + " " + QuotePath(given) + ": " +
                                         link_ec.message());
    target = next.is_absolute() ? next : target.parent_path() / next;
  }
  const std::string path = target.string();
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      return absl::PermissionDeniedError("cannot write " + flag + " " + QuotePath(path) + ": " +
                                         std::strerror(errno));
    out << content;
    out.close();
    if (!out) {
      std::error_code ignored;
      fs::remove(tmp, ignored);
      return absl::DataLossError("cannot write " + flag + " " + QuotePath(path) + ": " +
                                 std::strerror(errno));
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return absl::PermissionDeniedError("cannot write " + flag + " " + QuotePath(path) + ": " +
                                       ec.message());
  }
  return absl::OkStatus();
}

}  // namespace foothold::cli
