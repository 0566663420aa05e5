#pragma once
// Loading MuJoCo models from in-memory MJCF (through a VFS) and MuJoCo's error channel:
// mju_user_error throws cmpc::sim::MujocoError (so errors become exceptions, never exit(1) or a
// read from stdin), mju_user_warning records the message for the calling thread (read with
// take_mujoco_warnings() on that thread: a simulation steps on one thread and takes its own).
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace cmpc::sim {

class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Installs the error and warning handlers (idempotent; called by load_model_from_xml).
void install_mujoco_handlers();

/// Warnings MuJoCo reported on this thread since the last call on it (and clears them). Another
/// thread's warnings are never seen here.
std::vector<std::string> take_mujoco_warnings();

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Compiles an MJCF document given as text. Throws MujocoError with MuJoCo's message.
ModelPtr load_model_from_xml(const std::string& xml);

/// Id of a named object, or throws MujocoError naming it.
int require_id(const mjModel* m, mjtObj type, const std::string& name);

}  // namespace cmpc::sim
