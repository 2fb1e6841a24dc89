// Accepted models per zone, in SQLite, so a restarted agent or trainer continues with the model
// it last accepted or published.
//   models(zone_id TEXT, version INTEGER, trained_up_to_seq INTEGER, bytes BLOB,
//          PRIMARY KEY (zone_id, version))   -- bytes in the q_model_codec format
//   registry_meta(key TEXT PRIMARY KEY, value TEXT)  -- 'schema_version' = '1'
// WAL mode; opened by the rules of SqliteDb (sqlite_db.h): a damaged file, another program's file
// or another schema version is refused. A lookup that fails (a lock held past the busy timeout,
// a damaged page) is an error, never "no model". One owner per object.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/storage/sqlite_db.h"
#include "core/util/status.h"

namespace plugtherm::storage {

inline constexpr int kRegistrySchemaVersion = 1;

struct StoredModel {
  std::string zone_id;
  uint64_t version = 0;
  int64_t trained_up_to_seq = 0;
  std::vector<uint8_t> bytes;
};

class ModelRegistry {
 public:
  static Result<std::unique_ptr<ModelRegistry>> Open(const std::string& path, StoreOptions options = {});
  ~ModelRegistry();
  ModelRegistry(const ModelRegistry&) = delete;
  ModelRegistry& operator=(const ModelRegistry&) = delete;

  Status Save(const StoredModel& m);
  // The highest version stored for the zone, if any.
  Result<std::optional<StoredModel>> Latest(const std::string& zone_id) const;
  // The zone's model of that version, if stored.
  Result<std::optional<StoredModel>> Find(const std::string& zone_id, uint64_t version) const;
  // The largest trained_up_to_seq of any model of the zone, 0 if none: the book it came from
  // held at least that many transitions.
  Result<int64_t> MaxTrainedUpToSeq(const std::string& zone_id) const;

 private:
  Result<std::optional<StoredModel>> SelectOne(const char* sql, const std::string& zone_id, int64_t version) const;
  explicit ModelRegistry(std::unique_ptr<SqliteDb> db) : db_(std::move(db)) {}
  std::unique_ptr<SqliteDb> db_;
};

}  // namespace plugtherm::storage
