// SPDX-License-Identifier: MIT
// test_contact_phys.cpp: contact stiffness and strength from two materials (harmonic mean, min
// friction and cohesion) and InputError naming the field for bad materials or factors.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "contact/Ip2_GrainMat_GrainMat_ContactPhys.hpp"
#include "core/errors.hpp"

namespace capnmm {
namespace {

TEST(ContactPhys, DefaultsFromMaterials) {
  const GrainMat m1{1e9, 0.5, 2e3}, m2{3e9, 0.3, 5e3};
  const ContactPhys p = Ip2_GrainMat_GrainMat_ContactPhys{}(m1, m2);
  EXPECT_DOUBLE_EQ(p.kn, 10 * 1.5e9);  // beta = 10, E_h = 2 * 1e9 * 3e9 / 4e9
  EXPECT_DOUBLE_EQ(p.ks, 0.5 * p.kn);
  EXPECT_DOUBLE_EQ(p.tanFriction, std::tan(0.3));
  EXPECT_DOUBLE_EQ(p.cohesion, 2e3);
  Ip2_GrainMat_GrainMat_ContactPhys ip;
  ip.beta = 2, ip.ksRatio = 0.25;
  const ContactPhys q = ip(m1, m1);
  EXPECT_DOUBLE_EQ(q.kn, 2e9);
  EXPECT_DOUBLE_EQ(q.ks, 0.5e9);
}

TEST(ContactPhys, BadInputNamesTheField) {
  auto expectField = [](const Ip2_GrainMat_GrainMat_ContactPhys& ip, const GrainMat& m,
                        const std::string& field) {
    try {
      ip(GrainMat{}, m);
      ADD_FAILURE() << "no InputError for " << field;
    } catch (const InputError& err) {
      EXPECT_NE(std::string(err.what()).find(field), std::string::npos) << err.what();
    }
  };
  const Ip2_GrainMat_GrainMat_ContactPhys ip;
  expectField(ip, {0, 0.5, 0}, "young_modulus");
  expectField(ip, {NAN, 0.5, 0}, "young_modulus");
  expectField(ip, {1e9, -0.1, 0}, "friction_angle");
  expectField(ip, {1e9, 2, 0}, "friction_angle");
  expectField(ip, {1e9, 0.5, -1}, "cohesion");
  Ip2_GrainMat_GrainMat_ContactPhys bad;
  bad.beta = 0;
  expectField(bad, {}, "beta");
  bad = {};
  bad.ksRatio = -1;
  expectField(bad, {}, "ks_ratio");
}

}  // namespace
}  // namespace capnmm
