//! \file DynamicStabilization.hpp
//! Dynamic stabilization DS, after Tsuruta, Khayyer & Gotoh (2013, Comput. Fluids 82, 158-164): a
//! pairwise correction that keeps particles from coming closer than a minimum distance, in place of
//! the collision model. The collision model removes most of the approach velocity of close pairs
//! (restitution 0.2): it dissipates. DS instead moves a close pair apart to the minimum distance
//! along its line of centres and gives the particles the velocity of that move, so it is
//! antisymmetric (momentum is conserved pair by pair) and acts only on pairs that are too close.
#pragma once

#include "trimps/neighbors/CellList.hpp"

namespace trimps {

//! For every fluid particle i and every neighbour j closer than `distance` [m] (at the current
//! positions), the overlap (distance - r_ij) is removed along e_ij = r_ij / r_ij: i moves by
//! -(distance - r_ij) e_ij / 2 when j is fluid (j moves the other half), by the whole overlap when j
//! is a wall or dummy particle (they do not move). The moves of all pairs are summed from the same
//! positions (Jacobi), so the result does not depend on the particle order; each fluid particle's
//! velocity changes by its move / dt. velocityChange and displacement receive the per-particle
//! changes (query particles); the positions and velocities of the owned fluid particles are
//! updated. Returns the number of pairs seen from this rank's query particles.
template <int Dim>
int applyDynamicStabilization(const CellList<Dim>& neighbors, double distance, double dt, const IntView& kind,
                              const VectorView<Dim>& velocity, const VectorView<Dim>& position,
                              const VectorView<Dim>& displacement);

}  // namespace trimps
