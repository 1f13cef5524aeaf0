//! \file Probes.hpp
//! Probes: named particles, chosen by position at t = 0 and followed by global id.
#pragma once

#include <string>
#include <vector>

#include <Teuchos_ParameterList.hpp>

#include "trimps/distribution/Collective.hpp"
#include "trimps/particles/ParticleSet.hpp"

namespace trimps {

struct Probe {
  std::string name;
  double x = 0.0, y = 0.0;  //!< the requested point
  long long globalId = -1;  //!< the particle followed
  double distance = 0.0;    //!< from the point to the chosen particle at t = 0
  double particleX = 0.0, particleY = 0.0;  //!< the chosen particle's position at t = 0
};

//! Chooses, for each probe of the validated case, the nearest particle of the requested kind (ties:
//! lowest global id). Throws CaseError if none lies within one spacing of the point.
std::vector<Probe> chooseProbes(const Teuchos::ParameterList& validatedCase, const HostParticles& particles,
                                const std::string& source);

//! Collective: the probes' pressures, in probe order, wherever their particles live. particles: the
//! owned particles sorted by global id first (DistributedParticles keeps them so). Throws
//! std::runtime_error on every rank if a probe's particle is owned by no rank or by several.
std::vector<double> probePressures(const std::vector<Probe>& probes, const ParticleSet& particles, const Comm& comm);

}  // namespace trimps
