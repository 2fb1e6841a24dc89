#include "core/storage/transitions_book.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <csignal>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/storage/store_test_util.h"

namespace plugtherm::storage {
namespace {

control::Transition Make(const std::string& zone, int64_t seq) {
  control::Transition t;
  t.zone_id = zone;
  t.seq = seq;
  t.step_time = 1000 + seq * 600;
  t.state = {1, 2, 3, 4};
  t.next_state = {5, 6, 7, 8};
  t.action = control::Action::kDecrease;
  t.energy_kwh = 0.25 * static_cast<double>(seq);
  t.pmv = -0.2;
  t.next_pmv = 0.8;
  t.terminal = true;
  t.setpoint_c = 23;
  return t;
}

std::string TempPath(const char* name) { return testutil::TempPath(name); }

TEST(TransitionsBook, StoresEveryFieldAndReopens) {
  const std::string path = TempPath("reopen");
  {
    auto book = TransitionsBook::Open(path);
    ASSERT_TRUE(book.ok()) << book.status().ToString();
    ASSERT_TRUE((*book)->Append(Make("a", 1)).ok());
    ASSERT_TRUE((*book)->AppendAll({Make("a", 2), Make("b", 1)}).ok());
  }
  auto book = TransitionsBook::Open(path);
  ASSERT_TRUE(book.ok());
  auto a = (*book)->Load("a");
  ASSERT_TRUE(a.ok());
  ASSERT_EQ(a->size(), 2u);
  const control::Transition& t = (*a)[1];
  EXPECT_EQ(t.seq, 2);
  EXPECT_EQ(t.step_time, 2200);
  EXPECT_EQ(t.state[3], 4.0f);
  EXPECT_EQ(t.next_state[0], 5.0f);
  EXPECT_EQ(t.action, control::Action::kDecrease);
  EXPECT_DOUBLE_EQ(t.energy_kwh, 0.5);
  EXPECT_DOUBLE_EQ(t.next_pmv, 0.8);
  EXPECT_TRUE(t.terminal);
  EXPECT_EQ(*(*book)->MaxSeq("a"), 2);
  EXPECT_EQ(*(*book)->MaxSeq("none"), 0);
  EXPECT_EQ((*book)->Zones()->size(), 2u);
  std::filesystem::remove(path);
}

TEST(TransitionsBook, AppendIsIdempotent) {
  auto book = TransitionsBook::Open(":memory:");
  ASSERT_TRUE(book.ok());
  ASSERT_TRUE((*book)->Append(Make("z", 1)).ok());
  control::Transition again = Make("z", 1);
  again.energy_kwh = 99;
  ASSERT_TRUE((*book)->Append(again).ok());
  auto all = (*book)->Load("z");
  ASSERT_EQ(all->size(), 1u);
  EXPECT_DOUBLE_EQ((*all)[0].energy_kwh, 0.25);
}

TEST(TransitionsBook, FileBookUsesWal) {
  const std::string path = TempPath("wal");
  { ASSERT_TRUE(TransitionsBook::Open(path).ok()); }
  sqlite3* db;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* s;
  sqlite3_prepare_v2(db, "PRAGMA journal_mode", -1, &s, nullptr);
  ASSERT_EQ(sqlite3_step(s), SQLITE_ROW);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(s, 0)), "wal");
  sqlite3_finalize(s);
  sqlite3_close(db);
  std::filesystem::remove(path);
}

TEST(TransitionsBook, RefusesAnotherSchemaVersion) {
  const std::string path = TempPath("schema");
  { ASSERT_TRUE(TransitionsBook::Open(path).ok()); }
  sqlite3* db;
  sqlite3_open(path.c_str(), &db);
  sqlite3_exec(db, "UPDATE book_meta SET value='7' WHERE key='schema_version'", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  auto r = TransitionsBook::Open(path);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("schema version 7"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(TransitionsBook, MarksManualTransitions) {
  auto book = TransitionsBook::Open(":memory:");
  ASSERT_TRUE(book.ok());
  control::Transition t = Make("a", 1);
  t.manual = true;
  ASSERT_TRUE((*book)->AppendAll({t, Make("a", 2)}).ok());
  auto all = (*book)->Load("a");
  ASSERT_TRUE(all.ok());
  ASSERT_EQ(all->size(), 2u);
  EXPECT_TRUE((*all)[0].manual);
  EXPECT_FALSE((*all)[1].manual);
}

TEST(TransitionsBook, KeepsWhoChoseEachAction) {
  auto book = TransitionsBook::Open(":memory:");
  ASSERT_TRUE(book.ok());
  control::Transition a = Make("a", 1), b = Make("a", 2);
  a.source = control::SetpointSource::kModel;
  b.source = control::SetpointSource::kNetwork;
  ASSERT_TRUE((*book)->AppendAll({a, b}).ok());
  auto all = (*book)->Load("a");
  ASSERT_TRUE(all.ok());
  ASSERT_EQ(all->size(), 2u);
  EXPECT_EQ((*all)[0].source, control::SetpointSource::kModel);
  EXPECT_EQ((*all)[1].source, control::SetpointSource::kNetwork);
}

// A book written before `manual` existed opens, keeps its rows (none manual) and takes new ones.
TEST(TransitionsBook, MigratesAVersion1Book) {
  const std::string path = TempPath("v1");
  sqlite3* db;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, R"sql(
CREATE TABLE book_meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
INSERT INTO book_meta VALUES('schema_version','1');
CREATE TABLE transitions(zone_id TEXT NOT NULL, seq INTEGER NOT NULL CHECK (seq >= 1), step_time INTEGER NOT NULL,
  outdoor_c REAL NOT NULL, solar_w_m2 REAL NOT NULL, indoor_rh_pct REAL NOT NULL, indoor_c REAL NOT NULL,
  action INTEGER NOT NULL CHECK (action BETWEEN 0 AND 2), next_outdoor_c REAL NOT NULL, next_solar_w_m2 REAL NOT NULL,
  next_indoor_rh_pct REAL NOT NULL, next_indoor_c REAL NOT NULL, energy_kwh REAL NOT NULL, pmv REAL NOT NULL,
  next_pmv REAL NOT NULL, terminal INTEGER NOT NULL CHECK (terminal IN (0, 1)), setpoint_c REAL NOT NULL,
  PRIMARY KEY (zone_id, seq)) WITHOUT ROWID;
INSERT INTO transitions VALUES('a',1,1600,1,2,3,4,2,5,6,7,8,0.25,-0.2,0.8,1,23);
)sql", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
  {
    auto book = TransitionsBook::Open(path);
    ASSERT_TRUE(book.ok()) << book.status().ToString();
    control::Transition t = Make("a", 2);
    t.manual = true;
    ASSERT_TRUE((*book)->Append(t).ok());
  }
  auto book = TransitionsBook::Open(path);  // and again, now at version 2
  ASSERT_TRUE(book.ok()) << book.status().ToString();
  auto all = (*book)->Load("a");
  ASSERT_TRUE(all.ok());
  ASSERT_EQ(all->size(), 2u);
  EXPECT_EQ((*all)[0].energy_kwh, 0.25);
  EXPECT_FALSE((*all)[0].manual);
  EXPECT_TRUE((*all)[1].manual);
  EXPECT_EQ((*all)[0].source, control::SetpointSource::kRule) << "a row from before sources reads as the rule's";
  std::filesystem::remove(path);
}

TEST(TransitionsBook, FailedBatchWritesNothing) {
  auto book = TransitionsBook::Open(":memory:");
  control::Transition bad = Make("z", 0);  // violates seq >= 1
  EXPECT_FALSE((*book)->AppendAll({Make("z", 1), bad}).ok());
  EXPECT_EQ(*(*book)->Count("z"), 0);
}

std::vector<int64_t> Seqs(const std::vector<control::Transition>& ts) {
  std::vector<int64_t> out;
  for (const auto& t : ts) out.push_back(t.seq);
  return out;
}

// Zone a holds 1 2 3 5 6 9, zone b holds 2 3 (no seq 1).
std::unique_ptr<TransitionsBook> HoledBook() {
  auto book = TransitionsBook::Open(":memory:");
  EXPECT_TRUE(book.ok());
  for (int64_t seq : {1, 2, 3, 5, 6, 9}) EXPECT_TRUE((*book)->Append(Make("a", seq)).ok());
  EXPECT_TRUE((*book)->AppendAll({Make("b", 2), Make("b", 3)}).ok());
  return std::move(book).value();
}

TEST(TransitionsBook, ContiguousSeqStopsBeforeTheFirstGap) {
  auto book = HoledBook();
  EXPECT_EQ(*book->ContiguousSeq("a"), 3);
  EXPECT_EQ(*book->ContiguousSeq("b"), 0);  // seq 1 missing: a resend starts at 1
  EXPECT_EQ(*book->ContiguousSeq("none"), 0);
  ASSERT_TRUE(book->Append(Make("a", 4)).ok());
  EXPECT_EQ(*book->ContiguousSeq("a"), 6);
  ASSERT_TRUE(book->Append(Make("b", 1)).ok());
  EXPECT_EQ(*book->ContiguousSeq("b"), 3);
}

TEST(TransitionsBook, GapsNameEveryMissingRange) {
  auto book = HoledBook();
  using Gaps = std::vector<std::pair<int64_t, int64_t>>;
  EXPECT_EQ(*book->Gaps("a"), (Gaps{{4, 4}, {7, 8}}));
  EXPECT_EQ(*book->Gaps("b"), (Gaps{{1, 1}}));
  EXPECT_EQ(*book->Gaps("none"), Gaps{});
}

TEST(TransitionsBook, LoadRangeHoldsOnlyThatZonesRange) {
  auto book = HoledBook();
  EXPECT_EQ(Seqs(*book->LoadRange("a", 2, 6)), (std::vector<int64_t>{2, 3, 5, 6}));
  EXPECT_EQ(Seqs(*book->LoadRange("a", 7, 8)), std::vector<int64_t>{});
  EXPECT_EQ(Seqs(*book->LoadRange("b", 1, 100)), (std::vector<int64_t>{2, 3}));
  EXPECT_EQ(Seqs(*book->LoadRange("a", 6, 2)), std::vector<int64_t>{});
  auto range = book->LoadRange("a", 9, 9);
  ASSERT_EQ(range->size(), 1u);
  EXPECT_EQ((*range)[0].step_time, Make("a", 9).step_time);
}

// A file book of `rows` transitions, closed (so its WAL is checkpointed into it).
std::string WrittenBook(const char* name, int rows) {
  const std::string path = TempPath(name);
  auto book = TransitionsBook::Open(path);
  EXPECT_TRUE(book.ok());
  std::vector<control::Transition> ts;
  for (int i = 1; i <= rows; ++i) ts.push_back(Make(i % 2 ? "a" : "b", (i + 1) / 2));
  EXPECT_TRUE((*book)->AppendAll(ts).ok());
  return path;
}

TEST(TransitionsBook, DamagedFileIsRefusedByName) {
  const std::string path = WrittenBook("damaged", 4000);
  testutil::FlipBytesMidFile(path);
  for (OpenMode mode : {OpenMode::kReadOnly, OpenMode::kReadWrite}) {
    auto r = TransitionsBook::Open(path, {mode});
    ASSERT_FALSE(r.ok()) << "a damaged book opened";
    EXPECT_EQ(r.status().code(), Status::Code::kCorruption) << r.status().ToString();
    EXPECT_NE(r.status().message().find(path), std::string::npos) << r.status().ToString();
  }
  std::filesystem::remove(path);
}

TEST(TransitionsBook, TruncatedFileIsRefused) {
  const std::string path = WrittenBook("truncated", 4000);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
  auto r = TransitionsBook::Open(path, {OpenMode::kReadOnly});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), Status::Code::kCorruption) << r.status().ToString();
  std::filesystem::remove(path);
}

TEST(TransitionsBook, ReadOnlyOpenReadsAndNeverWrites) {
  const std::string path = WrittenBook("readonly", 10);
  const auto size = std::filesystem::file_size(path);
  auto book = TransitionsBook::Open(path, {OpenMode::kReadOnly});
  ASSERT_TRUE(book.ok()) << book.status().ToString();
  EXPECT_EQ(*(*book)->Count("a"), 5);
  EXPECT_FALSE((*book)->Append(Make("a", 6)).ok());
  book = Status::NotFound("closed");
  EXPECT_EQ(std::filesystem::file_size(path), size);
  std::filesystem::remove(path);
}

TEST(TransitionsBook, ReadOnlyOpenRefusesAnEmptyFileAndLeavesItEmpty) {
  const std::string path = TempPath("empty");
  std::ofstream(path).close();
  auto r = TransitionsBook::Open(path, {OpenMode::kReadOnly});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("not a transitions book"), std::string::npos) << r.status().ToString();
  EXPECT_EQ(std::filesystem::file_size(path), 0u);
  std::filesystem::remove(path);
}

TEST(TransitionsBook, AnotherProgramsFileIsRefusedAndLeftAlone) {
  const std::string path = TempPath("foreign");
  testutil::WriteForeignDatabase(path);
  for (OpenMode mode : {OpenMode::kReadOnly, OpenMode::kReadWrite}) {
    auto r = TransitionsBook::Open(path, {mode});
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.status().message().find("not a transitions book"), std::string::npos) << r.status().ToString();
  }
  EXPECT_EQ(testutil::TableNames(path), "photos");
  std::filesystem::remove(path);
}

// Other plugtherm state may live in the book's file beside its tables.
TEST(TransitionsBook, ABookWithMoreTablesStillOpens) {
  const std::string path = WrittenBook("more_tables", 10);
  testutil::Exec(path, "CREATE TABLE agent_state(key TEXT PRIMARY KEY, value BLOB)");
  auto book = TransitionsBook::Open(path);
  ASSERT_TRUE(book.ok()) << book.status().ToString();
  EXPECT_EQ(*(*book)->Count("a"), 5);
  std::filesystem::remove(path);
}

TEST(TransitionsBook, NotADatabaseIsCorruption) {
  const std::string path = TempPath("text");
  std::ofstream(path) << std::string(8192, 'x');
  auto r = TransitionsBook::Open(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), Status::Code::kCorruption) << r.status().ToString();
  std::filesystem::remove(path);
}

// A query that cannot finish (here: another connection holds the file locked past the busy
// timeout) is an error, never an empty or partial answer.
TEST(TransitionsBook, LockedBookIsAnErrorNotPartialRows) {
  const std::string path = WrittenBook("locked", 10);
  testutil::SetRollbackJournal(path);  // so that an exclusive lock keeps readers out
  auto book = TransitionsBook::Open(path, {OpenMode::kReadOnly, 50});
  ASSERT_TRUE(book.ok()) << book.status().ToString();
  testutil::ExclusiveLock lock(path);
  EXPECT_FALSE((*book)->Zones().ok());
  EXPECT_FALSE((*book)->Gaps("a").ok());
  EXPECT_FALSE((*book)->LoadRange("a", 1, 5).ok());
  EXPECT_FALSE((*book)->Load("a").ok());
  EXPECT_FALSE((*book)->ContiguousSeq("a").ok());
  lock.Release();
  EXPECT_EQ((*book)->Zones()->size(), 2u);
  std::filesystem::remove(path);
}

TEST(TransitionsBook, UnwritablePathIsAnErrorNamingIt) {
  auto r = TransitionsBook::Open("/nonexistent-dir/book.db");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("/nonexistent-dir/book.db"), std::string::npos);
}

// A step's transition, answer and resume state are one transaction: all of a step or none.
TEST(TransitionsBook, CommitStepWritesAllOrNothing) {
  const std::string path = TempPath("commit");
  {
    auto book = TransitionsBook::Open(path);
    ASSERT_TRUE(book.ok());
    const control::Transition t1 = Make("a", 1);
    ASSERT_TRUE((*book)->CommitStep("a", &t1, 7, "answer 7", "state 1").ok());
    ASSERT_TRUE((*book)->CommitStep("a", nullptr, -1, "", "state 1b").ok());  // a state alone
    control::Transition bad = Make("a", 2);
    bad.seq = 0;  // refused by the schema's CHECK
    EXPECT_FALSE((*book)->CommitStep("a", &bad, 8, "answer 8", "state 2").ok());
    int64_t hooked = -1;
    (*book)->SetBeforeCommitHook([&](int64_t seq) { hooked = seq; });
    const control::Transition t2 = Make("a", 2);
    ASSERT_TRUE((*book)->CommitStep("a", &t2, 9, "answer 9", "state 3").ok());
    EXPECT_EQ(hooked, 2);
  }
  auto book = TransitionsBook::Open(path);
  ASSERT_TRUE(book.ok());
  EXPECT_EQ(*(*book)->Count("a"), 2);
  EXPECT_EQ(**(*book)->LoadState("a"), "state 3");
  EXPECT_EQ(**(*book)->LoadAnswer("a", 7), "answer 7");
  EXPECT_FALSE((*book)->LoadAnswer("a", 8)->has_value()) << "the failed step left its answer";
  EXPECT_EQ(**(*book)->LoadAnswer("a", 9), "answer 9");
  EXPECT_FALSE((*book)->LoadState("b")->has_value());
  std::filesystem::remove(path);
}

// A kill inside the transaction (here: the process image stops before COMMIT, as with the
// agent's commit@n fault point) leaves the last committed step.
TEST(TransitionsBook, KillBeforeCommitLeavesTheLastStep) {
  const std::string path = TempPath("commit_kill");
  {
    auto book = TransitionsBook::Open(path);
    ASSERT_TRUE(book.ok());
    const control::Transition t1 = Make("a", 1);
    ASSERT_TRUE((*book)->CommitStep("a", &t1, 1, "answer 1", "state 1").ok());
  }
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto book = TransitionsBook::Open(path);
    if (!book.ok()) _exit(1);
    (*book)->SetBeforeCommitHook([](int64_t) { raise(SIGKILL); });
    const control::Transition t2 = Make("a", 2);
    (void)(*book)->CommitStep("a", &t2, 2, "answer 2", "state 2");
    _exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  auto book = TransitionsBook::Open(path);
  ASSERT_TRUE(book.ok());
  EXPECT_EQ(*(*book)->MaxSeq("a"), 1);
  EXPECT_EQ(**(*book)->LoadState("a"), "state 1");
  EXPECT_FALSE((*book)->LoadAnswer("a", 2)->has_value());
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace plugtherm::storage
