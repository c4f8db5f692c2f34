#pragma once
// ODE has no cone primitive. This is the closed triangle mesh that stands in for one: a right
// pyramid over a regular polygon inscribed in the cone's base, laid out as
// dGeomTriMeshDataBuildDouble reads it.
//
// A mesh rather than a convex hull (dCreateConvex) because this ODE build collides hulls through
// libccd, which returns one contact point per pair: a cone on its base then rests on a single
// point that wanders round the rim, rocking and sinking about 15 mm under its own weight.

#include <ode/ode.h>

#include <vector>

namespace bench::ode {

inline constexpr int kConeMeshSides = 32;

struct ConeMesh {
  std::vector<double> points;        // x y z per vertex; 0 is the apex, 1.. the base ring
  std::vector<dTriIndex> triangles;  // three vertices each, counter-clockwise seen from outside

  int pointCount() const { return static_cast<int>(points.size() / 3); }
  int indexCount() const { return static_cast<int>(triangles.size()); }
};

/// The mesh of a cone with axis +y, apex at +height/2 and base at -height/2 (the shape's own
/// frame, whatever the body's centre of mass).
ConeMesh makeConeMesh(double radius, double height);

}  // namespace bench::ode
