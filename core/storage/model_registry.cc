#include "core/storage/model_registry.h"

#include <fmt/format.h>
#include <sqlite3.h>

namespace plugtherm::storage {
namespace {

// Version 1 is the first with a meta table; a registry from before it has the same models table
// and is given the meta table on its next read-write open.
const StoreSchema kRegistrySchema{
    "model registry", "registry_meta", {"models"},
    "CREATE TABLE IF NOT EXISTS models(zone_id TEXT NOT NULL, version INTEGER NOT NULL, "
    "trained_up_to_seq INTEGER NOT NULL, bytes BLOB NOT NULL, PRIMARY KEY (zone_id, version)) WITHOUT ROWID;",
    kRegistrySchemaVersion};

}  // namespace

Result<std::unique_ptr<ModelRegistry>> ModelRegistry::Open(const std::string& path, StoreOptions options) {
  auto db = SqliteDb::Open(path, kRegistrySchema, options);
  if (!db.ok()) return db.status();
  return std::unique_ptr<ModelRegistry>(new ModelRegistry(std::move(db).value()));
}

ModelRegistry::~ModelRegistry() = default;

Status ModelRegistry::Save(const StoredModel& m) {
  Statement q(*db_, "INSERT OR REPLACE INTO models VALUES(?,?,?,?)", "save");
  if (!q.status().ok()) return q.status();
  q.BindText(1, m.zone_id);
  q.BindInt(2, static_cast<int64_t>(m.version));
  q.BindInt(3, m.trained_up_to_seq);
  sqlite3_bind_blob(q.get(), 4, m.bytes.data(), static_cast<int>(m.bytes.size()), SQLITE_TRANSIENT);
  return q.Run();
}

Result<std::optional<StoredModel>> ModelRegistry::SelectOne(const char* sql, const std::string& zone_id,
                                                            int64_t version) const {
  Statement q(*db_, sql, "select");
  if (!q.status().ok()) return q.status();
  q.BindText(1, zone_id);
  if (version >= 0) q.BindInt(2, version);
  auto row = q.Step();
  if (!row.ok()) return row.status();
  std::optional<StoredModel> out;
  if (*row) {
    StoredModel m;
    m.zone_id = zone_id;
    m.version = static_cast<uint64_t>(sqlite3_column_int64(q.get(), 0));
    m.trained_up_to_seq = sqlite3_column_int64(q.get(), 1);
    const auto* data = static_cast<const uint8_t*>(sqlite3_column_blob(q.get(), 2));
    m.bytes.assign(data, data + sqlite3_column_bytes(q.get(), 2));
    out = std::move(m);
  }
  return out;
}

Result<std::optional<StoredModel>> ModelRegistry::Latest(const std::string& zone_id) const {
  return SelectOne("SELECT version, trained_up_to_seq, bytes FROM models WHERE zone_id=? ORDER BY version DESC LIMIT 1",
                   zone_id, -1);
}

Result<std::optional<StoredModel>> ModelRegistry::Find(const std::string& zone_id, uint64_t version) const {
  return SelectOne("SELECT version, trained_up_to_seq, bytes FROM models WHERE zone_id=? AND version=?", zone_id,
                   static_cast<int64_t>(version));
}

Result<int64_t> ModelRegistry::MaxTrainedUpToSeq(const std::string& zone_id) const {
  auto m = SelectOne("SELECT 0, COALESCE(MAX(trained_up_to_seq), 0), x'' FROM models WHERE zone_id=?", zone_id, -1);
  if (!m.ok()) return m.status();
  return *m ? (*m)->trained_up_to_seq : 0;
}

}  // namespace plugtherm::storage
