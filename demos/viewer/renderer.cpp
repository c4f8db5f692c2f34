#include "renderer.h"

#include <array>

#include "gl.h"
#include "palette.h"
#include "shader.h"
#include "shape_mesh.h"
#include "tumble/world.h"

namespace tumble::viewer {
namespace {

constexpr const char* kShapeVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 uModel;
uniform mat4 uViewProjection;
uniform mat3 uNormalMatrix;
out vec3 vWorld;
out vec3 vNormal;
void main() {
  vec4 world = uModel * vec4(aPosition, 1.0);
  vWorld = world.xyz;
  vNormal = uNormalMatrix * aNormal;
  gl_Position = uViewProjection * world;
}
)";

// Lambert plus ambient. The grid is procedural in world x and z, so it follows any floor
// height, and fwidth keeps its lines one pixel wide at every distance.
constexpr const char* kShapeFragment = R"(#version 330 core
in vec3 vWorld;
in vec3 vNormal;
uniform vec3 uColour;
uniform vec3 uLightDirection;
uniform float uAmbient;
uniform float uGrid;
out vec4 fragColour;
void main() {
  vec3 n = normalize(vNormal);
  float lambert = max(dot(n, uLightDirection), 0.0);
  vec3 colour = uColour * (uAmbient + (1.0 - uAmbient) * lambert);
  if (uGrid > 0.0) {
    vec2 p = vWorld.xz;
    vec2 g = abs(fract(p - 0.5) - 0.5) / max(fwidth(p), vec2(1e-4));
    float line = 1.0 - min(min(g.x, g.y), 1.0);
    float upward = smoothstep(0.5, 0.9, n.y);
    colour = mix(colour, colour * 0.45, line * upward);
  }
  fragColour = vec4(colour, 1.0);
}
)";

constexpr const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aColour;
uniform mat4 uViewProjection;
out vec3 vColour;
void main() {
  vColour = aColour;
  gl_Position = uViewProjection * vec4(aPosition, 1.0);
}
)";

constexpr const char* kLineFragment = R"(#version 330 core
in vec3 vColour;
out vec4 fragColour;
void main() { fragColour = vec4(vColour, 1.0); }
)";

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei count = 0;

  explicit GpuMesh(const MeshData& mesh) : count(static_cast<GLsizei>(mesh.indices.size())) {
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    glGenBuffers(1, &ebo);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(float)),
                 mesh.vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(std::uint32_t)),
                 mesh.indices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          reinterpret_cast<void*>(3 * sizeof(float)));
    glBindVertexArray(0);
  }
  ~GpuMesh() {
    glDeleteBuffers(1, &ebo);
    glDeleteBuffers(1, &vbo);
    glDeleteVertexArrays(1, &vao);
  }
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;
};

}  // namespace

struct Renderer::Resources {
  Shader shapes{kShapeVertex, kShapeFragment};
  Shader lines{kLineVertex, kLineFragment};
  GpuMesh sphere{unitSphere()};
  GpuMesh box{unitBox()};
  GpuMesh cone{unitCone()};
  GLuint lineVao = 0, lineVbo = 0;

  Resources() {
    glGenVertexArrays(1, &lineVao);
    glGenBuffers(1, &lineVbo);
    glBindVertexArray(lineVao);
    glBindBuffer(GL_ARRAY_BUFFER, lineVbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(DebugLines::Vertex), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(DebugLines::Vertex),
                          reinterpret_cast<void*>(3 * sizeof(float)));
    glBindVertexArray(0);
  }
  ~Resources() {
    glDeleteBuffers(1, &lineVbo);
    glDeleteVertexArrays(1, &lineVao);
  }
  const GpuMesh& mesh(const collision::Shape& shape) const {
    return collision::visitShape(
        shape, [&](const collision::Sphere&) -> const GpuMesh& { return sphere; },
        [&](const collision::Box&) -> const GpuMesh& { return box; },
        [&](const collision::Cone&) -> const GpuMesh& { return cone; });
  }
};

Renderer::Renderer() : gl_(std::make_unique<Resources>()) {}

Renderer::~Renderer() = default;

void Renderer::draw(const World& world, const OrbitCamera& camera, const DebugLines& lines,
                    int width, int height) {
  glViewport(0, 0, width, height);
  glClearColor(0.16f, 0.18f, 0.22f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);

  const double aspect = double(width) / std::max(height, 1);
  const Eigen::Matrix4f viewProjection = (camera.projection(aspect) * camera.view()).cast<float>();
  // A light from the upper front left, fixed in the world.
  const Eigen::Vector3f lightDirection = Eigen::Vector3f(-0.4f, 1.0f, 0.6f).normalized();

  const Shader& shader = gl_->shapes;
  shader.use();
  shader.set("uViewProjection", viewProjection);
  shader.set("uLightDirection", lightDirection);
  shader.set("uAmbient", 0.3f);
  const std::vector<BodyId> ids = world.bodyIds();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const Body& body = world.body(ids[i]);
    const Pose shapePose = body.pose() * body.colliderPose();
    const Mat3 rotation = shapePose.orientation.toRotationMatrix();
    const Vec3 scale = meshScale(body.shape());
    Eigen::Matrix4d model = Eigen::Matrix4d::Identity();
    model.block<3, 3>(0, 0) = rotation * scale.asDiagonal();
    model.block<3, 1>(0, 3) = shapePose.position;
    // The inverse transpose of R S is R S^-1.
    const Mat3 normalMatrix = rotation * scale.cwiseInverse().asDiagonal();
    shader.set("uModel", Eigen::Matrix4f(model.cast<float>()));
    shader.set("uNormalMatrix", Eigen::Matrix3f(normalMatrix.cast<float>()));
    shader.set("uColour", bodyColour(body, i));
    shader.set("uGrid", body.type() == BodyType::Static ? 1.0f : 0.0f);
    const GpuMesh& mesh = gl_->mesh(body.shape());
    glBindVertexArray(mesh.vao);
    glDrawElements(GL_TRIANGLES, mesh.count, GL_UNSIGNED_INT, nullptr);
  }

  if (!lines.vertices().empty()) {
    // Overlays are drawn over everything: a centre of mass or a spin axis is inside its body.
    glDisable(GL_DEPTH_TEST);
    gl_->lines.use();
    gl_->lines.set("uViewProjection", viewProjection);
    glBindVertexArray(gl_->lineVao);
    glBindBuffer(GL_ARRAY_BUFFER, gl_->lineVbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(lines.vertices().size() * sizeof(DebugLines::Vertex)),
                 lines.vertices().data(), GL_STREAM_DRAW);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines.vertices().size()));
    glEnable(GL_DEPTH_TEST);
  }
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace tumble::viewer
