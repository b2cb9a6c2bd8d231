// The grasp database alone (no MuJoCo): record round trip, stored planes = recomputation, batch
// idempotence, refusal of stale/foreign/corrupt files, and a SIGKILL in the middle of writing.
#include "grasp/grasp_database.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <thread>

#include "core/error.h"
#include "grasp/quality.h"

namespace wg::grasp {
namespace {

namespace fs = std::filesystem;

std::string TempPath(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("wg_grasp_db_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(p.string() + suffix);
  return p.string();
}

// Removes this process's temp folder after the last test.
class TempCleanUp : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(fs::temp_directory_path() / ("wg_grasp_db_test_" + std::to_string(getpid())),
                   ec);
  }
};
[[maybe_unused]] ::testing::Environment* const kCleanUp =
    ::testing::AddGlobalTestEnvironment(new TempCleanUp);

ObjectKey Key() {
  ObjectKey k;
  k.name = "box";
  k.size << 0.06, 0.06, 0.2;
  k.mass = 0.5;
  k.friction = 0.8;
  k.hand_hash = "hand-1";
  k.params_json = R"({"spacing":0.03})";
  k.params_hash = StableHash(k.params_json);
  k.n_candidates = 100;
  return k;
}

// A deterministic synthetic grasp for candidate i: three or four contacts on the box's faces.
CandidateResult Synthetic(int i) {
  CandidateResult r;
  r.index = i;
  if (i % 3 == 2) {
    r.outcome = CandidateOutcome::kTooFewContacts;
    return r;
  }
  r.outcome = CandidateOutcome::kGrasp;
  GraspRecord g;
  g.object = "box";
  g.candidate.index = i;
  g.candidate.face = i % 6;
  g.candidate.u = 0.01 * (i % 5);
  g.candidate.roll = 0.1 * i;
  g.candidate.preshape = i % 3;
  g.candidate.standoff = 0.04;
  g.X_OE.linear() =
      Eigen::AngleAxisd(0.3 + i, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  g.X_OE.translation() << 0.1, 0.02 * i, -0.03;
  g.q_pre << 0.5, 0.5, 0.5, 0.5;
  g.q_gr << 0.5, 1.0 + 0.001 * i, 1.1, 1.2;
  g.q_gr_distal << 0.3, 0.4, 0.5;
  g.contacts.params.mu = 0.8;
  g.contacts.r_max = 0.11;
  const double z = -0.08 + 0.001 * i;
  g.contacts.contacts = {
      {Eigen::Vector3d(0.03, 0.01, z), -Eigen::Vector3d::UnitX(), std::nullopt, {}},
      {Eigen::Vector3d(-0.03, 0.0, z), Eigen::Vector3d::UnitX(), std::nullopt, {}},
      {Eigen::Vector3d(0.0, 0.03, z + 0.02), -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX(),
       0.5}};
  if (i % 2 == 0)
    g.contacts.contacts.push_back({Eigen::Vector3d(0, -0.03, z), Eigen::Vector3d::UnitY(), {}, {}});
  for (size_t k = 0; k < g.contacts.contacts.size(); ++k) {
    g.parts.push_back(k == 0 ? "palm" : "f" + std::to_string(k));
    g.normal_forces.push_back(1.0 + k);
  }
  g.gws = BuildWrenchSpace(g.contacts);
  r.grasp = g;
  return r;
}

// Planes rebuilt from stored facets (grasp/hull_blob.h) against qhull's: the same plane through
// the same six points, solved another way, so equal to round-off of unit normals and offsets of
// order 0.1.
constexpr double kRebuiltPlaneTolerance = 1e-12;

void ExpectSamePlanes(const WrenchSpace& a, const WrenchSpace& b) {
  ASSERT_EQ(a.n_planes(), b.n_planes());
  if (a.n_planes() == 0) return;
  EXPECT_LT((a.normals - b.normals).cwiseAbs().maxCoeff(), kRebuiltPlaneTolerance);
  EXPECT_LT((a.offsets - b.offsets).cwiseAbs().maxCoeff(), kRebuiltPlaneTolerance);
  // a plane through the origin stays exactly through it (WQ treats d = 0 apart)
  EXPECT_EQ((a.offsets.array() == 0).count(), (b.offsets.array() == 0).count());
}

void ExpectSameGrasp(const GraspRecord& a, const GraspRecord& b) {
  EXPECT_EQ(a.candidate.index, b.candidate.index);
  EXPECT_EQ(a.candidate.face, b.candidate.face);
  EXPECT_EQ(a.candidate.roll, b.candidate.roll);
  EXPECT_EQ(a.candidate.preshape, b.candidate.preshape);
  EXPECT_EQ(a.X_OE.matrix(), b.X_OE.matrix());
  EXPECT_EQ(a.q_pre, b.q_pre);
  EXPECT_EQ(a.q_gr, b.q_gr);
  EXPECT_EQ(a.q_gr_distal, b.q_gr_distal);
  ASSERT_EQ(a.contacts.contacts.size(), b.contacts.contacts.size());
  EXPECT_EQ(a.contacts.params.mu, b.contacts.params.mu);
  EXPECT_EQ(a.contacts.params.cone_edges, b.contacts.params.cone_edges);
  EXPECT_EQ(a.contacts.r_max, b.contacts.r_max);
  for (size_t k = 0; k < a.contacts.contacts.size(); ++k) {
    EXPECT_EQ(a.contacts.contacts[k].p, b.contacts.contacts[k].p);
    EXPECT_EQ(a.contacts.contacts[k].n, b.contacts.contacts[k].n);
    EXPECT_EQ(a.contacts.contacts[k].t.has_value(), b.contacts.contacts[k].t.has_value());
    EXPECT_EQ(a.contacts.contacts[k].mu, b.contacts.contacts[k].mu);
  }
  EXPECT_EQ(a.parts, b.parts);
  EXPECT_EQ(a.normal_forces, b.normal_forces);
  EXPECT_EQ(a.gws.force_closure, b.gws.force_closure);
  EXPECT_EQ(a.gws.epsilon, b.gws.epsilon);
  EXPECT_EQ(a.gws.volume, b.gws.volume);
  EXPECT_EQ(a.gws.torque_scale, b.gws.torque_scale);
  ExpectSamePlanes(a.gws, b.gws);
}

std::string Message(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(no core::InputError)";
}

TEST(GraspDatabase, RecordsRoundTripExactly) {
  const std::string path = TempPath("roundtrip.sqlite");
  std::vector<CandidateResult> batch;
  for (int i = 0; i < 10; ++i) batch.push_back(Synthetic(i));
  {
    GraspDatabase db(path, OpenMode::kCreate);
    const int64_t id = db.EnsureObject(Key());
    db.CommitBatch(id, batch);
  }
  GraspDatabase db(path, OpenMode::kReadWrite);
  const std::vector<GraspRecord> loaded = db.LoadGrasps("box");
  std::vector<GraspRecord> want;
  for (const auto& r : batch)
    if (r.grasp) want.push_back(*r.grasp);
  ASSERT_EQ(loaded.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    ExpectSameGrasp(loaded[i], want[i]);
    EXPECT_EQ(loaded[i].id, int64_t(i + 1)) << "ids follow the commit order";
    EXPECT_EQ(loaded[i].object, "box");
  }
  // deferred: every column but the planes now, the same planes once loaded
  std::vector<GraspRecord> deferred = db.LoadGrasps("box", PlaneLoading::kDeferred);
  ASSERT_EQ(deferred.size(), want.size());
  std::vector<int> all;
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_TRUE(deferred[i].gws.planes_deferred());
    EXPECT_EQ(deferred[i].gws.n_planes(), 0);
    all.push_back(int(i));
  }
  LoadDeferredPlanes(deferred, all);
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_FALSE(deferred[i].gws.planes_deferred());
    ExpectSameGrasp(deferred[i], want[i]);
  }
  const auto one = db.LoadGrasp(3);
  ASSERT_TRUE(one.has_value());
  ExpectSameGrasp(*one, want[2]);
  EXPECT_FALSE(db.LoadGrasp(999).has_value());
  const auto summary = db.FindObject("box");
  ASSERT_TRUE(summary.has_value());
  EXPECT_EQ(summary->candidates_done, 10);
  EXPECT_EQ(summary->grasps, static_cast<int>(want.size()));
  EXPECT_EQ(summary->outcome_counts[static_cast<int>(CandidateOutcome::kTooFewContacts)], 3);
}

TEST(GraspDatabase, StoredPlanesEqualARecomputationFromTheStoredContacts) {
  const std::string path = TempPath("planes.sqlite");
  GraspDatabase db(path, OpenMode::kCreate);
  const int64_t id = db.EnsureObject(Key());
  std::vector<CandidateResult> batch;
  for (int i = 0; i < 12; ++i) batch.push_back(Synthetic(i));
  db.CommitBatch(id, batch);
  int force_closure = 0;
  for (const GraspRecord& g : db.LoadGrasps("box")) {
    const WrenchSpace again = BuildWrenchSpace(g.contacts);
    ASSERT_TRUE(again.status.ok);
    EXPECT_EQ(again.force_closure, g.gws.force_closure);
    EXPECT_NEAR(again.epsilon, g.gws.epsilon, 1e-12);
    EXPECT_NEAR(again.volume, g.gws.volume, 1e-12 * std::max(1.0, g.gws.volume));
    ASSERT_EQ(again.n_planes(), g.gws.n_planes());
    EXPECT_LT((again.normals - g.gws.normals).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((again.offsets - g.gws.offsets).cwiseAbs().maxCoeff(), 1e-12);
    force_closure += g.gws.force_closure;
  }
  EXPECT_GT(force_closure, 0) << "the synthetic set must exercise force-closure hulls";
}

// The planes are stored as facets and rebuilt on load: M of the loaded set equals M of the set
// as generated (relative 1e-12) for wrenches in every direction, and a hull without a facet list
// (a flat wrench set: one contact) is stored as planes and comes back bit for bit.
TEST(GraspDatabase, LoadedPlanesGiveTheMOfTheGeneratedSet) {
  const std::string path = TempPath("m.sqlite");
  std::vector<CandidateResult> batch;
  for (int i = 0; i < 12; ++i) batch.push_back(Synthetic(i));
  CandidateResult flat = Synthetic(12);
  flat.grasp->contacts.contacts.resize(1);
  flat.grasp->parts.resize(1);
  flat.grasp->normal_forces.resize(1);
  flat.grasp->gws = BuildWrenchSpace(flat.grasp->contacts);
  ASSERT_LT(flat.grasp->gws.rank, 6);
  ASSERT_TRUE(flat.grasp->gws.facets.empty());
  batch.push_back(flat);
  {
    GraspDatabase db(path, OpenMode::kCreate);
    db.CommitBatch(db.EnsureObject(Key()), batch);
  }
  std::vector<WrenchSpace> generated;
  for (const CandidateResult& r : batch)
    if (r.grasp) generated.push_back(r.grasp->gws);
  const std::vector<GraspRecord> loaded =
      GraspDatabase(path, OpenMode::kReadOnly).LoadGrasps("box");
  ASSERT_EQ(loaded.size(), generated.size());
  std::mt19937 rng(5);
  std::normal_distribution<double> n01(0, 1);
  WrenchMatrix W(6, 200);
  for (int j = 0; j < W.cols(); ++j)
    for (int k = 0; k < 6; ++k) W(k, j) = (k < 3 ? 1.0 : 0.05) * n01(rng);
  int facet_sets = 0;
  for (size_t i = 0; i < loaded.size(); ++i) {
    SCOPED_TRACE(i);
    facet_sets += !loaded[i].gws.facets.empty();
    for (int j = 0; j < W.cols(); ++j) {
      const double want = WrenchQuality(generated[i], W.col(j));
      const double got = WrenchQuality(loaded[i].gws, W.col(j));
      EXPECT_NEAR(got, want, 1e-12 * std::max(1.0, want)) << j;
    }
  }
  EXPECT_EQ(facet_sets, static_cast<int>(loaded.size()) - 1) << "all but the flat one";
  EXPECT_EQ(loaded.back().gws.normals, generated.back().normals);
  EXPECT_EQ(loaded.back().gws.offsets, generated.back().offsets);
}

TEST(GraspDatabase, ABatchWrittenTwiceAddsNothing) {
  const std::string path = TempPath("twice.sqlite");
  GraspDatabase db(path, OpenMode::kCreate);
  const int64_t id = db.EnsureObject(Key());
  std::vector<CandidateResult> batch = {Synthetic(0), Synthetic(1), Synthetic(2)};
  db.CommitBatch(id, batch);
  db.CommitBatch(id, batch);
  db.CommitBatch(id, {Synthetic(1), Synthetic(3)});
  EXPECT_EQ(db.LoadGrasps("box").size(), 3u);  // 0, 1, 3 (2 has too few contacts)
  EXPECT_EQ(db.DoneCandidates(id), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(db.EnsureObject(Key()), id) << "the same key finds the same object";
}

TEST(GraspDatabase, AStaleSetIsRefusedNamingTheFileAndTheMismatch) {
  const std::string path = TempPath("stale.sqlite");
  GraspDatabase db(path, OpenMode::kCreate);
  const int64_t id = db.EnsureObject(Key());
  // an interrupted set is not one to evaluate or plan with
  std::string m = Message([&] { db.RequireObject("box", Key().size, 0.8); });
  EXPECT_NE(m.find(path), std::string::npos) << m;
  EXPECT_NE(m.find("incomplete"), std::string::npos) << m;
  db.MarkComplete(id);
  ObjectKey k = Key();
  k.size.z() = 0.25;
  m = Message([&] { db.EnsureObject(k); });
  EXPECT_NE(m.find(path), std::string::npos) << m;
  EXPECT_NE(m.find("size"), std::string::npos) << m;
  k = Key();
  k.hand_hash = "hand-2";
  m = Message([&] { db.EnsureObject(k); });
  EXPECT_NE(m.find("hand model"), std::string::npos) << m;
  k = Key();
  k.params_json = R"({"spacing":0.05})";
  k.params_hash = StableHash(k.params_json);
  m = Message([&] { db.EnsureObject(k); });
  EXPECT_NE(m.find("generator parameters"), std::string::npos) << m;
  k = Key();
  k.friction = 0.5;
  m = Message([&] { db.EnsureObject(k); });
  EXPECT_NE(m.find("friction"), std::string::npos) << m;
  // the mass is not part of generation (no gravity): another mass uses the same set
  k = Key();
  k.mass = 2.0;
  EXPECT_NO_THROW(db.EnsureObject(k));
  // evaluation against a scenario object
  EXPECT_NO_THROW(db.RequireObject("box", Key().size, 0.8));
  m = Message([&] { db.RequireObject("box", Eigen::Vector3d(0.05, 0.06, 0.2), 0.8); });
  EXPECT_NE(m.find("stale"), std::string::npos) << m;
  m = Message([&] { db.RequireObject("cup", Key().size, 0.8); });
  EXPECT_NE(m.find("cup"), std::string::npos) << m;
  // another object name is another entry
  k = Key();
  k.name = "box2";
  EXPECT_NO_THROW(db.EnsureObject(k));
  EXPECT_EQ(db.ListObjects().size(), 2u);
}

TEST(GraspDatabase, MissingCorruptAndForeignFilesAreRefused) {
  // missing, without create
  const std::string missing = TempPath("missing.sqlite");
  std::string m = Message([&] { GraspDatabase db(missing, OpenMode::kReadWrite); });
  EXPECT_NE(m.find(missing), std::string::npos) << m;
  EXPECT_FALSE(fs::exists(missing)) << "a read must not create the file";
  // not SQLite at all
  const std::string garbage = TempPath("garbage.sqlite");
  {
    std::ofstream out(garbage, std::ios::binary);
    for (int i = 0; i < 5000; ++i) out << "not a database " << i << "\n";
  }
  m = Message([&] { GraspDatabase db(garbage, OpenMode::kReadWrite); });
  EXPECT_NE(m.find(garbage), std::string::npos) << m;
  m = Message([&] { GraspDatabase db(garbage, OpenMode::kCreate); });
  EXPECT_NE(m.find("SQLite"), std::string::npos) << m;
  // an SQLite file of someone else
  const std::string foreign = TempPath("foreign.sqlite");
  {
    sqlite3* db = nullptr;
    sqlite3_open(foreign.c_str(), &db);
    sqlite3_exec(db, "CREATE TABLE t(x); INSERT INTO t VALUES (1);", nullptr, nullptr, nullptr);
    sqlite3_close(db);
  }
  m = Message([&] { GraspDatabase db(foreign, OpenMode::kCreate); });
  EXPECT_NE(m.find("not a wrenchgrasp grasp database"), std::string::npos) << m;
  // a wrenchgrasp file of another schema version
  const std::string old = TempPath("old.sqlite");
  { GraspDatabase db(old, OpenMode::kCreate); }
  {
    sqlite3* db = nullptr;
    sqlite3_open(old.c_str(), &db);
    sqlite3_exec(db, "PRAGMA user_version=99", nullptr, nullptr, nullptr);
    sqlite3_close(db);
  }
  m = Message([&] { GraspDatabase db(old, OpenMode::kReadWrite); });
  EXPECT_NE(m.find("schema version 99"), std::string::npos) << m;
  // a valid file whose pages were overwritten in the middle
  const std::string damaged = TempPath("damaged.sqlite");
  {
    GraspDatabase db(damaged, OpenMode::kCreate);
    const int64_t id = db.EnsureObject(Key());
    std::vector<CandidateResult> batch;
    for (int i = 0; i < 30; ++i) batch.push_back(Synthetic(i));
    db.CommitBatch(id, batch);
  }
  {
    std::fstream f(damaged, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(4096 + 100);
    const std::string junk(3 * 4096, '\x5a');
    f.write(junk.data(), std::streamsize(junk.size()));
  }
  m = Message([&] {
    GraspDatabase db(damaged, OpenMode::kReadWrite);
    db.LoadGrasps("box");
  });
  EXPECT_NE(m.find(damaged), std::string::npos) << m;
}

// A child writes batches in candidate order until it is SIGKILLed; the file stays valid, the
// grasps are exactly those of the candidates marked done, and finishing the writes gives the set
// of an uninterrupted run.
// A file as schema version 1 wrote it (planes as raw doubles), made here with SQLite alone.
void WriteVersion1File(const std::string& path) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  const char* sql = R"sql(
    CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
    INSERT INTO meta VALUES ('format', 'wrenchgrasp-grasps'), ('schema', '1');
    CREATE TABLE objects(id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE, size_x REAL NOT NULL,
      size_y REAL NOT NULL, size_z REAL NOT NULL, mass REAL NOT NULL, friction REAL NOT NULL,
      hand_hash TEXT NOT NULL, params_hash TEXT NOT NULL, params_json TEXT NOT NULL,
      n_candidates INTEGER NOT NULL, complete INTEGER NOT NULL DEFAULT 0);
    INSERT INTO objects VALUES (1, 'box', 0.06, 0.06, 0.2, 0.5, 0.8, 'h', 'p', '{}', 1, 1);
    CREATE TABLE candidates(object_id INTEGER NOT NULL, idx INTEGER NOT NULL,
      outcome INTEGER NOT NULL, PRIMARY KEY(object_id, idx)) WITHOUT ROWID;
    CREATE TABLE grasps(id INTEGER PRIMARY KEY, object_id INTEGER NOT NULL,
      candidate INTEGER NOT NULL, face INTEGER NOT NULL, u REAL NOT NULL, v REAL NOT NULL,
      roll REAL NOT NULL, preshape INTEGER NOT NULL, standoff REAL NOT NULL,
      x_oe BLOB NOT NULL, q_pre BLOB NOT NULL, q_gr BLOB NOT NULL, q_gr_distal BLOB NOT NULL,
      force_closure INTEGER NOT NULL, epsilon REAL NOT NULL, volume REAL NOT NULL,
      torque_scale REAL NOT NULL, rank INTEGER NOT NULL, n_primitives INTEGER NOT NULL,
      reason TEXT NOT NULL, n_planes INTEGER NOT NULL, planes BLOB NOT NULL,
      contacts TEXT NOT NULL, UNIQUE(object_id, candidate));
    PRAGMA user_version = 1;
    PRAGMA application_id = 1464288322;
  )sql";
  char* err = nullptr;
  EXPECT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, &err), SQLITE_OK) << (err ? err : "");
  sqlite3_free(err);
  sqlite3_close(db);
}

std::string FileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Refused, not migrated (grasp_database.cc says why): every mode names the file, its version
// and the command that makes the set again, and leaves the file as it was.
TEST(GraspDatabase, AVersion1FileIsRefusedNamingItsVersionAndTheCommandThatRegeneratesIt) {
  const std::string path = TempPath("v1.sqlite");
  WriteVersion1File(path);
  const std::string before = FileBytes(path);
  for (OpenMode mode : {OpenMode::kReadOnly, OpenMode::kReadWrite, OpenMode::kCreate}) {
    const std::string m = Message([&] { GraspDatabase db(path, mode); });
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find("schema version 1,"), std::string::npos) << m;
    EXPECT_NE(m.find("reads version 2"), std::string::npos) << m;
    EXPECT_NE(m.find("wrenchgrasp grasps generate --scenario"), std::string::npos) << m;
    EXPECT_NE(m.find("--db " + path), std::string::npos) << m;
  }
  EXPECT_EQ(FileBytes(path), before) << "a refused file is not touched";
  for (const char* suffix : {"-wal", "-shm", "-journal"})
    EXPECT_FALSE(fs::exists(path + suffix)) << suffix;
}

TEST(GraspDatabase, SigkillWhileWritingLeavesAValidResumableFile) {
  constexpr int kTotal = 400, kBatch = 5;
  const std::string path = TempPath("killed.sqlite");
  {
    GraspDatabase db(path, OpenMode::kCreate);
    db.EnsureObject(Key());
  }
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    GraspDatabase db(path, OpenMode::kCreate);
    const int64_t id = db.EnsureObject(Key());
    for (int i = 0; i < kTotal; i += kBatch) {
      std::vector<CandidateResult> batch;
      for (int k = i; k < i + kBatch; ++k) batch.push_back(Synthetic(k));
      db.CommitBatch(id, batch);
    }
    _exit(0);
  }
  // kill once a part has been written, at a moment unrelated to the child's transactions
  int done = 0;
  for (int tries = 0; tries < 2000 && done < 60; ++tries) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    try {
      GraspDatabase reader(path, OpenMode::kReadOnly);
      done = static_cast<int>(reader.DoneCandidates(1).size());
    } catch (const std::exception&) {
    }
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_GT(done, 0) << "the child wrote nothing";

  GraspDatabase db(path, OpenMode::kReadWrite);
  const int64_t id = db.EnsureObject(Key());
  const std::vector<int> marked = db.DoneCandidates(id);
  ASSERT_GE(marked.size(), size_t(done));
  for (size_t i = 0; i < marked.size(); ++i) ASSERT_EQ(marked[i], int(i)) << "done = a prefix";
  const std::vector<GraspRecord> partial = db.LoadGrasps("box");
  int expected = 0;
  for (int i : marked) expected += Synthetic(i).grasp.has_value();
  EXPECT_EQ(int(partial.size()), expected) << "a grasp row for every done grasp, no more";
  // resume: write what is not done
  std::vector<CandidateResult> rest;
  for (int i = static_cast<int>(marked.size()); i < kTotal; ++i) rest.push_back(Synthetic(i));
  db.CommitBatch(id, rest);
  const std::vector<GraspRecord> all = db.LoadGrasps("box");
  std::vector<GraspRecord> want;
  for (int i = 0; i < kTotal; ++i)
    if (auto r = Synthetic(i); r.grasp) want.push_back(*r.grasp);
  ASSERT_EQ(all.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(all[i].id, int64_t(i + 1));
    ExpectSameGrasp(all[i], want[i]);
  }
}

// ------------------------------------------------------------------------- read-only opens

std::string FileBytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<std::string> SideFiles(const std::string& path) {
  std::vector<std::string> out;
  for (const char* suffix : {"-wal", "-shm", "-journal"})
    if (fs::exists(path + suffix)) out.push_back(path + suffix);
  return out;
}

// A closed database of `n` synthetic candidates, complete when `complete`.
void WriteSet(const std::string& path, int n, bool complete) {
  GraspDatabase db(path, OpenMode::kCreate);
  const int64_t id = db.EnsureObject(Key());
  std::vector<CandidateResult> batch;
  for (int i = 0; i < n; ++i) batch.push_back(Synthetic(i));
  db.CommitBatch(id, batch);
  if (complete) db.MarkComplete(id);
}

TEST(GraspDatabase, AClosedWriterLeavesOneSelfContainedFile) {
  const std::string path = TempPath("closed.sqlite");
  WriteSet(path, 12, true);
  EXPECT_EQ(SideFiles(path), std::vector<std::string>{}) << "the WAL is folded back on close";
}

TEST(GraspDatabase, AReadOnlyOpenWritesNothing) {
  const std::string path = TempPath("shared.sqlite");
  WriteSet(path, 20, true);
  const std::string bytes = FileBytesOf(path);
  const auto mtime = fs::last_write_time(path);
  // a later write would show in the mtime even on a coarse clock
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  {
    GraspDatabase db(path, OpenMode::kReadOnly);
    EXPECT_TRUE(db.read_only());
    EXPECT_EQ(db.ListObjects().size(), 1u);
    EXPECT_EQ(db.LoadGrasps("box").size(), 14u);
    EXPECT_TRUE(db.LoadGrasp(3).has_value());
    EXPECT_NO_THROW(db.RequireObject("box", Key().size, 0.8));
    ASSERT_TRUE(db.MatchObject(Key()).has_value());
    EXPECT_EQ(db.EnsureObject(Key()), db.MatchObject(Key())->id) << "finding needs no write";
    EXPECT_EQ(db.DoneCandidates(1).size(), 20u);
    EXPECT_EQ(db.FileBytes(), static_cast<int64_t>(bytes.size()));
    EXPECT_EQ(SideFiles(path), std::vector<std::string>{}) << "while open";
    // every write is refused before SQLite sees it, and the handle stays usable
    EXPECT_THROW(db.CommitBatch(1, {Synthetic(100)}), std::logic_error);
    EXPECT_THROW(db.MarkComplete(1), std::logic_error);
    ObjectKey other = Key();
    other.name = "cup";
    try {
      db.EnsureObject(other);
      ADD_FAILURE() << "no error";
    } catch (const std::logic_error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("read-only"), std::string::npos) << e.what();
    }
    EXPECT_EQ(db.LoadGrasps("box").size(), 14u);
  }
  EXPECT_EQ(SideFiles(path), std::vector<std::string>{}) << "after close";
  EXPECT_EQ(FileBytesOf(path), bytes) << "the file's bytes are unchanged";
  EXPECT_EQ(fs::last_write_time(path), mtime) << "the file's mtime is unchanged";
}

TEST(GraspDatabase, AReadOnlyHandleCannotWriteEvenThroughSqlite) {
  // the read-only flag is SQLite's, not only this class's: a raw write on the same kind of open
  // fails with SQLITE_READONLY and leaves the file as it was
  const std::string path = TempPath("raw.sqlite");
  WriteSet(path, 3, true);
  const std::string bytes = FileBytesOf(path);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  EXPECT_EQ(sqlite3_exec(db, "UPDATE objects SET complete = 0", nullptr, nullptr, nullptr),
            SQLITE_READONLY);
  sqlite3_close(db);
  EXPECT_EQ(FileBytesOf(path), bytes);
  EXPECT_EQ(SideFiles(path), std::vector<std::string>{});
}

TEST(GraspDatabase, AReadOnlyOpenOfAMissingFileOrAnIncompleteSetNamesTheFile) {
  const std::string missing = TempPath("absent.sqlite");
  std::string m = Message([&] { GraspDatabase db(missing, OpenMode::kReadOnly); });
  EXPECT_NE(m.find(missing), std::string::npos) << m;
  EXPECT_FALSE(fs::exists(missing)) << "a read-only open must not create the file";
  EXPECT_EQ(SideFiles(missing), std::vector<std::string>{});
  const std::string partial = TempPath("partial.sqlite");
  WriteSet(partial, 7, false);
  GraspDatabase db(partial, OpenMode::kReadOnly);
  m = Message([&] { db.RequireObject("box", Key().size, 0.8); });
  EXPECT_NE(m.find(partial), std::string::npos) << m;
  EXPECT_NE(m.find("incomplete"), std::string::npos) << m;
  EXPECT_NE(m.find("7 of 100"), std::string::npos) << m;
}

TEST(GraspDatabase, AReaderOpensAFileAWriterHasOpen) {
  // the generator's file while it writes: in WAL mode, the reader sees what is committed
  const std::string path = TempPath("busy.sqlite");
  GraspDatabase writer(path, OpenMode::kCreate);
  const int64_t id = writer.EnsureObject(Key());
  writer.CommitBatch(id, {Synthetic(0), Synthetic(1)});
  GraspDatabase reader(path, OpenMode::kReadOnly);
  EXPECT_EQ(reader.LoadGrasps("box").size(), 2u);
  writer.CommitBatch(id, {Synthetic(3)});
  EXPECT_EQ(reader.LoadGrasps("box").size(), 3u);
}

// ------------------------------------------------------------------------- corrupt rows

// Runs `sql` on a copy of `base` (plain SQLite, as a damaged or hand-edited file would be).
std::string Corrupted(const std::string& base, const std::string& name, const std::string& sql) {
  const std::string path = TempPath(name);
  fs::copy_file(base, path, fs::copy_options::overwrite_existing);
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* err = nullptr;
  EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err), SQLITE_OK)
      << (err ? err : "") << " in " << sql;
  sqlite3_free(err);
  sqlite3_close(db);
  return path;
}

// A blob literal of doubles, as SQL text (x'...'), in the file's little-endian layout.
std::string DoublesLiteral(const std::vector<double>& v) {
  std::string hex = "x'";
  for (double x : v) {
    unsigned char b[sizeof(double)];
    std::memcpy(b, &x, sizeof(double));
    for (unsigned char c : b) {
      char two[3];
      std::snprintf(two, sizeof(two), "%02x", c);
      hex += two;
    }
  }
  return hex + "'";
}

std::string BlobLiteral(const std::string& bytes) {
  std::string hex = "x'";
  for (unsigned char c : bytes) {
    char two[3];
    std::snprintf(two, sizeof(two), "%02x", c);
    hex += two;
  }
  return hex + "'";
}

// A hull column holding `raw` (a kind byte and its payload, grasp/hull_blob.h) and n_planes =
// `planes` (SQL assignments).
std::string HullLiteral(const std::string& raw, int planes) {
  uLongf size = compressBound(raw.size());
  std::string blob(size, '\0');
  compress2(reinterpret_cast<Bytef*>(blob.data()), &size,
            reinterpret_cast<const Bytef*>(raw.data()), raw.size(), 9);
  blob.resize(size);
  return BlobLiteral(blob) + ", n_planes = " + std::to_string(planes);
}

std::string Facet(std::initializer_list<int> ids) {
  std::string out;
  for (int id : ids) out.push_back(static_cast<char>(id));
  return out;
}

std::string PlaneBytes(const std::vector<double>& plane) {
  return std::string(reinterpret_cast<const char*>(plane.data()), plane.size() * sizeof(double));
}

TEST(GraspDatabase, ACorruptRowIsBadInputNamingFileTableRowAndColumn) {
  const std::string base = TempPath("base.sqlite");
  WriteSet(base, 6, true);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> identity = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0.1, 0, 0};
  std::vector<double> sheared = identity;
  sheared[1] = 0.2;
  std::vector<double> mirrored = identity;
  mirrored[8] = -1;
  struct Case {
    const char* column;
    std::string set;
  };
  const std::vector<Case> cases = {
      {"face", "face = 6"},
      {"face", "face = -1"},
      {"candidate", "candidate = -3"},
      {"preshape", "preshape = -1"},
      {"standoff", "standoff = 9e999"},
      {"x_oe", "x_oe = zeroblob(96)"},
      {"x_oe", "x_oe = zeroblob(88)"},
      {"x_oe", "x_oe = " + DoublesLiteral(sheared)},
      {"x_oe", "x_oe = " + DoublesLiteral(mirrored)},
      {"x_oe", "x_oe = 'text'"},
      {"q_pre", "q_pre = zeroblob(24)"},
      {"q_gr", "q_gr = " + DoublesLiteral({0.5, 1, nan, 1})},
      {"q_gr", "q_gr = " + DoublesLiteral({0.5, 3.0, 1, 1})},
      {"q_gr", "q_gr = " + DoublesLiteral({-0.5, 1, 1, 1})},
      {"q_gr_distal", "q_gr_distal = " + DoublesLiteral({0.3, 0.3, 1.5})},
      {"q_gr_distal", "q_gr_distal = zeroblob(32)"},
      {"hull", "hull = zeroblob(57)"},
      {"hull", "hull = substr(hull, 1, length(hull) / 2)"},
      {"hull", "n_planes = n_planes + 1"},
      {"hull", "n_planes = n_planes - 1"},
      {"hull", "hull = " + HullLiteral("\x01" + Facet({0, 1, 2, 3, 4, 200}), 1)},  // no point 200
      {"hull", "hull = " + HullLiteral("\x01" + Facet({0, 1, 2, 3, 4, 4}), 1)},    // 5 points
      {"hull", "hull = " + HullLiteral("\x01" + Facet({0, 1, 2, 3, 4}), 1)},       // truncated
      {"hull", "hull = " + HullLiteral("\x01\xff" + PlaneBytes({1, 0, 0, 0, 0, 0, nan}), 1)},
      {"hull", "hull = " + HullLiteral("\x02" + PlaneBytes({1, 0, 0, 0, 0, 0, nan}), 1)},
      {"hull", "hull = " + HullLiteral("\x02" + PlaneBytes({1, 0, 0, 0, 0, 0, 0}), 2)},
      {"hull", "hull = " + HullLiteral("\x07", 0)},  // unknown kind
      {"n_planes", "n_planes = -1"},
      {"epsilon", "epsilon = -9e999"},
      {"volume", "volume = -1"},
      {"torque_scale", "torque_scale = 9e999"},
      {"rank", "rank = 7"},
      {"force_closure", "force_closure = 2"},
      {"n_primitives", "n_primitives = -1"},
      {"contacts", "contacts = '{\"model\": '"},
      {"contacts", "contacts = '[]'"},
      {"contacts", "contacts = '{\"model\": \"pcwf\", \"mu\": 0.8, \"com\": [0, 0, 0]}'"},
      {"contacts", "contacts = json_set(contacts, '$.contacts[0].n', json('[0, 0, 0]'))"},
      {"contacts", "contacts = json_set(contacts, '$.contacts[0].part', 'thumb')"},
      {"contacts", "contacts = json_set(contacts, '$.contacts[0].part', 3)"},
      {"contacts", "contacts = json_set(contacts, '$.contacts[0].normal_force', -1)"},
  };
  int n = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.set);
    const std::string path = Corrupted(base, "row" + std::to_string(n++) + ".sqlite",
                                       "UPDATE grasps SET " + c.set + " WHERE id = 2");
    GraspDatabase db(path, OpenMode::kReadOnly);
    EXPECT_TRUE(db.LoadGrasp(1).has_value()) << "the other rows stay readable";
    // a deferred load checks every column but the hull, whose planes are loaded later
    const auto deferred = [&] {
      std::vector<GraspRecord> G = db.LoadGrasps("box", PlaneLoading::kDeferred);
      LoadDeferredPlanes(G, {0, 1, 2, 3});
    };
    for (const auto& load : std::vector<std::function<void()>>{
             [&] { db.LoadGrasp(2); }, [&] { db.LoadGrasps("box"); }, deferred}) {
      const std::string m = Message(load);
      EXPECT_NE(m.find(path), std::string::npos) << m;
      EXPECT_NE(m.find("table grasps"), std::string::npos) << m;
      EXPECT_NE(m.find("row id 2"), std::string::npos) << m;
      EXPECT_NE(m.find(std::string("column ") + c.column), std::string::npos) << m;
    }
  }
}

TEST(GraspDatabase, ACorruptObjectRowIsBadInput) {
  const std::string base = TempPath("objbase.sqlite");
  WriteSet(base, 3, true);
  const std::vector<std::pair<const char*, std::string>> cases = {
      {"size_x", "size_x = -0.1"},          {"size_z", "size_z = 9e999"},
      {"friction", "friction = -1"},        {"n_candidates", "n_candidates = -5"},
      {"params_json", "params_json = '{'"}, {"complete", "complete = 7"}};
  int n = 0;
  for (const auto& [column, set] : cases) {
    SCOPED_TRACE(set);
    const std::string path = Corrupted(base, "obj" + std::to_string(n++) + ".sqlite",
                                       "UPDATE objects SET " + set + " WHERE id = 1");
    GraspDatabase db(path, OpenMode::kReadOnly);
    const std::string m = Message([&] { db.ListObjects(); });
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find("table objects, row id 1"), std::string::npos) << m;
    EXPECT_NE(m.find(std::string("column ") + column), std::string::npos) << m;
  }
}

TEST(GraspDatabase, AMissingTableOrColumnOrAForeignApplicationIdIsBadInput) {
  const std::string base = TempPath("schemabase.sqlite");
  WriteSet(base, 3, true);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"DROP TABLE candidates", "table candidates"},
      {"DROP TABLE grasps", "table grasps"},
      {"ALTER TABLE grasps RENAME TO old_grasps; CREATE TABLE grasps(id INTEGER PRIMARY KEY)",
       "table grasps, column object_id"},
      {"ALTER TABLE objects RENAME COLUMN hand_hash TO hand", "table objects, column hand_hash"},
      {"PRAGMA application_id = 1", "application_id 1"},
      {"PRAGMA user_version = 0", "schema version 0"},
      {"DELETE FROM meta", "meta.format"},
  };
  int n = 0;
  for (const auto& [sql, want] : cases) {
    SCOPED_TRACE(sql);
    const std::string path = Corrupted(base, "schema" + std::to_string(n++) + ".sqlite", sql);
    for (OpenMode mode : {OpenMode::kReadOnly, OpenMode::kReadWrite}) {
      const std::string m = Message([&] { GraspDatabase db(path, mode); });
      EXPECT_NE(m.find(path), std::string::npos) << m;
      EXPECT_NE(m.find(want), std::string::npos) << m;
    }
  }
}

TEST(GraspDatabase, DecodeGraspRowAcceptsWhatCommitBatchWrote) {
  // the decoder is the only reader: a stored row decodes to the record that was written
  const std::string path = TempPath("decode.sqlite");
  WriteSet(path, 4, true);
  GraspDatabase db(path, OpenMode::kReadOnly);
  const std::vector<GraspRecord> loaded = db.LoadGrasps("box");
  ASSERT_EQ(loaded.size(), 3u);
  ExpectSameGrasp(loaded[0], *Synthetic(0).grasp);
  // and a default row (all zeros, empty blobs) is refused, naming the first bad column
  const std::string m = Message([] { DecodeGraspRow(GraspRow{}, "f.sqlite"); });
  EXPECT_NE(m.find("f.sqlite: table grasps, row id 0, column x_oe"), std::string::npos) << m;
}

// ------------------------------------------------------------------------- file names

TEST(GraspDatabase, TheFileNameCoversEveryKeyedItem) {
  const std::string base = GraspSetFileName(Key());
  EXPECT_EQ(base.rfind("box-", 0), 0u) << base;
  EXPECT_EQ(base.size(), std::string("box-").size() + 12 + std::string(".sqlite").size()) << base;
  EXPECT_EQ(GraspSetFileName(Key()), base) << "stable";
  std::vector<ObjectKey> changed(6, Key());
  changed[0].name = "box2";
  changed[1].size.x() += 1e-9;
  changed[2].friction = 0.81;
  changed[3].hand_hash = "hand-2";
  changed[4].params_hash = "other";
  changed[5].mass = 3;  // not keyed: generation has no gravity
  for (int i = 0; i < 5; ++i) EXPECT_NE(GraspSetFileName(changed[i]), base) << i;
  EXPECT_EQ(GraspSetFileName(changed[5]), base);
}

TEST(GraspDatabase, StableHashIsFnv1a) {
  EXPECT_EQ(StableHash(""), "cbf29ce484222325");
  EXPECT_EQ(StableHash("a"), "af63dc4c8601ec8c");
  EXPECT_NE(StableHash("spacing 0.03"), StableHash("spacing 0.05"));
}

}  // namespace
}  // namespace wg::grasp
