// Grasp generation by simulated finger closing, on a coarse candidate grid so the suite
// stays fast: 0.06 m rays, rolls 0/90 deg, the three preshapes, standoff 0.04 m (84 candidates).
#include "sim/grasp_generator.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <sstream>
#include <thread>

#include "common/paper_cuboid.h"
#include "core/error.h"
#include "core/statistics.h"
#include "grasp/candidate_symmetry.h"
#include "grasp/quality.h"
#include "grasp/task_wrenches.h"
#include "grasp_set_compare.h"

namespace wg::sim {
namespace {

namespace fs = std::filesystem;

core::ObjectSpec Box() { return testing::PaperCuboid(); }

GeneratorParams Coarse() {
  GeneratorParams p;
  p.spacing = 0.06;
  p.rolls_deg = {0, 90};
  p.standoffs = {0.04};
  return p;
}

std::string TempPath(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("wg_grasp_gen_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(p.string() + suffix);
  return p.string();
}

// Every stored field, exactly (grasp_set_compare.h).
void ExpectSameSet(const std::vector<grasp::GraspRecord>& a,
                   const std::vector<grasp::GraspRecord>& b) {
  EXPECT_EQ(testing::FirstSetDifference(a, b), "");
}

// One reference run (jobs 1) shared by the tests below. ctest runs each test in its own process,
// so the reference database is cached in the temp folder under a name that changes with the
// generator parameters, the hand model and this test binary (rebuilt code = new reference).
class GraspGeneration : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const grasp::ObjectKey key = MakeObjectKey(Box(), Coarse());
    std::error_code ec;
    const auto stamp = fs::last_write_time("/proc/self/exe", ec).time_since_epoch().count();
    // beside the test binary, so that builds of other checkouts never share or delete it
    const fs::path dir = fs::canonical("/proc/self/exe", ec).parent_path();
    ref_path_ = (dir / ("wg_grasp_gen_ref_" +
                        grasp::StableHash(key.params_hash + key.hand_hash + std::to_string(stamp)) +
                        ".sqlite"))
                    .string();
    // references of earlier builds are stale
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("wg_grasp_gen_ref_", 0) == 0 &&
          name.rfind(fs::path(ref_path_).filename().string(), 0) != 0)
        fs::remove(e.path(), ec);
    }
    // ctest runs these tests in parallel processes: each that finds no reference makes its own
    // under a name of its own and renames it into place (the same set whichever lands last), so
    // none opens a file another is still writing
    if (!fs::exists(ref_path_)) {
      const std::string mine = ref_path_ + ".part" + std::to_string(getpid());
      {
        grasp::GraspDatabase db(mine, grasp::OpenMode::kCreate);
        GenerateOptions options;
        options.jobs = 1;
        report_ = GenerateGrasps(db, Box(), Coarse(), options);
      }
      fs::rename(mine, ref_path_);
    }
    grasp::GraspDatabase db(ref_path_, grasp::OpenMode::kReadOnly);
    summary_ = *db.FindObject("box");
    ref_ = db.LoadGrasps("box");
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(fs::temp_directory_path() / ("wg_grasp_gen_test_" + std::to_string(getpid())),
                   ec);
  }
  static std::string ref_path_;
  static std::optional<GenerateReport> report_;  // set when this process generated the reference
  static grasp::ObjectSummary summary_;
  static std::vector<grasp::GraspRecord> ref_;
};
std::string GraspGeneration::ref_path_;
std::optional<GenerateReport> GraspGeneration::report_;
grasp::ObjectSummary GraspGeneration::summary_;
std::vector<grasp::GraspRecord> GraspGeneration::ref_;

TEST_F(GraspGeneration, CandidatesAreCountedAndMostGiveGrasps) {
  EXPECT_EQ(summary_.key.n_candidates, 84);  // (3 + 3 + 3 + 3 + 1 + 1) rays x 2 rolls x 3 preshapes
  EXPECT_TRUE(summary_.complete);
  EXPECT_EQ(summary_.candidates_done, 84);
  int outcomes = 0;
  for (int c : summary_.outcome_counts) outcomes += c;
  EXPECT_EQ(outcomes, 84);
  EXPECT_EQ(summary_.grasps, static_cast<int>(ref_.size()));
  EXPECT_GT(ref_.size(), 84u / 2);
  EXPECT_GT(summary_.force_closure, 0);
  EXPECT_EQ(summary_.outcome_counts[static_cast<int>(grasp::CandidateOutcome::kSimulationError)],
            0);
  if (report_)
    std::printf("84 candidates: %d grasps, %d force closure, %.1f candidates/s on one thread\n",
                report_->grasps, report_->force_closure, report_->simulated / report_->seconds);
  for (const auto& g : ref_) {
    // at least two distinct hand parts, contacts on the box surface with unit inward normals
    std::vector<std::string> parts = g.parts;
    std::sort(parts.begin(), parts.end());
    EXPECT_GE(std::unique(parts.begin(), parts.end()) - parts.begin(), 2);
    for (const auto& c : g.contacts.contacts) {
      const Eigen::Vector3d d = (c.p.cwiseAbs() - 0.5 * Box().size);
      EXPECT_LT(d.maxCoeff(), 1e-3) << "contact off the box surface: " << c.p.transpose();
      EXPECT_GT(d.maxCoeff(), -1e-3) << "contact inside the box: " << c.p.transpose();
      EXPECT_NEAR(c.n.norm(), 1.0, 1e-9);
      EXPECT_LT(c.n.dot(c.p), 0) << "normal must point into the box";
    }
    EXPECT_EQ(g.q_pre, Coarse().preshapes[g.candidate.preshape]);
    for (int k = 1; k < 4; ++k) EXPECT_GE(g.q_gr(k), g.q_pre(k) - 1e-3) << "fingers close";
  }
}

// The candidates whose grasps the generator simulated (not rotated from another's closing).
std::vector<bool> Simulated(const std::vector<grasp::GraspCandidate>& candidates) {
  const std::vector<grasp::CandidateSource> sources = grasp::FindCandidateSources(
      candidates, Box().size,
      [](const grasp::GraspCandidate& c) { return CandidatePose(Box(), c, 0); });
  std::vector<bool> simulated;
  for (const auto& s : sources) simulated.push_back(!s.image);
  return simulated;
}

TEST_F(GraspGeneration, ResimulatingAStoredGraspReproducesItsContactsAndConfiguration) {
  ASSERT_GE(ref_.size(), 6u);
  GraspGenerator fresh(Box(), Coarse());  // a new model; candidates in another order
  // the simulated ones to round-off (a rotated one differs more: grasp_symmetry_test.cc)
  const std::vector<bool> simulated = Simulated(EnumerateCandidates(Box(), Coarse()));
  int checked = 0;
  for (size_t i = ref_.size() - 1; i < ref_.size() && checked < 6; --i) {
    const grasp::GraspRecord& g = ref_[i];
    if (!simulated[g.candidate.index]) continue;
    ++checked;
    const grasp::CandidateResult r = fresh.Simulate(g.candidate);
    ASSERT_TRUE(r.grasp.has_value());
    EXPECT_LT((r.grasp->q_gr - g.q_gr).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((r.grasp->X_OE.matrix() - g.X_OE.matrix()).cwiseAbs().maxCoeff(), 1e-9);
    ASSERT_EQ(r.grasp->contacts.contacts.size(), g.contacts.contacts.size());
    for (size_t k = 0; k < g.contacts.contacts.size(); ++k) {
      EXPECT_LT((r.grasp->contacts.contacts[k].p - g.contacts.contacts[k].p).norm(), 1e-9);
      EXPECT_LT((r.grasp->contacts.contacts[k].n - g.contacts.contacts[k].n).norm(), 1e-9);
    }
  }
  // and statically: the hand placed at a stored X_OE and q_gr (with the stored distal angles, as
  // the fingers broke away) touches the object where the stored contacts are
  HandSimulation& hs = fresh.simulation();
  const mjModel* m = hs.model();
  for (size_t i = 0; i < ref_.size(); i += 7) {
    const grasp::GraspRecord& g = ref_[i];
    hs.PlaceHand(g.X_OE, g.q_gr);
    for (int k = 0; k < 3; ++k) {
      const std::string j = "hand_f" + std::to_string(k + 1) + "_distal_joint";
      hs.data()->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, j.c_str())]] = g.q_gr_distal(k);
    }
    mj_forward(m, hs.data());
    const std::vector<HandObjectContact> now = hs.Contacts();
    for (const auto& c : g.contacts.contacts) {
      double nearest = 1e9;
      for (const auto& h : now) nearest = std::min(nearest, (h.p_O - c.p).norm());
      EXPECT_LT(nearest, 0.01) << "grasp " << g.id << " contact " << c.p.transpose();
    }
  }
}

// A simulated grasp's stored planes are those of its contacts' hull, in order. A rotated grasp's
// are its representative's, rotated: they come in another order than those of a hull of its own
// contacts, and where qhull split a flat region of the hull into other simplices, a plane through
// a sliver of it differs by round-off amplified by the sliver's shape (measured up to 9e-8), and
// near-duplicate planes may be merged differently (1189 planes against 1168 measured). Its wrench
// qualities are the recomputed hull's all the same.
TEST_F(GraspGeneration, StoredPlanesEqualARecomputationFromTheStoredContacts) {
  const std::vector<bool> simulated = Simulated(EnumerateCandidates(Box(), Coarse()));
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  for (const auto& g : ref_) {
    const grasp::WrenchSpace again = grasp::BuildWrenchSpace(g.contacts);
    EXPECT_EQ(again.force_closure, g.gws.force_closure) << g.id;
    EXPECT_NEAR(again.epsilon, g.gws.epsilon, 1e-12) << g.id;
    if (simulated[g.candidate.index]) {
      ASSERT_EQ(again.n_planes(), g.gws.n_planes()) << g.id;
      EXPECT_LT((again.normals - g.gws.normals).cwiseAbs().maxCoeff(), 1e-12) << g.id;
      EXPECT_LT((again.offsets - g.gws.offsets).cwiseAbs().maxCoeff(), 1e-12) << g.id;
      continue;
    }
    for (int k = 0; k < 20; ++k) {
      core::Wrench w;
      for (int i = 0; i < 6; ++i) w(i) = normal(rng);
      const double q = grasp::WrenchQuality(again, w);
      EXPECT_NEAR(grasp::WrenchQuality(g.gws, w), q, 1e-9 * q) << g.id;
    }
  }
}

// Rotating a representative's closing onto its images gives the set simulating every candidate
// gives: the same outcome for each candidate and the same grasps to the rounding bounded in
// grasp_symmetry_test.cc.
TEST_F(GraspGeneration, TheRotatedSetIsTheFullySimulatedOne) {
  GeneratorParams every = Coarse();
  every.cuboid_rotations = false;
  const std::string path = TempPath("every.sqlite");
  grasp::GraspDatabase db(path, grasp::OpenMode::kCreate);
  const GenerateReport r = GenerateGrasps(db, Box(), every, {});
  EXPECT_EQ(r.stats.rotated, 0);
  EXPECT_EQ(r.outcome_counts, summary_.outcome_counts);
  const std::vector<bool> simulated = Simulated(EnumerateCandidates(Box(), Coarse()));
  const int images = static_cast<int>(std::count(simulated.begin(), simulated.end(), false));
  EXPECT_GT(images, 84 / 3);
  const std::vector<grasp::GraspRecord> all = db.LoadGrasps("box");
  ASSERT_EQ(all.size(), ref_.size());
  for (size_t i = 0; i < all.size(); ++i) {
    ASSERT_EQ(all[i].candidate.index, ref_[i].candidate.index);
    EXPECT_LT((all[i].X_OE.matrix() - ref_[i].X_OE.matrix()).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT((all[i].q_gr - ref_[i].q_gr).cwiseAbs().maxCoeff(), 1e-3);
    ASSERT_EQ(all[i].contacts.contacts.size(), ref_[i].contacts.contacts.size());
    EXPECT_EQ(all[i].gws.force_closure, ref_[i].gws.force_closure);
    EXPECT_NEAR(all[i].gws.epsilon, ref_[i].gws.epsilon, 1e-5);
  }
  // another key: a set made one way is not taken for the other
  EXPECT_NE(MakeObjectKey(Box(), every).params_hash, MakeObjectKey(Box(), Coarse()).params_hash);
}

TEST_F(GraspGeneration, TheDatabaseIsTheSameForOneAndTwoJobs) {
  const std::string path = TempPath("jobs2.sqlite");
  grasp::GraspDatabase db(path, grasp::OpenMode::kCreate);
  GenerateOptions options;
  options.jobs = 2;
  options.batch = 7;
  const GenerateReport r = GenerateGrasps(db, Box(), Coarse(), options);
  EXPECT_EQ(r.outcome_counts, summary_.outcome_counts);
  // one closing per orbit, the rest rotated
  const std::vector<bool> simulated = Simulated(EnumerateCandidates(Box(), Coarse()));
  const int images = static_cast<int>(std::count(simulated.begin(), simulated.end(), false));
  EXPECT_EQ(r.stats.rotated, images);
  EXPECT_EQ(r.stats.candidates, 84 - images);
  ExpectSameSet(db.LoadGrasps("box"), ref_);
  EXPECT_EQ(db.DoneCandidates(1),
            grasp::GraspDatabase(ref_path_, grasp::OpenMode::kReadOnly).DoneCandidates(1));
}

TEST_F(GraspGeneration, KilledMidRunAndResumedGivesExactlyTheUninterruptedSet) {
  const std::string path = TempPath("killed.sqlite");
  { grasp::GraspDatabase db(path, grasp::OpenMode::kCreate); }
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      grasp::GraspDatabase db(path, grasp::OpenMode::kCreate);
      GenerateOptions options;
      options.batch = 3;
      GenerateGrasps(db, Box(), Coarse(), options);
    } catch (...) {
      _exit(3);
    }
    _exit(0);
  }
  int done = 0;
  for (int tries = 0; tries < 3000 && done < 20; ++tries) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    try {
      grasp::GraspDatabase reader(path, grasp::OpenMode::kReadOnly);
      if (auto o = reader.FindObject("box")) done = o->candidates_done;
    } catch (const std::exception&) {
    }
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the child finished before it was killed";
  ASSERT_GT(done, 0);
  grasp::GraspDatabase db(path, grasp::OpenMode::kReadWrite);
  const auto partial = db.FindObject("box");
  ASSERT_TRUE(partial.has_value());
  EXPECT_FALSE(partial->complete);
  EXPECT_LT(partial->candidates_done, 84);
  // resume with another job count
  GenerateOptions options;
  options.jobs = 2;
  const GenerateReport r = GenerateGrasps(db, Box(), Coarse(), options);
  EXPECT_EQ(r.resumed, partial->candidates_done);
  EXPECT_EQ(r.resumed + r.simulated, 84);
  EXPECT_TRUE(r.complete);
  ExpectSameSet(db.LoadGrasps("box"), ref_);
}

TEST_F(GraspGeneration, ALimitedRunThenACancelledRunResume) {
  const std::string path = TempPath("limited.sqlite");
  grasp::GraspDatabase db(path, grasp::OpenMode::kCreate);
  GenerateOptions options;
  options.limit = 10;
  GenerateReport r = GenerateGrasps(db, Box(), Coarse(), options);
  EXPECT_EQ(r.simulated, 10);
  EXPECT_FALSE(r.complete);
  std::atomic<bool> cancel{false};
  options.limit = -1;
  options.batch = 2;
  options.cancel = &cancel;
  int calls = 0;
  options.progress = [&](const GenerateProgress& p) {
    EXPECT_EQ(p.total, 84);
    if (++calls == 3) cancel = true;  // like a SIGINT during the run
  };
  r = GenerateGrasps(db, Box(), Coarse(), options);
  EXPECT_TRUE(r.cancelled);
  EXPECT_EQ(r.resumed, 10);
  options.cancel = nullptr;
  options.progress = nullptr;
  r = GenerateGrasps(db, Box(), Coarse(), options);
  EXPECT_TRUE(r.complete);
  ExpectSameSet(db.LoadGrasps("box"), ref_);
  // the B_gengr entry point loads the complete set without simulating
  const auto loaded = LoadOrGenerateGraspSet(path, Box(), Coarse(), {});
  EXPECT_EQ(loaded.size(), ref_.size());
  // the read-only half (the run's prefetch): the set, nothing for a missing file, and a stale set
  // refused as Load refuses it
  const auto complete = LoadCompleteGraspSet(path, Box(), Coarse());
  ASSERT_TRUE(complete.has_value());
  ExpectSameSet(*complete, ref_);
  EXPECT_FALSE(LoadCompleteGraspSet(TempPath("none.sqlite"), Box(), Coarse()).has_value());
  GeneratorParams other = Coarse();
  other.standoffs = {0.06};
  EXPECT_THROW(LoadCompleteGraspSet(path, Box(), other), core::InputError);
}

TEST_F(GraspGeneration, AStoredSetMadeWithOtherParametersIsRefused) {
  grasp::GraspDatabase db(ref_path_, grasp::OpenMode::kReadWrite);
  GeneratorParams other = Coarse();
  other.standoffs = {0.06};
  try {
    GenerateGrasps(db, Box(), other, {});
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(ref_path_), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("generator parameters"), std::string::npos) << e.what();
  }
}

std::vector<double> TaskM(const std::vector<grasp::GraspRecord>& grasps,
                          const std::vector<core::TaskPoseSpec>& poses) {
  core::TaskSpec task;
  task.object = "box";
  task.poses = poses;
  grasp::TaskWrenchSpec spec;
  spec.mass = Box().mass;
  // the lift_up scenario's initial pose (yaw -20 deg)
  const core::Pose X_WO0 = core::MakePose(
      Eigen::Vector3d(0.6, 0, 0.85),
      Eigen::Quaterniond(Eigen::AngleAxisd(-20 * M_PI / 180, Eigen::Vector3d::UnitZ())));
  spec.poses_WO = core::TaskObjectPoses(X_WO0, task);
  const grasp::WrenchMatrix W = grasp::TaskWrenchSet(spec);
  grasp::GwsBatch batch;
  for (const auto& g : grasps) batch.Add(g.gws);
  const Eigen::VectorXd M = batch.MinQuality(W);
  return std::vector<double>(M.data(), M.data() + M.size());
}

// The paper's Fig. 5 result on the 0.06 x 0.06 x 0.20 m cuboid.
TEST_F(GraspGeneration, PaperResultLiftUpScoresMostGraspsHighAndRotationFavoursTheCentre) {
  std::vector<grasp::GraspRecord> fc;
  for (const auto& g : ref_)
    if (g.gws.force_closure) fc.push_back(g);
  ASSERT_GE(fc.size(), 15u);
  core::TaskPoseSpec up, rotated;
  up.translate << 0, 0, 0.10;
  rotated.translate << 0, 0, 0.10;
  rotated.axis = Eigen::Vector3d::UnitX();
  rotated.angle_deg = 90;
  const std::vector<double> m_up = TaskM(fc, {up});
  const std::vector<double> m_rot = TaskM(fc, {up, rotated});
  const double best_up = *std::max_element(m_up.begin(), m_up.end());
  int high = 0;
  for (double m : m_up) high += m >= 0.5 * best_up;
  // distance of the grasp centre (the contacts' centroid) from the centre of mass
  std::vector<double> dist;
  for (const auto& g : fc) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& ct : g.contacts.contacts) c += ct.p;
    dist.push_back((c / g.contacts.contacts.size()).norm());
  }
  const double rho_rot = core::SpearmanCorrelation(dist, m_rot);
  const double rho_up = core::SpearmanCorrelation(dist, m_up);
  std::printf(
      "force-closure grasps: %zu; lift-up: %d with M >= 0.5 M_best; Spearman(distance, M): "
      "lift-up %.3f, lift + 90 deg rotation %.3f\n",
      fc.size(), high, rho_up, rho_rot);
  // "most force-closure grasps score high" under lift-up: more than 60 % reach half of M_best
  EXPECT_GT(high, 0.6 * fc.size());
  // with the rotation, M falls as the grasp centre leaves the com: rank correlation below -0.3
  EXPECT_LT(rho_rot, -0.3);
  EXPECT_LT(rho_rot, rho_up);
}

// ---------------------------------------------------------------------------------- CLI
int RunCli(const std::string& args, std::string* out = nullptr, bool merge_stderr = true) {
  const std::string cmd =
      std::string(WG_BINARY) + " " + args + (merge_stderr ? " 2>&1" : " 2>/dev/null");
  FILE* p = popen(cmd.c_str(), "r");
  std::string text;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof(buf), p)) text.append(buf, n);
  const int status = pclose(p);
  if (out) *out = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST_F(GraspGeneration, CliRefusesStaleAndCorruptDatabasesWithExitCode2) {
  std::string out;
  // stale: the CLI's default generator parameters differ from the coarse ones stored
  const std::string copy = TempPath("cli_stale.sqlite");
  fs::copy_file(ref_path_, copy);
  EXPECT_EQ(RunCli("grasps generate --scenario scenes/lift_up.yaml --db " + copy, &out), 2) << out;
  EXPECT_NE(out.find(copy), std::string::npos) << out;
  EXPECT_NE(out.find("generator parameters"), std::string::npos) << out;
  // stale for evaluation: the scenario's box is another size
  std::ifstream in("scenes/lift_up.yaml");
  std::stringstream yaml;
  yaml << in.rdbuf();
  std::string text = yaml.str();
  text.replace(text.find("[0.06, 0.06, 0.20]"), 18, "[0.06, 0.06, 0.25]");
  text.replace(text.find("workcell: workcell.xml"), 22,
               std::string("workcell: ") + WG_SOURCE_DIR + "/scenes/workcell.xml");
  const std::string scenario = TempPath("longer_box.yaml");
  std::ofstream(scenario) << text;
  EXPECT_EQ(RunCli("grasps evaluate --db " + copy + " --scenario " + scenario, &out), 2) << out;
  EXPECT_NE(out.find("stale"), std::string::npos) << out;
  // corrupt and missing files
  const std::string garbage = TempPath("cli_garbage.sqlite");
  std::ofstream(garbage) << std::string(10000, 'x');
  EXPECT_EQ(RunCli("grasps list --db " + garbage, &out), 2) << out;
  EXPECT_NE(out.find(garbage), std::string::npos) << out;
  EXPECT_EQ(RunCli("grasps show --db " + TempPath("none.sqlite") + " --id 1", &out), 2) << out;
  // the valid file works
  EXPECT_EQ(RunCli("grasps list --db " + copy, &out), 0) << out;
  EXPECT_EQ(
      RunCli("grasps evaluate --db " + copy + " --scenario scenes/lift_up.yaml --top 3", &out), 0)
      << out;
}

TEST_F(GraspGeneration, CliShowJsonIsAContactsFileThatGwsRecomputesTheSame) {
  const grasp::GraspRecord* g = nullptr;
  for (const auto& r : ref_)
    if (r.gws.force_closure) g = &r;
  ASSERT_NE(g, nullptr);
  std::string out;
  ASSERT_EQ(RunCli("grasps show --db " + ref_path_ + " --id " + std::to_string(g->id) + " --json",
                   &out, false),
            0)
      << out;
  const std::string file = TempPath("grasp.json");
  std::ofstream(file) << out;
  ASSERT_EQ(RunCli("gws --contacts " + file + " --json", &out, false), 0) << out;
  const nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_EQ(j["force_closure"].get<bool>(), g->gws.force_closure);
  EXPECT_NEAR(j["epsilon"].get<double>(), g->gws.epsilon, 1e-12);
  EXPECT_NEAR(j["volume"].get<double>(), g->gws.volume, 1e-12 * std::max(1.0, g->gws.volume));
  EXPECT_EQ(j["n_planes"].get<int>(), g->gws.n_planes());
  EXPECT_NEAR(j["torque_scale"].get<double>(), g->gws.torque_scale, 1e-15);
}

}  // namespace
}  // namespace wg::sim
