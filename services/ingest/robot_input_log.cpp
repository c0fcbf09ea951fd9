// SPDX-License-Identifier: Apache-2.0
// The live ingest's input log in SQLite (see robot_input_log.hpp).
#include "robot_input_log.hpp"

#include <algorithm>

namespace streak::services {
namespace {

constexpr std::int64_t kReport = 0;
constexpr std::int64_t kClock = 1;

}  // namespace

Result<std::unique_ptr<RobotInputLog>> RobotInputLog::open(const std::filesystem::path& path) {
  auto db = store::Database::open(path);
  if (!db) return db.error();
  if (Status made =
          (*db)->exec("CREATE TABLE IF NOT EXISTS robot_input ("
                      " id INTEGER PRIMARY KEY,"  // arrival order
                      " kind INTEGER NOT NULL,"   // 0 report, 1 clock
                      " stamp_s REAL NOT NULL,"
                      " household TEXT, object_id INTEGER, relation INTEGER, location_id INTEGER)");
      !made) {
    return made.error();
  }
  if (Status indexed = (*db)->exec(
          "CREATE INDEX IF NOT EXISTS robot_input_report ON robot_input (stamp_s, object_id)");
      !indexed) {
    return indexed.error();
  }
  auto insert_report = (*db)->prepare(
      "INSERT INTO robot_input (kind, stamp_s, household, object_id, relation, location_id) "
      "VALUES (?, ?, ?, ?, ?, ?)");
  if (!insert_report) return insert_report.error();
  auto insert_clock =
      (*db)->prepare("INSERT INTO robot_input (kind, stamp_s) VALUES (?, ?) RETURNING id");
  if (!insert_clock) return insert_clock.error();
  auto update_clock = (*db)->prepare("UPDATE robot_input SET stamp_s = ? WHERE id = ?");
  if (!update_clock) return update_clock.error();
  auto find_report = (*db)->prepare(
      "SELECT 1 FROM robot_input WHERE kind = 0 AND stamp_s = ? AND object_id = ? AND "
      "household = ? AND relation = ? AND location_id = ? LIMIT 1");
  if (!find_report) return find_report.error();
  std::unique_ptr<RobotInputLog> log(
      new RobotInputLog(std::move(*db), std::move(*insert_report), std::move(*insert_clock),
                        std::move(*update_clock), std::move(*find_report)));
  auto last = log->db_->prepare(
      "SELECT (SELECT COUNT(*) FROM robot_input), id, kind, stamp_s FROM robot_input "
      "ORDER BY id DESC LIMIT 1");
  if (!last) return last.error();
  auto row = last->step();
  if (!row) return row.error();
  if (*row) {
    log->n_entries_ = last->column_int(0);
    if (last->column_int(2) == kClock) {
      log->clock_row_ = last->column_int(1);
      log->clock_stamp_s_ = last->column_double(3);
    }
  }
  return log;
}

Status RobotInputLog::append(const scene::RobotReport& report) {
  insert_report_.bind(1, kReport)
      .bind(2, report.stamp_s)
      .bind(3, report.household)
      .bind(4, std::int64_t{report.object_id})
      .bind(5, std::int64_t{report.relation == scene::Relation::kInside ? 0 : 1})
      .bind(6, std::int64_t{report.location_id});
  if (Status done = insert_report_.run(); !done) return done;
  ++n_entries_;
  clock_row_.reset();
  return ok_status();
}

Result<bool> RobotInputLog::contains(const scene::RobotReport& report) {
  find_report_.bind(1, report.stamp_s)
      .bind(2, std::int64_t{report.object_id})
      .bind(3, report.household)
      .bind(4, std::int64_t{report.relation == scene::Relation::kInside ? 0 : 1})
      .bind(5, std::int64_t{report.location_id});
  auto row = find_report_.step();
  find_report_.reset();
  if (!row) return row.error();
  return *row;
}

Status RobotInputLog::append_clock(double stamp_s) {
  if (clock_row_) {
    if (stamp_s <= clock_stamp_s_) return ok_status();
    update_clock_.bind(1, stamp_s).bind(2, *clock_row_);
    if (Status done = update_clock_.run(); !done) return done;
    clock_stamp_s_ = stamp_s;
    return ok_status();
  }
  insert_clock_.bind(1, kClock).bind(2, stamp_s);
  auto row = insert_clock_.step();  // RETURNING id
  if (!row) {
    insert_clock_.reset();
    return row.error();
  }
  const std::int64_t id = insert_clock_.column_int(0);
  if (Status done = insert_clock_.run(); !done) return done;
  clock_row_ = id;
  clock_stamp_s_ = stamp_s;
  ++n_entries_;
  return ok_status();
}

Status RobotInputLog::replay(const std::function<Status(const scene::RobotReport&)>& on_report,
                             const std::function<Status(double stamp_s)>& on_clock) const {
  auto select = db_->prepare(
      "SELECT kind, stamp_s, household, object_id, relation, location_id FROM robot_input "
      "ORDER BY id");
  if (!select) return select.error();
  while (true) {
    auto row = select->step();
    if (!row) return row.error();
    if (!*row) return ok_status();
    Status done = ok_status();
    if (select->column_int(0) == kClock) {
      done = on_clock(select->column_double(1));
    } else {
      done = on_report(scene::RobotReport{
          select->column_text(2), select->column_double(1),
          static_cast<std::int32_t>(select->column_int(3)),
          select->column_int(4) == 0 ? scene::Relation::kInside : scene::Relation::kOn,
          static_cast<std::int32_t>(select->column_int(5))});
    }
    if (!done) return done;
  }
}

}  // namespace streak::services
