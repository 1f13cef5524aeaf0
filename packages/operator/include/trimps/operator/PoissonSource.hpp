//! \file PoissonSource.hpp
//! Right-hand sides of the pressure Poisson equation <lap p>_i = s_i (docs/methods.md, the step).
#pragma once

#include "trimps/neighbors/CellList.hpp"
#include "trimps/operator/MpsParameters.hpp"

namespace trimps {

//! MPS source, eq. (4): s_i = (rho / dt^2) (n0 - n*_i) / n0. Compressed regions (n* > n0) get
//! s < 0, a pressure maximum.
void sourceMPS(const ScalarView& numberDensity, const LatticeConstants& kernel, double density, double dt,
               const IntView& kind, const ScalarView& source);

//! Higher-order source of CMPS-HS, eq. (17) with the sign derived from (10), (11), (14)-(16):
//! Dn*_i/Dt = -sum_j (r_e/r^3)(r_ij . u*_ij) with r_ij = r_j - r_i, u_ij = u_j - u_i, and the
//! corrected velocity must cancel that compression, so
//!   s_i = +(rho / (n0 dt)) sum_{j != i} (r_e / r^3) (r_ij . u*_ij).
//! Approaching particles (r_ij . u_ij < 0) give s < 0: a pressure maximum, as it must be. The CMPS-HS paper
//! prints a leading minus, which with its own definitions would pull a compressed column together.
//! Sums over every neighbour inside the number-density radius (n counts all kinds).
template <int Dim>
void sourceHigherOrder(const CellList<Dim>& neighbors, const LatticeConstants& kernel, double density, double dt,
                       const VectorView<Dim>& velocity, const IntView& kind, const ScalarView& source);

//! The rate of change of the number density from the velocities, eq. (16) summed:
//! (Dn/Dt)_i = -sum_{j != i} (r_e / r^3) (r_ij . u_ij) over every neighbour inside the number-density
//! radius; positive while the neighbourhood compresses. Zero for dummy particles.
template <int Dim>
void numberDensityRate(const CellList<Dim>& neighbors, const LatticeConstants& kernel, const VectorView<Dim>& velocity,
                       const IntView& kind, const ScalarView& rate);

//! The error-compensating source ECS of Khayyer & Gotoh (2011, J. Comput. Phys. 230, 3093-3118),
//! added to the HS source (whose rho / (n0 dt) Dn/Dt it extends, with its sign):
//!   s_i -= (rho / (n0 dt)) [ |eps_i| (Dn/Dt)_i + |(Dn/Dt)_i| eps_i ],  eps_i = (n_i - n0) / n0,
//! with n and Dn/Dt at the start of the step (positions r^k, velocities u^k). The first term adds
//! last step's compression rate where the density is already off, the second the density error
//! itself where it is changing: both grow with the error they correct and vanish for an exact
//! incompressible state, so ECS cannot introduce a bias of its own.
//! With freeSurface given, surface particles get no ECS (poissonSource says why).
void addErrorCompensation(const LatticeConstants& kernel, double density, double dt,
                          const ScalarView& startNumberDensity, const ScalarView& startRate, const IntView& kind,
                          const ScalarView& source, const IntView& freeSurface = IntView(), bool skipWalls = false);

//! The source of the chosen model, with the optional mixed term: HS + gamma * MPS. With freeSurface
//! given, surface particles (freeSurface != 0) get no source: with the space potential they keep
//! their unknown, and their pressure is then the interpolation between the fluid below and p = 0 at
//! the free surface, their own volume left free as a Dirichlet particle's is. (Their deficit of n is
//! the empty side, which the MPS and mixed terms would read as expansion and pull p to zero; with
//! the HS source kept there, the standing wave lost 6.5 % of its amplitude per period against 3.3 %.)
//! With wallDivergenceOnly, wall particles get the HS source alone, whatever the model (Method::
//! wallDivergenceSource says why); addErrorCompensation's skipWalls is its ECS half.
template <int Dim>
void poissonSource(SourceModel model, const MpsParameters& parameters, double dt, const CellList<Dim>& neighbors,
                   const ScalarView& numberDensity, const VectorView<Dim>& velocity, const IntView& kind,
                   const ScalarView& work, const ScalarView& source, const IntView& freeSurface = IntView(),
                   bool wallDivergenceOnly = false);

}  // namespace trimps
