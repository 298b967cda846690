// The benchmark database of compare --sqlite: the tables, columns and values that Debian's
// ompl_benchmark_statistics writes when it reads the logs of compare --ompl-log (its schema, its
// ALTER TABLE columns named from the properties, its text values left to SQLite's affinities).
#include <sqlite3.h>

#include <algorithm>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "eval/ompl_log.hpp"
#include "world/map.hpp"

namespace fb {
namespace {

constexpr const char* kSchema = R"(PRAGMA FOREIGN_KEYS = ON;
CREATE TABLE IF NOT EXISTS experiments
  (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512),
  totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER,
  version VARCHAR(128), hostname VARCHAR(1024), cpuinfo TEXT,
  date DATETIME, seed VARCHAR(24), setup TEXT);
CREATE TABLE IF NOT EXISTS plannerConfigs
  (id INTEGER PRIMARY KEY AUTOINCREMENT,
  name VARCHAR(512) NOT NULL, settings TEXT);
CREATE TABLE IF NOT EXISTS enums
  (name VARCHAR(512), value INTEGER, description TEXT,
  PRIMARY KEY (name, value));
CREATE TABLE IF NOT EXISTS runs
  (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER,
  FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE,
  FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE);
CREATE TABLE IF NOT EXISTS progress
  (runid INTEGER, time REAL, PRIMARY KEY (runid, time),
  FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE))";

class Db {
 public:
  explicit Db(const std::string& path) {
    if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK) fail(path + ": cannot create the database");
  }
  ~Db() { sqlite3_close(db_); }
  void exec(const std::string& sql) {
    char* err = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
      const std::string msg = err ? err : "?";
      sqlite3_free(err);
      fail("sqlite: " + msg);
    }
  }
  /// INSERT of text values (empty: NULL, as the script stores empty, nan and inf); the new row id.
  int64_t insert(const std::string& table, const std::vector<std::string>& columns, const std::vector<std::string>& values) {
    std::string sql = "INSERT INTO " + table + " (", marks;
    for (size_t i = 0; i < columns.size(); ++i) sql += (i ? "," : "") + columns[i], marks += i ? ",?" : "?";
    sql += ") VALUES (" + marks + ")";
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st, nullptr) != SQLITE_OK) fail("sqlite: " + std::string(sqlite3_errmsg(db_)));
    for (size_t i = 0; i < values.size(); ++i) {
      const std::string& v = values[i];
      if (v.empty() || v == "nan" || v == "inf") sqlite3_bind_null(st, static_cast<int>(i + 1));
      else sqlite3_bind_text(st, static_cast<int>(i + 1), v.c_str(), -1, SQLITE_TRANSIENT);
    }
    const int rc = sqlite3_step(st);
    sqlite3_finalize(st);
    if (rc != SQLITE_DONE) fail("sqlite: " + std::string(sqlite3_errmsg(db_)));
    return sqlite3_last_insert_rowid(db_);
  }

 private:
  [[noreturn]] static void fail(const std::string& what) { throw std::runtime_error(what); }
  sqlite3* db_ = nullptr;
};

/// The column name the script derives from a property "a b TYPE": words joined by '_'.
std::string column(const std::string& name) {
  std::string c = name;
  for (char& ch : c)
    if (ch == ' ') ch = '_';
  return c;
}

/// Planner configurations already stored, by (name, settings): the script reuses their rows.
using ConfigIds = std::map<std::pair<std::string, std::string>, int64_t>;

void writeExperiment(Db& db, const BenchmarkExperiment& e, std::vector<std::string>& run_columns, ConfigIds& configs) {
  std::vector<std::string> cols{"name", "totaltime", "timelimit", "memorylimit", "runcount", "version",
                                "hostname", "cpuinfo", "date", "seed", "setup"};
  std::vector<std::string> vals{e.name, benchmarkNumber(e.total_s), benchmarkNumber(e.time_limit_s), "0", std::to_string(e.runs_per_planner),
                                "OMPL " + omplVersion(), e.host, e.cpuinfo, e.date, e.seed, e.setup};
  for (const auto& [k, v] : e.properties) cols.push_back(k.substr(0, k.find(' '))), vals.push_back(v);
  const int64_t experiment = db.insert("experiments", cols, vals);
  for (const auto& p : e.planners) {
    std::string settings;
    for (const auto& [k, v] : p.common) settings += k + " = " + v + "\n;";
    const auto key = std::make_pair(p.name, settings);
    if (!configs.count(key)) configs[key] = db.insert("plannerConfigs", {"name", "settings"}, {p.name, settings});
    const int64_t planner = configs[key];
    for (const auto& [name, type] : e.run_properties)
      if (std::find(run_columns.begin(), run_columns.end(), column(name)) == run_columns.end()) {
        db.exec("ALTER TABLE runs ADD " + column(name) + " " + type);
        run_columns.push_back(column(name));
      }
    std::vector<std::string> rc{"experimentid", "plannerid"};
    for (const auto& [name, type] : e.run_properties) rc.push_back(column(name));
    for (const auto& run : p.runs) {
      std::vector<std::string> rv{std::to_string(experiment), std::to_string(planner)};
      rv.insert(rv.end(), run.begin(), run.end());
      db.insert("runs", rc, rv);
    }
  }
}

}  // namespace

void writeBenchmarkDatabase(const std::filesystem::path& path, const std::vector<BenchmarkExperiment>& experiments) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  std::filesystem::remove(tmp);
  {
    Db db(tmp.string());
    db.exec(kSchema);
    db.exec("BEGIN");
    if (!experiments.empty()) {
      // Experiment properties become columns, added in sorted order as the script adds them.
      std::vector<std::string> props;
      for (const auto& [k, v] : experiments[0].properties) props.push_back(k);
      std::sort(props.begin(), props.end());
      for (const auto& k : props) db.exec("ALTER TABLE experiments ADD " + k.substr(0, k.find(' ')) + " " + k.substr(k.find(' ') + 1));
      for (size_t j = 0; j < experiments[0].status_values.size(); ++j)
        db.insert("enums", {"name", "value", "description"}, {"status", std::to_string(j), experiments[0].status_values[j]});
    }
    std::vector<std::string> run_columns;
    ConfigIds configs;
    for (const auto& e : experiments) writeExperiment(db, e, run_columns, configs);
    db.exec("COMMIT");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace fb
