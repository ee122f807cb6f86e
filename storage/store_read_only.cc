// Store::OpenReadOnly (see store.h).
#include <filesystem>
#include <system_error>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "storage/store.h"

namespace foothold::storage {

absl::StatusOr<std::unique_ptr<Store>> Store::OpenReadOnly(const std::string& path,
                                                           const StoreOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return absl::NotFoundError(
        absl::StrCat("read-only database ", path, " is not an existing file"));
  }
  // Immutable mode ignores a write-ahead log: commits still in one would be invisible.
  const std::string wal = path + "-wal";
  if (std::filesystem::exists(wal, ec) && std::filesystem::file_size(wal, ec) > 0) {
    return absl::FailedPreconditionError(absl::StrCat(
        "database ", path, " has a write-ahead log (", wal,
        "): stop the daemon that writes it (a clean stop folds the log in) before serving it "
        "read-only"));
  }
  absl::StatusOr<Db> db = Db::OpenImmutable(path);
  if (!db.ok()) return db.status();
  std::unique_ptr<Store> store(new Store(std::move(*db), options));
  std::lock_guard<std::mutex> lock(store->mu_);
  absl::StatusOr<std::string> text = store->db_.QueryText("PRAGMA user_version");
  if (!text.ok()) return text.status();
  int version = 0;
  if (!absl::SimpleAtoi(*text, &version)) return absl::DataLossError("unreadable user_version");
  const int latest = static_cast<int>(options.migrations.size());
  if (version != latest) {
    return absl::FailedPreconditionError(absl::StrCat(
        "read-only database ", path, " is at schema version ", version, ", this build needs ",
        latest, " (open it once without --read-only to migrate it)"));
  }
  absl::StatusOr<std::string> integrity = store->db_.QueryText("PRAGMA integrity_check");
  if (!integrity.ok()) return integrity.status();
  if (*integrity != "ok") {
    return absl::DataLossError(absl::StrCat("database integrity check failed: ", *integrity));
  }
  store->schema_version_ = latest;
  return store;
}

}  // namespace foothold::storage
