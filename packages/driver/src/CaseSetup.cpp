//! \file CaseSetup.cpp
#include "trimps/driver/CaseSetup.hpp"

#include "trimps/driver/Geometry.hpp"

#include <cmath>
#include <vector>

namespace trimps {

MpsParameters operatorParameters(const Teuchos::ParameterList& c) {
  MpsParameters p;
  p.spacing = c.sublist("particles").get<double>("spacing");
  p.density = c.sublist("physics").get<double>("density");
  const auto& kernel = c.sublist("kernel");
  p.numberDensityKernel = computeLatticeConstants(p.spacing, kernel.get<double>("number density radius") * p.spacing);
  p.gradientKernel = computeLatticeConstants(p.spacing, kernel.get<double>("gradient radius") * p.spacing);
  p.laplacianKernel = computeLatticeConstants(p.spacing, kernel.get<double>("laplacian radius") * p.spacing);
  p.freeSurfaceThreshold = c.sublist("free surface").get<double>("threshold");
  const auto& pressure = c.sublist("pressure");
  p.clampNegativePressure = pressure.get<bool>("clamp negative");
  p.cmpsMinimum = pressure.get<std::string>("cmps minimum") == "global" ? CmpsMinimum::Global : CmpsMinimum::Neighbourhood;
  p.mixedSourceCoefficient = pressure.get<double>("mixed source coefficient");
  p.artificialCompressibility = pressure.get<double>("artificial compressibility");
  const auto& collision = c.sublist("collision");
  p.collisionEnabled = collision.get<bool>("enabled");
  p.collisionDistance = collision.get<double>("distance");
  p.restitution = collision.get<double>("restitution");
  return p;
}

ParticleSet buildInitialParticles(const Teuchos::ParameterList& c) {
  const std::vector<SeedParticle> seeds = generateParticles(readCaseGeometry(c));
  ParticleSet particles(static_cast<int>(seeds.size()));
  auto host = copyToHost(particles);
  for (size_t k = 0; k < seeds.size(); ++k) {
    host.position(k, 0) = seeds[k].x;
    host.position(k, 1) = seeds[k].y;
    host.kind(k) = kindCode(seeds[k].kind);
    host.globalId(k) = static_cast<long long>(k);
  }
  Kokkos::deep_copy(particles.position, host.position);
  Kokkos::deep_copy(particles.kind, host.kind);
  Kokkos::deep_copy(particles.globalId, host.globalId);
  return particles;
}

}  // namespace trimps
