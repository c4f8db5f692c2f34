#include "scene_builders.h"

#include <cmath>

namespace tumble::catalog {

Scene emptyScene(double duration) {
  Scene scene;
  scene.settings.gravity = Vec3(0.0, -kG, 0.0);
  scene.dt = kSceneDt;
  scene.duration = duration;
  return scene;
}

SceneEntry toLookAt(std::string name, std::string description, std::function<Scene()> build,
                    double quickDuration) {
  SceneEntry entry;
  entry.name = std::move(name);
  entry.description = std::move(description);
  entry.build = std::move(build);
  entry.quickDuration = quickDuration;
  return entry;
}

BodyDef staticBox(const std::string& name, const Vec3& halfExtents, const Vec3& position) {
  BodyDef body;
  body.name = name;
  body.type = BodyType::Static;
  body.shape.emplace<collision::Box>(halfExtents);
  body.position = position;
  return body;
}

BodyDef floorBody(const std::string& name) {
  return staticBox(name, Vec3(50.0, 0.5, 50.0), Vec3(0.0, -0.5, 0.0));
}

BodyDef cube(const std::string& name, const Vec3& position, double size) {
  BodyDef body;
  body.name = name;
  body.shape.emplace<collision::Box>(Vec3::Constant(0.5 * size));
  body.position = position;
  return body;
}

namespace {

BodyDef solidBody(const std::string& name, const collision::Shape& shape, double mass,
                  const Vec3& position) {
  BodyDef body;
  body.name = name;
  body.shape = shape;
  body.mass = mass;
  body.position = position;
  return body;
}

}  // namespace

BodyDef solidBox(const std::string& name, const Vec3& halfExtents, double mass,
                 const Vec3& position) {
  return solidBody(name, collision::Box{halfExtents}, mass, position);
}

BodyDef solidSphere(const std::string& name, double radius, double mass, const Vec3& position) {
  return solidBody(name, collision::Sphere{radius}, mass, position);
}

BodyDef solidCone(const std::string& name, double radius, double height, double mass,
                  const Vec3& position) {
  return solidBody(name, collision::Cone{radius, height}, mass, position);
}

Quat aboutAxis(const Vec3& axis, double angle) {
  const double s = std::sin(angle / 2.0);
  return Quat(std::cos(angle / 2.0), axis.x() * s, axis.y() * s, axis.z() * s);
}

Vec3 rotate(const Quat& q, const Vec3& v) {
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  const Vec3 t(2.0 * (y * v.z() - z * v.y()), 2.0 * (z * v.x() - x * v.z()),
               2.0 * (x * v.y() - y * v.x()));
  return Vec3(v.x() + w * t.x() + (y * t.z() - z * t.y()),
              v.y() + w * t.y() + (z * t.x() - x * t.z()),
              v.z() + w * t.z() + (x * t.y() - y * t.x()));
}

}  // namespace tumble::catalog
