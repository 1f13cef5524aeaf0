//! \file Probes.hpp
//! The probes' pressures: named particles (chosen by the case, SensorLayout.hpp) followed by global id.
#pragma once

#include <vector>

#include "trimps/case/SensorLayout.hpp"
#include "trimps/distribution/Collective.hpp"
#include "trimps/particles/ParticleSet.hpp"

namespace trimps {

//! Collective: the probes' pressures, in probe order, wherever their particles live. particles: the
//! owned particles sorted by global id first (DistributedParticles keeps them so). Throws
//! std::runtime_error on every rank if a probe's particle is owned by no rank or by several.
template <int Dim>
std::vector<double> probePressures(const std::vector<Probe>& probes, const ParticleSet<Dim>& particles,
                                   const Comm& comm);

}  // namespace trimps
