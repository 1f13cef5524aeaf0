//! \file Probes.cpp
#include "trimps/driver/Probes.hpp"

#include <Teuchos_CommHelpers.hpp>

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
  // Exactly one rank owns each particle: one sum over ranks gives every value and owner count.
  const size_t count = probes.size();
  std::vector<double> local(2 * count, 0.0), global(2 * count, 0.0);
  for (size_t k = 0; k < count; ++k) {
    const long long* at = std::lower_bound(begin, end, probes[k].globalId);
    if (at != end && *at == probes[k].globalId) {
      local[k] = pressure(at - begin);
      local[count + k] = 1.0;
    }
  }
  if (count > 0) Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, static_cast<int>(2 * count), local.data(), global.data());
  for (size_t k = 0; k < count; ++k) {
    if (global[count + k] != 1.0) {
      std::ostringstream msg;
      msg << "probe '" << probes[k].name << "': particle " << probes[k].globalId << " is owned by " << global[count + k]
          << " ranks";
      throw std::runtime_error(msg.str());
    }
  }
  std::vector<double> values(global.begin(), global.begin() + static_cast<long>(count));
  return values;
}

}  // namespace trimps
