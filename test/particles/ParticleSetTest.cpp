//! \file ParticleSetTest.cpp
//! ParticleSet<2> allocation, host copy, kind counting and names.
#include <gtest/gtest.h>

#include <string>

#include "trimps/particles/ParticleSet.hpp"

namespace {

using trimps::kindCode;
using trimps::ParticleKind;

//! A new set is zero-initialised in every field (the documented contract the driver relies on
//! when it fills only some fields), and copyToHost reproduces what was written.
TEST(ParticleSet, AllocatesZeroedFieldsAndCopiesToHost) {
  trimps::ParticleSet<2> p(5);
  EXPECT_EQ(p.size(), 5);
  auto h = trimps::copyToHost(p);
  ASSERT_EQ(h.size(), 5);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(h.position(i, 0), 0.0);
    EXPECT_EQ(h.position(i, 1), 0.0);
    EXPECT_EQ(h.velocity(i, 0), 0.0);
    EXPECT_EQ(h.pressure(i), 0.0);
    EXPECT_EQ(h.numberDensity(i), 0.0);
    EXPECT_EQ(h.kind(i), 0);
    EXPECT_EQ(h.freeSurface(i), 0);
    EXPECT_EQ(h.globalId(i), 0);
  }
  auto position = Kokkos::create_mirror_view(p.position);
  position(3, 1) = 2.5;
  Kokkos::deep_copy(p.position, position);
  EXPECT_EQ(trimps::copyToHost(p).position(3, 1), 2.5);
}

//! countKinds counts each kind exactly (2 fluid, 3 wall, 1 dummy set by hand).
TEST(ParticleSet, CountsKinds) {
  trimps::ParticleSet<2> p(6);
  auto kind = Kokkos::create_mirror_view(p.kind);
  const int kinds[6] = {kindCode(ParticleKind::Wall), kindCode(ParticleKind::Fluid), kindCode(ParticleKind::Dummy),
                        kindCode(ParticleKind::Wall), kindCode(ParticleKind::Fluid), kindCode(ParticleKind::Wall)};
  for (int i = 0; i < 6; ++i) kind(i) = kinds[i];
  Kokkos::deep_copy(p.kind, kind);
  const trimps::KindCounts c = trimps::countKinds(p);
  EXPECT_EQ(c.fluid, 2);
  EXPECT_EQ(c.wall, 3);
  EXPECT_EQ(c.dummy, 1);
  EXPECT_EQ(c.total(), 6);
}

//! Kind predicates and names: fluid and wall carry pressure, dummy does not; only fluid is fluid.
TEST(ParticleSet, KindPredicatesAndNames) {
  EXPECT_TRUE(trimps::carriesPressure(kindCode(ParticleKind::Fluid)));
  EXPECT_TRUE(trimps::carriesPressure(kindCode(ParticleKind::Wall)));
  EXPECT_FALSE(trimps::carriesPressure(kindCode(ParticleKind::Dummy)));
  EXPECT_TRUE(trimps::isFluid(kindCode(ParticleKind::Fluid)));
  EXPECT_FALSE(trimps::isFluid(kindCode(ParticleKind::Wall)));
  EXPECT_EQ(std::string(trimps::kindName(kindCode(ParticleKind::Fluid))), "fluid");
  EXPECT_EQ(std::string(trimps::kindName(kindCode(ParticleKind::Wall))), "wall");
  EXPECT_EQ(std::string(trimps::kindName(kindCode(ParticleKind::Dummy))), "dummy");
  EXPECT_EQ(std::string(trimps::kindName(17)), "unknown");
}

}  // namespace
