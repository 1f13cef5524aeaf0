//! \file TimeStepper.cpp
#include "trimps/driver/TimeStepper.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "trimps/distribution/Collective.hpp"

#include "trimps/operator/Collision.hpp"
#include "trimps/operator/DynamicStabilization.hpp"
#include "trimps/operator/ExplicitUpdate.hpp"
#include "trimps/operator/GradientCorrection.hpp"
#include "trimps/operator/Laplacian.hpp"
#include "trimps/operator/NumberDensity.hpp"
#include "trimps/operator/ParticleShifting.hpp"
#include "trimps/operator/PoissonSource.hpp"
#include "trimps/operator/PressureGradient.hpp"

namespace trimps {

namespace {

//! One timed stretch of a phase: a Kokkos profiling region (seen by Kokkos Tools, e.g. the
//! space-time stack or a Caliper connector) named after it, and the seconds from construction to
//! destruction (after a fence) added to its total in PhaseTimes.
class ScopedPhase {
 public:
  ScopedPhase(const char* region, double& total) : total_(total), start_(std::chrono::steady_clock::now()) {
    Kokkos::Profiling::pushRegion(region);
  }
  ~ScopedPhase() {
    Kokkos::fence();
    Kokkos::Profiling::popRegion();
    total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  ScopedPhase(const ScopedPhase&) = delete;
  ScopedPhase& operator=(const ScopedPhase&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

template <int Dim>
TimeStepper<Dim>::TimeStepper(DistributedParticles<Dim>& particles, const MpsParameters& parameters,
                              const Method& method, const StepOptions& options, PressureSolver& solver)
    : distributed_(particles),
      particles_(particles.particles()),
      parameters_(parameters),
      method_(method),
      options_(options),
      solver_(solver),
      poisson_(particles.comm()) {
  resizeScratch(particles_.size());
}

template <int Dim>
SpaceVector<Dim> TimeStepper<Dim>::gravity() const {
  SpaceVector<Dim> g = SpaceVector<Dim>::zero();
  g[Dim - 1] = options_.gravity;
  return g;
}

template <int Dim>
void TimeStepper<Dim>::resizeScratch(int n) {
  if (static_cast<int>(source_.extent(0)) == n) return;
  auto vector = [n](const std::string& label) {
    return VectorView<Dim>(Kokkos::view_alloc(Kokkos::WithoutInitializing, label), n);
  };
  auto scalar = [n](const std::string& label) {
    return ScalarView(Kokkos::view_alloc(Kokkos::WithoutInitializing, label), n);
  };
  viscousAcceleration_ = vector("trimps::viscousAcceleration");
  velocityChange_ = vector("trimps::velocityChange");
  pressureGradient_ = vector("trimps::pressureGradient");
  startPosition_ = vector("trimps::startPosition");
  source_ = scalar("trimps::source");
  work_ = scalar("trimps::work");
  pressureMinimum_ = scalar("trimps::pressureMinimum");
  // Only the schemes that use them get these.
  const bool ecs = method_.errorCompensation;
  startNumberDensity_ = ecs ? scalar("trimps::startNumberDensity") : ScalarView();
  startRate_ = ecs ? scalar("trimps::startNumberDensityRate") : ScalarView();
  asymmetry_ = (method_.surfaceDetection == SurfaceDetection::Asymmetry || method_.spacePotential)
                   ? vector("trimps::auxiliaryVector")
                   : VectorView<Dim>();
  correction_ =
      method_.gradientCorrection
          ? SymmetricTensorView<Dim>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "trimps::correctiveMatrix"), n)
          : SymmetricTensorView<Dim>();
  displacement_ = (method_.shifting || method_.stabilizer == ParticleStabilizer::Dynamic)
                      ? vector("trimps::displacement")
                      : VectorView<Dim>();
}

template <int Dim>
void TimeStepper<Dim>::updateNumberDensity() {
  const ParticleSet<Dim>& p = particles_;
  agreeOnFailure(*distributed_.comm(),
                 [&] { neighbors_.build(p.position, parameters_.largestRadius(), p.numOwned, p.globalId); });
  computeNumberDensity(neighbors_, parameters_.numberDensityKernel.radius, p.numberDensity);
}

template <int Dim>
void TimeStepper<Dim>::buildNeighbors(bool withCandidates) {
  ScopedPhase t("trimps::neighbors", times_.neighborSearch);
  const ParticleSet<Dim>& p = particles_;
  // A non-finite position throws on one rank only; every rank must leave the step together.
  agreeOnFailure(*distributed_.comm(), [&] {
    neighbors_.build(p.position, parameters_.largestRadius(), p.numOwned, p.globalId, withCandidates);
  });
}

template <int Dim>
void TimeStepper<Dim>::redistribute(StepReport& report) {
  ScopedPhase t("trimps::distribution", times_.distribution);
  ParticleSet<Dim>& p = particles_;
  report.distribution = distributed_.redistribute();
  resizeScratch(p.size());
  const auto owned = std::make_pair(0, p.numOwned);
  Kokkos::deep_copy(Kokkos::subview(startPosition_, owned, Kokkos::ALL),
                    Kokkos::subview(p.position, owned, Kokkos::ALL));
}

template <int Dim>
void TimeStepper<Dim>::predict(double time, double dt) {
  ParticleSet<Dim>& p = particles_;
  // Neighbours at r^k serve the viscous term and the start-of-step state of ECS: two or three
  // kernels, not worth the candidate lists.
  buildNeighbors(false);
  {
    ScopedPhase t("trimps::operators", times_.operators);
    if (method_.errorCompensation) {  // n^k and (Dn/Dt)^k, before anything moves
      computeNumberDensity(neighbors_, parameters_.numberDensityKernel.radius, startNumberDensity_);
      numberDensityRate(neighbors_, parameters_.numberDensityKernel, p.velocity, p.kind, startRate_);
    }
    if (options_.kinematicViscosity > 0.0) {
      viscousAcceleration(neighbors_, parameters_.laplacianKernel, options_.kinematicViscosity, p.velocity, p.kind,
                          viscousAcceleration_);
    } else {
      Kokkos::deep_copy(viscousAcceleration_, 0.0);
    }
    predictVelocityAndPosition(dt, viscousAcceleration_, gravity(), p.kind, p.velocity, p.position);
    if (hasBody_) movePrescribedBody(time, dt);
  }
  ScopedPhase t("trimps::distribution", times_.distribution);
  distributed_.halo().refresh(p.position, p.velocity);
}

template <int Dim>
void TimeStepper<Dim>::collide(double dt, StepReport& report) {
  // Collisions at r*: the bins are from r^k, but the pair distances are read from the current
  // positions, and a Courant-limited step moves a particle far less than cellSize - alpha l0.
  if (method_.stabilizer != ParticleStabilizer::Collision) return;
  ParticleSet<Dim>& p = particles_;
  {
    ScopedPhase t("trimps::operators", times_.operators);
    const int local = applyCollisions(neighbors_, parameters_.collisionDistance * parameters_.spacing,
                                      parameters_.restitution, dt, p.kind, p.velocity, p.position, velocityChange_);
    report.stabilizedPairs = static_cast<int>(globalSum(*distributed_.comm(), static_cast<long long>(local)));
  }
  ScopedPhase t("trimps::distribution", times_.distribution);
  distributed_.halo().refresh(p.position, p.velocity);
}

template <int Dim>
void TimeStepper<Dim>::densityAndSurface(StepReport& report) {
  ParticleSet<Dim>& p = particles_;
  const auto owned = std::make_pair(0, p.numOwned);
  buildNeighbors(true);
  ScopedPhase t("trimps::operators", times_.operators);
  const auto& kernel = parameters_.numberDensityKernel;
  computeNumberDensity(neighbors_, kernel.radius, p.numberDensity);
  int surface = 0;
  if (method_.surfaceDetection == SurfaceDetection::Asymmetry) {
    auxiliaryVector(neighbors_, kernel, asymmetry_);
    surface = detectFreeSurfaceByAsymmetry(Kokkos::subview(p.numberDensity, owned), asymmetry_,
                                           Kokkos::subview(p.kind, owned), kernel, parameters_.freeSurfaceThreshold,
                                           parameters_.surfaceAsymmetryThreshold, parameters_.thinFilmThreshold,
                                           Kokkos::subview(p.freeSurface, owned));
  } else {
    surface =
        detectFreeSurface(Kokkos::subview(p.numberDensity, owned), Kokkos::subview(p.kind, owned), kernel.numberDensity,
                          parameters_.freeSurfaceThreshold, Kokkos::subview(p.freeSurface, owned));
  }
  report.freeSurfaceParticles = static_cast<int>(globalSum(*distributed_.comm(), static_cast<long long>(surface)));
  if (method_.spacePotential) {
    if (method_.surfaceDetection != SurfaceDetection::Asymmetry) auxiliaryVector(neighbors_, kernel, asymmetry_);
    markSpacePotential(asymmetry_, kernel, parameters_.surfaceAsymmetryThreshold,
                       Kokkos::subview(p.freeSurface, owned));
  }
}

template <int Dim>
void TimeStepper<Dim>::assemblePressureEquation(double dt, StepReport& report) {
  ParticleSet<Dim>& p = particles_;
  const Halo& halo = distributed_.halo();
  {
    ScopedPhase t("trimps::operators", times_.operators);
    const auto& kernel = parameters_.numberDensityKernel;
    // With the space potential, surface particles keep their unknown but get no source.
    const IntView surfaceRows = method_.spacePotential ? p.freeSurface : IntView();
    poissonSource(method_.source, parameters_, dt, neighbors_, p.numberDensity, p.velocity, p.kind, work_, source_,
                  surfaceRows, method_.wallDivergenceSource);
    if (method_.errorCompensation)
      addErrorCompensation(kernel, parameters_.density, dt, startNumberDensity_, startRate_, p.kind, source_,
                           surfaceRows, method_.wallDivergenceSource);
  }
  {
    ScopedPhase t("trimps::distribution", times_.distribution);
    halo.refresh(p.freeSurface);
  }
  ScopedPhase t("trimps::assembly", times_.assembly);
  PoissonScheme scheme;
  scheme.laplacian = method_.laplacian;
  report.assembly = poisson_.assemble(neighbors_, p, halo, source_, parameters_, dt, scheme);
  if (options_.warmStart) poisson_.setInitialGuess(p.pressure);
  else poisson_.solution()->putScalar(0.0);
}

template <int Dim>
void TimeStepper<Dim>::solvePressure(StepReport& report) {
  report.solve =
      solver_.solve(poisson_.matrix(), poisson_.rightHandSide(), poisson_.solution(), poisson_.coordinates());
  times_.preconditionerSetup += report.solve.setupSeconds;
  times_.solve += report.solve.solveSeconds;
  ScopedPhase t("trimps::assembly", times_.assembly);
  poisson_.scatterSolution(particles_.pressure);
}

template <int Dim>
void TimeStepper<Dim>::correct(double dt) {
  ScopedPhase t("trimps::operators", times_.operators);
  ParticleSet<Dim>& p = particles_;
  SymmetricTensorView<Dim> correction;
  if (method_.gradientCorrection) {
    correctiveMatrix(neighbors_, parameters_.gradientKernel, parameters_.correctionDeterminantFloor, p.kind,
                     correction_);
    correction = correction_;
  }
  pressureGradient(method_.gradient, parameters_.cmpsMinimum, neighbors_, parameters_.gradientKernel,
                   parameters_.clampNegativePressure, p.pressure, p.kind, work_, pressureMinimum_, pressureGradient_,
                   &distributed_.halo(), correction);
  correctVelocityAndPosition(dt, parameters_.density, pressureGradient_, p.kind, p.velocity, p.position);
}

template <int Dim>
void TimeStepper<Dim>::regularize(double dt, StepReport& report) {
  const bool stabilize = method_.stabilizer == ParticleStabilizer::Dynamic;
  if (!stabilize && !method_.shifting) return;
  ParticleSet<Dim>& p = particles_;
  const Halo& halo = distributed_.halo();
  const Comm& comm = *distributed_.comm();
  // Both read the corrected positions of the neighbours, ghosts included: refresh them first (and
  // again between the two, which move particles), so the answer does not depend on the rank count.
  // The step's neighbour list still serves: it was built at r*, and its candidates reach cellSize.
  if (stabilize) {
    {
      ScopedPhase t("trimps::distribution", times_.distribution);
      halo.refresh(p.position, p.velocity);
    }
    ScopedPhase t("trimps::operators", times_.operators);
    const int local = applyDynamicStabilization(neighbors_, parameters_.stabilizationDistance * parameters_.spacing, dt,
                                                p.kind, p.velocity, p.position, displacement_);
    report.stabilizedPairs = static_cast<int>(globalSum(comm, static_cast<long long>(local)));
  }
  if (method_.shifting) {
    {
      ScopedPhase t("trimps::distribution", times_.distribution);
      halo.refresh(p.position, p.velocity);
    }
    ScopedPhase t("trimps::operators", times_.operators);
    const ShiftReport shift = shiftParticles(neighbors_, parameters_.numberDensityKernel, parameters_.spacing,
                                             parameters_.shiftingCoefficient, parameters_.shiftingLimit, dt, p.kind,
                                             p.freeSurface, p.velocity, p.position, displacement_, velocityChange_);
    report.shiftedParticles = static_cast<int>(globalSum(comm, static_cast<long long>(shift.shifted)));
    report.largestShift = globalMaximum(comm, shift.largestShift);
  }
}

template <int Dim>
void TimeStepper<Dim>::check(StepReport& report) {
  checkDisplacement(report);
  measureEnergy(report);
}

template <int Dim>
void TimeStepper<Dim>::checkDisplacement(StepReport& report) {
  // The ghosts of this step covered every neighbour only if nobody moved more than half the skin.
  ParticleSet<Dim>& p = particles_;
  double largest = 0.0;
  const VectorView<Dim> start = startPosition_, position = p.position;
  Kokkos::parallel_reduce(
      "trimps::LargestDisplacement", RangePolicy(0, p.numOwned),
      KOKKOS_LAMBDA(const int i, double& m) {
        SpaceVector<Dim> moved;
        for (int k = 0; k < Dim; ++k) moved[k] = position(i, k) - start(i, k);
        const double d = std::sqrt(squaredNorm(moved));
        m = (d > m || d != d) ? d : m;  // a NaN displacement counts as too large
      },
      Kokkos::Max<double>(largest));
  report.largestDisplacement = globalMaximum(*distributed_.comm(), largest);
  const double skin = distributed_.options().haloWidth - parameters_.largestRadius();
  if (!(report.largestDisplacement <= 0.5 * skin)) {
    std::ostringstream msg;
    msg << "a particle moved " << report.largestDisplacement << " m in one step, more than half the halo skin ("
        << 0.5 * skin << " m): reduce the time step or raise distribution/halo skin";
    throw std::runtime_error(msg.str());
  }
}

template <int Dim>
void TimeStepper<Dim>::measureEnergy(StepReport& report) {
  const ParticleSet<Dim>& p = particles_;
  const VectorView<Dim> position = p.position, velocity = p.velocity;
  const IntView kind = p.kind;
  const SpaceVector<Dim> g = gravity();
  double twiceKinetic = 0.0, height = 0.0;
  Kokkos::parallel_reduce(
      "trimps::FluidEnergy", RangePolicy(0, p.numOwned),
      KOKKOS_LAMBDA(const int i, double& k, double& h) {
        if (!isFluid(kind(i))) return;
        k += squaredNorm(vectorAt(velocity, i));
        double work = g[0] * position(i, 0);  // g . r
        for (int d = 1; d < Dim; ++d) work += g[d] * position(i, d);
        h -= work;
      },
      twiceKinetic, height);
  // A particle's mass: rho l0^2 per unit width in 2D, rho l0^3 in 3D.
  double mass = parameters_.density;
  for (int d = 0; d < Dim; ++d) mass *= parameters_.spacing;
  report.kineticEnergy = 0.5 * mass * globalSum(*distributed_.comm(), twiceKinetic);
  report.potentialEnergy = mass * globalSum(*distributed_.comm(), height);
}

template <int Dim>
StepReport TimeStepper<Dim>::advance(double time, double dt) {
  StepReport report;
  report.dt = dt;
  redistribute(report);                  // owners and ghosts for this step (r^k, u^k)
  predict(time, dt);                     // u*, r*: viscosity, gravity, a moving wall
  collide(dt, report);                   // the collision stabilizer at r*
  densityAndSurface(report);             // neighbours at r*, n*, free surface (and space potential)
  assemblePressureEquation(dt, report);  // source (MPS or HS, + ECS), matrix (standard or HL)
  solvePressure(report);                 // CG + AMG; ghost pressures through the matrix's importer
  correct(dt);                           // grad p at r*, u = u* - dt/rho grad p, r = r* + dt u'
  regularize(dt, report);                // DS and shifting at the corrected positions
  check(report);                         // displacement within the halo skin; the fluid's energy
  return report;
}

template <int Dim>
void TimeStepper<Dim>::setPrescribedBody(PrescribedBody body) {
  bodyIds_ = GlobalIdView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "trimps::bodyIds"), body.ids.size());
  const auto host = Kokkos::create_mirror_view(bodyIds_);
  for (size_t k = 0; k < body.ids.size(); ++k) host(k) = body.ids[k];
  Kokkos::deep_copy(bodyIds_, host);
  motion_ = std::move(body.motion);
  hasBody_ = true;
}

template <int Dim>
void TimeStepper<Dim>::movePrescribedBody(double time, double dt) {
  const PaddleState now = motion_(time), next = motion_(time + dt);
  const double shift = next.displacement - now.displacement, speed = next.velocity;
  const GlobalIdView ids = bodyIds_, globalId = particles_.globalId;
  const VectorView<Dim> position = particles_.position, velocity = particles_.velocity;
  const int count = static_cast<int>(ids.extent(0));
  Kokkos::parallel_for(
      "trimps::MovePrescribedBody", RangePolicy(0, particles_.numOwned), KOKKOS_LAMBDA(const int i) {
        // Binary search of the sorted body ids: is particle i part of the body?
        const long long id = globalId(i);
        int lo = 0, hi = count;
        while (lo < hi) {
          const int mid = (lo + hi) / 2;
          if (ids(mid) < id) lo = mid + 1;
          else hi = mid;
        }
        if (lo == count || ids(lo) != id) return;
        position(i, 0) += shift;
        velocity(i, 0) = speed;
        for (int d = 1; d < Dim; ++d) velocity(i, d) = 0.0;
      });
}

template class TimeStepper<2>;
template class TimeStepper<3>;

}  // namespace trimps
