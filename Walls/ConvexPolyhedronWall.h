#pragma once
// A convex polyhedral tool (e.g. the blade): the intersection of half-spaces n_k . x <= d_k.
// It may be unbounded (the blade is infinite along the periodic direction y). A particle touches
// it when the distance from its centre to the solid is below its radius (+ the adhesion range);
// faces, edges and corners are all handled by the exact closest point of the solid.
#include <Eigen/Core>

#include "Walls/Wall.h"

namespace dpm {

class ConvexPolyhedronWall : public Wall {
 public:
  // Adds the half-space on the inner side of the plane through pointOnFace.
  static constexpr std::size_t maxFaces = 32;
  void addFace(const Vec3& outwardNormal, const Vec3& pointOnFace);
  // Front face x = frontX (normal +x), back face x = frontX - thickness (-x), bottom face z = gap
  // (-z), top face z = gap + height (+z); infinite along y.
  static ConvexPolyhedronWall blade(double frontX, double gap, double thickness, double height);

  using Wall::findContacts;
  void findContacts(const ParticleStore& p, double range, std::size_t first, std::size_t last,
                    std::vector<WallContactCandidate>& out) const override;
  std::string name() const override { return "ConvexPolyhedronWall"; }

  // Distance of x from the solid in its current position (negative inside). normalOut: unit,
  // from the closest point of the solid towards x; inside: the normal of the nearest face.
  double signedDistance(const Vec3& x, Vec3& normalOut) const;
  std::size_t faceCount() const { return faces_.size(); }
  std::size_t edgeCount() const { return edges_.size(); }
  std::size_t vertexCount() const { return vertices_.size(); }

 private:
  struct Face {
    Vec3 normal;    // unit, outward
    double offset;  // d: n . x <= d inside, in the built position
  };
  struct Edge {  // line where faces a and b meet, kept only where it touches the solid
    std::uint32_t a, b;
    double cosine, inverseDeterminant;  // n_a . n_b and 1 / (1 - cosine^2)
  };
  struct Vertex {  // point where faces a, b and c meet, kept only if it belongs to the solid
    std::uint32_t a, b, c;
    Vec3 position;
    Eigen::Matrix3d multipliers;  // N^-T: x - v = N^T lambda gives lambda = N^-T (x - v)
  };

  void findEdgesAndVertices();
  bool inside(const Vec3& y, double tolerance) const;
  // Signed distance of y (built frame) from the solid, given s_k = n_k . y - d_k for every face.
  double distanceFromSolid(const Vec3& y, const double* s, Vec3& normalOut) const;
  double tolerance(const Vec3& y) const { return 1e-12 * (lengthScale_ + y.lpNorm<Eigen::Infinity>()); }

  std::vector<Face> faces_;
  std::vector<Edge> edges_;
  std::vector<Vertex> vertices_;
  double lengthScale_ = 0.0;  // largest |d_k|, for the round-off tolerance
};

}  // namespace dpm
