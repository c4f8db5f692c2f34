#include "mjcf_writer.h"

#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <utility>

namespace bench::mujoco {

namespace {

// MuJoCo's default torsional and rolling friction; unused at condim 3, written for completeness.
constexpr const char* kSpinAndRoll = "0.005 0.0001";

class MjcfStream {
public:
  MjcfStream() { out_.precision(17); }  // doubles survive the text round trip exactly

  MjcfStream& operator<<(const std::string& text) {
    out_ << text;
    return *this;
  }
  MjcfStream& operator<<(const char* text) {
    out_ << text;
    return *this;
  }
  MjcfStream& operator<<(char c) {
    out_ << c;
    return *this;
  }
  MjcfStream& operator<<(double value) {
    out_ << value;
    return *this;
  }
  MjcfStream& operator<<(int value) {
    out_ << value;
    return *this;
  }
  MjcfStream& operator<<(const Eigen::Vector3d& v) {
    out_ << v.x() << ' ' << v.y() << ' ' << v.z();
    return *this;
  }
  /// MuJoCo writes quaternions w first.
  MjcfStream& operator<<(const Eigen::Quaterniond& q) {
    out_ << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z();
    return *this;
  }
  std::string str() const { return out_.str(); }

private:
  std::ostringstream out_;
};

using ConeKey = std::pair<double, double>;  // radius, height

std::string meshName(const std::map<ConeKey, int>& meshes, const BodySpec& body) {
  return "cone" + std::to_string(meshes.at({body.radius, body.height}));
}

/// Vertices only: MuJoCo's compiler takes their convex hull as the mesh. The mesh is written in
/// the cone's own frame (mid-height); MuJoCo re-centres it on its centroid and moves the geom to
/// match, so the hull stays where the spec puts it.
void writeConeMesh(MjcfStream& xml, int index, double radius, double height) {
  xml << "    <mesh name=\"cone" << index << "\" vertex=\"";
  for (int k = 0; k < kConeSides; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / kConeSides;
    xml << radius * std::cos(angle) << ' ' << -0.5 * height << ' ' << radius * std::sin(angle)
        << ' ';
  }
  xml << 0.0 << ' ' << 0.5 * height << ' ' << 0.0 << "\"/>\n";
}

void writeContactReference(MjcfStream& xml, double restitution, double dt) {
  const ContactReference reference = contactReferenceFor(restitution, dt);
  if (reference.isDefault) return;
  xml << " solref=\"" << -reference.stiffness << ' ' << -reference.damping << '"';
}

void writeGeom(MjcfStream& xml, int index, const BodySpec& body, const Eigen::Vector3d& position,
               const Eigen::Quaterniond& orientation, int collisionBits, double dt,
               const std::map<ConeKey, int>& meshes) {
  xml << "<geom name=\"g" << index << '"';
  switch (body.shape) {
    case ShapeKind::Sphere: xml << " type=\"sphere\" size=\"" << body.radius << '"'; break;
    case ShapeKind::Box: xml << " type=\"box\" size=\"" << body.halfExtents << '"'; break;
    case ShapeKind::Cone: xml << " type=\"mesh\" mesh=\"" << meshName(meshes, body) << '"'; break;
  }
  xml << " pos=\"" << position << "\" quat=\"" << orientation << '"';
  // condim 1 is MuJoCo's frictionless contact: no tangent rows at all.
  xml << " condim=\"" << (body.friction > 0.0 ? 3 : 1) << '"';
  xml << " friction=\"" << body.friction << ' ' << kSpinAndRoll << '"';
  writeContactReference(xml, body.restitution, dt);
  xml << " contype=\"" << collisionBits << "\" conaffinity=\"" << collisionBits << "\"/>\n";
}

void writePair(MjcfStream& xml, const ExplicitPair& pair, double dt) {
  xml << "    <pair geom1=\"g" << pair.geomA << "\" geom2=\"g" << pair.geomB << '"';
  xml << " condim=\"" << (pair.friction > 0.0 ? 3 : 1) << '"';
  xml << " friction=\"" << pair.friction << ' ' << pair.friction << " 0.005 0.0001 0.0001\"";
  writeContactReference(xml, pair.restitution, dt);
  xml << "/>\n";
}

}  // namespace

std::string writeMjcf(const SceneSpec& scene, const ContactMaterials& materials, double dt) {
  std::map<ConeKey, int> meshes;
  for (const BodySpec& body : scene.bodies) {
    if (body.shape != ShapeKind::Cone) continue;
    meshes.try_emplace({body.radius, body.height}, static_cast<int>(meshes.size()));
  }

  MjcfStream xml;
  xml << "<mujoco model=\"bench\">\n";
  // Masses and inertias are the spec's, never the geometry's.
  xml << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
  xml << "  <option timestep=\"" << dt << "\" gravity=\"" << scene.gravity << "\"/>\n";
  if (!meshes.empty()) {
    xml << "  <asset>\n";
    for (const auto& [key, index] : meshes) writeConeMesh(xml, index, key.first, key.second);
    xml << "  </asset>\n";
  }
  xml << "  <worldbody>\n";
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const BodySpec& body = scene.bodies[i];
    const int index = static_cast<int>(i);
    const int bits = materials.collisionBits[i];
    if (body.mass == 0.0) {
      xml << "    ";
      writeGeom(xml, index, body, body.position + body.orientation * body.shapeOffset,
                body.orientation, bits, dt, meshes);
      continue;
    }
    xml << "    <body name=\"b" << index << "\" pos=\"" << body.position << "\" quat=\""
        << body.orientation << "\">\n";
    xml << "      <freejoint/>\n";
    xml << "      <inertial pos=\"0 0 0\" mass=\"" << body.mass << "\" diaginertia=\""
        << body.principalInertia << "\"/>\n";
    xml << "      ";
    writeGeom(xml, index, body, body.shapeOffset, Eigen::Quaterniond::Identity(), bits, dt, meshes);
    xml << "    </body>\n";
  }
  xml << "  </worldbody>\n";
  if (!materials.pairs.empty()) {
    xml << "  <contact>\n";
    for (const ExplicitPair& pair : materials.pairs) writePair(xml, pair, dt);
    xml << "  </contact>\n";
  }
  xml << "</mujoco>\n";
  return xml.str();
}

}  // namespace bench::mujoco
