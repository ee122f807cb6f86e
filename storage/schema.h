// The schema as a list of forward migrations: migration i (0-based) takes PRAGMA
// user_version from i to i + 1. Never edit a released migration; append a new one.
#ifndef FOOTHOLD_STORAGE_SCHEMA_H_
#define FOOTHOLD_STORAGE_SCHEMA_H_

#include <string>
#include <vector>

namespace foothold::storage {

struct Migration {
  std::string description;
  std::string sql;  // fixed DDL, run in one transaction together with the version bump
};

const std::vector<Migration>& DefaultMigrations();

}  // namespace foothold::storage

#endif  // FOOTHOLD_STORAGE_SCHEMA_H_
