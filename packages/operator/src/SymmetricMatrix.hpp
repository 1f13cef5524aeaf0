//! \file SymmetricMatrix.hpp
//! The determinant and inverse of a small symmetric matrix in a kernel (the corrective matrix of
//! the gradient correction, the moment matrix of the shifting's velocity correction), stored as
//! the upper triangle of SymmetricTensorView (symmetricIndex).
#pragma once

#include "trimps/particles/Types.hpp"

namespace trimps {

template <int Dim>
struct SymmetricMatrix {
  double entry[symmetricComponents<Dim>];
  KOKKOS_INLINE_FUNCTION double operator()(int a, int b) const { return entry[symmetricIndex<Dim>(a, b)]; }
  KOKKOS_INLINE_FUNCTION double& operator()(int a, int b) { return entry[symmetricIndex<Dim>(a, b)]; }
  KOKKOS_INLINE_FUNCTION static SymmetricMatrix zero() {
    SymmetricMatrix m{};
    for (int k = 0; k < symmetricComponents<Dim>; ++k) m.entry[k] = 0.0;
    return m;
  }
};

//! The cofactors of m: its inverse times its determinant (the adjugate, symmetric as m is).
KOKKOS_INLINE_FUNCTION SymmetricMatrix<2> cofactors(const SymmetricMatrix<2>& m) {
  SymmetricMatrix<2> c;
  c(0, 0) = m(1, 1);
  c(0, 1) = -m(0, 1);
  c(1, 1) = m(0, 0);
  return c;
}

KOKKOS_INLINE_FUNCTION SymmetricMatrix<3> cofactors(const SymmetricMatrix<3>& m) {
  SymmetricMatrix<3> c;
  c(0, 0) = m(1, 1) * m(2, 2) - m(1, 2) * m(1, 2);
  c(0, 1) = m(0, 2) * m(1, 2) - m(0, 1) * m(2, 2);
  c(0, 2) = m(0, 1) * m(1, 2) - m(0, 2) * m(1, 1);
  c(1, 1) = m(0, 0) * m(2, 2) - m(0, 2) * m(0, 2);
  c(1, 2) = m(0, 1) * m(0, 2) - m(0, 0) * m(1, 2);
  c(2, 2) = m(0, 0) * m(1, 1) - m(0, 1) * m(0, 1);
  return c;
}

KOKKOS_INLINE_FUNCTION double determinant(const SymmetricMatrix<2>& m) { return m(0, 0) * m(1, 1) - m(0, 1) * m(0, 1); }

KOKKOS_INLINE_FUNCTION double determinant(const SymmetricMatrix<3>& m) {
  const SymmetricMatrix<3> c = cofactors(m);
  return m(0, 0) * c(0, 0) + m(0, 1) * c(0, 1) + m(0, 2) * c(0, 2);
}

//! m^{-1} given det = determinant(m) != 0.
template <int Dim>
KOKKOS_INLINE_FUNCTION SymmetricMatrix<Dim> inverse(const SymmetricMatrix<Dim>& m, double det) {
  SymmetricMatrix<Dim> c = cofactors(m);
  for (int k = 0; k < symmetricComponents<Dim>; ++k) c.entry[k] /= det;
  return c;
}

//! trace(m) / Dim raised to the power Dim: the determinant of the isotropic matrix of the same
//! trace, the scale a determinant is judged against.
template <int Dim>
KOKKOS_INLINE_FUNCTION double isotropicDeterminant(const SymmetricMatrix<Dim>& m) {
  double trace = m(0, 0);
  for (int d = 1; d < Dim; ++d) trace += m(d, d);
  double product = 1.0;
  for (int d = 0; d < Dim; ++d) product *= trace / Dim;
  return product;
}

}  // namespace trimps
