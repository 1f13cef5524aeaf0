//! \file ExplicitUpdate.hpp
//! The explicit parts of the fractional step (docs/methods.md steps 1 and 6): prediction with viscosity
//! and gravity, and the pressure correction. Only fluid particles move.
#pragma once

#include "trimps/particles/Types.hpp"

namespace trimps {

//! u* = u + dt (a_visc + g), r* = r + dt u* for fluid particles (step 1).
void predictVelocityAndPosition(double dt, const VectorView& viscousAcceleration, double gravityX, double gravityY,
                                const IntView& kind, const VectorView& velocity, const VectorView& position);

//! u' = -(dt/rho) <grad p>; u = u* + u'; r = r* + dt u' for fluid particles (step 6).
void correctVelocityAndPosition(double dt, double density, const VectorView& pressureGradient, const IntView& kind,
                                const VectorView& velocity, const VectorView& position);

//! Largest particle speed over fluid particles, for the Courant condition and the progress line.
double maximumFluidSpeed(const VectorView& velocity, const IntView& kind);

}  // namespace trimps
