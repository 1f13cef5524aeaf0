//! \file PreviewImage.hpp
//! The preview picture of a particle set: every particle a dot coloured by kind, markers as black
//! crosses, written as a PNG.
#pragma once

#include <Teuchos_Comm.hpp>

#include <string>
#include <vector>

#include "trimps/particles/ParticleSet.hpp"

namespace trimps {

//! A point marked on the preview (a probe, a pressure sensor) [m]: its x and vertical coordinate.
struct PreviewMarker {
  double x, y;
};

//! Collective over comm: writes the preview picture of the particles of every rank to path (PNG).
//! particles: this rank's set, whose first numOwned particles (the owned ones) are drawn; ghosts
//! are ignored. spacing: the particle spacing l0 [m], the margin around the particles and the dot
//! size. markers: drawn by rank 0 only (the other ranks' lists are ignored), as black crosses.
//!
//! The picture spans the particles' bounding box over all ranks widened by l0 on each side, at most
//! 1600 x 1200 pixels at the largest scale that fits; each particle is a disc of radius
//! max(0.8, 0.45 l0) pixels. Colours: white background, fluid blue, dummy grey, wall red, markers
//! black; where dots overlap, markers show over walls over dummies over fluid, whatever the ranks
//! that hold them. The ranks' drawings are merged over the ranks, and rank 0 writes the file.
//! Returns nothing; throws std::runtime_error on every rank (the message of rank 0's failure,
//! prefixed "rank 0: " on more than one rank) if rank 0 cannot write the file. Every rank must
//! pass the same path and spacing. The directory of path must exist.
//! A 3D set is drawn as its slice at the middle of its y extent (one lattice layer: the particles
//! with y in [yc - l0/2, yc + l0/2)), seen from the side in the x-z plane; the picture spans the
//! x-z bounding box of all particles.
template <int Dim>
void writePreviewImage(const std::string& path, const ParticleSet<Dim>& particles, double spacing,
                       const std::vector<PreviewMarker>& markers, const Teuchos::Comm<int>& comm);

}  // namespace trimps
