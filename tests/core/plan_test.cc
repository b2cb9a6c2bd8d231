#include "core/plan.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace wg::core {
namespace {

const char* kPlan = R"(actions:
  - MoveGripper: {q: [0, 0.5, 0.5, 0.5], qdot: [1, 1, 1, 1], current: [1.5, 1.5, 1.5, 1.5]}
  - MoveJoint:
      s_q:
        - {q: [0, 0.5, 0, -1.4, 0, 1.2, 0], qdot: [0, 0, 0, 0, 0, 0, 0], t: 2.0}
        - {q: [0.1, 0.6, 0, -1.3, 0, 1.1, 0], t: 1.5}
      stiffness: [800, 800, 600, 600, 300, 200, 100]
  - Grasp: {}
  - MoveTask: {s_r: [{pose: [0.6, 0, 1.0, 0, 1, 0, 0], t: 2}], damping: 0.7, pivot: [0, 0, 0.12]}
)";

TEST(Plan, ParsesEveryActionAndRoundTripsThroughYamlAndJson) {
  const Plan p = ParsePlan(kPlan, "test.yaml");
  ASSERT_EQ(p.actions.size(), 4u);
  EXPECT_EQ(ActionName(p.actions[0]), "MoveGripper");
  const auto& mj = std::get<MoveJointAction>(p.actions[1]);
  ASSERT_EQ(mj.s_q.size(), 2u);
  EXPECT_DOUBLE_EQ(mj.s_q[1].t, 1.5);
  EXPECT_TRUE(mj.s_q[1].qdot.isZero());
  EXPECT_DOUBLE_EQ((*mj.stiffness)(6), 100);
  const auto& mt = std::get<MoveTaskAction>(p.actions[3]);
  // quaternion (w, x, y, z) = (0, 1, 0, 0): 180 deg about x, so E's z points down
  EXPECT_NEAR((mt.s_r[0].X_WE.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 0, 1e-12);
  for (const std::string& text : {PlanToYaml(p), PlanToJson(p)}) {
    const Plan q = ParsePlan(text, "roundtrip");
    ASSERT_EQ(q.actions.size(), 4u) << text;
    EXPECT_EQ(std::get<MoveJointAction>(q.actions[1]).s_q[0].q, mj.s_q[0].q);
    EXPECT_LT(
        ComparePoses(std::get<MoveTaskAction>(q.actions[3]).s_r[0].X_WE, mt.s_r[0].X_WE).rotation,
        1e-12);
    EXPECT_EQ(std::get<MoveGripperAction>(q.actions[0]).q,
              std::get<MoveGripperAction>(p.actions[0]).q);
    EXPECT_EQ(std::get<MoveTaskAction>(q.actions[3]).pivot_E, Eigen::Vector3d(0, 0, 0.12));
  }
  EXPECT_EQ(mt.pivot_E, Eigen::Vector3d(0, 0, 0.12));
  // a MoveTask without a pivot turns about E's origin and is written without one
  const Plan plain =
      ParsePlan("actions:\n  - MoveTask: {s_r: [{pose: [0, 0, 1, 1, 0, 0, 0], t: 1}]}\n", "p");
  EXPECT_TRUE(std::get<MoveTaskAction>(plain.actions[0]).pivot_E.isZero(0));
  EXPECT_EQ(PlanToJson(plain).find("pivot"), std::string::npos);
  EXPECT_FALSE(std::get<MoveTaskAction>(plain.actions[0]).s_r[0].q.has_value());
  EXPECT_EQ(PlanToJson(plain).find("\"q\""), std::string::npos);
}

std::string ErrorOf(const std::string& text) {
  try {
    ParsePlan(text, "bad.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Plan, ATaskWaypointKeepsItsPlannedConfiguration) {
  const Plan p = ParsePlan(
      "actions:\n  - MoveTask: {s_r: [{pose: [0, 0, 1, 1, 0, 0, 0], t: 1, q: [0.1, 0.2, 0.3, -1, "
      "0.5, 0.6, 0.7]}, {pose: [0, 0, 1.1, 1, 0, 0, 0], t: 1}]}\n",
      "p");
  const auto& s_r = std::get<MoveTaskAction>(p.actions[0]).s_r;
  ASSERT_TRUE(s_r[0].q.has_value());
  EXPECT_EQ(*s_r[0].q, (Vector7() << 0.1, 0.2, 0.3, -1, 0.5, 0.6, 0.7).finished());
  EXPECT_FALSE(s_r[1].q.has_value());
  for (const std::string& text : {PlanToYaml(p), PlanToJson(p)}) {
    const Plan parsed = ParsePlan(text, "roundtrip");
    const auto& back = std::get<MoveTaskAction>(parsed.actions[0]).s_r;
    EXPECT_EQ(back[0].q, s_r[0].q) << text;
    EXPECT_FALSE(back[1].q.has_value()) << text;
  }
  EXPECT_NE(
      ErrorOf("actions:\n  - MoveTask: {s_r: [{pose: [0, 0, 1, 1, 0, 0, 0], t: 1, q: [1, 2]}]}\n")
          .find("actions[0].MoveTask.s_r[0].q"),
      std::string::npos);
}

TEST(Plan, BadPlansNameTheActionAndTheField) {
  EXPECT_EQ(ErrorOf("actions:\n  - Jump: {}\n"),
            "bad.yaml: actions[0]: unknown action 'Jump' (use MoveJoint, MoveTask, MoveGripper or "
            "Grasp)");
  EXPECT_NE(ErrorOf("actions:\n  - Grasp: {}\n  - MoveGripper: {q: [0, 1, 1]}\n")
                .find("actions[1].MoveGripper.q: must be a list of 4"),
            std::string::npos);
  EXPECT_NE(ErrorOf("actions:\n  - MoveJoint: {s_q: [{q: [0,0,0,0,0,0,0], t: 1}, {q: "
                    "[0,0,0,0,0,0,0], t: 0}]}\n")
                .find("actions[0].MoveJoint.s_q[1].t: segment durations must be positive"),
            std::string::npos);
  EXPECT_NE(ErrorOf("actions:\n  - MoveTask: {s_r: [{pose: [0, 0, 1, 0, 0, 0, 0], t: 1}]}\n")
                .find("actions[0].MoveTask.s_r[0].pose: quaternion has zero norm"),
            std::string::npos);
  EXPECT_NE(ErrorOf("actions:\n  - MoveGripper: {q: [0, 2.6, 1, 1]}\n")
                .find("actions[0].MoveGripper.q: element 1 outside the joint range"),
            std::string::npos);
  EXPECT_NE(ErrorOf("actions: [\n").find("syntax error"), std::string::npos);
  EXPECT_NE(ErrorOf("steps: []\n").find("actions: missing required field"), std::string::npos);
}

TEST(Plan, UnknownKeysAndNonMapsAreErrorsNamingTheKey) {
  EXPECT_NE(ErrorOf("actions:\n  - MoveGripper: {q: [0, 1, 1, 1], qdott: [1, 1, 1, 1]}\n")
                .find("actions[0].MoveGripper.qdott: unknown key 'qdott' (did you mean 'qdot'?)"),
            std::string::npos);
  EXPECT_NE(ErrorOf("actions:\n  - MoveJoint: {s_q: [{q: [0,0,0,0,0,0,0], t: 1, tt: 2}]}\n")
                .find("actions[0].MoveJoint.s_q[0].tt: unknown key 'tt' (did you mean 't'?)"),
            std::string::npos);
  EXPECT_NE(ErrorOf("actions:\n  - MoveTask: {s_r: [{pose: [0, 0, 1, 1, 0, 0, 0], t: 1}], "
                    "stifness: [1, 1, 1, 1, 1, 1]}\n")
                .find("actions[0].MoveTask.stifness: unknown key"),
            std::string::npos);
  EXPECT_NE(ErrorOf("actions: []\nactoins: []\n").find("actoins: unknown key"), std::string::npos);
  EXPECT_NE(
      ErrorOf("actions:\n  - Grasp: {force: 1}\n").find("actions[0].Grasp.force: unknown key"),
      std::string::npos);
  EXPECT_NE(ErrorOf("actions: []\nactions: [Grasp]\n").find("actions: duplicate key"),
            std::string::npos);
  EXPECT_NE(ErrorOf("actions:\n  - {[MoveGripper]: {}}\n").find("actions[0]: the action's name"),
            std::string::npos);
  EXPECT_NE(ErrorOf("actions: []\n[a, b]: 1\n").find("keys must be plain names"),
            std::string::npos);
  // shorter than a control step: the effector would have to jump within one step
  EXPECT_NE(ErrorOf("actions:\n  - MoveJoint: {s_q: [{q: [0,0,0,0,0,0,0], t: 1e-12}]}\n")
                .find("actions[0].MoveJoint.s_q[0].t: segment durations must be at least one "
                      "control step"),
            std::string::npos);
  // a segment that is a scalar, not a map, is bad input, not an internal error
  EXPECT_NE(ErrorOf("actions:\n  - MoveJoint: {s_q: [1, 2]}\n")
                .find("actions[0].MoveJoint.s_q[0]: must be a map"),
            std::string::npos);
}

}  // namespace
}  // namespace wg::core
