// SPDX-License-Identifier: MIT
// test_contact_tolerance.cpp: two regular 36-gons face to face, a hair apart. Without a contact
// tolerance the hair is a water film and the suction acts on the whole facing flat; with one,
// they touch, the flat is solid, and the bridge force drops by exactly Sm L (L the flat's
// length) to the pressed-contact value 2 Ts y0 / r - Sm L (doc/derivations.md §5a). Faces that
// touch stay dry in a filled pore too.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "scenes.hpp"

namespace capnmm {
namespace {

using scene::relErr;

// Two 36-gons of circumradius R, a flat of each facing the other, `gap` apart along x.
std::vector<CapillaryBody> facingFlats(Real R, Real gap) {
  const Real a = R * std::cos(kPi / 36), phase = kPi / 36;
  return {
      scene::polygonBody(reference::regularPolygon(Vec2(-a - gap / 2, 0), R, 36, phase), 0, "left"),
      scene::polygonBody(reference::regularPolygon(Vec2(a + gap / 2, 0), R, 36, phase), 0,
                         "right")};
}

TEST(ContactTolerance, AHairlineGapBelowItIsAContactNotAFilm) {
  const Real R = 1e-5, r = 0.1 * R, ts = 0.07275, flat = 2 * R * std::sin(kPi / 36);
  CapillaryOptions touching;
  touching.contactTolerance = 1e-6 * R;
  for (Real gap : {1e-10 * R, 1e-8 * R}) {
    const CapillaryResult film = CapillarySolver(facingFlats(R, gap), {}).solveRadius(r);
    const CapillaryResult contact = CapillarySolver(facingFlats(R, gap), touching).solveRadius(r);
    const Real fFilm = film.bodies[0].force.x(), fContact = contact.bodies[0].force.x();
    // The film's force is 2 Ts y0 / r; the contact loses the suction on the flat.
    EXPECT_LT(relErr(fFilm - fContact, ts / r * flat), 1e-4) << "gap " << gap;
    EXPECT_LT(relErr(contact.bodies[0].wettedLength, film.bodies[0].wettedLength - flat), 1e-4);
    EXPECT_LT((contact.bodies[0].force + contact.bodies[1].force).norm(), 1e-9 * fContact);
    EXPECT_EQ(contact.nMenisci, 2);
  }
  // A gap wider than the tolerance stays a film.
  const Real wide = 1e-5 * R;
  const CapillaryResult film = CapillarySolver(facingFlats(R, wide), {}).solveRadius(r);
  const CapillaryResult apart = CapillarySolver(facingFlats(R, wide), touching).solveRadius(r);
  EXPECT_EQ(apart.bodies[0].force.x(), film.bodies[0].force.x());
}

// Two rectangles in a closed box [0, 3L] x [0, 2L], touching each other and the walls along
// faces: grain 0 = [L, 2L] x [0, L] on the floor, grain 1 = [L, 3L] x [L, 2L] on it, against the
// right wall and under the lid.
std::vector<CapillaryBody> twoGrainsInABox(Real L) {
  const Real W = 3 * L, H = 2 * L;
  return {scene::polygonBody(scene::squareRing(L, 0, 2 * L, L), 0, "grain 0"),
          scene::polygonBody(scene::squareRing(L, L, 3 * L, 2 * L), 0, "grain 1"),
          scene::polygonBody(scene::squareRing(-L, -L, W + L, 0), 0, "floor", true),
          scene::polygonBody(scene::squareRing(-L, 0, 0, H + L), 0, "left wall", true),
          scene::polygonBody(scene::squareRing(W, 0, W + L, H + L), 0, "right wall", true),
          scene::polygonBody(scene::squareRing(0, H, W, H + L), 0, "lid", true)};
}

TEST(ContactTolerance, FacesOnNeighboursAndWallsStayDryInAFilledPore) {
  // twoGrainsInABox: the two pores (left of both grains, right of grain 0) fill; the water wets
  // each body's free faces and none of its touching ones. The free faces include each grain's
  // last edge (back to vertex 0): a piece ending there must not wrap to the whole perimeter.
  const Real L = 1e-5, W = 3 * L, H = 2 * L;
  const std::vector<CapillaryBody> bodies = twoGrainsInABox(L);
  // Free faces: grain 0 its sides; grain 1 its left side and the right half of its bottom;
  // floor x in [0, L] and [2L, 3L]; left wall its whole inner face; right wall below grain 1;
  // lid left of grain 1.
  const Real freeLength[] = {2 * L, 2 * L, 2 * L, 2 * L, L, L};
  CapillaryOptions touching;
  touching.contactTolerance = 1e-6 * L;
  const CapillarySolver solver(bodies, touching);
  for (Real r : {0.6 * L, 3 * L}) {
    const CapillaryResult res = solver.solveRadius(r);
    EXPECT_LT(relErr(res.waterArea, W * H - 3 * L * L), 1e-9) << "r = " << r;  // pores filled
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const Real wet = res.bodies[b].wettedLength;
      EXPECT_LE(wet, freeLength[b] + 1e-9 * res.bodies[b].perimeter)
          << "body " << b << ", r = " << r;
      // The band within the tolerance is no water: a free face loses up to the tolerance at
      // each end where it meets a contact.
      EXPECT_GT(wet, freeLength[b] - 4 * touching.contactTolerance)
          << "body " << b << ", r = " << r;
    }
  }
}

TEST(ContactTolerance, BridgesWetNoFaceThroughAContactAtAnyRadius) {
  // twoGrainsInABox from small bridges to filled pores. Where two touching faces end together at a
  // third body (grain 1's top on the lid, at the right wall), a zero-size meniscus sits in that
  // corner, at the far end of the contact: its half bridge must not close at the neck across the
  // contact and wet it (grain 1 and the lid were wet 4 L and 5 L at r = L). Across the gap between
  // the left wall and grain 1, a meniscus from the corner where grains 0 and 1 meet bulges over its
  // neck into the pore above: the bridge's box must hold the bulge, else that pore, filling, counts
  // it again (water 3.0007 L^2 in a 3 L^2 pore at r = 0.9 L).
  const Real L = 1e-5, W = 3 * L, H = 2 * L;
  const std::vector<CapillaryBody> bodies = twoGrainsInABox(L);
  const Real freeLength[] = {2 * L, 2 * L, 2 * L, 2 * L, L, L};
  const Real poreArea = W * H - 3 * L * L;
  CapillaryOptions touching;
  touching.contactTolerance = 1e-6 * L;
  const CapillarySolver solver(bodies, touching);
  for (Real r : {0.3 * L, 0.6 * L, 0.9 * L, 0.95 * L, L, 1.5 * L, 3 * L}) {
    const CapillaryResult res = solver.solveRadius(r);
    EXPECT_LE(res.waterArea, poreArea * (1 + 1e-9)) << "r = " << r / L << " L";
    for (std::size_t b = 0; b < bodies.size(); ++b)
      EXPECT_LE(res.bodies[b].wettedLength, freeLength[b] + 1e-9 * res.bodies[b].perimeter)
          << "body " << b << ", r = " << r / L << " L";
  }
}

TEST(ContactTolerance, NegativeToleranceNamesTheField) {
  CapillaryOptions o;
  o.contactTolerance = -1e-9;
  try {
    CapillarySolver(facingFlats(1e-5, 0), o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("contact_tolerance"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace capnmm
