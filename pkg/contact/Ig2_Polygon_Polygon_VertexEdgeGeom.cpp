// SPDX-License-Identifier: MIT
#include "contact/Ig2_Polygon_Polygon_VertexEdgeGeom.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.hpp"

namespace capnmm {

namespace {

std::size_t next(std::size_t i, std::size_t n) { return (i + 1) % n; }
std::size_t prev(std::size_t i, std::size_t n) { return (i + n - 1) % n; }

// Squared distance from p to segment [a, b] [m^2].
Real segmentDistance2(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const Real t = std::clamp((p - a).dot(e) / e.squaredNorm(), Real(0), Real(1));
  return (a + t * e - p).squaredNorm();
}

// Distance from p to segment [a, b] [m].
Real segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  return std::sqrt(segmentDistance2(p, a, b));
}

// Signed distance of p to the convex ring v with edge normals n: negative inside, Euclidean
// outside [m]. Outside, the squared distance to each edge j goes to squared[j] [m^2], and
// `outside` is set.
Real signedDistance(const std::vector<Vec2>& v, const Vec2* n, const Vec2& p, Real* squared,
                    bool& outside) {
  Real maxPlane = -std::numeric_limits<Real>::infinity();
  for (std::size_t j = 0; j < v.size(); ++j) maxPlane = std::max(maxPlane, n[j].dot(p - v[j]));
  outside = maxPlane > 0;
  if (!outside) return maxPlane;
  // The smallest distance is the root of the smallest square (sqrt rounds monotonically).
  Real d2 = std::numeric_limits<Real>::infinity();
  for (std::size_t j = 0; j < v.size(); ++j)
    d2 = std::min(d2, squared[j] = segmentDistance2(p, v[j], v[next(j, v.size())]));
  return std::sqrt(d2);
}

// Length of the overlap of segment [p0, p1] projected on edge j of q [m].
Real overlapLength(const Vec2& p0, const Vec2& p1, const Vec2& q0, const Vec2& tangent, Real len) {
  const Real s0 = (p0 - q0).dot(tangent), s1 = (p1 - q0).dot(tangent);
  return std::max(Real(0), std::min(std::max(s0, s1), len) - std::max(std::min(s0, s1), Real(0)));
}

struct Candidate {
  VertexEdgeGeom geom;
  int nearVertex = -1;  // edge-body vertex next to the foot (angle-angle), else -1
};

// Per-thread scratch of one polygon pair, reused so that a call allocates nothing once warm.
struct Scratch {
  std::vector<Candidate> candidates;
  std::vector<char> keep;
};

// The edge normals of ring v, into n.
void edgeNormals(const std::vector<Vec2>& v, std::vector<Vec2>& n) {
  n.resize(v.size());
  for (std::size_t j = 0; j < v.size(); ++j)
    n[j] = Ig2_Polygon_Polygon_VertexEdgeGeom::edgeNormal(v, j);
}

// True if edge normal m is antiparallel, within the tolerance, to one of the vertex's two edge
// normals.
bool antiparallel(const Vec2& m, const Vec2& nPrev, const Vec2& nNext, Real cosTol) {
  return m.dot(nPrev) < -cosTol || m.dot(nNext) < -cosTol;
}

// The edge of q a vertex x next to q's corner is paired with: of the corner's two edges, the one
// antiparallel to an edge of the vertex (two flats in contact whose ends nearly coincide), even
// if the other is marginally nearer; else `best`. Without this a tiny slip of one flat along the
// other turns the end contacts onto the corner's sloping edge and tilts their normals.
int parallelEdgeAtCorner(const Ig2_Polygon_Polygon_VertexEdgeGeom& ig, Real cosTol, const Vec2& x,
                         const Vec2& nPrev, const Vec2& nNext, const std::vector<Vec2>& q,
                         const Vec2* normalsQ, int best) {
  const std::size_t nq = q.size(), j = static_cast<std::size_t>(best);
  if (antiparallel(normalsQ[j], nPrev, nNext, cosTol)) return best;
  const Vec2 e = q[next(j, nq)] - q[j];
  const Real s = (x - q[j]).dot(e) / e.squaredNorm();  // foot parameter on edge j
  std::size_t other;
  if (s <= ig.cornerTolerance)
    other = prev(j, nq);
  else if (s >= 1 - ig.cornerTolerance)
    other = next(j, nq);
  else
    return best;
  return antiparallel(normalsQ[other], nPrev, nNext, cosTol) ? static_cast<int>(other) : best;
}

// Contacts of p's vertices against q's edges (normalsP, normalsQ: their edge normals), appended
// to out. A vertex farther than reach from q's bounding box along an axis is skipped without the
// signed distance, which is at least as large (q's edges lie in the box; a deformed q need not be
// exactly convex, so no edge-line bound is used); the margin of 1e-6 of q's size is far above
// round-off.
void vertexPass(const Ig2_Polygon_Polygon_VertexEdgeGeom& ig, Real cosTol,
                const std::vector<Vec2>& p, const Vec2* normalsP, int bodyP,
                const std::vector<Vec2>& q, const Vec2* normalsQ, int bodyQ,
                std::vector<Candidate>& out) {
  const std::size_t np = p.size(), nq = q.size();
  Aabb box{q[0], q[0]};
  for (const Vec2& v : q) box.include(v);
  const Real far = ig.reach + 1e-6 * (box.hi - box.lo).maxCoeff();
  for (std::size_t i = 0; i < np; ++i) {
    const Vec2& x = p[i];
    const Vec2 outside = (box.lo - x).cwiseMax(x - box.hi);
    if (outside.maxCoeff() > far) continue;
    thread_local std::vector<Real> distance;
    distance.resize(nq);
    bool beyond = false;  // x outside q: distance holds the squared edge distances
    const Real depth = signedDistance(q, normalsQ, x, distance.data(), beyond);
    if (depth > ig.reach) continue;
    const Vec2& nPrev = normalsP[prev(i, np)];
    const Vec2& nNext = normalsP[i];
    const Vec2 bisector = nPrev + nNext;
    // The nearest edge that faces the vertex (normal against its bisector). Outside q only
    // facing edges within the reach of the nearest edge count, else the nearest edge is taken:
    // an outside vertex whose bisector turns away from the near edges must not be paired with a
    // facing edge on q's far side (a deep, false penetration).
    int best = -1;
    for (std::size_t j = 0; j < nq; ++j) {
      distance[j] = beyond ? std::sqrt(distance[j]) : segmentDistance(x, q[j], q[next(j, nq)]);
      if (best < 0 || distance[j] < distance[static_cast<std::size_t>(best)])
        best = static_cast<int>(j);
    }
    const Real band = depth > 0 ? distance[static_cast<std::size_t>(best)] + ig.reach
                                : std::numeric_limits<Real>::infinity();
    int facing = -1;
    for (std::size_t j = 0; j < nq; ++j)
      if (normalsQ[j].dot(bisector) < 0 && distance[j] <= band &&
          (facing < 0 || distance[j] < distance[static_cast<std::size_t>(facing)]))
        facing = static_cast<int>(j);
    if (facing >= 0) best = facing;
    best = parallelEdgeAtCorner(ig, cosTol, x, nPrev, nNext, q, normalsQ, best);
    const std::size_t j = static_cast<std::size_t>(best);
    const Vec2 q0 = q[j], q1 = q[next(j, nq)];
    Candidate c;
    VertexEdgeGeom& g = c.geom;
    g.vertexBody = bodyP, g.vertexIndex = static_cast<int>(i);
    g.edgeBody = bodyQ, g.edgeIndex = best;
    g.vertex = x;
    g.edgeLength = (q1 - q0).norm();
    g.tangent = (q1 - q0) / g.edgeLength;
    g.normal = perpRight(g.tangent);
    g.gap = g.normal.dot(x - q0);
    g.tangentialPosition = g.tangent.dot(x - q0);
    g.t = std::clamp(g.tangentialPosition / g.edgeLength, Real(0), Real(1));
    g.point = x - 0.5 * g.gap * g.normal;
    const Real corner = ig.cornerTolerance * g.edgeLength;
    if (g.t * g.edgeLength <= corner)
      c.nearVertex = best;
    else if ((1 - g.t) * g.edgeLength <= corner)
      c.nearVertex = static_cast<int>(next(j, nq));
    if (nPrev.dot(g.normal) < -cosTol) {
      g.kind = ContactKind::EdgeEdge;
      g.length = 0.5 * overlapLength(p[prev(i, np)], x, q0, g.tangent, g.edgeLength);
    } else if (nNext.dot(g.normal) < -cosTol) {
      g.kind = ContactKind::EdgeEdge;
      g.length = 0.5 * overlapLength(x, p[next(i, np)], q0, g.tangent, g.edgeLength);
    } else if (c.nearVertex >= 0) {
      g.kind = ContactKind::AngleAngle;
    }
    out.push_back(c);
  }
}

// True if the vertex's unclamped foot lies on its edge (not beyond an end).
bool footOnEdge(const VertexEdgeGeom& g) {
  return g.tangentialPosition >= 0 && g.tangentialPosition <= g.edgeLength;
}

// Which of two mutual-corner contacts stays: true for u. At the end of two overlapping flats
// (both EdgeEdge) the overlap ends at the vertex whose foot lies on the other flat; that choice
// only changes when the slip changes sign, so the contact keeps its shear history. Otherwise
// (and on a tie) the contact with the larger gap, A's on a tie.
bool keptOfMutualCorners(const VertexEdgeGeom& u, const VertexEdgeGeom& v) {
  if (u.kind == ContactKind::EdgeEdge && v.kind == ContactKind::EdgeEdge &&
      footOnEdge(u) != footOnEdge(v))
    return footOnEdge(u);
  return !(v.gap > u.gap);
}

}  // namespace

Vec2 Ig2_Polygon_Polygon_VertexEdgeGeom::edgeNormal(const std::vector<Vec2>& v, std::size_t j) {
  return perpRight(v[next(j, v.size())] - v[j]).normalized();
}

void Ig2_Polygon_Polygon_VertexEdgeGeom::validate() const {
  if (!(reach >= 0) || !std::isfinite(reach))
    throw inputError("reach: must be a finite number >= 0 (got ", reach, " m)");
  if (!(parallelTolerance >= 0 && parallelTolerance < kPi / 2))
    throw inputError("parallel_tolerance: must be in [0, pi/2) (got ", parallelTolerance, " rad)");
  if (!(cornerTolerance >= 0 && cornerTolerance < 0.5))
    throw inputError("corner_tolerance: must be in [0, 0.5) (got ", cornerTolerance, ")");
}

std::vector<VertexEdgeGeom> Ig2_Polygon_Polygon_VertexEdgeGeom::operator()(
    const std::vector<Vec2>& a, int bodyA, const std::vector<Vec2>& b, int bodyB) const {
  std::vector<VertexEdgeGeom> out;
  append(a, bodyA, b, bodyB, out);
  return out;
}

void Ig2_Polygon_Polygon_VertexEdgeGeom::append(const std::vector<Vec2>& a, int bodyA,
                                                const std::vector<Vec2>& b, int bodyB,
                                                std::vector<VertexEdgeGeom>& out) const {
  thread_local std::vector<Vec2> normalsA, normalsB;
  edgeNormals(a, normalsA);
  edgeNormals(b, normalsB);
  append(a, normalsA.data(), bodyA, b, normalsB.data(), bodyB, out);
}

void Ig2_Polygon_Polygon_VertexEdgeGeom::append(const std::vector<Vec2>& a, const Vec2* normalsA,
                                                int bodyA, const std::vector<Vec2>& b,
                                                const Vec2* normalsB, int bodyB,
                                                std::vector<VertexEdgeGeom>& out) const {
  validate();
  if (a.size() < 3) throw inputError("polygon_a: needs at least 3 vertices (got ", a.size(), ")");
  if (b.size() < 3) throw inputError("polygon_b: needs at least 3 vertices (got ", b.size(), ")");
  thread_local Scratch scratch;
  const Real cosTol = std::cos(parallelTolerance);
  std::vector<Candidate>& c = scratch.candidates;
  c.clear();
  vertexPass(*this, cosTol, a, normalsA, bodyA, b, normalsB, bodyB, c);
  const std::size_t nA = c.size();
  vertexPass(*this, cosTol, b, normalsB, bodyB, a, normalsA, bodyA, c);
  // Mutual corners: vertex i of A next to vertex k of B and vertex k of B next to vertex i of A.
  std::vector<char>& keep = scratch.keep;
  keep.assign(c.size(), 1);
  for (std::size_t u = 0; u < nA; ++u)
    for (std::size_t v = nA; v < c.size(); ++v) {
      if (c[u].nearVertex != c[v].geom.vertexIndex || c[v].nearVertex != c[u].geom.vertexIndex)
        continue;
      keep[keptOfMutualCorners(c[u].geom, c[v].geom) ? v : u] = 0;
    }
  for (std::size_t u = 0; u < c.size(); ++u)
    if (keep[u]) out.push_back(c[u].geom);
}

}  // namespace capnmm
