//! \file ExplicitUpdate.hpp
//! The explicit parts of the fractional step (docs/methods.md steps 1 and 6): prediction with viscosity
//! and gravity, and the pressure correction. Only fluid particles move.
#pragma once

#include "trimps/particles/Types.hpp"

namespace trimps {

//! u* = u + dt (a_visc + g), r* = r + dt u* for fluid particles (step 1).
template <int Dim>
void predictVelocityAndPosition(double dt, const VectorView<Dim>& viscousAcceleration, const SpaceVector<Dim>& gravity,
                                const IntView& kind, const VectorView<Dim>& velocity, const VectorView<Dim>& position);

//! u' = -(dt/rho) <grad p>; u = u* + u'; r = r* + dt u' for fluid particles (step 6).
template <int Dim>
void correctVelocityAndPosition(double dt, double density, const VectorView<Dim>& pressureGradient, const IntView& kind,
                                const VectorView<Dim>& velocity, const VectorView<Dim>& position);

//! Largest particle speed over fluid particles, for the Courant condition and the progress line.
template <int Dim>
double maximumFluidSpeed(const VectorView<Dim>& velocity, const IntView& kind);

}  // namespace trimps
