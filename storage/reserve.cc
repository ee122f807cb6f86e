#include "storage/reserve.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <vector>

#include "absl/strings/str_cat.h"

namespace foothold::storage {

absl::Status SpaceReserve::Ensure() {
  if (path_.empty() || bytes_ == 0) return absl::OkStatus();
  const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0600);
  if (fd < 0)
    return absl::FailedPreconditionError(
        absl::StrCat("cannot create ", path_, ": ", std::strerror(errno)));
  struct stat st {};
  std::size_t size = ::fstat(fd, &st) == 0 ? static_cast<std::size_t>(st.st_size) : 0;
  // Tops the file up from where it ends: on a nearly full disk it keeps what there was room
  // for (a smaller reserve still lets a delete through).
  const std::vector<char> zeros(1 << 16, 0);
  int error = 0;
  while (size < bytes_ && error == 0) {
    const ssize_t n =
        ::pwrite(fd, zeros.data(), std::min(zeros.size(), bytes_ - size), static_cast<off_t>(size));
    if (n < 0 && errno != EINTR) error = errno;
    if (n > 0) size += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 && error == 0) error = errno;
  ::close(fd);
  held_ = size > 0;
  if (error == 0) return absl::OkStatus();
  return error == ENOSPC || error == EDQUOT
             ? absl::ResourceExhaustedError(absl::StrCat("room for only ", size, " of ", bytes_,
                                                         " reserved bytes in ", path_))
             : absl::InternalError(absl::StrCat("cannot reserve ", bytes_, " bytes in ", path_,
                                                ": ", std::strerror(error)));
}

bool SpaceReserve::Release() {
  if (path_.empty()) return false;
  const bool had = ::unlink(path_.c_str()) == 0;
  held_ = false;
  return had;
}

}  // namespace foothold::storage
