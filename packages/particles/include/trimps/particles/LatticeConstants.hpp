//! \file LatticeConstants.hpp
//! The reference number density n0 and the Laplacian constant lambda of one radius of influence,
//! computed on an interior particle of the initial square or cubic lattice (docs/methods.md, Notation).
#pragma once

namespace trimps {

//! n0 = sum_j w(r_ij) and lambda = sum_j r_ij^2 w(r_ij) / sum_j w(r_ij) over a full neighbourhood,
//! and the two sums the enhanced schemes normalise by.
struct LatticeConstants {
  int dimension = 2;            //!< of the lattice: 2 (square) or 3 (cubic)
  double radius = 0.0;          //!< radius of influence r_e [m]
  double numberDensity = 0.0;   //!< n0 (dimensionless)
  double lambda = 0.0;          //!< lambda [m^2]
  double higherOrderSum = 0.0;  //!< sum_j r_e / r_ij^3 [1/m^2], the weight sum of the HL Laplacian
  //! |sum_j w(r_ij) e_ij| / n0 for a particle of the top layer of a flat lattice (the neighbours
  //! at or below it on the vertical axis): the auxiliary vector's size on a flat free surface.
  double flatSurfaceAsymmetry = 0.0;
};

//! Sums over the ideal square (dimension 2) or cubic (3) lattice of spacing l0 around one particle,
//! as a labelled Kokkos reduction. Throws std::invalid_argument for a dimension other than 2 or 3,
//! a non-positive spacing or a radius that holds no neighbour.
LatticeConstants computeLatticeConstants(int dimension, double spacing, double radius);

}  // namespace trimps
