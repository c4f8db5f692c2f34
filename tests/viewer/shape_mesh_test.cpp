// The viewer's meshes are the engine's shapes: each closed mesh, placed by the body's pose and
// collider pose, encloses the shape's volume with its centroid at the body's centre of mass.
// For a cone that is h/4 above the base, not the bounding-box centre the mesh is built around.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "shape_mesh.h"
#include "tumble/world.h"

namespace tumble::testing {
namespace {

struct Solid {
  double volume = 0.0;
  Vec3 centroid = Vec3::Zero();
};

// Divergence theorem over outward-wound triangles: tetrahedra from the origin to each face.
Solid solidOf(const viewer::MeshData& mesh, const Mat3& linear, const Vec3& offset) {
  const auto vertex = [&](std::uint32_t i) {
    const float* v = &mesh.vertices[std::size_t(i) * 6];
    return Vec3(linear * Vec3(v[0], v[1], v[2]) + offset);
  };
  Solid solid;
  Vec3 moment = Vec3::Zero();
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const Vec3 a = vertex(mesh.indices[t]), b = vertex(mesh.indices[t + 1]),
               c = vertex(mesh.indices[t + 2]);
    const double v = a.dot(b.cross(c)) / 6.0;
    solid.volume += v;
    moment += v * (a + b + c) / 4.0;
  }
  solid.centroid = moment / solid.volume;
  return solid;
}

viewer::MeshData meshFor(const collision::Shape& shape) {
  if (std::holds_alternative<collision::Sphere>(shape)) return viewer::unitSphere(64, 32);
  if (std::holds_alternative<collision::Box>(shape)) return viewer::unitBox();
  return viewer::unitCone(128);
}

void expectMeshMatchesBody(const collision::Shape& shape, double volumeTolerance) {
  World world;
  BodyDef def;
  def.shape = shape;
  def.position = Vec3(1.0, 2.0, -3.0);
  def.orientation = Quat(Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, 0.5).normalized()));
  const Body& body = world.body(world.createBody(def));

  const Pose placed = body.pose() * body.colliderPose();  // what the renderer draws with
  const Mat3 linear = placed.orientation.toRotationMatrix() * viewer::meshScale(shape).asDiagonal();
  const Solid solid = solidOf(meshFor(shape), linear, placed.position);
  // Faceted meshes fall short of the curved solids by a known fraction; the centroid does not move.
  EXPECT_NEAR(solid.volume / collision::volume(shape), 1.0, volumeTolerance)
      << collision::shapeName(shape);
  // The vertices are floats (7 digits); a cone drawn about the wrong point is h/4 = 0.3 m off.
  EXPECT_LT((solid.centroid - body.position()).norm(), 1e-6) << collision::shapeName(shape);
}

TEST(ViewerMesh, BoxMatchesItsBody) {
  expectMeshMatchesBody(collision::Box{Vec3(0.3, 0.8, 1.4)}, 1e-12);
}

TEST(ViewerMesh, SphereMatchesItsBody) { expectMeshMatchesBody(collision::Sphere{0.7}, 0.01); }

TEST(ViewerMesh, ConeCentroidIsAQuarterUpFromTheBase) {
  expectMeshMatchesBody(collision::Cone{0.5, 1.2}, 0.01);
  // In its own frame the mesh spans y from -h/2 (base) to +h/2 (apex), as the shape frame does.
  const viewer::MeshData cone = viewer::unitCone();
  float low = 1.0f, high = -1.0f;
  for (std::size_t i = 1; i < cone.vertices.size(); i += 6) {
    low = std::min(low, cone.vertices[i]);
    high = std::max(high, cone.vertices[i]);
  }
  EXPECT_FLOAT_EQ(low, -0.5f);
  EXPECT_FLOAT_EQ(high, 0.5f);
}

}  // namespace
}  // namespace tumble::testing
