//! \file PoissonMatrix.hpp
//! The pressure Poisson equation as a Tpetra linear system (docs/methods.md step 4).
//!
//! Unknowns are the fluid and wall particles. Rows are this rank's owned unknowns in local particle
//! order; a particle's global row index is its global id minus the number of dummy particles with a
//! smaller id (0..N-1 without gaps, and fixed for the whole run wherever the particle is owned: a
//! preconditioner of an earlier step stays valid after migration). The row map object is kept
//! while no particle changes owner. The column map is the owned unknowns, then
//! every ghost unknown in local particle order, and its importer (built from the known ghost owners) is also
//! what brings the solved pressure to the ghosts. Free-surface particles keep their row, as a
//! Dirichlet row. Rows are the Laplacian model multiplied by -1, which makes the matrix symmetric
//! positive definite:
//!   A_ii = c sum_j K_ij + rho alpha / dt^2,  A_ij = -c K_ij (j not Dirichlet),  b_i = -s_i,
//! over the pressure-carrying neighbours j within the Laplacian radius: the standard model has
//! K = w, c = 2d / (lambda n0); the higher-order Laplacian HL (Khayyer & Gotoh 2010) K = r_e / r^3,
//! c = c_HL / n0. A Dirichlet particle (p = 0) has the row c (sum of K over the lattice) p_i = 0 and
//! no entry in other rows (its p_j = 0 adds nothing to their right-hand side), so symmetry is kept.
#pragma once
#include <vector>

#include "trimps/distribution/Halo.hpp"
#include "trimps/neighbors/CellList.hpp"
#include "trimps/operator/MpsParameters.hpp"
#include "trimps/operator/NumberDensity.hpp"
#include "trimps/operator/TpetraTypes.hpp"
#include "trimps/particles/ParticleSet.hpp"

namespace trimps {

//! What one assembly found (global counts).
struct AssemblyReport {
  long long dirichletUnknowns = 0;  //!< free-surface and isolated particles with p = 0
  long long isolatedParticles = 0;  //!< unknowns in clusters with no Dirichlet particle
  long long isolatedClusters = 0;   //!< number of such clusters
  long long globalNonzeros = 0;
  int clusterRounds = 0;  //!< label exchanges the isolated-cluster search needed
};

//! The choices of the PPE's left-hand side.
struct PoissonScheme {
  LaplacianModel laplacian = LaplacianModel::Standard;
};

class PoissonSystem {
 public:
  PoissonSystem() = default;
  explicit PoissonSystem(Teuchos::RCP<const Comm> comm) : comm_(comm) {}

  //! Collective. Builds maps, A, b and the MueLu coordinates for the current particles: owned
  //! particles first, then ghosts whose kind and free-surface flag are current; halo gives the
  //! ghosts' owners and brings their row numbers. neighbors: built on particles.position with the
  //! owned particles as queries.
  //!
  //! Dirichlet unknowns are the free-surface particles plus, unless artificial compressibility
  //! grounds every row, every particle of a cluster that has no Dirichlet particle within the
  //! Laplacian radius of any of its members (a splash droplet in free flight): without this the
  //! operator is singular. Such particles get p = 0, which is the pressure of a free droplet;
  //! the report counts them. Clusters that span ranks are found by exchanging cluster labels
  //! through the column importer until no rank's labels change.
  //! scheme.laplacian: the standard model (c = 2d / (lambda n0), K = w) or HL (c from the parameters
  //! over n0, K = r_e / r^3). particles.freeSurface: surfaceDirichlet (1) rows are Dirichlet p = 0;
  //! surfaceSpacePotential (2) rows keep their unknown and get the space potential of their empty
  //! side (markSpacePotential, NumberDensity.hpp): c |sum_j K_ij r_ij| / (l0 / 2) on the diagonal, the
  //! virtual particles there carrying the pressure that falls linearly to 0 at the free surface half
  //! a spacing out. Such a row grounds its cluster as a Dirichlet neighbour would.
  //! Compiled for Dim = 2 and 3; the coordinates have Dim columns.
  template <int Dim>
  AssemblyReport assemble(const CellList<Dim>& neighbors, const ParticleSet<Dim>& particles, const Halo& halo,
                          const ScalarView& source, const MpsParameters& parameters, double dt,
                          const PoissonScheme& scheme = PoissonScheme());

  //! Copies the particle pressures of the owned unknowns into the solution vector (warm start);
  //! Dirichlet rows start at their value, 0.
  void setInitialGuess(const ScalarView& pressure);

  //! Writes the solution into the pressure of every local particle, owned and ghost (ghost values
  //! through the matrix's column importer): unknowns get their solved value (exactly 0 on
  //! Dirichlet rows), dummy particles 0.
  void scatterSolution(const ScalarView& pressure) const;

  Teuchos::RCP<CrsMatrix> matrix() const { return matrix_; }
  Teuchos::RCP<Vector> rightHandSide() const { return rightHandSide_; }
  Teuchos::RCP<Vector> solution() const { return solution_; }
  Teuchos::RCP<MultiVector> coordinates() const { return coordinates_; }
  Teuchos::RCP<const Map> rowMap() const { return rowMap_; }
  long long numUnknowns() const { return numUnknowns_; }
  //! Per local particle: 1 where the last assembly fixed p = 0.
  const IntView& dirichlet() const { return dirichlet_; }
  //! Per local particle: its local row (owned) or column (ghost) index, or -1 for dummy particles.
  const IntView& unknownOfParticle() const { return unknownOfParticle_; }

 private:
  template <int Dim>
  void updateParticlesWithoutUnknown(const ParticleSet<Dim>& particles);
  template <int Dim>
  void numberUnknowns(const ParticleSet<Dim>& particles, const Halo& halo);
  template <int Dim>
  void markIsolatedClusters(const CellList<Dim>& neighbors, const ParticleSet<Dim>& particles, double radius,
                            AssemblyReport& report);

  Teuchos::RCP<const Comm> comm_;
  long long numUnknowns_ = 0;
  int numRows_ = 0;     // owned unknowns
  int numColumns_ = 0;  // owned then ghost unknowns
  IntView unknownOfParticle_;
  IntView particleOfUnknown_;  // per local row or column
  IntView dirichlet_;
  std::vector<long long> withoutUnknown_;  // sorted global ids of the dummies, on every rank
  std::vector<GlobalOrdinal> rowIds_;      // of rowMap_
  Teuchos::RCP<const Map> rowMap_, columnMap_;
  Teuchos::RCP<const Import> importer_;
  Teuchos::RCP<CrsMatrix> matrix_;
  Teuchos::RCP<Vector> rightHandSide_;
  Teuchos::RCP<Vector> solution_;
  Teuchos::RCP<MultiVector> coordinates_;
};

}  // namespace trimps
