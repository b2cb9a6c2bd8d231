#include "grasp/grasp_database.h"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <filesystem>
#include <functional>
#include <limits>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "core/error.h"
#include "core/parallel_for.h"
#include "grasp/contacts_json.h"
#include "grasp/hull_blob.h"
#include "robot/barrett_hand.h"

namespace wg::grasp {
namespace {

constexpr int kApplicationId = 0x57474442;  // "WGDB"
constexpr const char* kFormat = "wrenchgrasp-grasps";

// A prepared statement that finalises itself; Bind* take 1-based parameter indices.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK)
      throw std::runtime_error(std::string("sqlite prepare: ") + sqlite3_errmsg(db) + " in " + sql);
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  void Bind(int i, int64_t x) { sqlite3_bind_int64(stmt_, i, x); }
  void Bind(int i, double x) { sqlite3_bind_double(stmt_, i, x); }
  void Bind(int i, const std::string& s) {
    sqlite3_bind_text(stmt_, i, s.data(), static_cast<int>(s.size()), SQLITE_TRANSIENT);
  }
  void BindBlob(int i, const std::string& bytes) {
    sqlite3_bind_blob(stmt_, i, bytes.data(), static_cast<int>(bytes.size()), SQLITE_TRANSIENT);
  }
  void BindBlob(int i, const std::vector<double>& v) {
    sqlite3_bind_blob(stmt_, i, v.data(), static_cast<int>(v.size() * sizeof(double)),
                      SQLITE_TRANSIENT);
  }
  // true while a row is available
  bool Step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw std::runtime_error(std::string("sqlite step: ") + sqlite3_errmsg(db_));
  }
  void Reset() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  int64_t Int(int col) const { return sqlite3_column_int64(stmt_, col); }
  double Real(int col) const { return sqlite3_column_double(stmt_, col); }
  std::string Text(int col) const {
    const unsigned char* t = sqlite3_column_text(stmt_, col);
    return t ? std::string(reinterpret_cast<const char*>(t), sqlite3_column_bytes(stmt_, col)) : "";
  }
  // the raw bytes of a blob (or of a value of another type, as SQLite converts it)
  std::string Bytes(int col) const {
    const void* b = sqlite3_column_blob(stmt_, col);
    const int n = sqlite3_column_bytes(stmt_, col);
    return b && n > 0 ? std::string(static_cast<const char*>(b), size_t(n)) : std::string();
  }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

std::vector<double> PoseBlob(const core::Pose& X) {
  std::vector<double> v;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) v.push_back(X.linear()(r, c));
  for (int i = 0; i < 3; ++i) v.push_back(X.translation()(i));
  return v;
}

template <int N>
std::vector<double> VectorBlob(const Eigen::Matrix<double, N, 1>& x) {
  return std::vector<double>(x.data(), x.data() + N);
}

nlohmann::json ContactsDocument(const GraspRecord& g) {
  nlohmann::json doc = ContactsToJson(g.contacts);
  for (size_t i = 0; i < g.contacts.contacts.size(); ++i) {
    if (i < g.parts.size()) doc["contacts"][i]["part"] = g.parts[i];
    if (i < g.normal_forces.size()) doc["contacts"][i]["normal_force"] = g.normal_forces[i];
  }
  return doc;
}

// The columns LoadGrasp(s) read, in the order ReadRow expects.
constexpr const char* kGraspColumns =
    "g.id, o.name, g.candidate, g.face, g.u, g.v, g.roll, g.preshape, g.standoff, g.x_oe, g.q_pre, "
    "g.q_gr, g.q_gr_distal, g.force_closure, g.epsilon, g.volume, g.torque_scale, g.rank, "
    "g.n_primitives, g.reason, g.n_planes, g.hull, g.contacts";

GraspRow ReadRow(const Statement& s) {
  GraspRow r;
  r.id = s.Int(0);
  r.object = s.Text(1);
  r.candidate = s.Int(2);
  r.face = s.Int(3);
  r.u = s.Real(4);
  r.v = s.Real(5);
  r.roll = s.Real(6);
  r.preshape = s.Int(7);
  r.standoff = s.Real(8);
  r.x_oe = s.Bytes(9);
  r.q_pre = s.Bytes(10);
  r.q_gr = s.Bytes(11);
  r.q_gr_distal = s.Bytes(12);
  r.force_closure = s.Int(13);
  r.epsilon = s.Real(14);
  r.volume = s.Real(15);
  r.torque_scale = s.Real(16);
  r.rank = s.Int(17);
  r.n_primitives = s.Int(18);
  r.reason = s.Text(19);
  r.n_planes = s.Int(20);
  r.hull = s.Bytes(21);
  r.contacts = s.Text(22);
  return r;
}

// Joint angles of a simulated grasp may pass a limit by the penetration of MuJoCo's soft joint
// limits (well under a degree at the hand's gains); anything beyond this is not a generator's.
constexpr double kJointRangeTolerance = 0.05;  // [rad]
// X_OE is a product of MuJoCo's orientation matrices: orthonormal to round-off.
constexpr double kRotationTolerance = 1e-6;

// Validation of one grasps row; each check throws naming the file, table, row and column.
class RowChecker {
 public:
  RowChecker(const std::string& path, int64_t id) : path_(path), id_(id) {}

  [[noreturn]] void Fail(const std::string& column, const std::string& message) const {
    throw core::InputError(path_, Where(column), message + " (corrupt database)");
  }
  std::string Where(const std::string& column) const {
    return "table grasps, row id " + std::to_string(id_) + ", column " + column;
  }
  void Finite(double x, const char* column) const {
    if (!std::isfinite(x)) Fail(column, "not a finite number");
  }
  void Range(double x, double lo, double hi, const char* column) const {
    Finite(x, column);
    if (x < lo || x > hi) Fail(column, Fmt(x) + " outside [" + Fmt(lo) + ", " + Fmt(hi) + "]");
  }
  void IntRange(int64_t x, int64_t lo, int64_t hi, const char* column) const {
    if (x < lo || x > hi)
      Fail(column,
           std::to_string(x) + " outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  // The doubles of a blob that must hold exactly `n` of them (n < 0: any multiple of -n).
  std::vector<double> Doubles(const std::string& bytes, int n, const char* column) const {
    const size_t want = size_t(std::abs(n)) * sizeof(double);
    if (n >= 0 ? bytes.size() != want : bytes.size() % want != 0)
      Fail(column, std::to_string(bytes.size()) + " bytes, expected " +
                       (n >= 0 ? std::to_string(want) : "a multiple of " + std::to_string(want)));
    std::vector<double> v(bytes.size() / sizeof(double));
    if (!v.empty()) std::memcpy(v.data(), bytes.data(), v.size() * sizeof(double));
    for (double x : v) Finite(x, column);
    return v;
  }
  static std::string Fmt(double x) {
    std::ostringstream s;
    s.precision(6);
    s << x;
    return s.str();
  }

 private:
  const std::string& path_;
  int64_t id_;
};

}  // namespace

GraspRecord DecodeGraspRow(const GraspRow& row, const std::string& path, PlaneLoading planes) {
  namespace hand = robot::barrett;
  const RowChecker check(path, row.id);
  const double tol = kJointRangeTolerance;
  GraspRecord g;
  g.id = row.id;
  g.object = row.object;
  check.IntRange(row.candidate, 0, std::numeric_limits<int>::max(), "candidate");
  check.IntRange(row.face, 0, 5, "face");
  check.IntRange(row.preshape, 0, std::numeric_limits<int>::max(), "preshape");
  check.Finite(row.u, "u");
  check.Finite(row.v, "v");
  check.Finite(row.roll, "roll");
  check.Range(row.standoff, 0, 1, "standoff");
  g.candidate.index = static_cast<int>(row.candidate);
  g.candidate.face = static_cast<int>(row.face);
  g.candidate.u = row.u;
  g.candidate.v = row.v;
  g.candidate.roll = row.roll;
  g.candidate.preshape = static_cast<int>(row.preshape);
  g.candidate.standoff = row.standoff;

  const std::vector<double> x = check.Doubles(row.x_oe, 12, "x_oe");
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = x[3 * r + c];
  const double off = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(off <= kRotationTolerance) || !(R.determinant() > 0))
    check.Fail("x_oe", "R_OE is not a rotation (|R^T R - I| = " + RowChecker::Fmt(off) + ", det " +
                           RowChecker::Fmt(R.determinant()) + ")");
  g.X_OE.linear() = R;
  g.X_OE.translation() << x[9], x[10], x[11];

  const Eigen::Vector4d upper = hand::MotorUpperLimits();
  auto hand_q = [&](const std::string& bytes, const char* column) {
    const std::vector<double> q = check.Doubles(bytes, 4, column);
    for (int k = 0; k < 4; ++k) check.Range(q[k], -tol, upper(k) + tol, column);
    return Eigen::Vector4d(q[0], q[1], q[2], q[3]);
  };
  g.q_pre = hand_q(row.q_pre, "q_pre");
  g.q_gr = hand_q(row.q_gr, "q_gr");
  const std::vector<double> qd = check.Doubles(row.q_gr_distal, 3, "q_gr_distal");
  for (double q : qd) check.Range(q, -tol, hand::kDistalMax + tol, "q_gr_distal");
  g.q_gr_distal << qd[0], qd[1], qd[2];

  WrenchSpace& w = g.gws;
  w.norm = GwsNorm::kL1;
  check.IntRange(row.force_closure, 0, 1, "force_closure");
  w.force_closure = row.force_closure != 0;
  check.Range(row.epsilon, 0, std::numeric_limits<double>::max(), "epsilon");
  check.Range(row.volume, 0, std::numeric_limits<double>::max(), "volume");
  check.Range(row.torque_scale, 0, std::numeric_limits<double>::max(), "torque_scale");
  check.IntRange(row.rank, 0, 6, "rank");
  check.IntRange(row.n_primitives, 0, std::numeric_limits<int>::max(), "n_primitives");
  w.epsilon = row.epsilon;
  w.volume = row.volume;
  w.torque_scale = row.torque_scale;
  w.rank = static_cast<int>(row.rank);
  w.n_primitives = static_cast<int>(row.n_primitives);
  w.reason = row.reason;
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(row.contacts);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number beyond double (e.g. 1e99999)
    check.Fail("contacts", std::string("invalid JSON: ") + e.what());
  }
  g.contacts = ParseContacts(doc, path + ": " + check.Where("contacts"));
  // ParseContacts accepted doc["contacts"] as an array of objects
  const nlohmann::json& contacts = doc["contacts"];
  for (size_t i = 0; i < contacts.size(); ++i) {
    const nlohmann::json& c = contacts[i];
    const std::string at = "contacts[" + std::to_string(i) + "].";
    const auto part = c.find("part");
    std::string name;
    if (part != c.end()) {
      if (!part->is_string()) check.Fail("contacts", at + "part: not a string");
      name = part->get<std::string>();
      if (name != "palm" && name != "f1" && name != "f2" && name != "f3")
        check.Fail("contacts", at + "part: not one of palm, f1, f2, f3");
    }
    double force = 0;
    const auto f = c.find("normal_force");
    if (f != c.end()) {
      if (!f->is_number()) check.Fail("contacts", at + "normal_force: not a number");
      force = f->get<double>();
      if (!std::isfinite(force) || force < 0)
        check.Fail("contacts", at + "normal_force: not a finite number >= 0");
    }
    g.parts.push_back(name);
    g.normal_forces.push_back(force);
  }
  // the planes last: a facet list is rebuilt from the contacts
  check.IntRange(row.n_planes, 0, kMaxStoredPlanes, "n_planes");
  if (planes == PlaneLoading::kDeferred) {
    w.deferred = DeferredPlanes{row.hull, row.n_planes, path};
    return g;
  }
  const std::string corrupt = DecodeHullBlob(row.hull, row.n_planes, g.contacts, w);
  if (!corrupt.empty()) check.Fail("hull", corrupt);
  return g;
}

namespace {

std::string FormatVector(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << "[" << v(0) << ", " << v(1) << ", " << v(2) << "]";
  return s.str();
}

}  // namespace

const char* CandidateOutcomeName(CandidateOutcome outcome) {
  switch (outcome) {
    case CandidateOutcome::kGrasp:
      return "grasp";
    case CandidateOutcome::kStartCollision:
      return "start_collision";
    case CandidateOutcome::kNoTouch:
      return "no_touch";
    case CandidateOutcome::kTooFewContacts:
      return "too_few_contacts";
    case CandidateOutcome::kSimulationError:
      return "simulation_error";
  }
  return "?";
}

std::string StableHash(const std::string& bytes) {
  uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string GraspSetFileName(const ObjectKey& key) {
  std::ostringstream id;
  id.precision(17);
  id << "schema " << kGraspDbSchemaVersion << "\n"  // a file of another schema is never reused
     << key.name << "\n"
     << key.size(0) << " " << key.size(1) << " " << key.size(2) << "\n"
     << key.friction << "\n"
     << key.hand_hash << "\n"
     << key.params_hash;
  return key.name + "-" + StableHash(id.str()).substr(0, 12) + ".sqlite";
}

GraspDatabase::GraspDatabase(const std::string& path, OpenMode mode)
    : path_(path), read_only_(mode == OpenMode::kReadOnly) {
  namespace fs = std::filesystem;
  const bool create = mode == OpenMode::kCreate;
  std::error_code ec;
  const bool exists = fs::exists(path, ec);
  if (!exists && !create) throw core::InputError(path, "", "no such grasp database");
  const bool fresh = !exists || fs::file_size(path, ec) == 0;
  if (fresh && !create) throw core::InputError(path, "", "empty file: not a grasp database");
  const int flags =
      read_only_ ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0);
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw core::InputError(path, "", "cannot open the grasp database: " + msg);
  }
  sqlite3_busy_timeout(db_, 5000);
  try {
    if (fresh) {
      CreateSchema();
    } else {
      VerifySchema();
    }
    if (!read_only_) {
      Exec("PRAGMA journal_mode=WAL");
      // with WAL, NORMAL keeps every committed transaction across a process kill (only an OS
      // crash or power loss may lose the last ones), at a fraction of FULL's fsyncs
      Exec("PRAGMA synchronous=NORMAL");
    }
    Exec("PRAGMA foreign_keys=ON");
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

GraspDatabase::~GraspDatabase() {
  if (!db_) return;
  if (!read_only_) {
    // back to a rollback journal: the WAL is checkpointed into the file and removed, so the closed
    // file is complete on its own and a read-only open finds nothing to recover. Only the last
    // connection can switch; with another one open the file simply stays in WAL mode (no wait).
    sqlite3_busy_timeout(db_, 0);
    sqlite3_exec(db_, "PRAGMA journal_mode=DELETE", nullptr, nullptr, nullptr);
  }
  sqlite3_close(db_);
}

void GraspDatabase::RequireWritable(const char* what) const {
  if (read_only_)
    throw std::logic_error(path_ + ": " + what + " through a grasp database opened read-only");
}

void GraspDatabase::Exec(const char* sql) {
  char* err = nullptr;
  const int rc = sqlite3_exec(db_, sql, nullptr, nullptr, &err);
  if (rc != SQLITE_OK) {
    const std::string msg = err ? err : sqlite3_errstr(rc);
    sqlite3_free(err);
    if (rc == SQLITE_NOTADB || rc == SQLITE_CORRUPT)
      throw core::InputError(path_, "", "not a valid SQLite file (" + msg + ")");
    throw std::runtime_error(path_ + ": " + msg + " in " + sql);
  }
}

void GraspDatabase::CreateSchema() {
  Exec("BEGIN IMMEDIATE");
  Exec(R"sql(
    CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
    CREATE TABLE objects(
      id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE,
      size_x REAL NOT NULL, size_y REAL NOT NULL, size_z REAL NOT NULL,
      mass REAL NOT NULL, friction REAL NOT NULL,
      hand_hash TEXT NOT NULL, params_hash TEXT NOT NULL, params_json TEXT NOT NULL,
      n_candidates INTEGER NOT NULL, complete INTEGER NOT NULL DEFAULT 0);
    CREATE TABLE candidates(
      object_id INTEGER NOT NULL REFERENCES objects(id), idx INTEGER NOT NULL,
      outcome INTEGER NOT NULL, PRIMARY KEY(object_id, idx)) WITHOUT ROWID;
    CREATE TABLE grasps(
      id INTEGER PRIMARY KEY, object_id INTEGER NOT NULL REFERENCES objects(id),
      candidate INTEGER NOT NULL, face INTEGER NOT NULL, u REAL NOT NULL, v REAL NOT NULL,
      roll REAL NOT NULL, preshape INTEGER NOT NULL, standoff REAL NOT NULL,
      x_oe BLOB NOT NULL, q_pre BLOB NOT NULL, q_gr BLOB NOT NULL, q_gr_distal BLOB NOT NULL,
      force_closure INTEGER NOT NULL, epsilon REAL NOT NULL, volume REAL NOT NULL,
      torque_scale REAL NOT NULL, rank INTEGER NOT NULL, n_primitives INTEGER NOT NULL,
      reason TEXT NOT NULL, n_planes INTEGER NOT NULL, hull BLOB NOT NULL,
      contacts TEXT NOT NULL, UNIQUE(object_id, candidate));
  )sql");
  {
    Statement s(db_, "INSERT INTO meta(key, value) VALUES (?, ?)");
    s.Bind(1, std::string("format"));
    s.Bind(2, std::string(kFormat));
    s.Step();
    s.Reset();
    s.Bind(1, std::string("schema"));
    s.Bind(2, std::to_string(kGraspDbSchemaVersion));
    s.Step();
  }
  Exec(("PRAGMA user_version=" + std::to_string(kGraspDbSchemaVersion)).c_str());
  Exec(("PRAGMA application_id=" + std::to_string(kApplicationId)).c_str());
  Exec("COMMIT");
}

void GraspDatabase::VerifySchema() {
  auto pragma = [&](const char* sql) -> int64_t {
    sqlite3_stmt* st = nullptr;
    int rc = sqlite3_prepare_v2(db_, sql, -1, &st, nullptr);
    if (rc == SQLITE_OK) rc = sqlite3_step(st);
    const int64_t v = rc == SQLITE_ROW ? sqlite3_column_int64(st, 0) : 0;
    sqlite3_finalize(st);
    if (rc != SQLITE_ROW) {
      const int code = sqlite3_errcode(db_);
      const std::string msg = sqlite3_errmsg(db_);
      if (code == SQLITE_NOTADB || code == SQLITE_CORRUPT)
        throw core::InputError(path_, "",
                               "not a grasp database: not a valid SQLite file (" + msg + ")");
      throw core::InputError(path_, "", "cannot read the grasp database: " + msg);
    }
    return v;
  };
  const int64_t app = pragma("PRAGMA application_id");
  if (app != kApplicationId)
    throw core::InputError(
        path_, "",
        "not a wrenchgrasp grasp database (SQLite application_id " + std::to_string(app) + ")");
  const int64_t version = pragma("PRAGMA user_version");
  // Refused, not migrated: a version-1 file has no facet lists, and making them means a qhull
  // run per grasp (~5 ms) and a write, which a read-only shared set does not allow; cached sets
  // are not hit anyway, as GraspSetFileName changes with the version.
  if (version != kGraspDbSchemaVersion)
    throw core::InputError(
        path_, "",
        "grasp database schema version " + std::to_string(version) +
            ", this program reads version " + std::to_string(kGraspDbSchemaVersion) +
            ": delete the file and regenerate it with `wrenchgrasp grasps generate --scenario "
            "<scenario.yaml> --db " +
            path_ + "` (or let `wrenchgrasp run` make its set again)");
  // a damaged page shows here rather than halfway through a command
  sqlite3_stmt* st = nullptr;
  int rc = sqlite3_prepare_v2(db_, "PRAGMA quick_check", -1, &st, nullptr);
  std::string result = "?";
  if (rc == SQLITE_OK && sqlite3_step(st) == SQLITE_ROW)
    result = reinterpret_cast<const char*>(sqlite3_column_text(st, 0));
  else
    result = sqlite3_errmsg(db_);
  sqlite3_finalize(st);
  if (result != "ok") throw core::InputError(path_, "", "corrupt grasp database: " + result);
  // every table and column this program reads: a file lacking one is not a database it wrote
  const std::vector<std::pair<const char*, std::vector<const char*>>> tables = {
      {"meta", {"key", "value"}},
      {"objects",
       {"id", "name", "size_x", "size_y", "size_z", "mass", "friction", "hand_hash", "params_hash",
        "params_json", "n_candidates", "complete"}},
      {"candidates", {"object_id", "idx", "outcome"}},
      {"grasps", {"id",       "object_id",    "candidate",   "face",          "u",
                  "v",        "roll",         "preshape",    "standoff",      "x_oe",
                  "q_pre",    "q_gr",         "q_gr_distal", "force_closure", "epsilon",
                  "volume",   "torque_scale", "rank",        "n_primitives",  "reason",
                  "n_planes", "hull",         "contacts"}}};
  for (const auto& [table, columns] : tables) {
    std::vector<std::string> have;
    Statement info(db_, (std::string("PRAGMA table_info(") + table + ")").c_str());
    while (info.Step()) have.push_back(info.Text(1));
    if (have.empty())
      throw core::InputError(path_, std::string("table ") + table,
                             "missing: not a wrenchgrasp grasp database of schema version " +
                                 std::to_string(kGraspDbSchemaVersion));
    for (const char* column : columns)
      if (std::find(have.begin(), have.end(), column) == have.end())
        throw core::InputError(path_, std::string("table ") + table + ", column " + column,
                               "missing: not a wrenchgrasp grasp database of schema version " +
                                   std::to_string(kGraspDbSchemaVersion));
  }
  try {
    Statement s(db_, "SELECT value FROM meta WHERE key = 'format'");
    if (!s.Step() || s.Text(0) != kFormat)
      throw core::InputError(path_, "", "not a wrenchgrasp grasp database (meta.format)");
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const core::InputError*>(&e)) throw;
    throw core::InputError(path_, "", std::string("not a wrenchgrasp grasp database: ") + e.what());
  }
}

std::string GraspDatabase::DescribeMismatch(const ObjectSummary& stored,
                                            const ObjectKey& key) const {
  const ObjectKey& s = stored.key;
  std::vector<std::string> diff;
  if ((s.size - key.size).cwiseAbs().maxCoeff() > 1e-12)
    diff.push_back("size " + FormatVector(s.size) + " (wanted " + FormatVector(key.size) + ")");
  if (std::abs(s.friction - key.friction) > 1e-12)
    diff.push_back("friction " + std::to_string(s.friction) + " (wanted " +
                   std::to_string(key.friction) + ")");
  if (s.hand_hash != key.hand_hash)
    diff.push_back("hand model " + s.hand_hash + " (this program's: " + key.hand_hash + ")");
  if (s.params_hash != key.params_hash)
    diff.push_back("generator parameters " + s.params_json + " (wanted " + key.params_json + ")");
  else if (s.n_candidates != key.n_candidates)
    diff.push_back("candidate count " + std::to_string(s.n_candidates) + " (wanted " +
                   std::to_string(key.n_candidates) + ")");
  std::string msg;
  for (size_t i = 0; i < diff.size(); ++i) msg += (i ? "; " : "") + diff[i];
  return msg;
}

std::optional<ObjectSummary> GraspDatabase::MatchObject(const ObjectKey& key) const {
  std::optional<ObjectSummary> stored = FindObject(key.name);
  if (!stored) return std::nullopt;
  const std::string diff = DescribeMismatch(*stored, key);
  if (!diff.empty())
    throw core::InputError(path_, "objects." + key.name,
                           "the grasps of object '" + key.name + "' were made for another " + diff +
                               "; use another --db file or delete this one");
  return stored;
}

int64_t GraspDatabase::EnsureObject(const ObjectKey& key) {
  if (const std::optional<ObjectSummary> stored = MatchObject(key)) return stored->id;
  RequireWritable("adding an object");
  Statement s(db_,
              "INSERT INTO objects(name, size_x, size_y, size_z, mass, friction, hand_hash, "
              "params_hash, params_json, n_candidates) VALUES (?,?,?,?,?,?,?,?,?,?)");
  s.Bind(1, key.name);
  for (int i = 0; i < 3; ++i) s.Bind(2 + i, key.size(i));
  s.Bind(5, key.mass);
  s.Bind(6, key.friction);
  s.Bind(7, key.hand_hash);
  s.Bind(8, key.params_hash);
  s.Bind(9, key.params_json);
  s.Bind(10, int64_t(key.n_candidates));
  s.Step();
  return sqlite3_last_insert_rowid(db_);
}

std::vector<ObjectSummary> GraspDatabase::ListObjects() const {
  std::vector<ObjectSummary> out;
  Statement s(db_,
              "SELECT id, name, size_x, size_y, size_z, mass, friction, hand_hash, params_hash, "
              "params_json, n_candidates, complete FROM objects ORDER BY id");
  while (s.Step()) {
    ObjectSummary o;
    o.id = s.Int(0);
    o.key.name = s.Text(1);
    o.key.size << s.Real(2), s.Real(3), s.Real(4);
    o.key.mass = s.Real(5);
    o.key.friction = s.Real(6);
    o.key.hand_hash = s.Text(7);
    o.key.params_hash = s.Text(8);
    o.key.params_json = s.Text(9);
    o.key.n_candidates = static_cast<int>(s.Int(10));
    o.complete = s.Int(11) != 0;
    o.outcome_counts.assign(kNumCandidateOutcomes, 0);
    auto fail = [&](const char* column, const std::string& message) {
      throw core::InputError(path_,
                             "table objects, row id " + std::to_string(o.id) + ", column " + column,
                             message + " (corrupt database)");
    };
    for (int i = 0; i < 3; ++i)
      if (!(o.key.size(i) > 0) || !std::isfinite(o.key.size(i)))
        fail(i == 0 ? "size_x" : i == 1 ? "size_y" : "size_z", "not a finite length > 0");
    if (!std::isfinite(o.key.mass) || o.key.mass < 0) fail("mass", "not a finite mass >= 0");
    if (!std::isfinite(o.key.friction) || o.key.friction < 0)
      fail("friction", "not a finite coefficient >= 0");
    if (s.Int(10) < 0 || s.Int(10) > std::numeric_limits<int>::max())
      fail("n_candidates", "out of range");
    if (s.Int(11) != 0 && s.Int(11) != 1) fail("complete", "neither 0 nor 1");
    if (!nlohmann::json::accept(o.key.params_json)) fail("params_json", "invalid JSON");
    out.push_back(o);
  }
  for (ObjectSummary& o : out) {
    Statement c(db_,
                "SELECT outcome, count(*) FROM candidates WHERE object_id = ? GROUP BY outcome");
    c.Bind(1, o.id);
    while (c.Step()) {
      const int k = static_cast<int>(c.Int(0));
      if (k >= 0 && k < kNumCandidateOutcomes) o.outcome_counts[k] = static_cast<int>(c.Int(1));
      o.candidates_done += static_cast<int>(c.Int(1));
    }
    Statement g(db_, "SELECT count(*), sum(force_closure) FROM grasps WHERE object_id = ?");
    g.Bind(1, o.id);
    if (g.Step()) {
      o.grasps = static_cast<int>(g.Int(0));
      o.force_closure = static_cast<int>(g.Int(1));
    }
  }
  return out;
}

std::optional<ObjectSummary> GraspDatabase::FindObject(const std::string& name) const {
  for (ObjectSummary& o : ListObjects())
    if (o.key.name == name) return o;
  return std::nullopt;
}

ObjectSummary GraspDatabase::RequireObject(const std::string& name, const Eigen::Vector3d& size,
                                           double friction) const {
  const std::optional<ObjectSummary> o = FindObject(name);
  if (!o) {
    std::string have;
    for (const ObjectSummary& s : ListObjects()) have += (have.empty() ? "" : ", ") + s.key.name;
    throw core::InputError(path_, "objects." + name,
                           "no grasps for this object (the database has: " +
                               (have.empty() ? std::string("none") : have) + ")");
  }
  std::vector<std::string> diff;
  if ((o->key.size - size).cwiseAbs().maxCoeff() > 1e-12)
    diff.push_back("size " + FormatVector(o->key.size) + " (scenario: " + FormatVector(size) + ")");
  if (std::abs(o->key.friction - friction) > 1e-12)
    diff.push_back("friction " + std::to_string(o->key.friction) +
                   " (scenario: " + std::to_string(friction) + ")");
  if (!diff.empty()) {
    std::string msg = "stale grasp set: made for another object, ";
    for (size_t i = 0; i < diff.size(); ++i) msg += (i ? "; " : "") + diff[i];
    throw core::InputError(path_, "objects." + name, msg);
  }
  if (!o->complete)
    throw core::InputError(path_, "objects." + name,
                           "incomplete grasp set (" + std::to_string(o->candidates_done) + " of " +
                               std::to_string(o->key.n_candidates) +
                               " candidates simulated): finish it with `wrenchgrasp grasps "
                               "generate` on the same file");
  return *o;
}

std::vector<int> GraspDatabase::DoneCandidates(int64_t object_id) const {
  std::vector<int> out;
  Statement s(db_, "SELECT idx FROM candidates WHERE object_id = ? ORDER BY idx");
  s.Bind(1, object_id);
  while (s.Step()) out.push_back(static_cast<int>(s.Int(0)));
  return out;
}

std::optional<CandidateResult> GraspDatabase::LoadCandidateResult(int64_t object_id,
                                                                  int candidate) const {
  Statement done(db_, "SELECT outcome FROM candidates WHERE object_id = ? AND idx = ?");
  done.Bind(1, object_id);
  done.Bind(2, int64_t(candidate));
  if (!done.Step()) return std::nullopt;
  CandidateResult r;
  r.index = candidate;
  r.outcome = static_cast<CandidateOutcome>(done.Int(0));
  Statement grasp(db_, "SELECT id FROM grasps WHERE object_id = ? AND candidate = ?");
  grasp.Bind(1, object_id);
  grasp.Bind(2, int64_t(candidate));
  if (grasp.Step()) r.grasp = LoadGrasp(grasp.Int(0));
  return r;
}

void GraspDatabase::CommitBatch(int64_t object_id, const std::vector<CandidateResult>& batch) {
  RequireWritable("writing grasps");
  Exec("BEGIN IMMEDIATE");
  try {
    Statement done(db_, "INSERT OR IGNORE INTO candidates(object_id, idx, outcome) VALUES (?,?,?)");
    Statement grasp(
        db_,
        "INSERT INTO grasps(object_id, candidate, face, u, v, roll, preshape, standoff, "
        "x_oe, q_pre, q_gr, q_gr_distal, force_closure, epsilon, volume, torque_scale, "
        "rank, n_primitives, reason, n_planes, hull, contacts) "
        "VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
    for (const CandidateResult& r : batch) {
      done.Reset();
      done.Bind(1, object_id);
      done.Bind(2, int64_t(r.index));
      done.Bind(3, int64_t(static_cast<int>(r.outcome)));
      done.Step();
      // a candidate marked done earlier (a batch written twice) keeps its first grasp
      if (sqlite3_changes(db_) == 0 || r.outcome != CandidateOutcome::kGrasp || !r.grasp) continue;
      const GraspRecord& g = *r.grasp;
      grasp.Reset();
      grasp.Bind(1, object_id);
      grasp.Bind(2, int64_t(r.index));
      grasp.Bind(3, int64_t(g.candidate.face));
      grasp.Bind(4, g.candidate.u);
      grasp.Bind(5, g.candidate.v);
      grasp.Bind(6, g.candidate.roll);
      grasp.Bind(7, int64_t(g.candidate.preshape));
      grasp.Bind(8, g.candidate.standoff);
      grasp.BindBlob(9, PoseBlob(g.X_OE));
      grasp.BindBlob(10, VectorBlob<4>(g.q_pre));
      grasp.BindBlob(11, VectorBlob<4>(g.q_gr));
      grasp.BindBlob(12, VectorBlob<3>(g.q_gr_distal));
      grasp.Bind(13, int64_t(g.gws.force_closure ? 1 : 0));
      grasp.Bind(14, g.gws.epsilon);
      grasp.Bind(15, g.gws.volume);
      grasp.Bind(16, g.gws.torque_scale);
      grasp.Bind(17, int64_t(g.gws.rank));
      grasp.Bind(18, int64_t(g.gws.n_primitives));
      grasp.Bind(19, g.gws.reason);
      grasp.Bind(20, int64_t(g.gws.n_planes()));
      grasp.BindBlob(21, EncodeHullBlob(g.contacts, g.gws));
      grasp.Bind(22, ContactsDocument(g).dump());
      grasp.Step();
    }
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
  Exec("COMMIT");
}

void GraspDatabase::MarkComplete(int64_t object_id) {
  RequireWritable("marking a set complete");
  Statement s(db_, "UPDATE objects SET complete = 1 WHERE id = ?");
  s.Bind(1, object_id);
  s.Step();
}

namespace {

// The rows of a query decoded while they are read: SQLite's connection stays on this thread,
// which hands the rows to decoding threads in chunks as it reads them (reading alone is ~10 ms of
// the default box's set, decoding ~55 ms of CPU without the planes) and decodes too once the
// last row is read. The result and the error thrown, that of the first corrupt row in the
// query's order, do not depend on the thread count.
class PipelinedDecoder {
 public:
  PipelinedDecoder(const std::string& path, PlaneLoading planes) : path_(path), planes_(planes) {}

  std::vector<GraspRecord> Run(Statement& s) {
    const unsigned workers = std::max(1u, std::thread::hardware_concurrency()) - 1;
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < workers; ++t) pool.emplace_back([this] { Decode(); });
    std::exception_ptr read_error;
    try {
      Read(s);
    } catch (...) {
      read_error = std::current_exception();
    }
    Finish();
    Decode();
    for (std::thread& th : pool) th.join();
    if (read_error) std::rethrow_exception(read_error);
    std::vector<GraspRecord> out;
    for (Chunk& c : chunks_) {
      for (const std::exception_ptr& e : c.errors)
        if (e) std::rethrow_exception(e);
      for (GraspRecord& g : c.out) out.push_back(std::move(g));
    }
    return out;
  }

 private:
  static constexpr size_t kChunkRows = 32;
  struct Chunk {
    std::vector<GraspRow> rows;
    std::vector<GraspRecord> out;
    std::vector<std::exception_ptr> errors;
  };

  void Read(Statement& s) {
    Chunk chunk;
    while (s.Step()) {
      chunk.rows.push_back(ReadRow(s));
      if (chunk.rows.size() == kChunkRows) Hand(std::move(chunk)), chunk = Chunk();
    }
    if (!chunk.rows.empty()) Hand(std::move(chunk));
  }
  void Hand(Chunk chunk) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      chunks_.push_back(std::move(chunk));  // a deque: the chunks being decoded stay in place
    }
    ready_.notify_one();
  }
  void Finish() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      read_all_ = true;
    }
    ready_.notify_all();
  }
  // Decodes chunks until every chunk read is taken and the reading is over.
  void Decode() {
    while (true) {
      Chunk* c = nullptr;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        ready_.wait(lock, [this] { return next_ < chunks_.size() || read_all_; });
        if (next_ == chunks_.size()) return;
        c = &chunks_[next_++];
      }
      c->out.resize(c->rows.size());
      c->errors.resize(c->rows.size());
      for (size_t i = 0; i < c->rows.size(); ++i) {
        try {
          c->out[i] = DecodeGraspRow(c->rows[i], path_, planes_);
        } catch (...) {
          c->errors[i] = std::current_exception();
        }
      }
    }
  }

  const std::string& path_;
  const PlaneLoading planes_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Chunk> chunks_;
  size_t next_ = 0;  // the first chunk no thread has taken
  bool read_all_ = false;
};

}  // namespace

void LoadDeferredPlanes(std::vector<GraspRecord>& G, const std::vector<int>& which) {
  std::vector<int> todo;
  for (int i : which)
    if (G.at(i).gws.planes_deferred()) todo.push_back(i);
  std::sort(todo.begin(), todo.end());  // each grasp once, however often `which` names it
  todo.erase(std::unique(todo.begin(), todo.end()), todo.end());
  // a grasp's ~650 planes take ~80 us, so a few grasps already pay for a thread
  core::ParallelFor(todo.size(), 8, [&](size_t k) {
    GraspRecord& g = G[todo[k]];
    DeferredPlanes stored = std::move(*g.gws.deferred);
    g.gws.deferred.reset();
    const std::string corrupt = DecodeHullBlob(stored.blob, stored.n_planes, g.contacts, g.gws);
    if (corrupt.empty()) return;
    const std::string path = stored.path;
    g.gws.deferred = std::move(stored);  // still deferred: a later load reports the same error
    RowChecker(path, g.id).Fail("hull", corrupt);
  });
}

std::vector<GraspRecord> GraspDatabase::LoadGrasps(const std::string& object,
                                                   PlaneLoading planes) const {
  Statement s(db_, (std::string("SELECT ") + kGraspColumns +
                    " FROM grasps g JOIN objects o ON g.object_id = o.id WHERE o.name = ? "
                    "ORDER BY g.id")
                       .c_str());
  s.Bind(1, object);
  return PipelinedDecoder(path_, planes).Run(s);
}

std::optional<GraspRecord> GraspDatabase::LoadGrasp(int64_t id) const {
  Statement s(db_, (std::string("SELECT ") + kGraspColumns +
                    " FROM grasps g JOIN objects o ON g.object_id = o.id WHERE g.id = ?")
                       .c_str());
  s.Bind(1, id);
  if (!s.Step()) return std::nullopt;
  return DecodeGraspRow(ReadRow(s), path_);
}

int64_t GraspDatabase::FileBytes() {
  if (!read_only_)
    sqlite3_wal_checkpoint_v2(db_, nullptr, SQLITE_CHECKPOINT_TRUNCATE, nullptr, nullptr);
  std::error_code ec;
  const auto n = std::filesystem::file_size(path_, ec);
  return ec ? -1 : static_cast<int64_t>(n);
}

}  // namespace wg::grasp
