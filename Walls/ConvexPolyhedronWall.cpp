#include <array>
#include "Walls/ConvexPolyhedronWall.h"

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dpm {

void ConvexPolyhedronWall::addFace(const Vec3& outwardNormal, const Vec3& pointOnFace) {
  if (!(outwardNormal.norm() > 0.0)) throw std::invalid_argument("ConvexPolyhedronWall: a face normal is zero");
  if (faces_.size() == maxFaces)
    throw std::invalid_argument("ConvexPolyhedronWall: at most " + std::to_string(maxFaces) + " faces");
  const Vec3 n = outwardNormal.normalized();
  faces_.push_back({n, n.dot(pointOnFace)});
  lengthScale_ = std::max(lengthScale_, std::abs(faces_.back().offset));
  findEdgesAndVertices();
}

ConvexPolyhedronWall ConvexPolyhedronWall::blade(double frontX, double gap, double thickness, double height) {
  if (!(thickness > 0.0 && height > 0.0)) throw std::invalid_argument("blade: thickness and height must be > 0");
  ConvexPolyhedronWall w;
  w.addFace(Vec3(1, 0, 0), Vec3(frontX, 0, gap));
  w.addFace(Vec3(0, 0, -1), Vec3(frontX, 0, gap));
  w.addFace(Vec3(-1, 0, 0), Vec3(frontX - thickness, 0, gap));
  w.addFace(Vec3(0, 0, 1), Vec3(frontX, 0, gap + height));
  return w;
}

bool ConvexPolyhedronWall::inside(const Vec3& y, double tolerance) const {
  for (const Face& f : faces_)
    if (f.normal.dot(y) - f.offset > tolerance) return false;
  return true;
}

// Keeps the face pairs whose common line touches the solid (its edges) and the face triples
// whose common point belongs to it (its vertices); parallel pairs and degenerate triples are skipped.
void ConvexPolyhedronWall::findEdgesAndVertices() {
  edges_.clear();
  vertices_.clear();
  const std::uint32_t nf = std::uint32_t(faces_.size());
  constexpr double parallel = 1e-12;
  for (std::uint32_t a = 0; a < nf; ++a)
    for (std::uint32_t b = a + 1; b < nf; ++b) {
      const Face &fa = faces_[a], &fb = faces_[b];
      const double c = fa.normal.dot(fb.normal), det = 1.0 - c * c;
      if (det < parallel) continue;
      const Vec3 direction = fa.normal.cross(fb.normal) / std::sqrt(det);
      const Vec3 base = ((fa.offset - c * fb.offset) * fa.normal + (fb.offset - c * fa.offset) * fb.normal) / det;
      const double tol = tolerance(base);
      double lo = -std::numeric_limits<double>::infinity(), hi = -lo;
      bool empty = false;
      for (std::uint32_t k = 0; k < nf && !empty; ++k) {
        if (k == a || k == b) continue;
        const double slope = faces_[k].normal.dot(direction), room = faces_[k].offset - faces_[k].normal.dot(base);
        if (std::abs(slope) < parallel) empty = room < -tol;
        else if (slope > 0.0) hi = std::min(hi, room / slope);
        else lo = std::max(lo, room / slope);
      }
      if (!empty && lo <= hi + tol) edges_.push_back({a, b, c, 1.0 / det});
    }
  for (std::uint32_t a = 0; a < nf; ++a)
    for (std::uint32_t b = a + 1; b < nf; ++b)
      for (std::uint32_t c = b + 1; c < nf; ++c) {
        Eigen::Matrix3d n;
        n.row(0) = faces_[a].normal.transpose();
        n.row(1) = faces_[b].normal.transpose();
        n.row(2) = faces_[c].normal.transpose();
        if (std::abs(n.determinant()) < 1e-9) continue;
        const Eigen::Matrix3d inverse = n.inverse();
        const Vec3 v = inverse * Vec3(faces_[a].offset, faces_[b].offset, faces_[c].offset);
        if (inside(v, tolerance(v))) vertices_.push_back({a, b, c, v, inverse.transpose()});
      }
}

// The closest point q of the solid satisfies y - q = sum lambda_k n_k (lambda_k >= 0) over the
// faces it lies on, with at least one of them violated by y. Candidates: projections onto a
// violated face, onto an edge line, onto a vertex. A feasible face projection is the closest
// point (its distance s_k is the lower bound max s); a feasible edge or vertex candidate with
// lambda >= 0 meets the optimality conditions. The nearest feasible candidate is the fallback.
double ConvexPolyhedronWall::distanceFromSolid(const Vec3& y, const double* s, Vec3& normalOut) const {
  const std::size_t nf = faces_.size();
  std::size_t nearest = 0;
  for (std::size_t k = 1; k < nf; ++k)
    if (s[k] > s[nearest]) nearest = k;
  normalOut = faces_[nearest].normal;
  if (s[nearest] <= 0.0) return s[nearest];  // inside (or on the surface): the nearest face
  const double tol = tolerance(y);
  if (inside(y - s[nearest] * faces_[nearest].normal, tol)) return s[nearest];
  for (std::size_t k = 0; k < nf; ++k)
    if (k != nearest && s[k] > 0.0 && inside(y - s[k] * faces_[k].normal, tol)) {
      normalOut = faces_[k].normal;
      return s[k];
    }
  double best = std::numeric_limits<double>::infinity();
  Vec3 bestOffset = Vec3::Zero();
  auto consider = [&](const Vec3& offset, bool optimal) {
    const double d = offset.norm();
    if (d < best || optimal) {
      best = d;
      bestOffset = offset;
    }
    return optimal;
  };
  bool done = false;
  for (const Edge& e : edges_) {
    if (s[e.a] <= 0.0 && s[e.b] <= 0.0) continue;
    const double la = (s[e.a] - e.cosine * s[e.b]) * e.inverseDeterminant;
    const double lb = (s[e.b] - e.cosine * s[e.a]) * e.inverseDeterminant;
    const Vec3 offset = la * faces_[e.a].normal + lb * faces_[e.b].normal;  // y - q
    if (!inside(y - offset, tol)) continue;
    if ((done = consider(offset, la >= -tol && lb >= -tol))) break;
  }
  for (std::size_t k = 0; k < vertices_.size() && !done; ++k) {
    const Vertex& v = vertices_[k];
    if (s[v.a] <= 0.0 && s[v.b] <= 0.0 && s[v.c] <= 0.0) continue;
    const Vec3 offset = y - v.position;
    done = consider(offset, (v.multipliers * offset).minCoeff() >= -tol);
  }
  if (best == std::numeric_limits<double>::infinity()) return best;  // empty solid
  normalOut = bestOffset / best;
  return best;
}

double ConvexPolyhedronWall::signedDistance(const Vec3& x, Vec3& normalOut) const {
  if (faces_.empty()) {
    normalOut = Vec3::Zero();
    return -std::numeric_limits<double>::infinity();
  }
  const Vec3 y = x - displacement_;
  std::vector<double> s(faces_.size());
  for (std::size_t k = 0; k < faces_.size(); ++k) s[k] = faces_[k].normal.dot(y) - faces_[k].offset;
  return distanceFromSolid(y, s.data(), normalOut);
}

void ConvexPolyhedronWall::findContacts(const ParticleStore& p, double range, std::size_t first, std::size_t last,
                                        std::vector<WallContactCandidate>& out) const {
  const std::size_t nf = faces_.size();
  if (nf == 0) return;
  std::array<double, maxFaces> offset, s;  // offsets of the faces where the wall is now
  for (std::size_t k = 0; k < nf; ++k) offset[k] = faces_[k].offset + faces_[k].normal.dot(displacement_);
  for (std::size_t i = first; i < last; ++i) {
    const Vec3& x = p.position[i];
    const double reach = p.radius[i] + range;
    bool far = false;
    for (std::size_t k = 0; k < nf && !far; ++k) {
      s[k] = faces_[k].normal.dot(x) - offset[k];
      far = s[k] >= reach;  // the distance to the solid is at least s_k
    }
    if (far) continue;
    Vec3 normal;
    const double overlap = p.radius[i] - distanceFromSolid(x - displacement_, s.data(), normal);
    if (overlap > -range) out.push_back({std::uint32_t(i), normal, overlap, velocity_, Vec3::Zero()});
  }
}

}  // namespace dpm
