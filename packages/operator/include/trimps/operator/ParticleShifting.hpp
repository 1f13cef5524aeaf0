//! \file ParticleShifting.hpp
//! Particle shifting: fluid particles are moved a little down the gradient of the particle
//! concentration, so the arrangement stays near-uniform without a repulsive background pressure
//! (Lind, Xu, Stansby & Rogers 2012, J. Comput. Phys. 231, 1499-1523, with the diffusion coefficient
//! of Skillen et al. 2013, Comput. Methods Appl. Mech. Engrg. 265, 163-173), tangential to the free
//! surface as in the optimized shifting of Khayyer, Gotoh & Shimizu (2017, J. Comput. Phys. 332,
//! 236-256), with the velocity carried to the new position by a first-order Taylor expansion.
#pragma once

#include "trimps/neighbors/CellList.hpp"
#include "trimps/particles/LatticeConstants.hpp"

namespace trimps {

//! What the shift of one step did (over this rank's query particles).
struct ShiftReport {
  int shifted = 0;            //!< fluid particles moved
  double largestShift = 0.0;  //!< [m]
};

//! Shifts the fluid particles among the query particles of `neighbors`, reading the current
//! positions and velocities of every binned particle (ghosts must be current):
//!   grad C_i = (1/n0) sum_j (r_e / r^3) r_ij          (the gradient of n / n0 at r_i; all kinds)
//!   dr_i = -A l0 |u_i| dt grad C_i,                     |dr_i| capped at limit x l0,
//! and where particle i is near the free surface (it or a neighbour within the radius is flagged in
//! freeSurface: the rows whose neighbourhood reaches the empty space above) only the component
//! tangential to the surface is kept, the normal being the direction of -F_i (the auxiliary vector,
//! NumberDensity.hpp). The concentration there falls towards the surface because the space above is
//! empty, not because particles are crowded: a normal shift would carry fluid up to the surface
//! step after step (measured: a standing wave's column dilated by 1.5 % in 3.5 s).
//! Then u_i += (grad u)_i dr_i, with grad u from the difference form over the fluid neighbours
//! corrected by their moment matrix (exact for a linear velocity on any arrangement spanning the
//! plane, a one-sided one at the surface included; no correction where the fluid neighbours lie
//! along one line). Positions and velocities of the owned fluid particles are updated; shift
//! receives the moves.
//! The velocity update does not conserve momentum exactly: its error is second order in the shift.
template <int Dim>
ShiftReport shiftParticles(const CellList<Dim>& neighbors, const LatticeConstants& kernel, double spacing,
                           double coefficient, double limit, double dt, const IntView& kind, const IntView& freeSurface,
                           const VectorView<Dim>& velocity, const VectorView<Dim>& position,
                           const VectorView<Dim>& shift, const VectorView<Dim>& velocityChange);

}  // namespace trimps
