//! \file TimeStepper.cpp
#include "trimps/driver/TimeStepper.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "trimps/distribution/Collective.hpp"

#include "trimps/operator/Collision.hpp"
#include "trimps/operator/ExplicitUpdate.hpp"
#include "trimps/operator/Laplacian.hpp"
#include "trimps/operator/NumberDensity.hpp"
#include "trimps/operator/PoissonSource.hpp"
#include "trimps/operator/PressureGradient.hpp"

namespace trimps {

namespace {

//! Adds the seconds from construction to destruction (after a fence) to a phase total.
class PhaseTimer {
 public:
  explicit PhaseTimer(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~PhaseTimer() {
    Kokkos::fence();
    total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

TimeStepper::TimeStepper(DistributedParticles& particles, const MpsParameters& parameters, const Method& method,
                         const StepOptions& options, PressureSolver& solver)
    : distributed_(particles),
      particles_(particles.particles()),
      parameters_(parameters),
      method_(method),
      options_(options),
      solver_(solver),
      poisson_(particles.comm()) {
  resizeScratch(particles_.size());
}

void TimeStepper::resizeScratch(int n) {
  if (static_cast<int>(source_.extent(0)) == n) return;
  auto vector = [n](const std::string& label) { return VectorView(Kokkos::view_alloc(Kokkos::WithoutInitializing, label), n); };
  auto scalar = [n](const std::string& label) { return ScalarView(Kokkos::view_alloc(Kokkos::WithoutInitializing, label), n); };
  viscousAcceleration_ = vector("trimps::viscousAcceleration");
  velocityChange_ = vector("trimps::velocityChange");
  pressureGradient_ = vector("trimps::pressureGradient");
  startPosition_ = vector("trimps::startPosition");
  source_ = scalar("trimps::source");
  work_ = scalar("trimps::work");
  pressureMinimum_ = scalar("trimps::pressureMinimum");
}

void TimeStepper::updateNumberDensity() {
  const ParticleSet& p = particles_;
  agreeOnFailure(*distributed_.comm(), [&] { neighbors_.build(p.position, parameters_.largestRadius(), p.numOwned, p.globalId); });
  computeNumberDensity(neighbors_, parameters_.numberDensityKernel.radius, p.numberDensity);
}

StepReport TimeStepper::advance(double dt) {
  StepReport report;
  report.dt = dt;
  ParticleSet& p = particles_;
  const Comm& comm = *distributed_.comm();
  const double cellSize = parameters_.largestRadius();
  auto buildNeighbors = [&](bool withCandidates) {
    PhaseTimer t(times_.neighborSearch);
    // A non-finite position throws on one rank only; every rank must leave the step together.
    agreeOnFailure(comm, [&] { neighbors_.build(p.position, cellSize, p.numOwned, p.globalId, withCandidates); });
  };
  auto owned = std::make_pair(0, p.numOwned);

  {  // 0. owner and ghosts for this step
    PhaseTimer t(times_.distribution);
    report.distribution = distributed_.redistribute();
    resizeScratch(p.size());
    owned = std::make_pair(0, p.numOwned);
    Kokkos::deep_copy(Kokkos::subview(startPosition_, owned, Kokkos::ALL), Kokkos::subview(p.position, owned, Kokkos::ALL));
  }
  const Halo& halo = distributed_.halo();
  {  // 1. explicit prediction, neighbours at r^k (two kernels: not worth the candidate lists)
    buildNeighbors(false);
    {
      PhaseTimer t(times_.operators);
      if (options_.kinematicViscosity > 0.0) {
        viscousAcceleration(neighbors_, parameters_.laplacianKernel, options_.kinematicViscosity, p.velocity, p.kind,
                            viscousAcceleration_);
      } else {
        Kokkos::deep_copy(viscousAcceleration_, 0.0);
      }
      predictVelocityAndPosition(dt, viscousAcceleration_, options_.gravityX, options_.gravityY, p.kind, p.velocity,
                                 p.position);
      if (hasBody_) movePrescribedBody(dt);
    }
    // 2. collisions at r*: the bins are from r^k, but the pair distances are read from the current
    // positions, and a Courant-limited step moves a particle far less than cellSize - alpha l0.
    if (parameters_.collisionEnabled) {
      {
        PhaseTimer t(times_.distribution);
        halo.refresh(p.position, p.velocity);
      }
      PhaseTimer t(times_.operators);
      const int local = applyCollisions(neighbors_, parameters_.collisionDistance * parameters_.spacing,
                                        parameters_.restitution, dt, p.kind, p.velocity, p.position, velocityChange_);
      report.collisions = static_cast<int>(globalSum(comm, static_cast<long long>(local)));
    }
    PhaseTimer t(times_.distribution);
    halo.refresh(p.position, p.velocity);
  }
  {  // 3. neighbours, number density and free surface at r*
    buildNeighbors(true);
    PhaseTimer t(times_.operators);
    computeNumberDensity(neighbors_, parameters_.numberDensityKernel.radius, p.numberDensity);
    const int surface = detectFreeSurface(Kokkos::subview(p.numberDensity, owned), Kokkos::subview(p.kind, owned),
                                          parameters_.numberDensityKernel.numberDensity,
                                          parameters_.freeSurfaceThreshold, Kokkos::subview(p.freeSurface, owned));
    report.freeSurfaceParticles = static_cast<int>(globalSum(comm, static_cast<long long>(surface)));
    poissonSource(method_.source, parameters_, dt, neighbors_, p.numberDensity, p.velocity, p.kind, work_, source_);
  }
  {
    PhaseTimer t(times_.distribution);
    halo.refresh(p.freeSurface);
  }
  {  // 4. the pressure Poisson equation
    {
      PhaseTimer t(times_.assembly);
      report.assembly = poisson_.assemble(neighbors_, p, halo, source_, parameters_, dt);
      if (options_.warmStart) poisson_.setInitialGuess(p.pressure);
      else poisson_.solution()->putScalar(0.0);
    }
    report.solve = solver_.solve(poisson_.matrix(), poisson_.rightHandSide(), poisson_.solution(), poisson_.coordinates());
    times_.preconditionerSetup += report.solve.setupSeconds;
    times_.solve += report.solve.solveSeconds;
    PhaseTimer t(times_.assembly);
    poisson_.scatterSolution(p.pressure);
  }
  {  // 5-6. pressure gradient and correction
    PhaseTimer t(times_.operators);
    pressureGradient(method_.gradient, parameters_.cmpsMinimum, neighbors_, parameters_.gradientKernel, parameters_.clampNegativePressure,
                     p.pressure, p.kind, work_, pressureMinimum_, pressureGradient_, &halo);
    correctVelocityAndPosition(dt, parameters_.density, pressureGradient_, p.kind, p.velocity, p.position);
  }
  {  // the ghosts of this step covered every neighbour only if nobody moved more than half the skin
    double largest = 0.0;
    const VectorView start = startPosition_, position = p.position;
    Kokkos::parallel_reduce(
        "trimps::LargestDisplacement", RangePolicy(0, p.numOwned),
        KOKKOS_LAMBDA(const int i, double& m) {
          const double dx = position(i, 0) - start(i, 0), dy = position(i, 1) - start(i, 1);
          const double d = std::sqrt(dx * dx + dy * dy);
          m = (d > m || d != d) ? d : m;  // a NaN displacement counts as too large
        },
        Kokkos::Max<double>(largest));
    report.largestDisplacement = globalMaximum(comm, largest);
    const double skin = distributed_.options().haloWidth - cellSize;
    if (!(report.largestDisplacement <= 0.5 * skin)) {
      std::ostringstream msg;
      msg << "a particle moved " << report.largestDisplacement << " m in one step, more than half the halo skin ("
          << 0.5 * skin << " m): reduce the time step or raise distribution/halo skin";
      throw std::runtime_error(msg.str());
    }
  }
  time_ += dt;
  return report;
}

void TimeStepper::movePrescribedBody(double dt) {
  const PaddleState now = body_.motion(time_), next = body_.motion(time_ + dt);
  const double shift = next.displacement - now.displacement;
  ParticleSet& p = particles_;
  for (int i = 0; i < p.numOwned; ++i) {
    if (!std::binary_search(body_.ids.begin(), body_.ids.end(), p.globalId(i))) continue;
    p.position(i, 0) += shift;
    p.velocity(i, 0) = next.velocity;
    p.velocity(i, 1) = 0.0;
  }
}

}  // namespace trimps
