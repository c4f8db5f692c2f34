// bench_smoke's checks of what is particular to the Bullet adapter: the collision margins.

#include <btBulletCollisionCommon.h>

#include <cstdio>
#include <limits>

#include "bullet_shapes.h"
#include "smoke_check.h"

namespace bench {
namespace {

using Eigen::Vector3d;
using smoke::Checker;

// The farthest point of the shape along `direction`, in the body's centre-of-mass frame.
double reach(const BodySpec& body, const Vector3d& direction) {
  const BulletShape shape(body);
  const btVector3 d(direction.x(), direction.y(), direction.z());
  btTransform place;
  place.setIdentity();
  const btConvexShape* convex = nullptr;
  if (shape.root()->isCompound()) {
    const auto* compound = static_cast<const btCompoundShape*>(shape.root());
    place = compound->getChildTransform(0);
    convex = static_cast<const btConvexShape*>(compound->getChildShape(0));
  } else {
    convex = static_cast<const btConvexShape*>(shape.root());
  }
  return (place * convex->localGetSupportingVertex(d)).dot(d);
}

void geometry(EngineAdapter&, const std::string&, Checker& checker) {
  // Margins included, the faces must be where the spec puts them.
  const std::string all = "shapes";
  const double exact = checker.roundOff();
  checker.check(all, "sphere: reach along (1,1,0)/sqrt2 [m]",
                reach(smoke::sphere(0.3, 1.0), Vector3d(1, 1, 0).normalized()), 0.3, exact);
  const BodySpec brick = smoke::box(Vector3d(0.5, 1.0, 1.5), 1.0);
  checker.check(all, "box: reach along +y [m]", reach(brick, Vector3d::UnitY()), 1.0, exact);
  checker.check(all, "box: reach along -z [m]", reach(brick, -Vector3d::UnitZ()), 1.5, exact);
  const BodySpec spire = smoke::cone(0.5, 1.0, 1.0);
  checker.check(all, "cone: base below the centre of mass [m]", reach(spire, -Vector3d::UnitY()),
                0.25, exact);
  // The side's outward normal leans up by the half angle; the plane of the side passes through the
  // apex, 0.75 m above the centre of mass.
  const double slant = std::hypot(0.5, 1.0);
  const Vector3d sideNormal(1.0 / slant, 0.5 / slant, 0.0);
  checker.check(all, "cone: side plane from the centre of mass [m]", reach(spire, sideNormal),
                0.75 * 0.5 / slant, exact);
  char text[160];
  std::snprintf(text, sizeof text, "%-46s %13.6g  (the spec's apex: 0.75; rounded by the margin)",
                "cone: apex above the centre of mass [m]", reach(spire, Vector3d::UnitY()));
  checker.note(all, text);
}

}  // namespace

smoke::EngineChecks bulletChecks() {
  // What the exact checks allow: rounding in Bullet's own scalar, double in the build this project
  // uses, float if only the single-precision package is installed.
  return {1e4 * std::numeric_limits<btScalar>::epsilon(), {{"bullet_geometry", false, geometry}}};
}

}  // namespace bench
