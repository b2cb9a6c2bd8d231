// Composes the MJCF of a run from the scenario: the static workcell, the arm attached at the
// workcell's "arm_mount" body, the hand at the arm's "flange", and the scenario's cuboids with
// their textured AprilTag markers. The result is MJCF text plus the generated files it references.
#pragma once

#include <string>

#include "core/scenario.h"
#include "sim/mujoco_handle.h"

namespace wg::sim {

struct ComposedScene {
  std::string xml;
  FileMap files;  // generated tag textures, referenced from xml by bare file name
};

// Throws core::InputError naming the file when the workcell or a model file is missing or
// malformed.
ComposedScene ComposeWorkcellScene(const core::Scenario& scenario);

// The hand alone, its mount welded to a mocap body "hand_mocap", plus one scenario object, no
// gravity: the grasp generator's model (paper section IV-B), with the object fixed in the world;
// or, with free_object, the object on a free joint (the grasp benchmark pulls it out of the hand).
ComposedScene ComposeHandOnlyScene(const core::ObjectSpec& object, bool free_object = false);

// The hand-only model for a task trial: gravity on, the object free at object.X_WO, resting on a
// table whose top is at height table_top_z (world z up).
ComposedScene ComposeHandTaskScene(const core::ObjectSpec& object, double table_top_z);
// The task scene's camera (videos of trials): 0.78 m from where the object rests, turned to it.
inline constexpr const char* kTrialCamera = "trial_cam";

// Writes xml to `path` and the generated files next to it, so that the saved model loads on its
// own.
void SaveComposedScene(const ComposedScene& scene, const std::string& path);

// Name of a marker's MuJoCo geom: "<object>_marker_<id>".
std::string MarkerGeomName(const std::string& object, int id);

}  // namespace wg::sim
