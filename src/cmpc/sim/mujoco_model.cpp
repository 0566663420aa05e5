#include "cmpc/sim/mujoco_model.hpp"

#include <cstring>

namespace cmpc::sim {

namespace {

// MuJoCo's callbacks are process-wide by design (mju_user_*), but MuJoCo calls them on the thread
// that compiles or steps the model. The warning list is kept per thread, so runs stepping on their
// own threads (`cmpc sweep --jobs N`) each take only their own warnings.
thread_local std::vector<std::string> t_warnings;

void on_error(const char* msg) { throw MujocoError(std::string("MuJoCo error: ") + msg); }

void on_warning(const char* msg) {
  if (t_warnings.size() < 100) t_warnings.emplace_back(msg);
}

struct VfsDeleter {
  void operator()(mjVFS* v) const {
    mj_deleteVFS(v);
    delete v;
  }
};

}  // namespace

void install_mujoco_handlers() {
  mju_user_error = &on_error;
  mju_user_warning = &on_warning;
}

std::vector<std::string> take_mujoco_warnings() {
  std::vector<std::string> out;
  out.swap(t_warnings);
  return out;
}

ModelPtr load_model_from_xml(const std::string& xml) {
  install_mujoco_handlers();
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);  // 2 MB: on the heap
  mj_defaultVFS(vfs.get());
  const char* name = "model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw MujocoError("cannot create the in-memory model file");
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  if (m == nullptr) throw MujocoError(std::string("cannot compile the MJCF model: ") + error);
  return ModelPtr(m);
}

int require_id(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw MujocoError("the model has no object named '" + name + "'");
  return id;
}

}  // namespace cmpc::sim
