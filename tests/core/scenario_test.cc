#include "core/scenario.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace wg::core {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    ParseScenario(text, std::string(WG_SOURCE_DIR) + "/scenes/test.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

const char* kBase = R"(name: t
workcell: workcell.xml
objects:
  - name: box
    size: [0.06, 0.06, 0.2]
    mass: MASS
    pose: {xyz: [0.6, 0, 0.85], rpy_deg: [0, 0, 90]}
    markers: [{id: 3, size: 0.04, face: FACE}]
task: {object: box, poses: [{translate: [0, 0, 0.05]}, {translate: [0, 0, 0.05], rotate_deg: {axis: [1, 0, 0], angle: 90}}]}
)";

std::string With(const std::string& mass, const std::string& face) {
  std::string s = kBase;
  s.replace(s.find("MASS"), 4, mass);
  s.replace(s.find("FACE"), 4, face);
  return s;
}

TEST(Scenario, MarkerFramesSitOnTheirFacesFacingOut) {
  const Scenario s =
      ParseScenario(With("0.5", "+x"), std::string(WG_SOURCE_DIR) + "/scenes/test.yaml");
  const MarkerSpec& m = s.objects[0].markers[0];
  EXPECT_NEAR((m.X_OM.translation() - Eigen::Vector3d(0.03, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((m.X_OM.linear().col(2) - Eigen::Vector3d::UnitX()).norm(), 0, 1e-12);
  EXPECT_NEAR((m.X_OM.linear().col(1) - Eigen::Vector3d::UnitZ()).norm(), 0,
              1e-12);  // tag up = object up
  EXPECT_NEAR(m.X_OM.linear().determinant(), 1.0, 1e-12);
  for (const char* face : {"-x", "+y", "-y", "+z", "-z"}) {
    const Pose X = MarkerPoseOnFace(face, Eigen::Vector3d(0.06, 0.06, 0.2), "", "");
    EXPECT_NEAR(X.linear().determinant(), 1.0, 1e-12) << face;
    EXPECT_NEAR(X.translation().dot(X.linear().col(2)), face[1] == 'z' ? 0.1 : 0.03, 1e-12) << face;
  }
}

TEST(Scenario, TaskPosesRotateAboutTheObjectCentreInWorldAxes) {
  const Scenario s =
      ParseScenario(With("0.5", "+x"), std::string(WG_SOURCE_DIR) + "/scenes/test.yaml");
  const auto poses = TaskObjectPoses(s.objects[0].X_WO, *s.task);
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_NEAR((poses[1].translation() - Eigen::Vector3d(0.6, 0, 0.9)).norm(), 0, 1e-12);
  // the object's z axis (up) is turned by 90 deg about world x: it points along -y
  EXPECT_NEAR((poses[1].linear().col(2) - Eigen::Vector3d(0, -1, 0)).norm(), 0, 1e-12);
}

TEST(Scenario, UnknownKeysAreErrorsNamingTheClosestKnownKey) {
  std::string typo = With("0.5", "+x");
  typo.insert(typo.find("    mass:"), "    frictoin: 0.05\n");
  EXPECT_NE(ErrorOf(typo).find("objects[0].frictoin: unknown key 'frictoin' (did you mean "
                               "'friction'?)"),
            std::string::npos)
      << ErrorOf(typo);
  EXPECT_NE(ErrorOf(With("0.5", "+x") + "robot: {a: 1}\n").find("robot.a: unknown key 'a'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(With("0.5", "+x") + "planer: {gamma: 0.5}\n")
                .find("planer: unknown key 'planer' (did you mean 'planner'?)"),
            std::string::npos);
  std::string pose_typo = With("0.5", "+x");
  pose_typo.replace(pose_typo.find("rpy_deg"), 7, "rpy_degs");
  EXPECT_NE(ErrorOf(pose_typo).find("objects[0].pose.rpy_degs: unknown key"), std::string::npos)
      << ErrorOf(pose_typo);
  std::string marker_typo = With("0.5", "+x");
  marker_typo.replace(marker_typo.find("face:"), 5, "fase:");
  EXPECT_NE(ErrorOf(marker_typo)
                .find("objects[0].markers[0].fase: unknown key 'fase' (did you "
                      "mean 'face'?)"),
            std::string::npos)
      << ErrorOf(marker_typo);
  std::string task_typo = With("0.5", "+x");
  task_typo.replace(task_typo.find("angle:"), 6, "angel:");
  EXPECT_NE(ErrorOf(task_typo).find("task.poses[1].rotate_deg.angel: unknown key"),
            std::string::npos)
      << ErrorOf(task_typo);
}

TEST(Scenario, DuplicateKeysAreErrors) {
  std::string dup = With("0.5", "+x");
  dup.insert(dup.find("    mass:"), "    mass: 0.7\n");
  EXPECT_NE(ErrorOf(dup).find("objects[0].mass: duplicate key 'mass'"), std::string::npos)
      << ErrorOf(dup);
  EXPECT_NE(ErrorOf("name: a\n" + With("0.5", "+x")).find("name: duplicate key"),
            std::string::npos);
}

// The first error of a scenario edited from the base: `from` replaced by `to`.
std::string ErrorOfEdit(const std::string& from, const std::string& to) {
  std::string text = With("0.5", "+x");
  const size_t at = text.find(from);
  if (at == std::string::npos) return "the edit does not apply";
  text.replace(at, from.size(), to);
  return ErrorOf(text);
}

TEST(Scenario, PhysicallyAbsurdOrAmbiguousScenesAreRejected) {
  auto has = [](const std::string& error, const std::string& part) {
    return error.find(part) != std::string::npos;
  };
  EXPECT_TRUE(has(ErrorOfEdit("mass: 0.5", "mass: 1e308"), "objects[0].mass: must be at most"));
  EXPECT_TRUE(has(ErrorOfEdit("size: [0.06", "size: [1e-5"), "objects[0].size: edge lengths"));
  EXPECT_TRUE(has(ErrorOfEdit("xyz: [0.6", "xyz: [1e6"), "objects[0].pose: the object is"));
  EXPECT_TRUE(
      has(ErrorOfEdit("size: 0.04", "size: 0.055"), "objects[0].markers[0].size: the printed tag"));
  EXPECT_TRUE(has(ErrorOfEdit("name: box", "name: \"box: x\""), "objects[0].name: 'box: x'"));
  // an unclosed quote swallows the rest of the file into the name
  EXPECT_TRUE(has(ErrorOfEdit("name: t", "name: \"t"), "name: is "));
  EXPECT_TRUE(has(ErrorOf("name: t\n"), "objects: must be a non-empty list"));
  EXPECT_TRUE(has(ErrorOf(With("0.5", "+x") + "seed: -1\n"), "seed: must not be negative"));
  // two objects with the same marker id: the camera could not tell them apart
  std::string two = With("0.5", "+x");
  const size_t task = two.find("task:");
  two.insert(task,
             "  - name: other\n    size: [0.06, 0.06, 0.2]\n    mass: 0.5\n"
             "    pose: {xyz: [0.4, 0.2, 0.85]}\n    markers: [{id: 3, size: 0.04, face: +y}]\n");
  EXPECT_TRUE(has(ErrorOf(two),
                  "objects[1].markers[0].id: marker id 3 is already used by "
                  "objects[0].markers[0]"))
      << ErrorOf(two);
}

TEST(Scenario, TheTaskToleranceDefaultsToTwoMillimetresAndHalfADegree) {
  const std::string dir = std::string(WG_SOURCE_DIR) + "/scenes/test.yaml";
  const Scenario plain = ParseScenario(With("0.5", "+x"), dir);
  EXPECT_EQ(plain.task->tolerance.m, 0.002);
  EXPECT_EQ(plain.task->tolerance.deg, 0.5);
  std::string text = With("0.5", "+x");
  text.replace(text.find("task: {object: box,"), 19, "task: {object: box, tolerance: {deg: 2},");
  const Scenario loose = ParseScenario(text, dir);
  EXPECT_EQ(loose.task->tolerance.m, 0.002) << "a field left out keeps its default";
  EXPECT_EQ(loose.task->tolerance.deg, 2);
  auto edit = [&](const std::string& tolerance) {
    std::string t = With("0.5", "+x");
    t.replace(t.find("task: {object: box,"), 19,
              "task: {object: box, tolerance: " + tolerance + ",");
    return ErrorOf(t);
  };
  EXPECT_NE(edit("{m: 0}").find("task.tolerance.m: must be a positive number"), std::string::npos)
      << edit("{m: 0}");
  EXPECT_NE(edit("{deg: -1}").find("task.tolerance.deg"), std::string::npos);
  EXPECT_NE(edit("{mm: 2}").find("task.tolerance"), std::string::npos) << edit("{mm: 2}");
}

TEST(Scenario, MissingTaskPosesAreBadInput) {
  // found by fuzzing: yaml-cpp's InvalidNode escaped as an internal error
  EXPECT_NE(ErrorOf("name: t\nobjects: [{name: b, size: [0.06, 0.06, 0.2], mass: 0.5, pose: {xyz: "
                    "[0.6, 0, 0.85]}}]\ntask: {object: b}\n")
                .find("task.poses: missing required field"),
            std::string::npos);
}

TEST(Scenario, KeysThatAreNotNamesAreErrors) {
  // found by fuzzing: a list as a map key threw yaml-cpp's bad conversion (an internal error)
  EXPECT_NE(ErrorOf(With("0.5", "+x") + "[a]: 1\n").find("keys must be plain names"),
            std::string::npos);
}

TEST(Scenario, AWorkcellPathTooLongToExamineIsAMissingFile) {
  // found by fuzzing: std::filesystem::exists threw "File name too long" out of the reader
  std::string long_name = With("0.5", "+x");
  long_name.replace(long_name.find("workcell.xml"), 12, std::string(5000, 'w') + ".xml");
  EXPECT_NE(ErrorOf(long_name).find("workcell: file not found"), std::string::npos)
      << ErrorOf(long_name);
}

TEST(Scenario, EveryShippedScenarioLoads) {
  // the known keys of the reader cover every key the shipped files use
  for (const char* name : {"lift_up", "lift_rotate", "lift_up_push", "out_of_reach", "no_marker",
                           "too_heavy", "too_slippery"})
    EXPECT_NO_THROW(LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/" + name + ".yaml")) << name;
}

TEST(Scenario, BadInputNamesTheFileAndTheField) {
  const std::string file = std::string(WG_SOURCE_DIR) + "/scenes/test.yaml";
  EXPECT_EQ(ErrorOf(With("-1", "+x")),
            file + ": objects[0].mass: must be a positive number, got -1.000000");
  EXPECT_EQ(
      ErrorOf(With("0.5", "+w")),
      file + ": objects[0].markers[0].face: unknown face '+w' (use +x, -x, +y, -y, +z or -z)");
  EXPECT_EQ(ErrorOf(With("heavy", "+x")),
            file + ": objects[0].mass: has the wrong type (expected a number)");
  EXPECT_EQ(ErrorOf("name: t\nobjects: [{name: b}]\n"),
            file + ": objects[0].size: missing required field");
  EXPECT_NE(ErrorOf("name: [t\n").find("YAML syntax error at line"), std::string::npos);
  EXPECT_EQ(ErrorOf("seed: 1\n"), file + ": name: missing required field");
  EXPECT_EQ(ErrorOf(With("0.5", "+x") + "planner: {gamma: 0}\n"),
            file + ": planner.gamma: must be within (0, 1]");
  EXPECT_EQ(ErrorOf(With("0.5", "+x") + "planner: {gamma: .nan}\n"),
            file + ": planner.gamma: must be within (0, 1]");
  EXPECT_NE(ErrorOf(With("0.5", "+x") + "robot: {hand_q0: [0, 3, 0, 0]}\n")
                .find("robot.hand_q0: element 1 outside the joint range"),
            std::string::npos);
}

}  // namespace
}  // namespace wg::core
