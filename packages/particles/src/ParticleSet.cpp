//! \file ParticleSet.cpp
#include "trimps/particles/ParticleSet.hpp"

namespace trimps {

template <int Dim>
ParticleSet<Dim>::ParticleSet(int n)
    : position("trimps::position", n),
      velocity("trimps::velocity", n),
      pressure("trimps::pressure", n),
      numberDensity("trimps::numberDensity", n),
      kind("trimps::kind", n),
      freeSurface("trimps::freeSurface", n),
      globalId("trimps::globalId", n),
      numOwned(n) {}

template <int Dim>
HostParticles<Dim>::HostParticles(int n)
    : position("trimps::host::position", n),
      velocity("trimps::host::velocity", n),
      pressure("trimps::host::pressure", n),
      numberDensity("trimps::host::numberDensity", n),
      kind("trimps::host::kind", n),
      freeSurface("trimps::host::freeSurface", n),
      globalId("trimps::host::globalId", n) {}

template <int Dim>
HostParticles<Dim> copyToHost(const ParticleSet<Dim>& p) {
  HostParticles<Dim> h;
  h.position = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.position);
  h.velocity = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.velocity);
  h.pressure = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.pressure);
  h.numberDensity = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.numberDensity);
  h.kind = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.kind);
  h.freeSurface = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.freeSurface);
  h.globalId = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.globalId);
  return h;
}

template <int Dim>
KindCounts countKinds(const ParticleSet<Dim>& p) {
  KindCounts c;
  const auto kind = p.kind;
  Kokkos::parallel_reduce(
      "trimps::CountKinds", RangePolicy(0, p.numOwned),
      KOKKOS_LAMBDA(const int i, long long& f, long long& w, long long& d) {
        if (kind(i) == kindCode(ParticleKind::Fluid)) ++f;
        else if (kind(i) == kindCode(ParticleKind::Wall)) ++w;
        else ++d;
      },
      c.fluid, c.wall, c.dummy);
  return c;
}

template struct ParticleSet<2>;
template struct ParticleSet<3>;
template struct HostParticles<2>;
template struct HostParticles<3>;
template HostParticles<2> copyToHost(const ParticleSet<2>&);
template HostParticles<3> copyToHost(const ParticleSet<3>&);
template KindCounts countKinds(const ParticleSet<2>&);
template KindCounts countKinds(const ParticleSet<3>&);

const char* kindName(int kind) {
  switch (kind) {
    case kindCode(ParticleKind::Fluid): return "fluid";
    case kindCode(ParticleKind::Wall): return "wall";
    case kindCode(ParticleKind::Dummy): return "dummy";
    default: return "unknown";
  }
}

}  // namespace trimps
