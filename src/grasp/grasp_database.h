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
//          n_primitives, n_planes, planes, contacts)
// Blobs are little-endian IEEE doubles: x_oe = R_OE row-major then p_OE (12), q_* (4 or 3),
// planes = n_planes rows of (n_1..n_6, d). contacts is the contacts.json document of
// grasp/contacts_json.h (plus a "part" and "normal_force" per contact, ignored by the parser).
//
// Durability: WAL journal. A candidate's grasp row and its candidates row are written in the same
// transaction (CommitBatch), so a kill at any moment leaves a valid file whose grasps are exactly
// those of the candidates marked done; the rolled-back batch is simulated again on resume.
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

constexpr int kGraspDbSchemaVersion = 1;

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
  // Opens `path`. create = true creates a missing or empty file with the schema; otherwise a
  // missing file throws. Throws core::InputError naming the file when it is not an SQLite file,
  // is corrupt (PRAGMA quick_check), is not a wrenchgrasp grasp database, or has another schema
  // version.
  GraspDatabase(const std::string& path, bool create);
  ~GraspDatabase();
  GraspDatabase(const GraspDatabase&) = delete;
  GraspDatabase& operator=(const GraspDatabase&) = delete;

  const std::string& path() const { return path_; }

  // Returns the object's id, inserting it when absent. Throws core::InputError naming the file,
  // the object and each mismatching item (size, friction, hand model, generator parameters,
  // candidate count) when a stored entry of that name was made for something else.
  int64_t EnsureObject(const ObjectKey& key);
  // The stored summary of an object, or nullopt.
  std::optional<ObjectSummary> FindObject(const std::string& name) const;
  std::vector<ObjectSummary> ListObjects() const;
  // Throws core::InputError naming the file when the stored object `name` is missing or its size
  // or friction differ from the given ones (a database made for another object).
  ObjectSummary RequireObject(const std::string& name, const Eigen::Vector3d& size,
                              double friction) const;

  // Candidate indices already simulated for an object, ascending.
  std::vector<int> DoneCandidates(int64_t object_id) const;
  // Writes the results of a batch (grasps and done marks) in one transaction; a candidate already
  // marked done is skipped, so a batch written twice changes nothing. Throws std::runtime_error
  // on an SQLite failure (the transaction is rolled back).
  void CommitBatch(int64_t object_id, const std::vector<CandidateResult>& batch);
  // Marks the object's set complete (every candidate simulated).
  void MarkComplete(int64_t object_id);

  // Every stored grasp of an object, by id.
  std::vector<GraspRecord> LoadGrasps(const std::string& object) const;
  std::optional<GraspRecord> LoadGrasp(int64_t id) const;

  // Bytes of the database file (after a checkpoint of the WAL).
  int64_t FileBytes();

 private:
  void Exec(const char* sql);
  void CreateSchema();
  void VerifySchema();

  std::string path_;
  sqlite3* db_ = nullptr;
};

// A 64-bit FNV-1a hash of bytes as 16 hex digits (stable across platforms and runs).
std::string StableHash(const std::string& bytes);

}  // namespace wg::grasp
