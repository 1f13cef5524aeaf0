//! \file Probes.cpp
#include "trimps/measurement/Probes.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace trimps {

template <int Dim>
std::vector<double> probePressures(const std::vector<Probe>& probes, const ParticleSet<Dim>& particles,
                                   const Comm& comm) {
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
  if (count > 0)
    Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, static_cast<int>(2 * count), local.data(), global.data());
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

template std::vector<double> probePressures(const std::vector<Probe>&, const ParticleSet<2>&, const Comm&);
template std::vector<double> probePressures(const std::vector<Probe>&, const ParticleSet<3>&, const Comm&);

}  // namespace trimps
