#include "core/storage/model_registry.h"

#include <filesystem>
#include <gtest/gtest.h>

#include "core/storage/store_test_util.h"

namespace plugtherm::storage {
namespace {

StoredModel Model(const std::string& zone, uint64_t version) {
  return {zone, version, static_cast<int64_t>(version) * 144, std::vector<uint8_t>(300, static_cast<uint8_t>(version))};
}

TEST(ModelRegistry, LatestIsTheHighestVersionAndSurvivesReopen) {
  const std::string path = testutil::TempPath("registry");
  {
    auto r = ModelRegistry::Open(path);
    ASSERT_TRUE(r.ok()) << r.status().ToString();
    for (uint64_t v : {1, 3, 2}) ASSERT_TRUE((*r)->Save(Model("a", v)).ok());
    ASSERT_TRUE((*r)->Save(Model("b", 7)).ok());
  }
  auto r = ModelRegistry::Open(path);
  ASSERT_TRUE(r.ok());
  auto a = (*r)->Latest("a");
  ASSERT_TRUE(a.ok() && a->has_value());
  EXPECT_EQ((*a)->version, 3u);
  EXPECT_EQ((*a)->trained_up_to_seq, 432);
  EXPECT_EQ((*a)->bytes, std::vector<uint8_t>(300, 3));
  auto none = (*r)->Latest("nosuch");
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(none->has_value());
  std::filesystem::remove(path);
}

TEST(ModelRegistry, SavingAVersionAgainReplacesIt) {
  auto r = ModelRegistry::Open(":memory:");
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE((*r)->Save(Model("a", 1)).ok());
  StoredModel again = Model("a", 1);
  again.bytes = {9};
  ASSERT_TRUE((*r)->Save(again).ok());
  EXPECT_EQ((**(*r)->Latest("a")).bytes, std::vector<uint8_t>{9});
}

// Registries written before the meta table have the same models table: they open, keep their
// models, and gain the version row.
TEST(ModelRegistry, RegistryFromBeforeTheMetaTableOpens) {
  const std::string path = testutil::TempPath("legacy");
  testutil::Exec(path,
                 "CREATE TABLE models(zone_id TEXT NOT NULL, version INTEGER NOT NULL, trained_up_to_seq INTEGER NOT NULL, "
                 "bytes BLOB NOT NULL, PRIMARY KEY (zone_id, version)) WITHOUT ROWID;"
                 "INSERT INTO models VALUES('a', 4, 10, x'0102');");
  auto r = ModelRegistry::Open(path);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ((**(*r)->Latest("a")).version, 4u);
  EXPECT_EQ(testutil::TableNames(path), "models,registry_meta");
  std::filesystem::remove(path);
}

TEST(ModelRegistry, AnotherProgramsFileIsRefusedAndLeftAlone) {
  const std::string path = testutil::TempPath("registry_foreign");
  testutil::WriteForeignDatabase(path);
  auto r = ModelRegistry::Open(path);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("not a model registry"), std::string::npos) << r.status().ToString();
  EXPECT_EQ(testutil::TableNames(path), "photos");
  std::filesystem::remove(path);
}

TEST(ModelRegistry, AnotherSchemaVersionIsRefused) {
  const std::string path = testutil::TempPath("registry_version");
  { ASSERT_TRUE(ModelRegistry::Open(path).ok()); }
  testutil::Exec(path, "UPDATE registry_meta SET value='2' WHERE key='schema_version'");
  auto r = ModelRegistry::Open(path);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("schema version 2"), std::string::npos) << r.status().ToString();
  std::filesystem::remove(path);
}

TEST(ModelRegistry, DamagedFileIsRefusedByName) {
  const std::string path = testutil::TempPath("registry_damaged");
  {
    auto r = ModelRegistry::Open(path);
    ASSERT_TRUE(r.ok());
    for (uint64_t v = 1; v <= 200; ++v) ASSERT_TRUE((*r)->Save(Model("a", v)).ok());
  }
  testutil::FlipBytesMidFile(path);
  auto r = ModelRegistry::Open(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), Status::Code::kCorruption) << r.status().ToString();
  EXPECT_NE(r.status().message().find(path), std::string::npos);
  std::filesystem::remove(path);
}

// A registry that cannot be read (locked past the busy timeout) is an error, not "no model": an
// agent that took it for "no model" would start again from scratch.
TEST(ModelRegistry, LockedRegistryIsAnErrorNotNoModel) {
  const std::string path = testutil::TempPath("registry_locked");
  {
    auto r = ModelRegistry::Open(path);
    ASSERT_TRUE(r.ok());
    ASSERT_TRUE((*r)->Save(Model("a", 1)).ok());
  }
  testutil::SetRollbackJournal(path);
  auto r = ModelRegistry::Open(path, {OpenMode::kReadOnly, 50});
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  {
    testutil::ExclusiveLock lock(path);
    EXPECT_FALSE((*r)->Latest("a").ok());
    EXPECT_FALSE((*r)->MaxTrainedUpToSeq("a").ok());
  }
  auto latest = (*r)->Latest("a");
  ASSERT_TRUE(latest.ok());
  EXPECT_TRUE(latest->has_value());
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace plugtherm::storage
