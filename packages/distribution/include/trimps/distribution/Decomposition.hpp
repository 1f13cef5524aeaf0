//! \file Decomposition.hpp
//! Which rank owns which part of space: one axis-aligned box per rank, the boxes tiling the plane
//! (2D) or space (3D), computed by Zoltan2's multi-jagged partitioner from weighted particle
//! coordinates.
#pragma once

#include <vector>

#include "trimps/distribution/Collective.hpp"
#include "trimps/particles/ParticleSet.hpp"

namespace trimps {

//! A half-open box [lower, upper) per axis; boxes on the outside of the partition reach to
//! +-infinity, so every point of space has exactly one owner. Three axes whatever the dimension:
//! a 2D box spans the whole z axis, and a 2D point is (x, y, 0).
struct Box {
  static constexpr int axes = 3;
  double lower[axes];
  double upper[axes];
  //! point: three coordinates.
  bool contains(const double* point) const;
  //! Euclidean distance from point (three coordinates) to the box (0 inside).
  double distance(const double* point) const;
  //! Euclidean distance between the closest points of the two boxes (0 when they touch).
  double distance(const Box& other) const;
};

//! Computational weight of a particle of each kind, for the load balance: fluid and wall particles
//! carry a PPE unknown and the pressure gradient; dummy particles only take part in the neighbour
//! search and the number density.
struct ParticleWeights {
  double fluid = 1.0;
  double wall = 1.0;
  double dummy = 0.5;
  double of(int kind) const;
};

class Decomposition {
 public:
  //! One rank: the whole of space.
  Decomposition();
  //! The given boxes, box r belonging to rank r (a decomposition restored from a checkpoint).
  explicit Decomposition(std::vector<Box> boxes);

  //! Collective: partitions the owned particles of every rank into comm.getSize() boxes of about
  //! equal total weight (Zoltan2 multi-jagged, boxes kept). Deterministic for a given input and
  //! rank count. Box r belongs to rank r.
  template <int Dim>
  static Decomposition partition(const ParticleSet<Dim>& particles, const ParticleWeights& weights, const Comm& comm);

  //! The rank whose box holds the point; the box of likely (e.g. the current owner) is tried first.
  template <int Dim>
  int ownerOf(const SpaceVector<Dim>& point, int likely = 0) const;
  const std::vector<Box>& boxes() const { return boxes_; }
  int numRanks() const { return static_cast<int>(boxes_.size()); }

 private:
  std::vector<Box> boxes_;
};

//! Collective: max over ranks of the owned weight, divided by the mean (1 is perfect balance).
template <int Dim>
double loadImbalance(const ParticleSet<Dim>& particles, const ParticleWeights& weights, const Comm& comm);

}  // namespace trimps
