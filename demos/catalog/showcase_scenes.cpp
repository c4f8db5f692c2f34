// Scenes to look at rather than to measure: the tutorial chapter's spinning bodies, rolling cones
// and a bin of mixed shapes.

#include <cmath>
#include <numbers>

#include "python_random.h"
#include "scene_builders.h"
#include "scene_families.h"

namespace tumble::catalog {
namespace {

constexpr double kPi = std::numbers::pi;

BodyDef damped(BodyDef body, const Vec3& spin) {
  body.mass = 1.0;
  body.angularVelocity = spin;
  body.linearDamping = 0.2;
  body.angularDamping = 0.2;
  return body;
}

Scene tutorial() {
  Scene scene = emptyScene(10.0);
  scene.settings.angularIntegrator = AngularIntegrator::Tutorial;
  scene.settings.rotationUpdate = RotationUpdate::Tutorial;
  scene.settings.dampingModel = DampingModel::PerFrame;
  scene.bodies.push_back(floorBody());
  const Vec3 spins[] = {{0.0, 2.0, 0.0}, {1.0, 0.0, 0.5}, {0.3, 1.5, -0.7}};
  const char* sizeNames[] = {"0.5", "1", "1.5"};
  const double sizes[] = {0.5, 1.0, 1.5};
  for (int i = 0; i < 3; ++i)
    scene.bodies.push_back(damped(cube(std::string("cube-") + sizeNames[i] + "m",
                                       Vec3(-6.0 + 2.0 * i, 2.0, 0.0), sizes[i]),
                                  spins[i]));
  for (const bool hollow : {false, true}) {
    BodyDef sphere;
    sphere.name = hollow ? "hollow-sphere" : "solid-sphere";
    sphere.shape.emplace<collision::Sphere>(0.5);
    if (hollow) sphere.massDistribution = MassDistribution::ThinShell;
    sphere.position = Vec3(hollow ? 2.0 : 0.0, 2.0, 0.0);
    scene.bodies.push_back(damped(sphere, Vec3(0.0, 0.0, -3.0)));
  }
  const double cones[][2] = {{0.5, 1.0}, {0.3, 1.2}};
  for (int i = 0; i < 2; ++i) {
    BodyDef cone;
    cone.name = "cone-" + std::to_string(i + 1);
    cone.shape.emplace<collision::Cone>(cones[i][0], cones[i][1]);
    cone.position = Vec3(4.0 + 2.0 * i, 2.0, 0.0);
    scene.bodies.push_back(damped(cone, Vec3(0.5, 2.0, 0.0)));
  }
  return scene;
}

Scene coneRoll() {
  Scene scene = emptyScene(10.0);
  scene.bodies.push_back(floorBody());
  const double specs[][3] = {{0.5, 1.0, 2.0}, {0.3, 1.2, 3.0}, {0.6, 0.8, -1.5}};
  for (int i = 0; i < 3; ++i) {
    const double r = specs[i][0], h = specs[i][1], rate = specs[i][2];
    const double slant = std::hypot(r, h);
    // Lying on its side, a cone touches the floor along one slant line. Turn it about z so that
    // the slant line's outward normal (h, r, 0)/slant points down.
    const Quat q = aboutAxis(Vec3::UnitZ(), -kPi / 2.0 - std::atan2(r, h));
    // centroid to slant line, the resting height
    const double height = 3.0 * h * r / (4.0 * slant);
    const Vec3 position(0.0, height, -3.0 + 3.0 * i);
    // Rolling without slipping spins it about the contact line through the apex.
    const Vec3 apex = position + rotate(q, Vec3(0.0, 0.75 * h, 0.0));
    const Vec3 omega = rate * rotate(q, Vec3(r / slant, -h / slant, 0.0));
    BodyDef cone;
    cone.name = "cone-" + std::to_string(i + 1);
    cone.shape.emplace<collision::Cone>(r, h);
    cone.density = 500.0;
    cone.position = position;
    cone.orientation = q;
    cone.linearVelocity = omega.cross(position - apex);
    cone.angularVelocity = omega;
    scene.bodies.push_back(cone);
  }
  return scene;
}

// The bodies were first drawn by Python's random module (seed 20261213); PythonRandom repeats
// its draws in the same order, so the pile is the one it has always been.
Scene pile() {
  Scene scene = emptyScene(10.0);
  PythonRandom rng(20261213u);
  const double inner = 7.0, wall = 0.25, height = 3.0;  // m: inside width, wall half thickness
  // The bottom is a thick slab: a cone hammered apex-first into it by the bodies landing on top
  // must not reach its mid-plane, past which the contact normal would point the other way.
  const double floorHalf = 1.0;
  const double across = inner / 2 + 2 * wall;
  scene.bodies.push_back(
      staticBox("bin-bottom", Vec3(across, floorHalf, across), Vec3(0.0, -floorHalf, 0.0)));
  const double side = inner / 2 + wall;
  scene.bodies.push_back(
      staticBox("bin-left", Vec3(wall, height / 2, across), Vec3(-side, height / 2, 0.0)));
  scene.bodies.push_back(
      staticBox("bin-right", Vec3(wall, height / 2, across), Vec3(side, height / 2, 0.0)));
  scene.bodies.push_back(
      staticBox("bin-back", Vec3(inner / 2, height / 2, wall), Vec3(0.0, height / 2, -side)));
  scene.bodies.push_back(
      staticBox("bin-front", Vec3(inner / 2, height / 2, wall), Vec3(0.0, height / 2, side)));
  const double cell = 1.0;
  const int columns = 6, layers = 9;
  int index = 0;
  for (int layer = 0; layer < layers; ++layer) {
    for (int i = 0; i < columns; ++i) {
      for (int k = 0; k < columns; ++k) {
        // Each body fits inside a sphere of radius 0.45 m centred in its cell, so nothing
        // overlaps at the start whatever its orientation.
        const double x = (i - (columns - 1) / 2.0) * cell + rng.uniform(-0.03, 0.03);
        const double y = height + 1.0 + layer * cell;
        const double z = (k - (columns - 1) / 2.0) * cell + rng.uniform(-0.03, 0.03);
        double v[4];
        for (double& c : v) c = rng.gauss(0.0, 1.0);
        const double norm =
            std::sqrt(((0.0 + v[0] * v[0]) + v[1] * v[1] + v[2] * v[2]) + v[3] * v[3]);
        BodyDef body;
        body.name = "piece-" + std::to_string(index);
        switch (index % 3) {
          case 0:
            body.shape.emplace<collision::Sphere>(roundToThousandths(rng.uniform(0.2, 0.45)));
            break;
          case 1: {
            // Half extents whose half diagonal stays below 0.45 m.
            Vec3 half;
            for (int a = 0; a < 3; ++a) half[a] = roundToThousandths(rng.uniform(0.12, 0.25));
            body.shape.emplace<collision::Box>(half);
            break;
          }
          default: {
            // Radius and height such that the cone fits in a 0.45 m sphere about its centroid.
            const double radius = roundToThousandths(rng.uniform(0.15, 0.3));
            body.shape.emplace<collision::Cone>(radius, roundToThousandths(rng.uniform(0.3, 0.5)));
          }
        }
        body.density = 500.0;
        body.position = Vec3(x, y, z);
        body.orientation = Quat(v[0] / norm, v[1] / norm, v[2] / norm, v[3] / norm);
        scene.bodies.push_back(body);
        ++index;
      }
    }
  }
  return scene;
}

}  // namespace

std::vector<SceneEntry> showcaseScenes() {
  return {
      toLookAt("tutorial",
               "the angular-motion chapter's scene: cubes of three sizes, solid and hollow spheres "
               "and cones spinning above a floor, with the chapter's integrator and damping",
               tutorial),
      toLookAt("cone_roll",
               "three cones on their sides on the floor, spun about their contact lines so that "
               "they roll in circles about their apexes",
               coneRoll),
      toLookAt("pile",
               "324 mixed spheres, boxes and cones raining into an open bin of 5 static walls",
               pile),
  };
}

}  // namespace tumble::catalog
