// The Transitions Book: every transition of every zone, in SQLite.
//
// Schema (version 2), documented in docs/transitions-book.md:
//   book_meta(key TEXT PRIMARY KEY, value TEXT)            -- 'schema_version' = '2'
//   transitions(zone_id, seq, step_time, state x4, action, next_state x4, energy_kwh, pmv,
//               next_pmv, terminal, setpoint_c, manual), PRIMARY KEY (zone_id, seq)
// A version-1 book (no `manual`) is migrated in place at Open.
// Beside them, for the edge agent's crash consistency (the trainer leaves both empty):
//   resume_state(zone_id TEXT PRIMARY KEY, state TEXT)     -- the owner's whole resume state
//   answers(zone_id, step, answer TEXT), PRIMARY KEY (zone_id, step)  -- each lockstep answer
// A file book runs in WAL mode; ":memory:" gives a private in-memory book for fast in-process
// runs. Appends are idempotent: a (zone_id, seq) already present is left as it is. Open follows
// the rules of SqliteDb (sqlite_db.h): a damaged file, another program's file or a book of
// another schema version is refused; read-only opens never write. Every query returns an error
// rather than partial rows. Not thread-safe: one owner per object.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include "core/control/transition.h"
#include "core/storage/sqlite_db.h"
#include "core/util/status.h"

namespace plugtherm::storage {

inline constexpr int kBookSchemaVersion = 3;

class TransitionsBook {
 public:
  static Result<std::unique_ptr<TransitionsBook>> Open(const std::string& path, StoreOptions options = {});
  ~TransitionsBook();
  TransitionsBook(const TransitionsBook&) = delete;
  TransitionsBook& operator=(const TransitionsBook&) = delete;

  // Inserts one transition in its own transaction.
  Status Append(const control::Transition& t);
  // Inserts several in one transaction; all or none.
  Status AppendAll(const std::vector<control::Transition>& ts);

  // One step of the owner, in one transaction: the transition it recorded (t may be null), its
  // answer to lockstep step `step` (none when step < 0) and its whole resume state, replacing
  // the zone's last. A crash leaves all of it or none, so book, answers and state always agree.
  Status CommitStep(const std::string& zone_id, const control::Transition* t, int64_t step, const std::string& answer,
                    const std::string& state);
  // The resume state last committed for the zone, if any.
  Result<std::optional<std::string>> LoadState(const std::string& zone_id) const;
  // The answer committed for the zone's `step`, if any.
  Result<std::optional<std::string>> LoadAnswer(const std::string& zone_id, int64_t step) const;
  // Fault injection for tests: called inside CommitStep's transaction, after its writes and
  // before COMMIT, with the transition's seq (0 when none); in AppendAll's, once per transition.
  void SetBeforeCommitHook(std::function<void(int64_t seq)> hook) { before_commit_ = std::move(hook); }

  // All transitions of a zone in sequence order.
  Result<std::vector<control::Transition>> Load(const std::string& zone_id) const;
  Result<std::vector<std::string>> Zones() const;
  // Largest seq stored for the zone, 0 if none.
  Result<int64_t> MaxSeq(const std::string& zone_id) const;
  Result<int64_t> Count(const std::string& zone_id) const;
  // Largest n such that 1..n are all stored (0 if seq 1 is missing): what a resend must follow.
  Result<int64_t> ContiguousSeq(const std::string& zone_id) const;
  // Missing ranges [first, last] below the largest stored seq.
  Result<std::vector<std::pair<int64_t, int64_t>>> Gaps(const std::string& zone_id) const;
  // Transitions first..last of a zone, in order.
  Result<std::vector<control::Transition>> LoadRange(const std::string& zone_id, int64_t first, int64_t last) const;
  const std::string& path() const;

 private:
  explicit TransitionsBook(std::unique_ptr<SqliteDb> db) : db_(std::move(db)) {}
  Status Insert(const control::Transition& t);
  Result<int64_t> ScalarForZone(const char* sql, const std::string& zone, const char* what) const;

  std::function<void(int64_t)> before_commit_;
  std::unique_ptr<SqliteDb> db_;
  std::unique_ptr<Statement> insert_;  // declared after db_: finalized before it closes
};

}  // namespace plugtherm::storage
