#include "script_report.h"

#include <cmath>
#include <cstdio>

#include "../terminal_text.h"
#include "palette.h"
#include "tumble/world.h"

namespace tumble::viewer {
namespace {

std::string triple(const Vec3& v) {
  char text[128];  // full precision: the tests recompute r x F from these
  std::snprintf(text, sizeof text, "%.17g,%.17g,%.17g", v.x(), v.y(), v.z());
  return text;
}

}  // namespace

void reportClick(const World& world, const ScriptedClick& click, const std::optional<Push>& push) {
  std::printf("click frame=%d pixel=%g,%g", click.frame, click.x, click.y);
  if (!push) {
    std::printf(" body=none\n");
  } else {
    const Body& body = world.body(push->body);
    std::printf(
        " body=%s point=%s centre=%s direction=%s force=%s omega_before=%s omega_after=%s\n",
        demos::printable(body.name()).c_str(), triple(push->point).c_str(),
        triple(push->centre).c_str(), triple(push->direction).c_str(), triple(push->force).c_str(),
        triple(push->omegaBefore).c_str(), triple(body.angularVelocity()).c_str());
  }
  std::fflush(stdout);
}

void reportBodies(const World& world, const OrbitCamera& camera, int width, int height) {
  const std::vector<BodyId> ids = world.bodyIds();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const Body& body = world.body(ids[i]);
    const auto pixel = camera.project(body.position(), width, height);
    const Eigen::Vector3f c = bodyColour(body, i) * 255.0f;
    std::printf("body index=%zu name=%s centre=%s", i, demos::printable(body.name()).c_str(),
                triple(body.position()).c_str());
    if (pixel) std::printf(" pixel=%.1f,%.1f", pixel->x(), pixel->y());
    else std::printf(" pixel=none");
    std::printf(" colour=%d,%d,%d\n", int(std::lround(c.x())), int(std::lround(c.y())),
                int(std::lround(c.z())));
  }
  std::fflush(stdout);
}

void reportScreenshot(const std::string& file, int width, int height) {
  std::printf("screenshot file=%s width=%d height=%d\n", file.c_str(), width, height);
  std::fflush(stdout);
}

}  // namespace tumble::viewer
