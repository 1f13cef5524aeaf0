//! \file Geometry.hpp
//! General 2D geometry of a case: the tank, wall polylines, obstacles and fluid regions, and their
//! particles on the l0 lattice of cell centres.
//!
//! The lattice: x = x_origin + (i + 1/2) l0, y = y_origin + (j + 1/2) l0, with the origin at
//! (tank x min, tank y min) when the tank is enabled, else geometry/lattice origin.
//!
//! Walls and obstacles are "shapes": polylines (open or closed) with a behind side. For a segment
//! from a to b, t is the projection of a lattice point on it and s its offset behind the segment's
//! line. A point with 0 <= t <= L and 0 <= s < layers l0 gets layer floor(s / l0); at a vertex
//! where the point lies beyond both adjacent segments (t1 > L1, t2 < 0) and behind the corner
//! (s1 + s2 > 0: the wall side's convex corner), floor(max(s1, s2) / l0) (a miter join: the max
//! norm at a right angle, filled out to the band at acute corners). Only points
//! behind the shape (by the side of its closest feature) count. A point takes the smallest layer
//! over all shapes (the first shape on a tie); layer < wall layers: Wall, else Dummy.
//! Fluid: lattice points inside a fluid box or polygon (and below its still-water level) that are
//! neither wall nor dummy nor behind any shape.
//! Order (= global ids): fluid boxes, fluid polygons (each in case order, row by row), then the
//! shapes' particles: tank, walls, obstacles (case order), each row by row.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "trimps/particles/ParticleSet.hpp"
#include "trimps/particles/Types.hpp"

namespace trimps {

struct Vec2 {
  double x = 0.0, y = 0.0;
};

//! A tank, a wall polyline or an obstacle.
struct GeometryShape {
  enum class Kind { Tank, Wall, Obstacle };
  Kind kind = Kind::Wall;
  std::string name;  //!< the entry's name ("tank" for the tank)
  std::string path;  //!< its key path, for messages
  std::vector<Vec2> points;
  bool closed = false;
  bool behindLeft = false;  //!< the wall side is on the left of the direction of travel
  int wallLayers = 2, dummyLayers = 2;
};

//! A fluid box or polygon.
struct FluidRegion {
  std::string name, path;
  bool box = false;
  std::vector<Vec2> polygon;  //!< a box as its four corners
  double level = 0.0;         //!< still-water level: only points below it (+inf: none)
};

struct CaseGeometry {
  std::string path = "geometry";  //!< the geometry's key path, for messages
  double spacing = 0.0;
  Vec2 origin;
  std::vector<GeometryShape> shapes;  //!< tank, walls, obstacles
  std::vector<FluidRegion> fluids;    //!< boxes, then polygons
};

//! A face of a wall: a segment with the unit normal pointing behind it (into the wall).
struct GeometryFace {
  std::string name;
  Vec2 a, b, normal;
};

struct SeedParticle {
  double x, y;
  ParticleKind kind;
};

//! Degenerate or inconsistent geometry. The message is "<key path>: <problem>", the key path
//! being the offending shape's or region's `path`.
class GeometryError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

//! What generating the geometry's particles would take, worked out from its shapes alone (in
//! floating point, without visiting a lattice point), so that a case too large for the machine is
//! refused before anything is allocated. Non-finite coordinates give infinite figures.
struct GeometryEstimate {
  //! An upper estimate of the particles: every segment's band of wall and dummy layers (its length
  //! plus a square band at each vertex, times the band's depth) and every fluid region's bounding box
  //! (below its still-water level), over l0^2. On the examples: 1.02 to 1.26 times the particles made.
  double particles = 0.0;
  //! The lattice points the generator visits and stores: its layer grid over the box around every
  //! shape, each shape's own box and each fluid region's bounding box.
  double latticePoints = 0.0;
};

GeometryEstimate estimateGeometry(const CaseGeometry& geometry);

//! Throws GeometryError naming the entry's key path, the vertex and its distance when a vertex of a
//! wall, an obstacle or a fluid region lies further outside the domain than the domain is large
//! (in x or y): the domain is the tank's interior when there is a tank, else the box around the
//! walls and obstacles (which then bound only the fluid). Such a vertex is a typing error (a
//! coordinate in mm, a sign) whose lattice would be many times the case's.
void checkGeometryExtent(const CaseGeometry& geometry);

//! Checks the geometry and returns its particles (generated once), in global-id order. Throws
//! GeometryError on degenerate or overlapping geometry: a zero-length segment, a self-intersecting
//! or folded polyline, a polygon of zero area, overlapping obstacles, a fluid region overlapping
//! another, or a fluid region that holds no fluid particle (behind a wall), a vertex far outside
//! (checkGeometryExtent); also when there is no wall or no fluid at all. It does not bound the
//! particle count: estimateGeometry first (describeCase does).
std::vector<SeedParticle> checkAndGenerate(const CaseGeometry& geometry);

//! Every particle of the geometry, in global-id order (see the file comment).
std::vector<SeedParticle> generateParticles(const CaseGeometry& geometry);

//! Every wall face: the tank's "left", "right" and "bottom", then each wall's segments
//! ("<name> segment <k>") and each obstacle's edges ("<name> edge <k>"), normals into the wall.
std::vector<GeometryFace> geometryFaces(const CaseGeometry& geometry);

//! The signed area of a polygon (> 0: counter-clockwise).
double polygonSignedArea(const std::vector<Vec2>& polygon);

//! A ParticleSet holding the seeds, global id = index, at rest.
ParticleSet<2> makeParticleSet(const std::vector<SeedParticle>& seeds);

}  // namespace trimps
