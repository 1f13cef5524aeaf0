//! \file Collision.hpp
//! Collision model (docs/methods.md step 2, Koshizuka 1998 style): fluid particles that approach another
//! particle closer than alpha l0 lose part of the approaching relative normal velocity.
#pragma once

#include "trimps/neighbors/CellList.hpp"

namespace trimps {

//! For each fluid particle i and each neighbour j closer than collisionRadius with
//! v_n = (u_j - u_i).e_ij < 0: a fluid j shares the impulse (du_i = (1+e)/2 v_n e_ij, and j gets
//! the opposite, so momentum is conserved pair by pair); a wall or dummy j is infinitely heavy
//! (du_i = (1+e) v_n e_ij). All changes are computed from the velocities before the model (Jacobi
//! style), so the result does not depend on particle order, then r_i += dt du_i.
//! Returns the number of colliding (i, j) pairs seen from fluid particles.
template <int Dim>
int applyCollisions(const CellList<Dim>& neighbors, double collisionRadius, double restitution, double dt,
                    const IntView& kind, const VectorView<Dim>& velocity, const VectorView<Dim>& position,
                    const VectorView<Dim>& velocityChange);

}  // namespace trimps
