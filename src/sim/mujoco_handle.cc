#include "sim/mujoco_handle.h"

#include <spdlog/spdlog.h>

#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>

#include "core/error.h"

namespace wg::sim {
namespace {

void OnMujocoWarning(const char* msg) { spdlog::warn("MuJoCo: {}", msg); }
void OnMujocoError(const char* msg) {
  // MuJoCo cannot continue after an error; never throw through its C frames
  spdlog::critical("MuJoCo error: {}", msg);
  std::exit(3);
}

const char* WarningName(int i) {
  switch (i) {
    case mjWARN_INERTIA:
      return "inertia matrix is too close to singular";
    case mjWARN_CONTACTFULL:
      return "too many contacts (nconmax exceeded)";
    case mjWARN_CNSTRFULL:
      return "too many constraints (njmax exceeded)";
    case mjWARN_VGEOMFULL:
      return "too many visual geoms";
    case mjWARN_BADQPOS:
      return "NaN, Inf or huge value in QPOS (simulation diverged)";
    case mjWARN_BADQVEL:
      return "NaN, Inf or huge value in QVEL (simulation diverged)";
    case mjWARN_BADQACC:
      return "NaN, Inf or huge value in QACC (simulation diverged)";
    case mjWARN_BADCTRL:
      return "NaN, Inf or huge value in CTRL";
    default:
      return "unknown warning";
  }
}

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = OnMujocoWarning;
    mju_user_error = OnMujocoError;
  });
}

ModelPtr CompileModel(const std::string& xml, const FileMap& files, const std::string& source) {
  InstallMujocoHandlers();
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB: keep it off the stack
  mj_defaultVFS(vfs.get());
  auto add = [&](const std::string& name, const void* bytes, size_t size) {
    if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), int(size)) != 0)
      throw std::runtime_error("MuJoCo VFS refused file " + name);
    const int i = mj_findFileVFS(vfs.get(), name.c_str());
    std::memcpy(vfs->filedata[i], bytes, size);
  };
  const std::string main_name = "wrenchgrasp_scene.xml";
  add(main_name, xml.data(), xml.size());
  for (const auto& [name, bytes] : files) add(name, bytes.data(), bytes.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(main_name.c_str(), vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m)
    throw core::InputError(source, "", std::string("MuJoCo could not compile the model: ") + error);
  if (error[0]) spdlog::warn("MuJoCo compiler: {}", error);
  return ModelPtr(m);
}

std::string TakeWarning(mjData* d) {
  std::string out;
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d->warning[i].number > 0 && out.empty())
      out = std::string(WarningName(i)) + " (info " + std::to_string(d->warning[i].lastinfo) + ")";
    d->warning[i].number = 0;
  }
  return out;
}

int RequireId(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::runtime_error("model has no element named " + name);
  return id;
}

}  // namespace wg::sim
