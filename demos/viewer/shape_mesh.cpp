#include "shape_mesh.h"

#include <cmath>
#include <numbers>

namespace tumble::viewer {
namespace {

std::uint32_t addVertex(MeshData& mesh, const Vec3& p, const Vec3& n) {
  const std::uint32_t index = static_cast<std::uint32_t>(mesh.vertices.size() / 6);
  for (const double v : {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()}) {
    mesh.vertices.push_back(static_cast<float>(v));
  }
  return index;
}

void addTriangle(MeshData& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

}  // namespace

MeshData unitSphere(int slices, int stacks) {
  MeshData mesh;
  constexpr double pi = std::numbers::pi;
  for (int i = 0; i <= stacks; ++i) {
    const double polar = pi * i / stacks;  // 0 at the north pole (+y)
    for (int j = 0; j <= slices; ++j) {
      const double azimuth = 2.0 * pi * j / slices;
      const Vec3 p(std::sin(polar) * std::cos(azimuth), std::cos(polar),
                   -std::sin(polar) * std::sin(azimuth));
      addVertex(mesh, p, p);
    }
  }
  const auto at = [slices](int i, int j) {
    return static_cast<std::uint32_t>(i * (slices + 1) + j);
  };
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      addTriangle(mesh, at(i, j), at(i + 1, j), at(i + 1, j + 1));
      addTriangle(mesh, at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
  return mesh;
}

MeshData unitBox() {
  MeshData mesh;
  // Each face: its normal and two in-plane axes u, v with u x v = normal (counter-clockwise).
  for (int axis = 0; axis < 3; ++axis) {
    for (const double sign : {1.0, -1.0}) {
      Vec3 n = Vec3::Zero();
      n[axis] = sign;
      Vec3 u = Vec3::Zero();
      u[(axis + 1) % 3] = 1.0;
      const Vec3 v = n.cross(u);
      const std::uint32_t a = addVertex(mesh, n - u - v, n);
      const std::uint32_t b = addVertex(mesh, n + u - v, n);
      const std::uint32_t c = addVertex(mesh, n + u + v, n);
      const std::uint32_t d = addVertex(mesh, n - u + v, n);
      addTriangle(mesh, a, b, c);
      addTriangle(mesh, a, c, d);
    }
  }
  return mesh;
}

MeshData unitCone(int slices) {
  MeshData mesh;
  constexpr double pi = std::numbers::pi;
  const Vec3 apex(0.0, 0.5, 0.0);
  const auto rim = [](double azimuth) { return Vec3(std::cos(azimuth), -0.5, -std::sin(azimuth)); };
  // For radius 1 and height 1 the outward slant normal is (cos a, 1, -sin a) / sqrt 2.
  const auto slantNormal = [](double azimuth) {
    return Vec3(std::cos(azimuth), 1.0, -std::sin(azimuth)).normalized();
  };
  for (int j = 0; j < slices; ++j) {
    const double a0 = 2.0 * pi * j / slices;
    const double a1 = 2.0 * pi * (j + 1) / slices;
    const std::uint32_t p0 = addVertex(mesh, rim(a0), slantNormal(a0));
    const std::uint32_t p1 = addVertex(mesh, rim(a1), slantNormal(a1));
    // One apex vertex per slice, with the slice's middle normal, keeps the shading smooth.
    const std::uint32_t top = addVertex(mesh, apex, slantNormal(0.5 * (a0 + a1)));
    addTriangle(mesh, p0, p1, top);
  }
  const Vec3 down(0.0, -1.0, 0.0);
  const std::uint32_t centre = addVertex(mesh, Vec3(0.0, -0.5, 0.0), down);
  for (int j = 0; j < slices; ++j) {
    const std::uint32_t p0 = addVertex(mesh, rim(2.0 * pi * j / slices), down);
    const std::uint32_t p1 = addVertex(mesh, rim(2.0 * pi * (j + 1) / slices), down);
    addTriangle(mesh, centre, p1, p0);
  }
  return mesh;
}

Vec3 meshScale(const collision::Shape& shape) {
  return collision::visitShape(
      shape, [](const collision::Sphere& s) -> Vec3 { return Vec3::Constant(s.radius); },
      [](const collision::Box& b) -> Vec3 { return b.halfExtents; },
      [](const collision::Cone& c) -> Vec3 { return Vec3(c.radius, c.height, c.radius); });
}

}  // namespace tumble::viewer
