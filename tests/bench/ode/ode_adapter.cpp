// ODE 0.16 behind the benchmark's EngineAdapter. The body frame is the centre of mass on the
// principal axes, which is also the frame ODE integrates, so states pass through unchanged; the
// shape is a geom offset from its body, and static bodies are geoms with no body at all.

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <deque>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine_adapter.h"
#include "ode_cone_mesh.h"
#include "ode_contact_reduction.h"
#include "ode_messages.h"
#include "ode_presets.h"

namespace bench {
namespace {

using ode::ConeMesh;
using ode::OdeSettings;

// ODE reports recoverable trouble (such as its pivoting LCP solver meeting a degenerate pivot in
// a stack of redundant contacts, after which it goes on with the rows it has) on stderr; a
// benchmark step prints nothing, so those reports are counted instead.
int odeMessageCount = 0;

void countOdeMessage(int, const char*, va_list) { ++odeMessageCount; }

/// ODE's global state, initialised on first use and closed at exit, after every adapter (which
/// live in main's scope) has freed its worlds.
void ensureOdeInitialised() {
  struct Library {
    Library() {
      dSetMessageHandler(&countOdeMessage);
      dInitODE2(0);
      dAllocateODEDataForThread(dAllocateMaskAll);
      // Headers and library disagreeing on dReal would read every number as garbage.
      if (dCheckConfiguration("ODE_double_precision") == 0)
        throw std::runtime_error("ode adapter: the ODE library is not built with double precision");
    }
    ~Library() { dCloseODE(); }
  };
  static const Library library;
}

// Static geoms are never paired with each other by the space: they share a category that only
// moving geoms collide with.
constexpr unsigned long kStaticCategory = 1;
constexpr unsigned long kMovingCategory = 2;

struct Material {
  double friction;
  double restitution;
};

// Tumble's restitution threshold: slower approaches do not bounce.
constexpr double kBounceThreshold = 1.0;
// Enough for a mesh face resting flat on a box (a 32-gon base gives about 90).
constexpr int kMeshContactCapacity = 128;

void toOde(const Eigen::Quaterniond& q, dQuaternion out) {
  out[0] = q.w();
  out[1] = q.x();
  out[2] = q.y();
  out[3] = q.z();
}

Eigen::Vector3d fromOde(const dReal* v) { return {v[0], v[1], v[2]}; }

/// The ODE objects of one scene, freed together even when building the scene fails halfway.
struct OdeObjects {
  dWorldID world = dWorldCreate();
  dSpaceID space = dHashSpaceCreate(nullptr);
  dJointGroupID contacts = dJointGroupCreate(0);
  std::vector<dTriMeshDataID> meshData;

  OdeObjects() = default;
  OdeObjects(const OdeObjects&) = delete;
  OdeObjects& operator=(const OdeObjects&) = delete;
  ~OdeObjects() {
    dJointGroupDestroy(contacts);
    dSpaceDestroy(space);  // destroys its geoms (cleanup mode is on by default)
    dWorldDestroy(world);  // destroys its bodies
    for (const dTriMeshDataID data : meshData) dGeomTriMeshDataDestroy(data);  // after its geoms
  }
};

class OdeScene {
public:
  OdeScene(const SceneSpec& scene, const OdeSettings& settings, double dt)
      : settings_(settings), dt_(dt) {
    dWorldSetGravity(ode_.world, scene.gravity.x(), scene.gravity.y(), scene.gravity.z());
    dWorldSetERP(ode_.world, settings.erp);
    dWorldSetCFM(ode_.world, settings.cfm);
    dWorldSetQuickStepNumIterations(ode_.world, settings.quickStepIterations);
    dWorldSetQuickStepW(ode_.world, settings.quickStepOverRelaxation);
    dWorldSetContactSurfaceLayer(ode_.world, settings.contactSurfaceLayer);
    if (settings.contactMaxCorrectingVelocity >= 0.0)
      dWorldSetContactMaxCorrectingVel(ode_.world, settings.contactMaxCorrectingVelocity);
    dWorldSetAutoDisableFlag(ode_.world, 0);

    materials_.reserve(scene.bodies.size());
    bodies_.reserve(scene.bodies.size());
    for (const BodySpec& spec : scene.bodies) addBody(spec);
  }

  void step() {
    dSpaceCollide(ode_.space, this, &OdeScene::nearCallback);
    if (settings_.stepper == ode::OdeStepper::QuickStep) dWorldQuickStep(ode_.world, dt_);
    else dWorldStep(ode_.world, dt_);
    dJointGroupEmpty(ode_.contacts);
  }

  void readStates(std::vector<BodyState>& out) const {
    out.resize(bodies_.size());
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      BodyState& state = out[i];
      const dBodyID body = bodies_[i].body;
      if (body == nullptr) {
        state = bodies_[i].staticState;
        continue;
      }
      const dReal* q = dBodyGetQuaternion(body);
      state.position = fromOde(dBodyGetPosition(body));
      state.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
      state.linearVelocity = fromOde(dBodyGetLinearVel(body));
      state.angularVelocity = fromOde(dBodyGetAngularVel(body));
    }
  }

private:
  struct Body {
    dBodyID body = nullptr;  // null for a static body
    BodyState staticState;   // what a static body reports
  };

  dGeomID createGeom(const BodySpec& spec) {
    switch (spec.shape) {
      case ShapeKind::Sphere: return dCreateSphere(ode_.space, spec.radius);
      case ShapeKind::Box:
        return dCreateBox(ode_.space, 2.0 * spec.halfExtents.x(), 2.0 * spec.halfExtents.y(),
                          2.0 * spec.halfExtents.z());
      case ShapeKind::Cone: {
        // ODE reads the mesh's arrays in place, so they live as long as the scene.
        const ConeMesh& mesh = meshes_.emplace_back(ode::makeConeMesh(spec.radius, spec.height));
        const dTriMeshDataID data = ode_.meshData.emplace_back(dGeomTriMeshDataCreate());
        dGeomTriMeshDataBuildDouble(data, mesh.points.data(), 3 * sizeof(double), mesh.pointCount(),
                                    mesh.triangles.data(), mesh.indexCount(),
                                    3 * sizeof(dTriIndex));
        return dCreateTriMesh(ode_.space, data, nullptr, nullptr, nullptr);
      }
    }
    throw std::invalid_argument("ode adapter: body '" + spec.name + "' has an unknown shape");
  }

  void addBody(const BodySpec& spec) {
    const dGeomID geom = createGeom(spec);
    dGeomSetData(geom, &materials_.emplace_back(Material{spec.friction, spec.restitution}));
    Body& entry = bodies_.emplace_back();
    dQuaternion orientation;
    toOde(spec.orientation, orientation);

    if (spec.mass == 0.0) {
      const Eigen::Vector3d shapeCentre = spec.position + spec.orientation * spec.shapeOffset;
      dGeomSetPosition(geom, shapeCentre.x(), shapeCentre.y(), shapeCentre.z());
      dGeomSetQuaternion(geom, orientation);
      dGeomSetCategoryBits(geom, kStaticCategory);
      dGeomSetCollideBits(geom, kMovingCategory);
      entry.staticState.position = spec.position;
      entry.staticState.orientation = spec.orientation;
      return;
    }

    const dBodyID body = dBodyCreate(ode_.world);
    // The spec's mass and principal inertia, not ODE's from the geometry (the mesh's would differ
    // from the cone's), with the centre of mass at the body origin as ODE requires.
    dMass mass;
    dMassSetParameters(&mass, spec.mass, 0.0, 0.0, 0.0, spec.principalInertia.x(),
                       spec.principalInertia.y(), spec.principalInertia.z(), 0.0, 0.0, 0.0);
    dBodySetMass(body, &mass);
    dBodySetPosition(body, spec.position.x(), spec.position.y(), spec.position.z());
    dBodySetQuaternion(body, orientation);
    dBodySetLinearVel(body, spec.linearVelocity.x(), spec.linearVelocity.y(),
                      spec.linearVelocity.z());
    dBodySetAngularVel(body, spec.angularVelocity.x(), spec.angularVelocity.y(),
                       spec.angularVelocity.z());
    dBodySetGyroscopicMode(body, settings_.gyroscopic ? 1 : 0);
    dBodySetFiniteRotationMode(body, settings_.finiteRotation ? 1 : 0);
    dBodySetAutoDisableFlag(body, 0);

    dGeomSetBody(geom, body);
    if (!spec.shapeOffset.isZero())
      dGeomSetOffsetPosition(geom, spec.shapeOffset.x(), spec.shapeOffset.y(),
                             spec.shapeOffset.z());
    dGeomSetCategoryBits(geom, kMovingCategory);
    dGeomSetCollideBits(geom, kStaticCategory | kMovingCategory);
    entry.body = body;
  }

  static void nearCallback(void* data, dGeomID a, dGeomID b) {
    static_cast<OdeScene*>(data)->collide(a, b);
  }

  void collide(dGeomID a, dGeomID b) {
    dContactGeom found[kMeshContactCapacity];
    const bool mesh = dGeomGetClass(a) == dTriMeshClass || dGeomGetClass(b) == dTriMeshClass;
    int count = dCollide(a, b, mesh ? kMeshContactCapacity : settings_.maxContactsPerPair, found,
                         sizeof(dContactGeom));
    if (count == 0) return;
    if (mesh) count = ode::keepSpreadContacts(found, count, settings_.maxContactsPerPair);

    const auto* materialA = static_cast<const Material*>(dGeomGetData(a));
    const auto* materialB = static_cast<const Material*>(dGeomGetData(b));
    const double friction = std::sqrt(materialA->friction * materialB->friction);
    const double restitution = std::max(materialA->restitution, materialB->restitution);
    const dBodyID bodyA = dGeomGetBody(a);
    const dBodyID bodyB = dGeomGetBody(b);
    for (int i = 0; i < count; ++i) {
      dContact contact{};
      contact.geom = found[i];
      dSurfaceParameters& surface = contact.surface;
      surface.mode = dContactApprox1;
      surface.mu = friction;
      if (restitution > 0.0) {
        surface.mode |= dContactBounce;
        surface.bounce = restitution;
        surface.bounce_vel = kBounceThreshold;
      }
      const dJointID joint = dJointCreateContact(ode_.world, ode_.contacts, &contact);
      dJointAttach(joint, bodyA, bodyB);
    }
  }

  OdeSettings settings_;
  double dt_;
  // Declared before the ODE objects, which read them, so that they are freed after them.
  std::vector<Material> materials_;  // reserved up front: geoms point into it
  std::deque<ConeMesh> meshes_;      // a deque never moves what it holds
  OdeObjects ode_;
  std::vector<Body> bodies_;
};

class OdeAdapter final : public EngineAdapter {
public:
  OdeAdapter() { ensureOdeInitialised(); }

  std::string engine() const override { return "ode"; }
  std::string version() const override { return dODE_VERSION; }

  std::vector<Preset> presets(const SceneSpec&) const override {
    std::vector<Preset> out;
    for (const ode::OdePreset& p : ode::odePresets()) out.push_back(p.preset);
    return out;
  }

  std::string substitutions(const SceneSpec& scene) const override {
    for (const BodySpec& body : scene.bodies) {
      if (body.shape == ShapeKind::Cone)
        return "no cone primitive: a closed triangle mesh (dCreateTriMesh) of the apex and a "
               "regular " +
               std::to_string(ode::kConeMeshSides) +
               "-gon inscribed in the base (ODE's convex hulls collide through libccd with one "
               "contact point per pair); mesh contacts are cut to the " +
               std::to_string(ode::kContactsPerPair) +
               " deepest well-spread points per pair; mass and inertia are the cone's";
    }
    return "";
  }

  void build(const SceneSpec& scene, const std::string& preset, double dt) override {
    const OdeSettings& settings = ode::findOdePreset(preset).settings;
    scene_.reset();  // the old world goes before the new one is made
    // QuickStep shuffles its rows with ODE's global generator; reseeding makes a run's result
    // independent of whatever ran before it in the process.
    dRandSetSeed(0);
    scene_ = std::make_unique<OdeScene>(scene, settings, dt);
  }

  void step() override { built().step(); }

  void readStates(std::vector<BodyState>& out) const override { built().readStates(out); }

private:
  OdeScene& built() const {
    if (!scene_) throw std::logic_error("ode adapter: step or readStates before build");
    return *scene_;
  }

  std::unique_ptr<OdeScene> scene_;
};

}  // namespace

std::unique_ptr<EngineAdapter> makeOdeAdapter() { return std::make_unique<OdeAdapter>(); }

int ode::odeMessagesSoFar() { return odeMessageCount; }

}  // namespace bench
