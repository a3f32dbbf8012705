// SPDX-License-Identifier: MIT
// test_contact_tolerance.cpp: two regular 36-gons face to face, a hair apart. Without a contact
// tolerance the hair is a water film and the suction acts on the whole facing flat; with one,
// they touch, the flat is solid, and the bridge force drops by exactly Sm L (L the flat's
// length) to the pressed-contact value 2 Ts y0 / r - Sm L (doc/derivations.md §5a).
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
