// MuJoCo behind the benchmark's EngineAdapter: the scene goes in as MJCF (mjcf_writer), the
// presets are mjOption settings (mujoco_presets), and states come straight from qpos and qvel.

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "contact_materials.h"
#include "engine_adapter.h"
#include "mjcf_writer.h"
#include "mujoco_presets.h"

namespace bench {

namespace {

using mujoco::ContactMaterials;

constexpr const char* kSceneFileName = "bench_scene.xml";
// MuJoCo 2.2 sizes mjData once, from nconmax, njmax and nstack, and keeps efc_AR (njmax^2),
// efc_J, efc_JT and their column indices (njmax x nv each) dense in one buffer that must stay
// under 2 GB. The sizes start at what a scene is likely to need, within a budget, and grow when
// a step runs out, the step being redone from the state before it. Growing happens inside the
// timed step, so the start is generous: a larger buffer costs nothing per step.
constexpr int kContactsPerDynamicBody = 8;
constexpr int kMinContacts = 100;
constexpr int kRowsPerContact = 4;  // at most, at condim 3 with pyramidal cones
constexpr double kStartingBufferBytes = 512e6;
constexpr double kLargestBufferBytes = 1.9e9;  // under MuJoCo's int byte count, with room left
// Newton's dense Hessian takes about 3 nv^2 of stack (measured); CG and the rest far less.
constexpr int kStackBase = 100000;
constexpr int kStackPerRow = 32;
// Newton's cost grows as nv^3: 300 free bodies (nv 1800) take about 0.9 s a step (measured,
// 300 spheres in a pile); beyond that a run would last hours, so those presets decline.
constexpr int kMaxNewtonDofs = 1800;
// The stack is counted in mjtNum; MuJoCo keeps its byte size in an int.
constexpr long kMaxStack = std::numeric_limits<int>::max() / 16;

/// The most rows whose efc arrays fit `bytes`: 12 r^2 (efc_AR and its int column indices) and
/// 24 r nv (efc_J, efc_JT and theirs).
int rowsWithin(double bytes, int nv) {
  const double b = 24.0 * nv;
  return static_cast<int>((-b + std::sqrt(b * b + 48.0 * bytes)) / 24.0);
}

/// mju_error as an exception, so that a full stack can be grown instead of ending the process.
struct MujocoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void ignoreMujocoWarning(const char*) {}
[[noreturn]] void throwMujocoError(const char* message) { throw MujocoError(message); }

bool isStackOverflow(const MujocoError& error) {
  return std::string(error.what()).find("tack") != std::string::npos;
}

int initialStack(const mjModel& model) {
  long stack = kStackBase + static_cast<long>(kStackPerRow) * (model.nv + model.njmax);
  if (model.opt.solver == mjSOL_NEWTON) stack += 3L * model.nv * model.nv;
  return static_cast<int>(std::min(stack, kMaxStack));
}

struct ModelDeleter {
  void operator()(mjModel* model) const { mj_deleteModel(model); }
};
struct DataDeleter {
  void operator()(mjData* data) const { mj_deleteData(data); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};

ModelPtr loadModel(const std::string& xml) {
  // mjVFS holds 2000 file names of 1000 bytes: too big for the stack.
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  const int size = static_cast<int>(xml.size());
  if (mj_makeEmptyFileVFS(vfs.get(), kSceneFileName, size) != 0)
    throw std::runtime_error("mujoco adapter: could not make the scene file in the VFS");
  const int file = mj_findFileVFS(vfs.get(), kSceneFileName);
  std::memcpy(vfs->filedata[file], xml.data(), xml.size());

  char error[1024] = "";
  ModelPtr model(mj_loadXML(kSceneFileName, vfs.get(), error, sizeof error));
  // The parser keeps its last document for mj_saveLastXML; nothing here needs it.
  mj_freeLastXML();
  if (!model) throw std::runtime_error(std::string("mujoco adapter: MJCF rejected: ") + error);
  return model;
}

int countDynamic(const SceneSpec& scene) {
  return static_cast<int>(std::count_if(scene.bodies.begin(), scene.bodies.end(),
                                        [](const BodySpec& b) { return b.mass != 0.0; }));
}

class MujocoAdapter final : public EngineAdapter {
public:
  MujocoAdapter() {
    mju_user_warning = ignoreMujocoWarning;
    mju_user_error = throwMujocoError;
  }

  std::string engine() const override { return "mujoco"; }
  std::string version() const override { return mj_versionString(); }
  std::vector<Preset> presets(const SceneSpec&) const override { return mujoco::mujocoPresets(); }
  std::string substitutions(const SceneSpec& scene) const override;

  void build(const SceneSpec& scene, const std::string& preset, double dt) override;
  void step() override;
  void readStates(std::vector<BodyState>& out) const override;

private:
  /// Where a spec body's free joint lives in qpos and qvel; -1 for static bodies.
  struct JointAddress {
    int qpos = -1;
    int qvel = -1;
  };

  enum class StepOutcome { Done, ContactsFull, RowsFull, StackFull };
  StepOutcome tryStep();
  void remakeDataFromSavedState();

  ModelPtr model_;
  DataPtr data_;
  std::vector<BodySpec> bodies_;
  std::vector<JointAddress> joints_;
  // The state before the current step, to redo a step whose contacts did not fit.
  std::vector<mjtNum> savedQpos_, savedQvel_, savedWarmstart_;
  mjtNum savedTime_ = 0.0;
  int rowsNeeded_ = 0;  // when the rows last ran out
};

std::string MujocoAdapter::substitutions(const SceneSpec& scene) const {
  std::vector<std::string> notes;
  const bool hasCone = std::any_of(scene.bodies.begin(), scene.bodies.end(),
                                   [](const BodySpec& b) { return b.shape == ShapeKind::Cone; });
  if (hasCone)
    notes.push_back("no cone primitive: a mesh geom, the convex hull of a " +
                    std::to_string(mujoco::kConeSides) +
                    "-sided cone inscribed in the spec's (MuJoCo keeps mesh vertices in single "
                    "precision), collided by MPR");
  const bool bounces = std::any_of(scene.bodies.begin(), scene.bodies.end(),
                                   [](const BodySpec& b) { return b.restitution > 0.0; });
  if (bounces)
    notes.push_back(
        "no coefficient of restitution: a contact with e > 0 gets solref (-k, -b), a spring of "
        "MuJoCo's default stiffness k = 1/tc^2 (tc = max(0.02 s, 2 dt)) with the damping "
        "b = 2 zeta sqrt(k) whose free rebound is e; the soft contact's impedance changes the "
        "rebound somewhat");
  const ContactMaterials materials = mujoco::assignContactMaterials(scene);
  if (!materials.exactPairRule)
    notes.push_back(
        "too many materials or cross-material pairs for explicit pairs: MuJoCo's own mixing "
        "(friction max(mu_a, mu_b), solref averaged) instead of sqrt(mu_a mu_b), max(e_a, e_b)");
  else if (!materials.pairs.empty())
    notes.push_back("friction mixes by max in MuJoCo: each material has its own collision bit "
                    "and each cross-material pair is an explicit <pair> with sqrt(mu_a mu_b) "
                    "and the solref of max(e_a, e_b)");
  if (hasCone)
    notes.push_back("MuJoCo's default MPR gives one contact point per cone pair, so a cone on "
                    "its base rocks; the accurate preset turns on multiccd");
  if (6 * countDynamic(scene) > kMaxNewtonDofs)
    notes.push_back("MuJoCo 2.2's Newton solver factors a dense nv x nv Hessian: with more than " +
                    std::to_string(kMaxNewtonDofs / 6) +
                    " free bodies the Newton presets (default, accurate, implicit) decline to "
                    "build; the cg preset runs");
  if (scene.needs.speculative)
    notes.push_back("no continuous collision detection: nothing stands in, fast bodies may "
                    "pass through thin ones");
  std::string joined;
  for (const std::string& note : notes) joined += (joined.empty() ? "" : "; ") + note;
  return joined;
}

void MujocoAdapter::build(const SceneSpec& scene, const std::string& preset, double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("mujoco adapter: dt must be positive");
  data_.reset();
  model_.reset();
  bodies_.clear();
  joints_.clear();

  const ContactMaterials materials = mujoco::assignContactMaterials(scene);
  ModelPtr model = loadModel(mujoco::writeMjcf(scene, materials, dt));
  mujoco::applyPreset(preset, model->opt);
  model->opt.timestep = dt;
  for (int axis = 0; axis < 3; ++axis) model->opt.gravity[axis] = scene.gravity[axis];
  if (model->opt.solver == mjSOL_NEWTON && model->nv > kMaxNewtonDofs)
    throw std::runtime_error("mujoco adapter: preset " + preset +
                             " uses the Newton solver, whose "
                             "dense Hessian (nv " +
                             std::to_string(model->nv) + " > " + std::to_string(kMaxNewtonDofs) +
                             ") would take hours; run preset cg");
  model->nconmax = std::max(kMinContacts, kContactsPerDynamicBody * countDynamic(scene));
  model->njmax = std::max(kRowsPerContact * kMinContacts,
                          std::min(kRowsPerContact * model->nconmax,
                                   rowsWithin(kStartingBufferBytes, model->nv)));
  model->nstack = initialStack(*model);

  DataPtr data(mj_makeData(model.get()));
  if (!data)
    throw std::runtime_error("mujoco adapter: mjData does not fit MuJoCo 2.2's 2 GB buffer");

  bodies_ = scene.bodies;
  joints_.assign(scene.bodies.size(), JointAddress{});
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const BodySpec& body = scene.bodies[i];
    if (body.mass == 0.0) continue;
    const int bodyId = mj_name2id(model.get(), mjOBJ_BODY, ("b" + std::to_string(i)).c_str());
    const int joint = model->body_jntadr[bodyId];
    JointAddress& address = joints_[i];
    address.qpos = model->jnt_qposadr[joint];
    address.qvel = model->jnt_dofadr[joint];
    // Exact doubles, rather than the text round trip of qpos0.
    const Eigen::Quaterniond orientation = body.orientation.normalized();
    mjtNum* qpos = data->qpos + address.qpos;
    for (int axis = 0; axis < 3; ++axis) qpos[axis] = body.position[axis];
    qpos[3] = orientation.w();
    qpos[4] = orientation.x();
    qpos[5] = orientation.y();
    qpos[6] = orientation.z();
    // A free joint's linear velocity is in the world frame, its angular velocity in the body's.
    const Eigen::Vector3d angularBody = orientation.conjugate() * body.angularVelocity;
    mjtNum* qvel = data->qvel + address.qvel;
    for (int axis = 0; axis < 3; ++axis) {
      qvel[axis] = body.linearVelocity[axis];
      qvel[3 + axis] = angularBody[axis];
    }
  }
  savedQpos_.resize(model->nq);
  savedQvel_.resize(model->nv);
  savedWarmstart_.resize(model->nv);
  model_ = std::move(model);
  data_ = std::move(data);
}

MujocoAdapter::StepOutcome MujocoAdapter::tryStep() {
  try {
    mj_step(model_.get(), data_.get());
  } catch (const MujocoError& error) {
    if (!isStackOverflow(error)) throw;
    return StepOutcome::StackFull;
  }
  if (data_->warning[mjWARN_CONTACTFULL].number > 0) return StepOutcome::ContactsFull;
  if (data_->warning[mjWARN_CNSTRFULL].number > 0) {
    // MuJoCo reports only the rows it had; the contacts found bound the rows they need.
    rowsNeeded_ = kRowsPerContact * data_->ncon;
    return StepOutcome::RowsFull;
  }
  return StepOutcome::Done;
}

void MujocoAdapter::remakeDataFromSavedState() {
  DataPtr grown(mj_makeData(model_.get()));
  if (!grown)
    throw std::runtime_error("mujoco adapter: the scene needs " + std::to_string(model_->njmax) +
                             " constraint rows, beyond MuJoCo 2.2's 2 GB mjData buffer");
  std::copy(savedQpos_.begin(), savedQpos_.end(), grown->qpos);
  std::copy(savedQvel_.begin(), savedQvel_.end(), grown->qvel);
  std::copy(savedWarmstart_.begin(), savedWarmstart_.end(), grown->qacc_warmstart);
  grown->time = savedTime_;
  data_ = std::move(grown);
}

void MujocoAdapter::step() {
  if (!data_) throw std::logic_error("mujoco adapter: step() before build()");
  std::copy(data_->qpos, data_->qpos + model_->nq, savedQpos_.begin());
  std::copy(data_->qvel, data_->qvel + model_->nv, savedQvel_.begin());
  std::copy(data_->qacc_warmstart, data_->qacc_warmstart + model_->nv, savedWarmstart_.begin());
  savedTime_ = data_->time;
  for (StepOutcome outcome = tryStep(); outcome != StepOutcome::Done; outcome = tryStep()) {
    if (outcome == StepOutcome::ContactsFull) {
      model_->nconmax *= 2;
    } else if (outcome == StepOutcome::RowsFull) {
      // Rows grow on their own, and only as far as the contacts ask (with a margin while it
      // fits): efc_AR costs njmax^2.
      const int roomy =
          std::min(rowsNeeded_ + rowsNeeded_ / 2, rowsWithin(kLargestBufferBytes, model_->nv));
      model_->njmax = std::max({model_->njmax + 1, rowsNeeded_, roomy});
    } else {
      if (model_->nstack >= kMaxStack)
        throw std::runtime_error("mujoco adapter: MuJoCo's stack is full at its largest size");
      model_->nstack = static_cast<int>(std::min<long>(2L * model_->nstack, kMaxStack));
    }
    remakeDataFromSavedState();
  }
  // MuJoCo answers a non-finite state by resetting the whole scene to its initial one, which
  // would pass for a valid (and wrong) result.
  if (data_->warning[mjWARN_BADQACC].number > 0 || data_->warning[mjWARN_BADQPOS].number > 0 ||
      data_->warning[mjWARN_BADQVEL].number > 0)
    throw std::runtime_error("mujoco adapter: the simulation diverged and MuJoCo reset it");
}

void MujocoAdapter::readStates(std::vector<BodyState>& out) const {
  if (!data_) throw std::logic_error("mujoco adapter: readStates() before build()");
  out.resize(bodies_.size());
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    BodyState& state = out[i];
    const JointAddress& address = joints_[i];
    if (address.qpos < 0) {
      state.position = bodies_[i].position;
      state.orientation = bodies_[i].orientation;
      state.linearVelocity.setZero();
      state.angularVelocity.setZero();
      continue;
    }
    const mjtNum* qpos = data_->qpos + address.qpos;
    const mjtNum* qvel = data_->qvel + address.qvel;
    state.position = Eigen::Vector3d(qpos[0], qpos[1], qpos[2]);
    state.orientation = Eigen::Quaterniond(qpos[3], qpos[4], qpos[5], qpos[6]);
    state.linearVelocity = Eigen::Vector3d(qvel[0], qvel[1], qvel[2]);
    state.angularVelocity = state.orientation * Eigen::Vector3d(qvel[3], qvel[4], qvel[5]);
  }
}

}  // namespace

std::unique_ptr<EngineAdapter> makeMujocoAdapter() { return std::make_unique<MujocoAdapter>(); }

}  // namespace bench
