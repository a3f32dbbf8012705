// SPDX-License-Identifier: MIT
// bridge_region.hpp: menisci, and the water region ("bridge") they close between two bodies.
//
// A liquid bridge between bodies A and B is bounded by two menisci and the two wetted boundary
// stretches between them. Where the bodies leave a gap, the full bridge is built from both
// menisci. Where they touch or overlap slightly (penalty contact), the bridge splits at the neck
// (the touching point, or the two crossing points of the boundaries) into two halves, each
// closed by one meniscus. Across a gap, a half whose twin is missing (blocked by a third body,
// or still crossing it below the bridging radius) stands only if the pore behind its neck fills.
#pragma once

#include <optional>
#include <vector>

#include "capillary/capillary_types.hpp"
#include "geometry/boundary_walk.hpp"

namespace capnmm {

/// Where two bodies meet: a point on each boundary, with its boundary parameters.
struct NeckPoint {
  Vec2 onFirst{0, 0}, onSecond{0, 0};
  Real sFirst = 0, sSecond = 0;
  /// Where the bodies touch or overlap: true if the contact begins here walking anticlockwise
  /// along first (and ends here anticlockwise along second), false where it ends. A half
  /// bridge with first as its meniscus's first body closes only at a neck point that opens.
  bool opensOnFirst = true;
};

/// The neck of a pair: two boundary crossings if the bodies overlap, else the closest points.
struct PairNeck {
  bool overlapping = false;
  std::vector<NeckPoint> points;
  Real gap = 0;  ///< distance between the bodies (0 when touching or overlapping) [m]
};

/// The neck of two bodies. Bodies closer than contactTolerance [m] (but not overlapping) touch:
/// their neck is where each boundary leaves the other's band of that width, as for an overlap,
/// so a film of water thinner than the tolerance between two faces is not water.
PairNeck computeNeck(const ConvexPolygon& first, const BoundaryWalk& firstWalk,
                     const ConvexPolygon& second, const BoundaryWalk& secondWalk,
                     Real contactTolerance = 0);

/// A meniscus: a circular arc from its contact on `first` clockwise about its centre to its
/// contact on `second`. The water lies ahead of the first contact along first's anticlockwise
/// boundary (clockwise CT variant) and behind the second contact (anticlockwise variant).
struct Meniscus {
  int first = -1, second = -1;
  Vec2 centre{0, 0};
  Real radius = 0;
  Vec2 pointFirst{0, 0}, pointSecond{0, 0};
  Real startAngle = 0;           ///< polar angle of pointFirst about the centre [rad]
  Real sweep = 0;                ///< clockwise arc angle [rad]
  Real sFirst = 0, sSecond = 0;  ///< boundary parameters of the contacts [m]
  std::vector<Vec2> arcSamples;  ///< points on the true arc (interior), for fusion tests
};

Meniscus makeMeniscus(int first, Real sFirst, const Vec2& pointFirst, int second, Real sSecond,
                      const Vec2& pointSecond, const Vec2& centre, Real radius);

/// True if the two menisci's arcs cross away from their contact points.
bool menisciCross(const Meniscus& a, const Meniscus& b);

/// A wetted boundary stretch, anticlockwise from `start` [m].
struct WetStretch {
  int body = -1;
  Real start = 0, length = 0;
};

/// A water region closed by one or two menisci: the anticlockwise polygon through the contact
/// points and body vertices (`chords`, each meniscus replaced by its chord) minus the circular
/// segment each meniscus cuts off it.
struct Bridge {
  std::vector<Meniscus> menisci;
  std::vector<WetStretch> wet;
  Ring chords;
  std::vector<std::size_t> arcStarts;  ///< per meniscus: index in `chords` of its first contact
  Real area = 0;                       ///< exact [m^2]
  Aabb box;                            ///< of `chords`, which contains the region
  /// A half closed across a gap stands only if the pore across its neck fills with water.
  bool acrossGap = false;
  Vec2 acrossNeck{0, 0};  ///< a point just across the neck from the water
  /// Bodies other than its own two that reach into the region (overlapping grains); the
  /// water is then measured with them subtracted.
  std::vector<int> intruders;

  /// True if p lies in the water region.
  bool contains(const Vec2& p) const;
  /// The region as a polygon, arcs polygonised area-preservingly with at most `arcStep` [rad]
  /// per chord.
  Ring polygon(Real arcStep) const;
};

/// The half bridge one meniscus closes down to the neck; nothing if it winds the wrong way.
/// `acrossGap`: the neck spans a gap (the half is conditional, see Bridge::acrossGap).
std::optional<Bridge> halfBridge(const Meniscus& m, const BoundaryWalk& firstWalk,
                                 const BoundaryWalk& secondWalk, const PairNeck& neck,
                                 bool acrossGap);

/// The full bridge between the menisci m (first A, second B) and twin (first B, second A).
std::optional<Bridge> fullBridge(const Meniscus& m, const Meniscus& twin, const BoundaryWalk& walkA,
                                 const BoundaryWalk& walkB);

/// Distance walked from a meniscus to the neck along both bodies (to pick the meniscus nearest
/// the neck among several candidates) [m].
Real distanceToNeck(const Meniscus& m, const BoundaryWalk& firstWalk,
                    const BoundaryWalk& secondWalk, const PairNeck& neck);

}  // namespace capnmm
