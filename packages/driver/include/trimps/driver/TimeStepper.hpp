//! \file TimeStepper.hpp
//! One semi-implicit MPS time step (METHOD.md "One time step"), with the time spent per phase.
#pragma once

#include <functional>
#include <vector>

#include "trimps/distribution/DistributedParticles.hpp"
#include "trimps/driver/Wavemaker.hpp"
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
  double output = 0.0;     //!< filled in by the driver
};

//! What one step did.
struct StepReport {
  double dt = 0.0;
  int collisions = 0;
  int freeSurfaceParticles = 0;
  RedistributionReport distribution;
  double largestDisplacement = 0.0;  //!< [m], over all particles
  AssemblyReport assembly;
  SolveReport solve;
};

//! Body forces and solver options of the step.
struct StepOptions {
  double gravityX = 0.0;
  double gravityY = -9.81;
  double kinematicViscosity = 1.0e-6;
  bool warmStart = true;
};

//! Particles (by sorted global id) that move with a prescribed horizontal motion: a paddle.
struct PrescribedBody {
  std::vector<long long> ids;
  std::function<PaddleState(double)> motion;  //!< displacement from the rest position and velocity at t
};

class TimeStepper {
 public:
  //! Keeps references to particles and solver, which must outlive the stepper.
  TimeStepper(DistributedParticles& particles, const MpsParameters& parameters, const Method& method,
              const StepOptions& options, PressureSolver& solver);

  //! Collective. Advances the particles by dt:
  //!   0. redistribute: rebalance if needed, migrate, rebuild ghosts (ghosts hold r, u of step k)
  //!   1. u* = u + dt (nu lap u + g), r* = r + dt u*        (neighbours at r)  -> refresh r*, u*
  //!   2. collisions at r*                                                      -> refresh r*, u*
  //!   3. neighbours at r*, n*, free surface (Dirichlet set)                    -> refresh surface flag
  //!   4. PPE source (MPS or HS), matrix, CG + AMG solve for p      -> ghost p by the matrix importer
  //!   5. grad p (MPS or CMPS) at r*, 6. u = u* - dt/rho grad p, r = r* + dt u'.
  //! Kernels compute the owned particles; the refreshes are the only places ghosts change.
  //! A solve that does not converge is reported in StepReport, not thrown: the caller applies the
  //! failure policy. Throws std::runtime_error on every rank when a particle moved more than half
  //! the halo skin (its ghosts would have missed neighbours). The number density field left in the
  //! particles is n* of this step.
  StepReport advance(double dt);

  //! Number density of the owned particles at the current positions (for the initial snapshot).
  void updateNumberDensity();

  //! From now on, the body's particles move with its motion: in each step's prediction they are
  //! placed at rest + x(t + dt) with velocity (v(t + dt), 0), so the PPE, its HS source and the
  //! collisions see the moving wall. Time starts at 0 with the first step.
  void setPrescribedBody(PrescribedBody body) { body_ = std::move(body); hasBody_ = true; }

  const PhaseTimes& phaseTimes() const { return times_; }
  PhaseTimes& phaseTimes() { return times_; }

 private:
  //! Reallocates the per-particle scratch views when the local particle count changed.
  void resizeScratch(int n);
  //! Moves the owned particles of the prescribed body from time_ to time_ + dt (host loop).
  void movePrescribedBody(double dt);

  DistributedParticles& distributed_;
  ParticleSet& particles_;
  MpsParameters parameters_;
  Method method_;
  StepOptions options_;
  PressureSolver& solver_;
  CellList neighbors_;
  PoissonSystem poisson_;
  VectorView viscousAcceleration_, velocityChange_, pressureGradient_;
  ScalarView source_, work_, pressureMinimum_;
  VectorView startPosition_;
  PhaseTimes times_;
  double time_ = 0.0;
  PrescribedBody body_;
  bool hasBody_ = false;
};

}  // namespace trimps
