//! \file TimeStepper.hpp
//! One semi-implicit MPS time step (docs/methods.md "One time step"), with the time spent per phase.
#pragma once

#include <functional>
#include <vector>

#include "trimps/case/Wavemaker.hpp"
#include "trimps/distribution/DistributedParticles.hpp"
#include "trimps/neighbors/CellList.hpp"
#include "trimps/operator/MpsParameters.hpp"
#include "trimps/operator/PoissonMatrix.hpp"
#include "trimps/particles/ParticleSet.hpp"
#include "trimps/solver/PressureSolver.hpp"

namespace trimps {

//! Wall-clock seconds spent in each phase, accumulated over the steps.
struct PhaseTimes {
  double distribution = 0.0;  //!< rebalancing, migration, ghost construction and ghost refreshes
  double neighborSearch = 0.0;
  double operators = 0.0;  //!< every explicit kernel: viscosity, collision, n*, source, gradient
  double assembly = 0.0;   //!< PPE matrix, right-hand side, isolated clusters
  double preconditionerSetup = 0.0;
  double solve = 0.0;
  double output = 0.0;  //!< filled in by the driver
};

//! What one step did.
struct StepReport {
  double dt = 0.0;
  int stabilizedPairs = 0;  //!< pairs the stabilizer acted on (collisions or DS)
  int shiftedParticles = 0;
  double largestShift = 0.0;  //!< [m]
  int freeSurfaceParticles = 0;
  double kineticEnergy = 0.0;    //!< of the fluid at the end of the step, per unit width in 2D [J/m], in 3D [J]
  double potentialEnergy = 0.0;  //!< of the fluid, -sum m g . r (per unit width in 2D)
  RedistributionReport distribution;
  double largestDisplacement = 0.0;  //!< [m], over all particles
  AssemblyReport assembly;
  SolveReport solve;
};

//! Body forces and solver options of the step.
struct StepOptions {
  double gravity = -9.81;  //!< [m/s^2], along the vertical axis (y in 2D, z in 3D)
  double kinematicViscosity = 1.0e-6;
  bool warmStart = true;
};

//! Particles (by sorted global id) that move with a prescribed horizontal motion: a paddle.
struct PrescribedBody {
  std::vector<long long> ids;
  std::function<PaddleState(double)> motion;  //!< displacement from the rest position and velocity at t
};

//! Compiled for Dim = 2 and 3.
template <int Dim>
class TimeStepper {
 public:
  //! Keeps references to particles and solver, which must outlive the stepper.
  TimeStepper(DistributedParticles<Dim>& particles, const MpsParameters& parameters, const Method& method,
              const StepOptions& options, PressureSolver& solver);

  //! Collective. Advances the particles from `time` to `time + dt` (the caller owns the time), in
  //! named phases, each a member function below and a Kokkos profiling region per timed part:
  //!   redistribute: rebalance if needed, migrate, rebuild ghosts (ghosts hold r, u of step k)
  //!   predict: [ECS: n^k, Dn/Dt^k] u* = u + dt (nu lap u + g), r* = r + dt u* (neighbours at r),
  //!            a prescribed body moved to its place at time + dt           -> refresh r*, u*
  //!   collide: the collision stabilizer at r* (when the method has it)     -> refresh r*, u*
  //!   densityAndSurface: neighbours at r*, n*, free surface (the Dirichlet set), space potential
  //!   assemblePressureEquation: source (MPS or HS, + ECS) -> refresh surface flag; matrix
  //!            (standard or HL Laplacian)
  //!   solvePressure: CG + AMG for p                               -> ghost p by the matrix importer
  //!   correct: grad p (MPS, CMPS or difference; GC) at r*, u = u* - dt/rho grad p, r = r* + dt u'
  //!   regularize: -> refresh r, u; DS; -> refresh r, u; shifting (each when the method has it)
  //!   check: no particle moved more than half the halo skin; the fluid's energy.
  //! Kernels compute the owned particles; the refreshes are the only places ghosts change.
  //! A solve that does not converge is reported in StepReport, not thrown: the caller applies the
  //! failure policy. Throws std::runtime_error on every rank when a particle moved more than half
  //! the halo skin (its ghosts would have missed neighbours). The number density field left in the
  //! particles is n* of this step.
  StepReport advance(double time, double dt);

  //! Number density of the owned particles at the current positions (for the initial snapshot).
  void updateNumberDensity();

  //! From now on, the body's particles move with its motion: in each step's prediction they are
  //! placed at rest + x(t + dt) with velocity (v(t + dt), 0), so the PPE, its HS source and the
  //! collisions see the moving wall. body.ids must be sorted.
  void setPrescribedBody(PrescribedBody body);

  const PhaseTimes& phaseTimes() const { return times_; }
  PhaseTimes& phaseTimes() { return times_; }

 private:
  //! The gravity vector: options' gravity on the vertical axis.
  SpaceVector<Dim> gravity() const;
  //! Reallocates the per-particle scratch views when the local particle count changed.
  void resizeScratch(int n);
  //! The phases of advance(), in order.
  void redistribute(StepReport& report);
  void predict(double time, double dt);
  void collide(double dt, StepReport& report);
  void densityAndSurface(StepReport& report);
  void assemblePressureEquation(double dt, StepReport& report);
  void solvePressure(StepReport& report);
  void correct(double dt);
  void regularize(double dt, StepReport& report);
  void check(StepReport& report);
  //! Throws on every rank when a particle moved more than half the halo skin in this step.
  void checkDisplacement(StepReport& report);
  //! Kinetic and potential energy of the fluid into the report (a diagnostic: waves, conservation).
  void measureEnergy(StepReport& report);
  //! Neighbours at the current positions (cell size: the largest radius), agreed on failure.
  void buildNeighbors(bool withCandidates);
  //! Moves the owned particles of the prescribed body from time to time + dt (a kernel).
  void movePrescribedBody(double time, double dt);

  DistributedParticles<Dim>& distributed_;
  ParticleSet<Dim>& particles_;
  MpsParameters parameters_;
  Method method_;
  StepOptions options_;
  PressureSolver& solver_;
  CellList<Dim> neighbors_;
  PoissonSystem poisson_;
  VectorView<Dim> viscousAcceleration_, velocityChange_, pressureGradient_;
  ScalarView source_, work_, pressureMinimum_;
  VectorView<Dim> startPosition_;
  ScalarView startNumberDensity_, startRate_;  // ECS: n^k and (Dn/Dt)^k
  VectorView<Dim> asymmetry_;                  // asymmetry surface detection: the auxiliary vector
  SymmetricTensorView<Dim> correction_;        // GC: the corrective matrix
  VectorView<Dim> displacement_;               // DS and shifting: this step's moves
  PhaseTimes times_;
  GlobalIdView bodyIds_;                       // the prescribed body's sorted global ids
  std::function<PaddleState(double)> motion_;  // and its motion
  bool hasBody_ = false;
};

}  // namespace trimps
