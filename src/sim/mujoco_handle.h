// RAII ownership of MuJoCo models and data, model loading from in-memory files, and a process-wide
// error/warning handler that turns MuJoCo's C callbacks into checkable state (never throwing across
// them).
#pragma once

#include <mujoco/mujoco.h>

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/simulation_error.h"

namespace wg::sim {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Files handed to MuJoCo's virtual file system: name -> bytes.
using FileMap = std::map<std::string, std::vector<unsigned char>>;

// Compiles MJCF text; `files` supplies textures and other assets by name.
// Throws core::InputError (source = `source`) with MuJoCo's message on a compile error.
ModelPtr CompileModel(const std::string& xml, const FileMap& files, const std::string& source);

// Installs the MuJoCo warning/error handlers once (idempotent). Warnings are logged; a MuJoCo
// error (which MuJoCo treats as fatal) is logged and the process exits with code 3.
void InstallMujocoHandlers();

// Returns a description of the first MuJoCo warning raised in `d` since the last call, or "" when
// none; clears the counters it reports.
std::string TakeWarning(mjData* d);

// Returns "" or a description of the first contact on a contact stand-in plane (a plane of group
// core::kContactStandInGroup) beyond the plane's size: the solid the plane stands in for ends
// there, so the contact is one the solid would not have made.
std::string StandInContactOutside(const mjModel* m, const mjData* d);

// Id of a named element or throws std::runtime_error naming the element (a broken model invariant).
int RequireId(const mjModel* m, mjtObj type, const std::string& name);

}  // namespace wg::sim
