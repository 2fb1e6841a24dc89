#include "core/storage/transitions_book.h"

#include <fmt/format.h>
#include <limits>
#include <sqlite3.h>

namespace plugtherm::storage {
namespace {

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS transitions(
  zone_id TEXT NOT NULL,
  seq INTEGER NOT NULL CHECK (seq >= 1),
  step_time INTEGER NOT NULL,
  outdoor_c REAL NOT NULL, solar_w_m2 REAL NOT NULL, indoor_rh_pct REAL NOT NULL, indoor_c REAL NOT NULL,
  action INTEGER NOT NULL CHECK (action BETWEEN 0 AND 2),
  next_outdoor_c REAL NOT NULL, next_solar_w_m2 REAL NOT NULL, next_indoor_rh_pct REAL NOT NULL,
  next_indoor_c REAL NOT NULL,
  energy_kwh REAL NOT NULL, pmv REAL NOT NULL, next_pmv REAL NOT NULL,
  terminal INTEGER NOT NULL CHECK (terminal IN (0, 1)),
  setpoint_c REAL NOT NULL,
  manual INTEGER NOT NULL DEFAULT 0 CHECK (manual IN (0, 1)),
  source INTEGER NOT NULL DEFAULT 7 CHECK (source BETWEEN 0 AND 11),
  PRIMARY KEY (zone_id, seq)) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS resume_state(zone_id TEXT PRIMARY KEY, state TEXT NOT NULL) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS answers(zone_id TEXT NOT NULL, step INTEGER NOT NULL, answer TEXT NOT NULL,
  PRIMARY KEY (zone_id, step)) WITHOUT ROWID;
)sql";

constexpr const char* kColumns =
    "zone_id, seq, step_time, outdoor_c, solar_w_m2, indoor_rh_pct, indoor_c, action, next_outdoor_c, "
    "next_solar_w_m2, next_indoor_rh_pct, next_indoor_c, energy_kwh, pmv, next_pmv, terminal, setpoint_c, manual, source";

// Version 2 added `manual`; every version-1 transition was the agent's own action. Version 3
// added `source` (control::SetpointSource); an older transition reads as the rule's.
const StoreSchema kBookSchema{"transitions book", "book_meta", {"transitions", "resume_state", "answers"}, kSchema,
                              kBookSchemaVersion,
                              {{1, "ALTER TABLE transitions ADD COLUMN manual INTEGER NOT NULL DEFAULT 0 CHECK (manual IN (0, 1));"},
                               {2, "ALTER TABLE transitions ADD COLUMN source INTEGER NOT NULL DEFAULT 7 CHECK (source BETWEEN 0 AND 11); "
                                   "UPDATE transitions SET source = 5 WHERE manual = 1;"}}};
// The schema's CHECKs and its migration name the sources' range: a transition's source is at
// most kModel (a warm-up step, the one source after it, records none; dds::CheckReceived).
static_assert(static_cast<int>(control::SetpointSource::kModel) == 11 && static_cast<int>(control::SetpointSource::kManual) == 5 &&
              static_cast<int>(control::SetpointSource::kRule) == 7);

control::Transition ReadRow(sqlite3_stmt* s) {
  control::Transition t;
  t.zone_id = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
  t.seq = sqlite3_column_int64(s, 1);
  t.step_time = sqlite3_column_int64(s, 2);
  for (int i = 0; i < 4; ++i) t.state[static_cast<size_t>(i)] = static_cast<float>(sqlite3_column_double(s, 3 + i));
  t.action = static_cast<control::Action>(sqlite3_column_int(s, 7));
  for (int i = 0; i < 4; ++i) t.next_state[static_cast<size_t>(i)] = static_cast<float>(sqlite3_column_double(s, 8 + i));
  t.energy_kwh = sqlite3_column_double(s, 12);
  t.pmv = sqlite3_column_double(s, 13);
  t.next_pmv = sqlite3_column_double(s, 14);
  t.terminal = sqlite3_column_int(s, 15) != 0;
  t.setpoint_c = sqlite3_column_double(s, 16);
  t.manual = sqlite3_column_int(s, 17) != 0;
  t.source = static_cast<control::SetpointSource>(sqlite3_column_int(s, 18));
  return t;
}

}  // namespace

Result<std::unique_ptr<TransitionsBook>> TransitionsBook::Open(const std::string& path, StoreOptions options) {
  auto db = SqliteDb::Open(path, kBookSchema, options);
  if (!db.ok()) return db.status();
  std::unique_ptr<TransitionsBook> book(new TransitionsBook(std::move(db).value()));
  const std::string sql = fmt::format(
      "INSERT INTO transitions({}) VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?) ON CONFLICT(zone_id, seq) DO NOTHING", kColumns);
  book->insert_ = std::make_unique<Statement>(*book->db_, sql, "insert");
  if (Status s = book->insert_->status(); !s.ok()) return s;
  return book;
}

TransitionsBook::~TransitionsBook() = default;

const std::string& TransitionsBook::path() const { return db_->path(); }

Status TransitionsBook::Insert(const control::Transition& t) {
  sqlite3_stmt* s = insert_->get();
  sqlite3_bind_text(s, 1, t.zone_id.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int64(s, 2, t.seq);
  sqlite3_bind_int64(s, 3, t.step_time);
  for (int i = 0; i < 4; ++i) sqlite3_bind_double(s, 4 + i, t.state[static_cast<size_t>(i)]);
  sqlite3_bind_int(s, 8, static_cast<int>(t.action));
  for (int i = 0; i < 4; ++i) sqlite3_bind_double(s, 9 + i, t.next_state[static_cast<size_t>(i)]);
  sqlite3_bind_double(s, 13, t.energy_kwh);
  sqlite3_bind_double(s, 14, t.pmv);
  sqlite3_bind_double(s, 15, t.next_pmv);
  sqlite3_bind_int(s, 16, t.terminal ? 1 : 0);
  sqlite3_bind_double(s, 17, t.setpoint_c);
  sqlite3_bind_int(s, 18, t.manual ? 1 : 0);
  sqlite3_bind_int(s, 19, static_cast<int>(t.source));
  if (Status st = insert_->Run(); !st.ok()) {
    const std::string m = fmt::format("{} (zone {} seq {})", st.message(), t.zone_id, t.seq);
    return st.code() == Status::Code::kCorruption ? Status::Corruption(m) : Status::IoError(m);
  }
  return Status::Ok();
}

Status TransitionsBook::Append(const control::Transition& t) { return Insert(t); }

Status TransitionsBook::AppendAll(const std::vector<control::Transition>& ts) {
  if (Status s = db_->Exec("BEGIN IMMEDIATE"); !s.ok()) return s;
  for (const auto& t : ts) {
    if (Status s = Insert(t); !s.ok()) {
      // The insert's error is the one to report; a failed rollback leaves SQLite to undo the
      // transaction itself (it does when the connection closes or on the next statement).
      (void)db_->Exec("ROLLBACK");
      return s;
    }
  }
  if (before_commit_) for (const auto& t : ts) before_commit_(t.seq);
  if (Status s = db_->Exec("COMMIT"); !s.ok()) {
    (void)db_->Exec("ROLLBACK");  // a COMMIT that fails (disk full) leaves the transaction open
    return s;
  }
  return Status::Ok();
}

namespace {
// Runs an upsert of (zone_id, [step,] text) once; no step when step < 0.
Status Upsert(const SqliteDb& db, const char* sql, const char* what, const std::string& zone_id, int64_t step,
              const std::string& text) {
  Statement q(db, sql, what);
  if (!q.status().ok()) return q.status();
  int i = 1;
  q.BindText(i++, zone_id);
  if (step >= 0) q.BindInt(i++, step);
  q.BindText(i, text);
  return q.Run();
}

// The text column of the one row `sql` selects for (zone_id, and step when step >= 0).
Result<std::optional<std::string>> SelectText(const SqliteDb& db, const char* sql, const std::string& zone_id,
                                              int64_t step) {
  Statement q(db, sql, "select");
  if (!q.status().ok()) return q.status();
  q.BindText(1, zone_id);
  if (step >= 0) q.BindInt(2, step);
  auto row = q.Step();
  if (!row.ok()) return row.status();
  if (!*row) return std::optional<std::string>();
  return std::optional<std::string>(reinterpret_cast<const char*>(sqlite3_column_text(q.get(), 0)));
}
}  // namespace

Status TransitionsBook::CommitStep(const std::string& zone_id, const control::Transition* t, int64_t step,
                                   const std::string& answer, const std::string& state) {
  if (Status s = db_->Exec("BEGIN IMMEDIATE"); !s.ok()) return s;
  Status s = t != nullptr ? Insert(*t) : Status::Ok();
  if (s.ok() && step >= 0)
    s = Upsert(*db_, "INSERT OR REPLACE INTO answers VALUES(?,?,?)", "answer", zone_id, step, answer);
  if (s.ok()) s = Upsert(*db_, "INSERT OR REPLACE INTO resume_state VALUES(?,?)", "resume state", zone_id, -1, state);
  if (s.ok()) {
    if (before_commit_) before_commit_(t != nullptr ? t->seq : 0);
    s = db_->Exec("COMMIT");
  }
  if (!s.ok()) (void)db_->Exec("ROLLBACK");  // the first error is the one to report
  return s;
}

Result<std::optional<std::string>> TransitionsBook::LoadState(const std::string& zone_id) const {
  return SelectText(*db_, "SELECT state FROM resume_state WHERE zone_id=?", zone_id, -1);
}

Result<std::optional<std::string>> TransitionsBook::LoadAnswer(const std::string& zone_id, int64_t step) const {
  return SelectText(*db_, "SELECT answer FROM answers WHERE zone_id=? AND step=?", zone_id, step);
}

Result<std::vector<control::Transition>> TransitionsBook::Load(const std::string& zone_id) const {
  return LoadRange(zone_id, 1, std::numeric_limits<int64_t>::max());
}

Result<std::vector<std::string>> TransitionsBook::Zones() const {
  Statement q(*db_, "SELECT DISTINCT zone_id FROM transitions ORDER BY zone_id", "zones");
  return q.TextColumn();
}

Result<int64_t> TransitionsBook::ScalarForZone(const char* sql, const std::string& zone, const char* what) const {
  Statement q(*db_, sql, what);
  if (!q.status().ok()) return q.status();
  q.BindText(1, zone);
  auto row = q.Step();
  if (!row.ok()) return row.status();
  if (!*row) return Status::Internal(fmt::format("transitions book {}: {}: no row", path(), what));
  return static_cast<int64_t>(sqlite3_column_int64(q.get(), 0));
}

Result<int64_t> TransitionsBook::ContiguousSeq(const std::string& zone_id) const {
  // The first stored seq whose successor is missing, provided seq 1 is there.
  auto first = ScalarForZone("SELECT COUNT(*) FROM transitions WHERE zone_id=? AND seq=1", zone_id, "contiguous seq");
  if (!first.ok() || *first == 0) return first;
  return ScalarForZone("SELECT MIN(seq) FROM transitions t WHERE zone_id=?1 AND NOT EXISTS "
                       "(SELECT 1 FROM transitions u WHERE u.zone_id=?1 AND u.seq=t.seq+1)",
                       zone_id, "contiguous seq");
}

Result<std::vector<std::pair<int64_t, int64_t>>> TransitionsBook::Gaps(const std::string& zone_id) const {
  Statement q(*db_, "SELECT seq FROM transitions WHERE zone_id=? ORDER BY seq", "gaps");
  if (!q.status().ok()) return q.status();
  q.BindText(1, zone_id);
  std::vector<std::pair<int64_t, int64_t>> gaps;
  int64_t expected = 1;
  Status s = q.ForEachRow([&](sqlite3_stmt* row) {
    const int64_t seq = sqlite3_column_int64(row, 0);
    if (seq > expected) gaps.emplace_back(expected, seq - 1);
    expected = seq + 1;
  });
  if (!s.ok()) return s;
  return gaps;
}

Result<std::vector<control::Transition>> TransitionsBook::LoadRange(const std::string& zone_id, int64_t first,
                                                                    int64_t last) const {
  const std::string sql =
      fmt::format("SELECT {} FROM transitions WHERE zone_id=? AND seq BETWEEN ? AND ? ORDER BY seq", kColumns);
  Statement q(*db_, sql, "load");
  if (!q.status().ok()) return q.status();
  q.BindText(1, zone_id);
  q.BindInt(2, first);
  q.BindInt(3, last);
  std::vector<control::Transition> out;
  Status s = q.ForEachRow([&](sqlite3_stmt* row) { out.push_back(ReadRow(row)); });
  if (!s.ok()) return s;
  return out;
}

Result<int64_t> TransitionsBook::MaxSeq(const std::string& zone_id) const {
  return ScalarForZone("SELECT COALESCE(MAX(seq),0) FROM transitions WHERE zone_id=?", zone_id, "max seq");
}

Result<int64_t> TransitionsBook::Count(const std::string& zone_id) const {
  return ScalarForZone("SELECT COUNT(*) FROM transitions WHERE zone_id=?", zone_id, "count");
}

}  // namespace plugtherm::storage
