// MuJoCo behind viscon's types: compiling MJCF text, stepping, contacts, state save/restore.
#include "viscon/physics/mujoco_simulation.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <utility>

#include "viscon/common/error.h"
#include "viscon/common/output_files.h"

namespace viscon::physics {

namespace {

int objectType(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::kBody: return mjOBJ_BODY;
    case ObjectKind::kJoint: return mjOBJ_JOINT;
    case ObjectKind::kGeom: return mjOBJ_GEOM;
    case ObjectKind::kCamera: return mjOBJ_CAMERA;
    case ObjectKind::kActuator: return mjOBJ_ACTUATOR;
    case ObjectKind::kSite: return mjOBJ_SITE;
  }
  return mjOBJ_UNKNOWN;
}

const char* kindName(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::kBody: return "body";
    case ObjectKind::kJoint: return "joint";
    case ObjectKind::kGeom: return "geom";
    case ObjectKind::kCamera: return "camera";
    case ObjectKind::kActuator: return "actuator";
    case ObjectKind::kSite: return "site";
  }
  return "object";
}

// MuJoCo reports warnings through a global callback; the default prints to stdout. Keep
// them quiet (they surface through mjData::warning counters instead).
void quietWarning(const char*) {}

// MuJoCo's parser keeps global state: compile one model at a time.
std::mutex& compileMutex() {
  static std::mutex m;
  return m;
}

// MuJoCo's own fatal errors (e.g. an offscreen buffer it cannot make) would print "Press
// Enter to exit" and wait for a key; say what failed and end instead (no output files
// left), with the status of an internal error.
[[noreturn]] void fatalError(const char* message) {
  std::fprintf(stderr, "viscon: internal error: MuJoCo: %s\n", message);
  std::fflush(stderr);
  OutputFiles::discardAll();
  std::_Exit(1);
}

std::size_t stateSize(const mjModel* m) {
  return 1 + static_cast<std::size_t>(m->nq + m->nv + m->na) + static_cast<std::size_t>(m->nv);
}

}  // namespace

Simulation::Simulation(const std::string& mjcf, const std::string& what) {
  std::lock_guard<std::mutex> lock(compileMutex());
  mju_user_warning = quietWarning;
  mju_user_error = fatalError;
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const char* file = "model.xml";
  if (mj_makeEmptyFileVFS(&vfs, file, static_cast<int>(mjcf.size())) != 0) {
    mj_deleteVFS(&vfs);
    throw InputError(what + ": MuJoCo could not hold the model text (" +
                     std::to_string(mjcf.size()) + " bytes)");
  }
  const int index = mj_findFileVFS(&vfs, file);
  std::memcpy(vfs.filedata[index], mjcf.data(), mjcf.size());
  std::array<char, 1024> error{};
  model_ = mj_loadXML(file, &vfs, error.data(), static_cast<int>(error.size()));
  mj_deleteVFS(&vfs);
  if (!model_)
    throw InputError(what + ": MuJoCo rejected the generated model: " + std::string(error.data()));
  data_ = mj_makeData(model_);
  if (!data_) {
    mj_deleteModel(model_);
    model_ = nullptr;
    throw InputError(what + ": MuJoCo could not allocate the simulation state");
  }
  mj_forward(model_, data_);
}

Simulation::~Simulation() {
  if (data_) mj_deleteData(data_);
  if (model_) mj_deleteModel(model_);
}

Simulation::Simulation(Simulation&& other) noexcept
    : model_(std::exchange(other.model_, nullptr)), data_(std::exchange(other.data_, nullptr)) {}

Simulation& Simulation::operator=(Simulation&& other) noexcept {
  if (this != &other) {
    if (data_) mj_deleteData(data_);
    if (model_) mj_deleteModel(model_);
    model_ = std::exchange(other.model_, nullptr);
    data_ = std::exchange(other.data_, nullptr);
  }
  return *this;
}

int Simulation::id(ObjectKind kind, const std::string& name) const {
  const int i = mj_name2id(model_, objectType(kind), name.c_str());
  if (i < 0)
    throw InputError(std::string("the MuJoCo model has no ") + kindName(kind) + " named '" +
                     name + "'");
  return i;
}

void Simulation::reset() {
  mj_resetData(model_, data_);
  mj_forward(model_, data_);
}

void Simulation::forward() {
  mj_forward(model_, data_);
}

void Simulation::step(int n) {
  for (int i = 0; i < n; ++i) mj_step(model_, data_);
}

double Simulation::time() const {
  return data_->time;
}

double Simulation::timestep() const {
  return model_->opt.timestep;
}

std::vector<ContactForce> Simulation::contacts() const {
  std::vector<ContactForce> out;
  out.reserve(static_cast<std::size_t>(data_->ncon));
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    if (c.exclude != 0 || c.efc_address < 0) continue;
    mjtNum local[6];
    mj_contactForce(model_, data_, i, local);
    // The contact frame's rows are the normal and two tangents (world coordinates); the
    // force acts on geom2 along +normal (from geom1 toward geom2).
    ContactForce f;
    f.geom1 = c.geom1;
    f.geom2 = c.geom2;
    f.position = Vec3(c.pos[0], c.pos[1], c.pos[2]);
    f.normal = Vec3(c.frame[0], c.frame[1], c.frame[2]);
    f.distance = c.dist;
    Vec3 world = Vec3::Zero();
    const int dim = std::min(c.dim, 3);
    for (int k = 0; k < dim; ++k)
      world += local[k] * Vec3(c.frame[3 * k], c.frame[3 * k + 1], c.frame[3 * k + 2]);
    f.force = world;
    out.push_back(f);
  }
  return out;
}

Simulation::State Simulation::saveState() const {
  State s;
  s.values.resize(stateSize(model_));
  std::size_t k = 0;
  s.values[k++] = data_->time;
  for (int i = 0; i < model_->nq; ++i) s.values[k++] = data_->qpos[i];
  for (int i = 0; i < model_->nv; ++i) s.values[k++] = data_->qvel[i];
  for (int i = 0; i < model_->na; ++i) s.values[k++] = data_->act[i];
  for (int i = 0; i < model_->nv; ++i) s.values[k++] = data_->qacc_warmstart[i];
  return s;
}

void Simulation::restoreState(const State& s) {
  VISCON_CHECK(s.values.size() == stateSize(model_), "a state saved from another model");
  std::size_t k = 0;
  data_->time = s.values[k++];
  for (int i = 0; i < model_->nq; ++i) data_->qpos[i] = s.values[k++];
  for (int i = 0; i < model_->nv; ++i) data_->qvel[i] = s.values[k++];
  for (int i = 0; i < model_->na; ++i) data_->act[i] = s.values[k++];
  for (int i = 0; i < model_->nv; ++i) data_->qacc_warmstart[i] = s.values[k++];
  mj_forward(model_, data_);
}

std::string Simulation::version() {
  return std::to_string(mj_version() / 100) + "." + std::to_string(mj_version() / 10 % 10) + "." +
         std::to_string(mj_version() % 10);
}

}  // namespace viscon::physics
