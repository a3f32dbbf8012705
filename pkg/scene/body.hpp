// SPDX-License-Identifier: MIT
// body.hpp: Body, one body of a Scene: a deformable NMM grain (its own cover and patch DOFs) or a
// rigid convex polygon (wall, plate, shear-box half, rigid grain). 2D, per unit thickness, SI.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dynamics/multi_grain_stepper.hpp"

namespace capnmm {

/// What carries a body's motion.
enum class BodyKind {
  Deformable,  ///< NMM grain: patch DOFs, elastic elements
  Rigid,       ///< rigid polygon: centroid position, rotation angle
};

/// Rigid-body DOFs that the integrator leaves alone (YADE's blockedDOFs "xyZ" in 2D), as bits.
constexpr unsigned kBlockX = 1;                                     ///< translation along x
constexpr unsigned kBlockY = 2;                                     ///< translation along y
constexpr unsigned kBlockRotation = 4;                              ///< rotation about z
constexpr unsigned kBlockAll = kBlockX | kBlockY | kBlockRotation;  ///< fixed or driven body

/// Parses YADE's blockedDOFs letters "x", "y", "Z" (any order, "" = free); throws InputError
/// naming `field` for any other letter.
unsigned parseBlockedDofs(const std::string& letters, const std::string& field);
/// The letters of a mask, "xyZ" order.
std::string blockedDofLetters(unsigned mask);

/// RigidState: the motion of a rigid body. Blocked DOFs keep their velocity: set it to drive a
/// wall at a prescribed speed.
struct RigidState {
  Vec2 position{0, 0};          ///< centroid [m]
  Real angle = 0;               ///< rotation from the reference orientation [rad]
  Vec2 velocity{0, 0};          ///< centroid velocity [m/s]
  Real angularVelocity = 0;     ///< [rad/s]
  Real mass = 0;                ///< [kg/m]
  Real inertia = 0;             ///< polar moment about the centroid [kg m^2/m]
  unsigned blocked = 0;         ///< BlockedDof mask
  Vec2 force{0, 0};             ///< resultant of this step's forces (reset every step) [N/m]
  Real torque = 0;              ///< about the centroid (reset every step) [N m/m]
  Vec2 appliedForce{0, 0};      ///< constant force, e.g. pressure x plate width [N/m]
  Real appliedTorque = 0;       ///< constant torque [N m/m]
  Real dampingDissipation = 0;  ///< work removed by damping [J/m]
  long steps = 0;               ///< steps integrated (0: velocity not yet staggered)
};

/// Body: shape, material and state of one body; `id` is its index in Scene::bodies.
class Body {
 public:
  /// A deformable grain: its cover is cut from a mathematical cover of spacing `spacing` over the
  /// grain's box (the mesh origin is fixed by the box, so each grain meshes independently).
  /// Throws InputError naming `spacing`, a material field or the polygon.
  static std::shared_ptr<Body> deformable(const ConvexPolygon& shape,
                                          const ElasticMaterial& material,
                                          const GrainMat& contactMaterial, Real spacing);
  /// A rigid body of density `density` [kg/m^3] (> 0; only free DOFs feel it), blocked DOFs as
  /// the mask. Throws InputError naming `density`.
  static std::shared_ptr<Body> rigid(const ConvexPolygon& shape, Real density,
                                     const GrainMat& contactMaterial, unsigned blocked);

  BodyKind kind() const { return kind_; }
  bool isDeformable() const { return kind_ == BodyKind::Deformable; }
  /// Deformable grain data; throws std::logic_error for a rigid body.
  DeformableGrain& grain();
  const DeformableGrain& grain() const;
  RigidState& rigid() { return rigid_; }
  const RigidState& rigid() const { return rigid_; }

  /// A rigid body gets a new shape (at rest, angle 0, same density and blocked DOFs); throws
  /// std::logic_error for a deformable grain (its cover is cut from the shape).
  void reshape(const ConvexPolygon& shape);

  /// The undeformed polygon [m].
  const ConvexPolygon& reference() const { return reference_; }
  /// Current boundary vertices (anticlockwise) [m]; updated by updateBoundary().
  const std::vector<Vec2>& current() const { return current_; }
  /// Recomputes current() from the state (x = X + u(X), or the rigid placement).
  void updateBoundary();
  /// Bounding box of current() [m].
  Aabb bound() const;

  /// Total (true) mass [kg/m].
  Real mass() const;
  /// A grain's true lumped mass per DOF (gravity acts on it) [kg/m]; empty for rigid bodies.
  const Eigen::VectorXd& trueMass() const { return trueMass_; }
  /// Total inertia / total true mass (density scaling, >= 1) [-].
  Real massScale() const;
  /// Inertia (not weight) = `factor` >= 1 times the true mass, uniformly.
  void setMassScale(Real factor);
  /// Selective mass scaling of a grain: each DOF's inertia is raised, from its true mass, to at
  /// least rowSum_i / elasticLimit (so its Gershgorin frequency^2 is <= elasticLimit), and each
  /// patch that weights a boundary vertex to at least contactFloor (so every boundary point mass
  /// is >= contactFloor, since sum w^2 <= 1); only the light rim patches change. Grains only
  /// (InputError for a rigid body). elasticLimit > 0 [rad^2/s^2], contactFloor >= 0 [kg/m].
  void raiseInertia(Real elasticLimit, Real contactFloor);
  /// Replaces a grain's inertia per DOF (restoring a checkpoint); throws InputError naming
  /// `mass` unless it has one entry per DOF, each >= the true mass.
  void setInertia(const Eigen::VectorXd& mass);

  /// Gershgorin bound omega_hat^2 = max_i rowSum_i / m_i of the grain's elements with the
  /// present inertia; 0 for rigid bodies [rad^2/s^2].
  Real elasticFrequency2() const { return elasticFrequency2_; }
  /// Smallest contactPointMass of the grain's boundary vertices with the present inertia;
  /// rigid bodies: see smallestPointMass (scene_time_step.hpp) [kg/m].
  Real grainPointMass() const { return grainPointMass_; }

  /// A fixed body: every DOF blocked (deformable: the grain does not move at all).
  bool fixed() const;
  void setFixed(bool fixed);

  const GrainMat& contactMaterial() const { return contactMaterial_; }
  int id = -1;            ///< index in Scene::bodies (set by Scene::addBody)
  Real contactAngle = 0;  ///< capillary contact angle theta [rad]
  bool wall = false;      ///< excluded from grain statistics (chi, porosity)

 private:
  Body(BodyKind kind, const ConvexPolygon& shape, const GrainMat& contactMaterial);

  BodyKind kind_;
  ConvexPolygon reference_;
  GrainMat contactMaterial_;
  std::unique_ptr<DeformableGrain> grain_;
  void placeRigid();  // mass, inertia, centroid and local vertices of reference_

  std::vector<Vec2> local_;  // rigid: reference vertices relative to the reference centroid
  Real density_ = 0;         // rigid: [kg/m^3]
  RigidState rigid_;
  bool fixedGrain_ = false;
  void refreshBounds();  // elasticFrequency2_ and grainPointMass_ from the present inertia

  Real massScale_ = 1;        // rigid: inertia / true mass
  Eigen::VectorXd trueMass_;  // grain: true lumped mass per DOF
  Eigen::VectorXd rowSums_;   // grain: Gershgorin stiffness row sums per DOF
  Real elasticFrequency2_ = 0, grainPointMass_ = 0;
  std::vector<Vec2> current_;
};

}  // namespace capnmm
