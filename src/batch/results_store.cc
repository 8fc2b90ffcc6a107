#include "batch/results_store.h"

#include <sqlite3.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "snookie/error.h"

namespace snookie::batch {
namespace {

constexpr const char* kSchema = R"(
CREATE TABLE batch (spec TEXT NOT NULL, spec_sha256 TEXT NOT NULL, version TEXT NOT NULL,
                    revision TEXT NOT NULL, started TEXT NOT NULL, grid_points INTEGER NOT NULL,
                    runs_per_point INTEGER NOT NULL, base_world TEXT NOT NULL,
                    base_name TEXT NOT NULL, base_dir TEXT NOT NULL, spec_dir TEXT NOT NULL,
                    shard INTEGER NOT NULL, shards INTEGER NOT NULL);
CREATE TABLE runs (point INTEGER NOT NULL, run INTEGER NOT NULL, seed TEXT NOT NULL,
                   drawn TEXT NOT NULL, grid TEXT NOT NULL, outcome TEXT NOT NULL, error TEXT NOT NULL,
                   contact_time REAL, contact_obstacle TEXT NOT NULL, detection_time REAL,
                   angle_error_deg REAL, min_clearance REAL, path_length REAL NOT NULL,
                   simulated_s REAL NOT NULL, wall_s REAL NOT NULL, detection_distance REAL,
                   goal_time REAL, contact_x REAL, contact_y REAL, contact_z REAL,
                   detections INTEGER NOT NULL, false_detections INTEGER NOT NULL,
                   PRIMARY KEY (point, run));
)";

constexpr int kRunColumns = 22;  // before the columns of the drawn values
// The run's own columns, in the order of the table and of RunRow.
constexpr const char* kRunColumnNames =
    "point, run, seed, drawn, grid, outcome, error, contact_time, contact_obstacle, "
    "detection_time, angle_error_deg, min_clearance, path_length, simulated_s, wall_s, "
    "detection_distance, goal_time, contact_x, contact_y, contact_z, detections, "
    "false_detections";

// An SQL identifier: the key path in double quotes.
std::string quoted(const std::string& name) {
  std::string q = "\"";
  for (char c : name) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  throw Error(file, 0, 0, "", what);
}

void bind(sqlite3_stmt* s, int i, const std::optional<double>& x) {
  if (x) {
    sqlite3_bind_double(s, i, *x);
  } else {
    sqlite3_bind_null(s, i);
  }
}
void bind(sqlite3_stmt* s, int i, const std::string& x) {
  sqlite3_bind_text(s, i, x.c_str(), static_cast<int>(x.size()), SQLITE_TRANSIENT);
}
std::string text(sqlite3_stmt* s, int i) {
  const unsigned char* t = sqlite3_column_text(s, i);
  return t ? reinterpret_cast<const char*>(t) : "";
}
std::optional<double> real(sqlite3_stmt* s, int i) {
  if (sqlite3_column_type(s, i) == SQLITE_NULL) return std::nullopt;
  return sqlite3_column_double(s, i);
}

}  // namespace

struct ResultsStore::Impl {
  std::string file;
  sqlite3* db = nullptr;
  sqlite3_stmt* insert = nullptr;
  ~Impl() {
    sqlite3_finalize(insert);
    sqlite3_close(db);
  }
  void check(int rc, const char* what) const {
    if (rc != SQLITE_OK && rc != SQLITE_DONE && rc != SQLITE_ROW) {
      fail(file, std::string(what) + ": " + sqlite3_errmsg(db));
    }
  }
  void exec(const char* sql) const {
    char* message = nullptr;
    if (sqlite3_exec(db, sql, nullptr, nullptr, &message) != SQLITE_OK) {
      const std::string m = message ? message : "?";
      sqlite3_free(message);
      fail(file, "SQLite: " + m);
    }
  }
  sqlite3_stmt* prepare(const char* sql) const {
    sqlite3_stmt* s = nullptr;
    check(sqlite3_prepare_v2(db, sql, -1, &s, nullptr), "SQLite");
    return s;
  }
  static std::unique_ptr<Impl> open(const std::string& file, int flags) {
    auto impl = std::make_unique<Impl>();
    impl->file = file;
    if (sqlite3_open_v2(file.c_str(), &impl->db, flags, nullptr) != SQLITE_OK) {
      fail(file, std::string("cannot open the results file: ") +
                     (impl->db ? sqlite3_errmsg(impl->db) : "out of memory"));
    }
    sqlite3_busy_timeout(impl->db, 10000);
    return impl;
  }
  std::vector<std::string> keys;  // the drawn values' columns, after the run's own
  void prepare_insert(const std::vector<std::string>& drawn_keys) {
    keys = drawn_keys;
    exec("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;");
    std::string sql = "INSERT INTO runs VALUES (?1";
    for (size_t i = 2; i <= kRunColumns + keys.size(); ++i) sql += ", ?" + std::to_string(i);
    insert = prepare((sql + ")").c_str());
  }
};

ResultsStore::ResultsStore(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ResultsStore::ResultsStore(ResultsStore&&) noexcept = default;
ResultsStore& ResultsStore::operator=(ResultsStore&&) noexcept = default;
ResultsStore::~ResultsStore() = default;

ResultsStore ResultsStore::create(const std::string& file, const BatchInfo& info) {
  std::error_code ec;
  if (std::filesystem::exists(file, ec)) {
    throw Error("<options>", 0, 0, "-o",
                "'" + file + "' exists; expected a new results file (--resume goes on with it)");
  }
  auto impl = Impl::open(file, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  impl->exec("BEGIN");
  impl->exec(kSchema);
  for (const std::string& key : info.drawn_keys) {
    impl->exec(("ALTER TABLE runs ADD COLUMN " + quoted(key)).c_str());
  }
  sqlite3_stmt* s = impl->prepare(
      "INSERT INTO batch VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13)");
  bind(s, 1, info.spec);
  bind(s, 2, info.spec_sha256);
  bind(s, 3, info.version);
  bind(s, 4, info.revision);
  bind(s, 5, info.started);
  sqlite3_bind_int64(s, 6, info.grid_points);
  sqlite3_bind_int64(s, 7, info.runs_per_point);
  bind(s, 8, info.base_world);
  bind(s, 9, info.base_name);
  bind(s, 10, info.base_dir);
  bind(s, 11, info.spec_dir);
  sqlite3_bind_int64(s, 12, info.shard);
  sqlite3_bind_int64(s, 13, info.shards);
  const int rc = sqlite3_step(s);
  sqlite3_finalize(s);
  impl->check(rc, "SQLite");
  impl->exec("COMMIT");
  impl->prepare_insert(info.drawn_keys);
  return ResultsStore(std::move(impl));
}

ResultsStore ResultsStore::resume(const std::string& file, const std::string& spec_sha256) {
  auto impl = Impl::open(file, SQLITE_OPEN_READWRITE);
  ResultsStore store(std::move(impl));
  if (store.info().spec_sha256 != spec_sha256) {
    throw Error("<options>", 0, 0, "--resume",
                "'" + file + "' holds a batch of another spec; expected the same spec to resume");
  }
  store.impl_->prepare_insert(store.info().drawn_keys);
  return store;
}

ResultsStore ResultsStore::open(const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) fail(file, "no such results file");
  ResultsStore store(Impl::open(file, SQLITE_OPEN_READONLY));
  (void)store.info();  // a file that is not a batch's fails here
  return store;
}

BatchInfo ResultsStore::info() const {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(impl_->db, "SELECT * FROM batch", -1, &s, nullptr) != SQLITE_OK) {
    fail(impl_->file,
         "not a batch's results file (no batch table); expected one that "
         "`snookie batch run` wrote");
  }
  BatchInfo info;
  const int rc = sqlite3_step(s);
  if (rc == SQLITE_ROW) {
    info.spec = text(s, 0);
    info.spec_sha256 = text(s, 1);
    info.version = text(s, 2);
    info.revision = text(s, 3);
    info.started = text(s, 4);
    info.grid_points = static_cast<long>(sqlite3_column_int64(s, 5));
    info.runs_per_point = static_cast<long>(sqlite3_column_int64(s, 6));
    info.base_world = text(s, 7);
    info.base_name = text(s, 8);
    info.base_dir = text(s, 9);
    info.spec_dir = text(s, 10);
    info.shard = static_cast<long>(sqlite3_column_int64(s, 11));
    info.shards = static_cast<long>(sqlite3_column_int64(s, 12));
  }
  sqlite3_finalize(s);
  if (rc != SQLITE_ROW) fail(impl_->file, "the batch table is empty");
  sqlite3_stmt* c = impl_->prepare("PRAGMA table_info(runs)");
  for (int i = 0; sqlite3_step(c) == SQLITE_ROW; ++i) {
    if (i >= kRunColumns) info.drawn_keys.push_back(text(c, 1));
  }
  sqlite3_finalize(c);
  return info;
}

std::set<std::pair<long, long>> ResultsStore::finished() const {
  std::set<std::pair<long, long>> out;
  sqlite3_stmt* s = impl_->prepare("SELECT point, run FROM runs");
  while (sqlite3_step(s) == SQLITE_ROW) {
    out.emplace(static_cast<long>(sqlite3_column_int64(s, 0)),
                static_cast<long>(sqlite3_column_int64(s, 1)));
  }
  sqlite3_finalize(s);
  return out;
}

void ResultsStore::write(const RunRow& r) {
  sqlite3_stmt* s = impl_->insert;
  sqlite3_reset(s);
  sqlite3_bind_int64(s, 1, r.point);
  sqlite3_bind_int64(s, 2, r.run);
  bind(s, 3, r.seed);
  bind(s, 4, r.drawn);
  bind(s, 5, r.grid);
  bind(s, 6, r.outcome);
  bind(s, 7, r.error);
  bind(s, 8, r.contact_time);
  bind(s, 9, r.contact_obstacle);
  bind(s, 10, r.detection_time);
  bind(s, 11, r.angle_error_deg);
  bind(s, 12, r.min_clearance);
  sqlite3_bind_double(s, 13, r.path_length);
  sqlite3_bind_double(s, 14, r.simulated_s);
  sqlite3_bind_double(s, 15, r.wall_s);
  bind(s, 16, r.detection_distance);
  bind(s, 17, r.goal_time);
  bind(s, 18, r.contact_x);
  bind(s, 19, r.contact_y);
  bind(s, 20, r.contact_z);
  sqlite3_bind_int64(s, 21, r.detections);
  sqlite3_bind_int64(s, 22, r.false_detections);
  // A column per drawn value: a number as REAL, any other YAML as its text.
  const nlohmann::json drawn = nlohmann::json::parse(r.drawn.empty() ? "{}" : r.drawn);
  for (size_t i = 0; i < impl_->keys.size(); ++i) {
    const int at = kRunColumns + 1 + static_cast<int>(i);
    if (!drawn.contains(impl_->keys[i])) {
      sqlite3_bind_null(s, at);
      continue;
    }
    const std::string v = drawn[impl_->keys[i]].get<std::string>();
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (!v.empty() && *end == '\0' && std::isfinite(x)) {
      sqlite3_bind_double(s, at, x);
    } else {
      bind(s, at, v);
    }
  }
  impl_->check(sqlite3_step(s), "SQLite insert");  // autocommit: one transaction per run
}

std::vector<RunRow> ResultsStore::rows() const {
  std::vector<RunRow> out;
  sqlite3_stmt* s = impl_->prepare(
      (std::string("SELECT ") + kRunColumnNames + " FROM runs ORDER BY point, run").c_str());
  while (sqlite3_step(s) == SQLITE_ROW) {
    RunRow r;
    r.point = static_cast<long>(sqlite3_column_int64(s, 0));
    r.run = static_cast<long>(sqlite3_column_int64(s, 1));
    r.seed = text(s, 2);
    r.drawn = text(s, 3);
    r.grid = text(s, 4);
    r.outcome = text(s, 5);
    r.error = text(s, 6);
    r.contact_time = real(s, 7);
    r.contact_obstacle = text(s, 8);
    r.detection_time = real(s, 9);
    r.angle_error_deg = real(s, 10);
    r.min_clearance = real(s, 11);
    r.path_length = sqlite3_column_double(s, 12);
    r.simulated_s = sqlite3_column_double(s, 13);
    r.wall_s = sqlite3_column_double(s, 14);
    r.detection_distance = real(s, 15);
    r.goal_time = real(s, 16);
    r.contact_x = real(s, 17);
    r.contact_y = real(s, 18);
    r.contact_z = real(s, 19);
    r.detections = static_cast<long>(sqlite3_column_int64(s, 20));
    r.false_detections = static_cast<long>(sqlite3_column_int64(s, 21));
    out.push_back(std::move(r));
  }
  sqlite3_finalize(s);
  return out;
}

}  // namespace snookie::batch
