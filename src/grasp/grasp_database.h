// The grasp database (paper IV-B): for each object, the grasps found by simulated finger closing,
// stored in one SQLite file with the object geometry, the hand model and the generator parameters
// they were made for, and the candidates already simulated (so an interrupted generation resumes).
//
// Schema (version kGraspDbSchemaVersion, PRAGMA user_version; PRAGMA application_id = 'WGDB'):
//   meta(key, value)              format = "wrenchgrasp-grasps", schema = <version>
//   objects(id, name UNIQUE, size_x/y/z, mass, friction, hand_hash, params_hash, params_json,
//           n_candidates, complete)
//   candidates(object_id, idx, outcome)   one row per simulated candidate (primary key both)
//   grasps(id, object_id, candidate UNIQUE per object, face, u, v, roll, preshape, standoff,
//          x_oe, q_pre, q_gr, q_gr_distal, force_closure, epsilon, volume, torque_scale, rank,
//          n_primitives, n_planes, hull, contacts)
// Blobs are little-endian IEEE doubles: x_oe = R_OE row-major then p_OE (12), q_* (4 or 3);
// hull holds the n_planes GWS planes as facets of the contacts' hull points, deflated
// (grasp/hull_blob.h), rebuilt on load. contacts is the contacts.json document of
// grasp/contacts_json.h (plus a "part" and "normal_force" per contact, ignored by the parser).
// Version 1 stored the planes as doubles (38 kB per grasp, now 3.8 kB); its files are refused.
//
// Durability: WAL journal while a writer has the file open. A candidate's grasp row and its
// candidates row are written in the same transaction (CommitBatch), so a kill at any moment leaves
// a valid file whose grasps are exactly those of the candidates marked done; the rolled-back batch
// is simulated again on resume. A writer that closes normally switches the file back to a rollback
// journal, so a closed file is one self-contained file: a reader (OpenMode::kReadOnly) then needs
// no -wal or -shm beside it and writes nothing, which is what a shared, read-only data set needs.
// Not thread-safe: one GraspDatabase per thread (the generator writes from one thread).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/pose.h"
#include "grasp/grasp.h"

struct sqlite3;

namespace wg::grasp {

constexpr int kGraspDbSchemaVersion = 2;

// Why a simulated candidate did not give a stored grasp.
enum class CandidateOutcome : int {
  kGrasp = 0,            // stored
  kStartCollision = 1,   // the hand touched the object at the start of the approach
  kNoTouch = 2,          // the approach never reached the object
  kTooFewContacts = 3,   // fewer than 2 hand parts (palm, F1, F2, F3) touch after closing
  kSimulationError = 4,  // MuJoCo reported an unstable step
};
constexpr int kNumCandidateOutcomes = 5;
const char* CandidateOutcomeName(CandidateOutcome outcome);

// How a GraspDatabase opens its file.
enum class OpenMode {
  // SQLITE_OPEN_READONLY: no journal mode switch and no writes (the write calls throw), so the
  // file's bytes and mtime stay as they were and no -wal/-shm/-journal file is made when the file
  // is closed in rollback mode (see Durability above). A missing file is an error.
  kReadOnly,
  kReadWrite,  // an existing database; a missing file is an error
  kCreate,     // creates a missing or empty file with the schema
};

// Whether a load rebuilds the GWS planes at once. Rebuilding them is most of a load (~0.12 us
// per plane, ~650 planes per grasp); kDeferred keeps each grasp's stored hull instead
// (WrenchSpace::deferred) for LoadDeferredPlanes, so that a caller that
// bounds M first (SelectForTask) rebuilds only the grasps it must evaluate. Every other column is
// decoded and validated either way.
enum class PlaneLoading { kNow, kDeferred };

// The columns of one grasps row as SQLite returns them, before any interpretation: blobs as raw
// bytes, so a blob of the wrong size is seen as such rather than truncated.
struct GraspRow {
  int64_t id = 0;
  std::string object;
  int64_t candidate = 0, face = 0, preshape = 0;
  double u = 0, v = 0, roll = 0, standoff = 0;
  std::string x_oe, q_pre, q_gr, q_gr_distal, hull;  // blobs
  int64_t force_closure = 0, rank = 0, n_primitives = 0, n_planes = 0;
  double epsilon = 0, volume = 0, torque_scale = 0;
  std::string reason, contacts;  // text
};

// Decodes and validates one grasps row: the only path from stored columns to a GraspRecord.
// Throws core::InputError naming `path`, the table, the row id and the column for a value no
// generator writes: face outside 0..5, a negative candidate or preshape, a non-finite number, a
// blob of the wrong size, an X_OE whose rotation is not orthonormal with determinant +1, q outside
// the BarrettHand's joint ranges (robot/barrett_hand.h, with a small tolerance for the simulated
// joints' soft limits), a hull blob that does not inflate, disagrees with n_planes or holds a
// facet whose points span no hyperplane, a GWS measure out of range, or contacts that are not a
// valid contacts.json document.
GraspRecord DecodeGraspRow(const GraspRow& row, const std::string& path,
                           PlaneLoading planes = PlaneLoading::kNow);

// Loads the planes of the grasps G[i], i in `which`, that were read with PlaneLoading::kDeferred
// (the others are left as they are), on up to hardware_concurrency threads. Throws
// core::InputError naming the file, row and column hull when a stored hull is corrupt (of the
// lowest such index), as a load with PlaneLoading::kNow would have.
void LoadDeferredPlanes(std::vector<GraspRecord>& G, const std::vector<int>& which);

// What a grasp set was made for: a stored set is used only when all of it matches.
struct ObjectKey {
  std::string name;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // full edge lengths [m]
  double mass = 0;          // informational: generation has no gravity, so mass is not checked
  double friction = 0;      // checked: it is in every contact's cone
  std::string hand_hash;    // hash of the hand model and controller constants
  std::string params_hash;  // hash of params_json
  std::string params_json;  // the generator parameters, canonical JSON
  int n_candidates = 0;
};

struct ObjectSummary {
  ObjectKey key;
  int64_t id = 0;
  bool complete = false;
  int candidates_done = 0;
  int grasps = 0;
  int force_closure = 0;
  std::vector<int> outcome_counts;  // kNumCandidateOutcomes entries
};

// One simulated candidate, as the generator hands it to CommitBatch.
struct CandidateResult {
  int index = 0;
  CandidateOutcome outcome = CandidateOutcome::kTooFewContacts;
  std::optional<GraspRecord> grasp;  // set iff outcome == kGrasp
};

class GraspDatabase {
 public:
  // Opens `path` (see OpenMode). Throws core::InputError naming the file when it is missing
  // (kReadOnly, kReadWrite), is not an SQLite file, is corrupt (PRAGMA quick_check), is not a
  // wrenchgrasp grasp database (application id, meta.format, a missing table or column), or has
  // another schema version (the message names the version and the command that regenerates it).
  GraspDatabase(const std::string& path, OpenMode mode);
  ~GraspDatabase();
  GraspDatabase(const GraspDatabase&) = delete;
  GraspDatabase& operator=(const GraspDatabase&) = delete;

  const std::string& path() const { return path_; }
  bool read_only() const { return read_only_; }

  // Returns the object's id, inserting it when absent. Throws core::InputError naming the file,
  // the object and each mismatching item (size, friction, hand model, generator parameters,
  // candidate count) when a stored entry of that name was made for something else.
  int64_t EnsureObject(const ObjectKey& key);
  // The stored entry `key.name`, checked against `key` as EnsureObject checks it, or nullopt when
  // there is none. Reads only, so it serves read-only handles.
  std::optional<ObjectSummary> MatchObject(const ObjectKey& key) const;
  // The stored summary of an object, or nullopt.
  std::optional<ObjectSummary> FindObject(const std::string& name) const;
  std::vector<ObjectSummary> ListObjects() const;
  // Throws core::InputError naming the file when the stored object `name` is missing, its size
  // or friction differ from the given ones (a database made for another object), or its set is
  // incomplete (an interrupted generation: its grasps are not the set to evaluate or plan with).
  ObjectSummary RequireObject(const std::string& name, const Eigen::Vector3d& size,
                              double friction) const;

  // Candidate indices already simulated for an object, ascending.
  std::vector<int> DoneCandidates(int64_t object_id) const;
  // The stored result of one candidate (its outcome and, for a grasp, the grasp with its planes),
  // or nullopt when it is not done.
  std::optional<CandidateResult> LoadCandidateResult(int64_t object_id, int candidate) const;
  // Writes the results of a batch (grasps and done marks) in one transaction; a candidate already
  // marked done is skipped, so a batch written twice changes nothing. Throws std::runtime_error
  // on an SQLite failure (the transaction is rolled back). Every write (EnsureObject inserting,
  // CommitBatch, MarkComplete) throws std::logic_error on a read-only handle, before SQLite.
  void CommitBatch(int64_t object_id, const std::vector<CandidateResult>& batch);
  // Marks the object's set complete (every candidate simulated).
  void MarkComplete(int64_t object_id);

  // Every stored grasp of an object, by id, each through DecodeGraspRow (rows decoded while they
  // are read, on up to hardware_concurrency threads; the first corrupt row by id is the one
  // reported).
  std::vector<GraspRecord> LoadGrasps(const std::string& object,
                                      PlaneLoading planes = PlaneLoading::kNow) const;
  std::optional<GraspRecord> LoadGrasp(int64_t id) const;

  // Bytes of the database file (after a checkpoint of the WAL on a writable handle).
  int64_t FileBytes();

 private:
  void Exec(const char* sql);
  void CreateSchema();
  void VerifySchema();
  void RequireWritable(const char* what) const;
  std::string DescribeMismatch(const ObjectSummary& stored, const ObjectKey& key) const;

  std::string path_;
  sqlite3* db_ = nullptr;
  bool read_only_ = false;
};

// A 64-bit FNV-1a hash of bytes as 16 hex digits (stable across platforms and runs).
std::string StableHash(const std::string& bytes);

// The file name of a grasp set's database in a cache folder: "<name>-<12 hex digits>.sqlite",
// the digits a StableHash of every keyed item of `key` (size, friction, hand hash, parameter
// hash), so a set made for other inputs lives in another file and is never picked up.
std::string GraspSetFileName(const ObjectKey& key);

}  // namespace wg::grasp
