#include "sim/mujoco_handle.h"

#include <spdlog/spdlog.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/error.h"
#include "core/workcell_conventions.h"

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

std::string StandInContactOutside(const mjModel* m, const mjData* d) {
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    for (const auto& [plane, other] : {std::pair{c.geom1, c.geom2}, std::pair{c.geom2, c.geom1}}) {
      if (m->geom_type[plane] != mjGEOM_PLANE || m->geom_group[plane] != core::kContactStandInGroup)
        continue;
      const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R_WP(d->geom_xmat +
                                                                                9 * plane);
      const Eigen::Vector3d p_P =
          R_WP.transpose() * (Eigen::Map<const Eigen::Vector3d>(c.pos) -
                              Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * plane));
      const double half_x = m->geom_size[3 * plane], half_y = m->geom_size[3 * plane + 1];
      if (std::abs(p_P.x()) <= half_x && std::abs(p_P.y()) <= half_y) continue;
      auto name = [&](mjtObj type, int id) {
        const char* n = mj_id2name(m, type, id);
        return std::string(n ? n : "#" + std::to_string(id));
      };
      std::ostringstream msg;
      msg << "geom '" << name(mjOBJ_GEOM, other) << "' (body '"
          << name(mjOBJ_BODY, m->geom_bodyid[other]) << "') touched '" << name(mjOBJ_GEOM, plane)
          << "' at (" << p_P.x() << ", " << p_P.y()
          << ") m in the plane's frame, beyond its half-size of " << half_x << " x " << half_y
          << " m: the plane is a contact stand-in (geom group " << core::kContactStandInGroup
          << ") for a solid that ends there";
      return msg.str();
    }
  }
  return "";
}

int RequireId(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::runtime_error("model has no element named " + name);
  return id;
}

}  // namespace wg::sim
