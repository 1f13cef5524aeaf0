//! \file Probes.cpp
#include "trimps/driver/Probes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <limits>
#include <sstream>

#include "trimps/driver/CaseError.hpp"
#include "trimps/driver/CaseSchema.hpp"

namespace trimps {

std::vector<Probe> chooseProbes(const Teuchos::ParameterList& c, const HostParticles& particles,
                                const std::string& source) {
  std::vector<Probe> probes;
  const double l0 = c.sublist("particles").get<double>("spacing");
  const auto& list = c.sublist("probes");
  for (auto it = list.begin(); it != list.end(); ++it) {
    const auto& entry = list.sublist(list.name(it));
    Probe probe;
    probe.name = list.name(it);
    probe.x = entry.get<double>("x");
    probe.y = entry.get<double>("y");
    const std::string wanted = entry.get<std::string>("kind");
    double best = std::numeric_limits<double>::infinity();
    int index = -1;
    for (int i = 0; i < particles.size(); ++i) {
      const int kind = particles.kind(i);
      if (wanted == "fluid" && kind != kindCode(ParticleKind::Fluid)) continue;
      if (wanted == "wall" && kind != kindCode(ParticleKind::Wall)) continue;
      const double d = std::hypot(particles.position(i, 0) - probe.x, particles.position(i, 1) - probe.y);
      if (d < best - 1.0e-12 * l0 || (std::abs(d - best) <= 1.0e-12 * l0 && particles.globalId(i) < probe.globalId)) {
        best = d;
        probe.globalId = particles.globalId(i);
        index = i;
      }
    }
    if (!(best <= l0)) {
      std::ostringstream msg;
      msg << source << ": " << caseRootName << "/probes/" << probe.name << ": no " << (wanted == "any" ? "" : wanted + " ")
          << "particle within one spacing (" << l0 << " m) of (" << probe.x << ", " << probe.y << ")";
      throw CaseError(msg.str());
    }
    probe.distance = best;
    probe.particleX = particles.position(index, 0);
    probe.particleY = particles.position(index, 1);
    probes.push_back(probe);
  }
  return probes;
}

std::vector<double> probePressures(const std::vector<Probe>& probes, const ParticleSet& particles, const Comm& comm) {
  const auto ids = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), particles.globalId);
  const auto pressure = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), particles.pressure);
  const long long* begin = ids.data();
  const long long* end = ids.data() + particles.numOwned;
  std::vector<double> values;
  values.reserve(probes.size());
  for (const auto& probe : probes) {
    const long long* at = std::lower_bound(begin, end, probe.globalId);
    const bool mine = at != end && *at == probe.globalId;
    // Exactly one rank owns the particle: the sums give its value and the owner count.
    const double value = globalSum(comm, mine ? pressure(at - begin) : 0.0);
    const long long owners = globalSum(comm, mine ? 1LL : 0LL);
    if (owners != 1) {
      std::ostringstream msg;
      msg << "probe '" << probe.name << "': particle " << probe.globalId << " is owned by " << owners << " ranks";
      throw std::runtime_error(msg.str());
    }
    values.push_back(value);
  }
  return values;
}

}  // namespace trimps
