//! \file Geometry.cpp
#include "trimps/driver/Geometry.hpp"

#include <Teuchos_Array.hpp>

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <utility>

#include "trimps/driver/CaseError.hpp"
#include "trimps/driver/CaseSchema.hpp"

namespace trimps {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
double norm(Vec2 a) { return std::hypot(a.x, a.y); }

std::string text(Vec2 p) {
  std::ostringstream out;
  out << "(" << p.x << ", " << p.y << ")";
  return out.str();
}

[[noreturn]] void fail(const std::string& source, const std::string& path, const std::string& problem) {
  throw CaseError(source + ": " + path + ": " + problem);
}

struct Segment {
  Vec2 a, b, d, n;  // ends, unit direction, unit normal pointing behind
  double length;
};

//! A shape prepared for the lattice queries.
struct ShapeData {
  const GeometryShape* shape;
  std::vector<Segment> segments;
  double band;  // (wall + dummy layers) l0
  bool closed;
};

ShapeData prepare(const GeometryShape& s, double l0) {
  ShapeData sd{&s, {}, (s.wallLayers + s.dummyLayers) * l0, s.closed};
  const size_t n = s.points.size();
  const size_t count = s.closed ? n : n - 1;
  for (size_t k = 0; k < count; ++k) {
    Segment g;
    g.a = s.points[k];
    g.b = s.points[(k + 1) % n];
    const Vec2 t = g.b - g.a;
    g.length = norm(t);
    g.d = (1.0 / g.length) * t;
    g.n = s.behindLeft ? Vec2{-g.d.y, g.d.x} : Vec2{g.d.y, -g.d.x};
    sd.segments.push_back(g);
  }
  return sd;
}

// The segments before and after vertex v (-1: none, at an open polyline's end).
std::pair<int, int> adjacent(const ShapeData& sd, int v) {
  const int m = static_cast<int>(sd.segments.size());
  if (sd.closed) return {(v + m - 1) % m, v % m};
  return {v > 0 ? v - 1 : -1, v < m ? v : -1};
}

//! Whether p lies behind the shape: on the behind side of its closest feature (a segment, or at a
//! vertex the sum of the adjacent normals). Beyond an open polyline's free end: not behind.
bool behind(const ShapeData& sd, Vec2 p, double l0) {
  const double eps = 1.0e-12 * l0;
  double best = infinity;
  int segment = -1, vertex = -1;
  for (size_t k = 0; k < sd.segments.size(); ++k) {
    const Segment& g = sd.segments[k];
    const double t = dot(p - g.a, g.d);
    const double tc = std::min(std::max(t, 0.0), g.length);
    const double dist = norm(p - (g.a + tc * g.d));
    const bool interior = t > 0.0 && t < g.length;
    if (dist < best - eps || (dist <= best + eps && interior && vertex >= 0)) {
      best = std::min(best, dist);
      segment = static_cast<int>(k);
      vertex = interior ? -1 : (t <= 0.0 ? static_cast<int>(k) : static_cast<int>(k) + 1);
    }
  }
  if (segment < 0) return false;
  // A point on a segment's line belongs to the wall (as in bandLayer: s >= 0).
  if (vertex < 0) return dot(p - sd.segments[segment].a, sd.segments[segment].n) >= 0.0;
  const auto [prev, next] = adjacent(sd, vertex);
  if (prev >= 0 && next >= 0) {
    const Segment& g = sd.segments[next];
    return dot(p - g.a, sd.segments[prev].n + g.n) > 0.0;
  }
  const Segment& g = sd.segments[prev >= 0 ? prev : next];
  const double t = dot(p - g.a, g.d);
  return t >= -eps && t <= g.length + eps && dot(p - g.a, g.n) > 0.0;
}

//! The layer of p in the shape's band, or -1.
int bandLayer(const ShapeData& sd, Vec2 p, double l0) {
  double best = infinity;
  const int m = static_cast<int>(sd.segments.size());
  for (const auto& g : sd.segments) {
    const double t = dot(p - g.a, g.d), s = dot(p - g.a, g.n);
    if (t >= 0.0 && t <= g.length && s >= 0.0 && s < sd.band) best = std::min(best, s);
  }
  const int vertices = sd.closed ? m : m + 1;
  for (int v = 0; v < vertices; ++v) {
    const auto [prev, next] = adjacent(sd, v);
    if (prev < 0 || next < 0) continue;
    const Segment& g1 = sd.segments[prev];
    const Segment& g2 = sd.segments[next];
    const double t1 = dot(p - g1.a, g1.d), s1 = dot(p - g1.a, g1.n);
    const double t2 = dot(p - g2.a, g2.d), s2 = dot(p - g2.a, g2.n);
    // Beyond both ends and behind the corner (s1 + s2 > 0: behind by the sum of the normals, as in
    // behind()); at an acute corner one of s1, s2 may be negative there.
    if (t1 > g1.length && t2 < 0.0 && s1 + s2 > 0.0) {
      const double miter = std::max(s1, s2);
      if (miter < sd.band) best = std::min(best, miter);
    }
  }
  if (best == infinity || !behind(sd, p, l0)) return -1;
  return static_cast<int>(std::floor(best / l0));
}

// Even-odd rule.
bool insidePolygon(const std::vector<Vec2>& poly, Vec2 p) {
  bool in = false;
  const size_t n = poly.size();
  for (size_t k = 0, l = n - 1; k < n; l = k++) {
    const Vec2 a = poly[k], b = poly[l];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

double distanceToBoundary(const std::vector<Vec2>& poly, Vec2 p) {
  double best = infinity;
  const size_t n = poly.size();
  for (size_t k = 0; k < n; ++k) {
    const Vec2 a = poly[k], b = poly[(k + 1) % n];
    const Vec2 t = b - a;
    const double tc = std::min(std::max(dot(p - a, t) / dot(t, t), 0.0), 1.0);
    best = std::min(best, norm(p - (a + tc * t)));
  }
  return best;
}

bool strictlyInside(const std::vector<Vec2>& poly, Vec2 p, double eps) {
  return insidePolygon(poly, p) && distanceToBoundary(poly, p) > eps;
}

double signedArea(const std::vector<Vec2>& poly) {
  double a = 0.0;
  for (size_t k = 0; k < poly.size(); ++k) a += cross(poly[k], poly[(k + 1) % poly.size()]);
  return 0.5 * a;
}

// Segments pq and rs meet (touching included); eps scales the orientation test.
bool segmentsMeet(Vec2 p, Vec2 q, Vec2 r, Vec2 s, double eps) {
  const double d1 = cross(s - r, p - r), d2 = cross(s - r, q - r);
  const double d3 = cross(q - p, r - p), d4 = cross(q - p, s - p);
  auto sign = [eps](double v) { return v > eps ? 1 : (v < -eps ? -1 : 0); };
  const int o1 = sign(d1), o2 = sign(d2), o3 = sign(d3), o4 = sign(d4);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  auto onSegment = [](Vec2 a, Vec2 b, Vec2 c) {  // c collinear with ab: within its box?
    return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
           c.y <= std::max(a.y, b.y);
  };
  if (o1 == 0 && onSegment(r, s, p)) return true;
  if (o2 == 0 && onSegment(r, s, q)) return true;
  if (o3 == 0 && onSegment(p, q, r)) return true;
  if (o4 == 0 && onSegment(p, q, s)) return true;
  return false;
}

// Segments pq and rs cross properly (each strictly separates the other's ends).
bool segmentsCross(Vec2 p, Vec2 q, Vec2 r, Vec2 s, double eps) {
  const double d1 = cross(s - r, p - r), d2 = cross(s - r, q - r);
  const double d3 = cross(q - p, r - p), d4 = cross(q - p, s - p);
  return ((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) && ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps));
}

std::vector<Vec2> pointsOf(const Teuchos::ParameterList& item) {
  std::vector<Vec2> points;
  const auto& raw = item.get<Teuchos::Array<double>>("points");
  for (int k = 0; k + 1 < static_cast<int>(raw.size()); k += 2) points.push_back({raw[k], raw[k + 1]});
  return points;
}

template <class T>
T valueOr(const Teuchos::ParameterList& list, const std::string& name, T fallback) {
  return list.isType<T>(name) ? list.get<T>(name) : fallback;
}

const Teuchos::ParameterList& sublistOrEmpty(const Teuchos::ParameterList& list, const std::string& name) {
  static const Teuchos::ParameterList empty;
  return list.isSublist(name) ? list.sublist(name) : empty;
}

//! The lattice of cell centres.
struct Lattice {
  double l0;
  Vec2 origin;
  Vec2 at(long long i, long long j) const { return {origin.x + (i + 0.5) * l0, origin.y + (j + 0.5) * l0}; }
  long long lowIndex(double v, double o) const { return static_cast<long long>(std::floor((v - o) / l0 - 0.5)) - 1; }
  long long highIndex(double v, double o) const { return static_cast<long long>(std::ceil((v - o) / l0 - 0.5)) + 1; }
};

struct Box {
  long long i0, i1, j0, j1;  // inclusive
};

Box boxAround(const Lattice& lat, const std::vector<Vec2>& points, double margin) {
  double xa = infinity, xb = -infinity, ya = infinity, yb = -infinity;
  for (const auto& p : points) {
    xa = std::min(xa, p.x);
    xb = std::max(xb, p.x);
    ya = std::min(ya, p.y);
    yb = std::max(yb, p.y);
  }
  return {lat.lowIndex(xa - margin, lat.origin.x), lat.highIndex(xb + margin, lat.origin.x),
          lat.lowIndex(ya - margin, lat.origin.y), lat.highIndex(yb + margin, lat.origin.y)};
}

//! The fluid lattice points of a region (before removing walls), row by row.
std::vector<std::pair<long long, long long>> regionPoints(const Lattice& lat, const FluidRegion& r) {
  std::vector<std::pair<long long, long long>> out;
  if (r.box) {
    const auto i0 = std::llround((r.polygon[0].x - lat.origin.x) / lat.l0);
    const auto i1 = std::llround((r.polygon[2].x - lat.origin.x) / lat.l0);
    const auto j0 = std::llround((r.polygon[0].y - lat.origin.y) / lat.l0);
    const auto j1 = std::llround((r.polygon[2].y - lat.origin.y) / lat.l0);
    for (long long j = j0; j < j1; ++j)
      for (long long i = i0; i < i1; ++i) out.push_back({i, j});
    return out;
  }
  const Box b = boxAround(lat, r.polygon, 0.0);
  for (long long j = b.j0; j <= b.j1; ++j) {
    for (long long i = b.i0; i <= b.i1; ++i) {
      const Vec2 p = lat.at(i, j);
      if (p.y < r.level && insidePolygon(r.polygon, p)) out.push_back({i, j});
    }
  }
  return out;
}

struct Generated {
  std::vector<SeedParticle> particles;
  std::vector<size_t> fluidPerRegion;
};

Generated generate(const CaseGeometry& g) {
  const double l0 = g.spacing;
  const Lattice lat{l0, g.origin};
  std::vector<ShapeData> shapes;
  for (const auto& s : g.shapes) shapes.push_back(prepare(s, l0));

  // The band grid over every shape's bounding box.
  Box all{LLONG_MAX, LLONG_MIN, LLONG_MAX, LLONG_MIN};
  std::vector<Box> boxes;
  for (const auto& sd : shapes) {
    const Box b = boxAround(lat, sd.shape->points, sd.band + l0);
    boxes.push_back(b);
    all = {std::min(all.i0, b.i0), std::max(all.i1, b.i1), std::min(all.j0, b.j0), std::max(all.j1, b.j1)};
  }
  const long long nx = shapes.empty() ? 0 : all.i1 - all.i0 + 1, ny = shapes.empty() ? 0 : all.j1 - all.j0 + 1;
  std::vector<int> layer(static_cast<size_t>(nx * ny), INT_MAX), owner(static_cast<size_t>(nx * ny), -1);
  auto cell = [&](long long i, long long j) { return static_cast<size_t>((j - all.j0) * nx + (i - all.i0)); };
  for (size_t s = 0; s < shapes.size(); ++s) {
    const Box& b = boxes[s];
    for (long long j = b.j0; j <= b.j1; ++j) {
      for (long long i = b.i0; i <= b.i1; ++i) {
        const int k = bandLayer(shapes[s], lat.at(i, j), l0);
        if (k < 0 || k >= layer[cell(i, j)]) continue;
        layer[cell(i, j)] = k;
        owner[cell(i, j)] = static_cast<int>(s);
      }
    }
  }
  auto solid = [&](long long i, long long j) {
    if (!shapes.empty() && i >= all.i0 && i <= all.i1 && j >= all.j0 && j <= all.j1 && owner[cell(i, j)] >= 0)
      return true;
    const Vec2 p = lat.at(i, j);
    for (const auto& sd : shapes)
      if (behind(sd, p, l0)) return true;
    return false;
  };

  Generated out;
  std::set<std::pair<long long, long long>> taken;
  for (const auto& r : g.fluids) {
    size_t count = 0;
    for (const auto& [i, j] : regionPoints(lat, r)) {
      if (solid(i, j) || !taken.insert({i, j}).second) continue;
      const Vec2 p = lat.at(i, j);
      out.particles.push_back({p.x, p.y, ParticleKind::Fluid});
      ++count;
    }
    out.fluidPerRegion.push_back(count);
  }
  for (size_t s = 0; s < shapes.size(); ++s) {
    for (long long j = all.j0; j <= all.j1; ++j) {
      for (long long i = all.i0; i <= all.i1; ++i) {
        if (owner[cell(i, j)] != static_cast<int>(s)) continue;
        const Vec2 p = lat.at(i, j);
        const bool wall = layer[cell(i, j)] < g.shapes[s].wallLayers;
        out.particles.push_back({p.x, p.y, wall ? ParticleKind::Wall : ParticleKind::Dummy});
      }
    }
  }
  return out;
}

// --- checks -------------------------------------------------------------------------------------

void checkPointList(const Teuchos::ParameterList& item, const std::string& path, size_t minimum,
                    const std::string& source) {
  const auto& raw = item.get<Teuchos::Array<double>>("points");
  if (raw.size() % 2 != 0) {
    fail(source, path + "/points",
         "has an odd number of coordinates (" + std::to_string(raw.size()) + "): expected [x0, y0, x1, y1, ...]");
  }
  if (static_cast<size_t>(raw.size()) < 2 * minimum) {
    fail(source, path + "/points",
         "needs at least " + std::to_string(minimum) + " points (" + std::to_string(2 * minimum) +
             " coordinates), got " + std::to_string(raw.size() / 2));
  }
  for (const double v : raw)
    if (!std::isfinite(v)) fail(source, path + "/points", "coordinates must be finite");
}

void checkPolyline(const std::vector<Vec2>& pts, bool closed, const std::string& path, double l0,
                   const std::string& source) {
  const size_t n = pts.size();
  const size_t m = closed ? n : n - 1;
  for (size_t k = 0; k < m; ++k) {
    const Vec2 a = pts[k], b = pts[(k + 1) % n];
    if (norm(b - a) <= 1.0e-9 * l0) {
      fail(source, path + "/points",
           "zero-length segment from vertex " + std::to_string(k) + " " + text(a) + " to vertex " +
               std::to_string((k + 1) % n) + " " + text(b) + (closed && k + 1 == n ? " (the polygon closes itself: do not repeat the first point)" : ""));
    }
  }
  const double eps = 1.0e-12 * l0 * l0;
  for (size_t k = 0; k < m; ++k) {
    const Vec2 a = pts[k], b = pts[(k + 1) % n];
    for (size_t q = k + 1; q < m; ++q) {
      const Vec2 c = pts[q], d = pts[(q + 1) % n];
      const bool adjacentAfter = q == k + 1, adjacentWrap = closed && k == 0 && q == m - 1;
      if (adjacentAfter || adjacentWrap) {
        // Adjacent: they share a vertex; a fold back onto the previous segment is degenerate.
        const Vec2 u = adjacentAfter ? b - a : a - b, v = adjacentAfter ? d - c : c - d;
        const Vec2 shared = adjacentAfter ? b : a;
        if (std::abs(cross(u, v)) <= 1.0e-12 * norm(u) * norm(v) && dot(u, v) < 0.0) {
          fail(source, path + "/points", "folds back on itself at vertex " + text(shared));
        }
        continue;
      }
      if (segmentsMeet(a, b, c, d, eps)) {
        fail(source, path + "/points",
             "intersects itself: segment " + text(a) + "-" + text(b) + " meets segment " + text(c) + "-" + text(d));
      }
    }
  }
  if (closed && std::abs(signedArea(pts)) <= 1.0e-9 * l0 * l0) {
    fail(source, path + "/points", "encloses zero area (its vertices are collinear)");
  }
}

// Empty when polygons a and b do not overlap, else where they do.
std::string polygonsOverlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b, double l0) {
  const double eps = 1.0e-12 * l0 * l0;
  for (size_t k = 0; k < a.size(); ++k)
    for (size_t q = 0; q < b.size(); ++q) {
      const Vec2 p0 = a[k], p1 = a[(k + 1) % a.size()], q0 = b[q], q1 = b[(q + 1) % b.size()];
      if (segmentsCross(p0, p1, q0, q1, eps))
        return "edge " + text(p0) + "-" + text(p1) + " crosses edge " + text(q0) + "-" + text(q1);
    }
  const double margin = 1.0e-9 * l0;
  for (const auto& p : a)
    if (strictlyInside(b, p, margin)) return "vertex " + text(p) + " lies inside it";
  for (const auto& p : b)
    if (strictlyInside(a, p, margin)) return "its vertex " + text(p) + " lies inside";
  Vec2 ca, cb;
  for (const auto& p : a) ca = ca + (1.0 / a.size()) * p;
  for (const auto& p : b) cb = cb + (1.0 / b.size()) * p;
  if (strictlyInside(a, ca, margin) && strictlyInside(b, ca, margin)) return "both contain " + text(ca);
  if (strictlyInside(a, cb, margin) && strictlyInside(b, cb, margin)) return "both contain " + text(cb);
  return "";
}

}  // namespace

CaseGeometry readCaseGeometry(const Teuchos::ParameterList& c) {
  CaseGeometry g;
  g.spacing = c.sublist("particles").get<double>("spacing");
  const auto& geometry = c.sublist("geometry");
  const std::string root = std::string(caseRootName) + "/geometry/";
  const auto& tank = sublistOrEmpty(geometry, "tank");
  const bool tankEnabled = valueOr<bool>(tank, "enabled", true);
  if (tankEnabled) {
    const double x0 = tank.get<double>("x min"), x1 = tank.get<double>("x max");
    const double y0 = tank.get<double>("y min"), top = y0 + tank.get<double>("height");
    GeometryShape s;
    s.kind = GeometryShape::Kind::Tank;
    s.name = "tank";
    s.path = root + "tank";
    s.points = {{x0, top}, {x0, y0}, {x1, y0}, {x1, top}};
    s.behindLeft = false;  // fluid on the left
    s.wallLayers = tank.get<int>("wall layers");
    s.dummyLayers = tank.get<int>("dummy layers");
    g.shapes.push_back(s);
    g.origin = {x0, y0};
  } else if (geometry.isParameter("lattice origin")) {
    const auto& o = geometry.get<Teuchos::Array<double>>("lattice origin");
    if (o.size() >= 2) g.origin = {o[0], o[1]};
  }
  const auto& walls = sublistOrEmpty(geometry, "walls");
  for (auto it = walls.begin(); it != walls.end(); ++it) {
    const auto& w = walls.sublist(walls.name(it));
    GeometryShape s;
    s.kind = GeometryShape::Kind::Wall;
    s.name = walls.name(it);
    s.path = root + "walls/" + s.name;
    s.points = pointsOf(w);
    s.closed = valueOr<bool>(w, "closed", false);
    s.behindLeft = valueOr<std::string>(w, "fluid side", "left") == "right";
    s.wallLayers = valueOr<int>(w, "wall layers", 2);
    s.dummyLayers = valueOr<int>(w, "dummy layers", 2);
    g.shapes.push_back(s);
  }
  const auto& obstacles = sublistOrEmpty(geometry, "obstacles");
  for (auto it = obstacles.begin(); it != obstacles.end(); ++it) {
    const auto& o = obstacles.sublist(obstacles.name(it));
    GeometryShape s;
    s.kind = GeometryShape::Kind::Obstacle;
    s.name = obstacles.name(it);
    s.path = root + "obstacles/" + s.name;
    s.points = pointsOf(o);
    s.closed = true;
    s.behindLeft = s.points.size() >= 3 && signedArea(s.points) > 0.0;  // inside is behind
    s.wallLayers = valueOr<int>(o, "wall layers", 2);
    s.dummyLayers = valueOr<int>(o, "dummy layers", 2);
    g.shapes.push_back(s);
  }
  const auto& boxes = sublistOrEmpty(geometry, "fluid");
  for (auto it = boxes.begin(); it != boxes.end(); ++it) {
    const auto& b = boxes.sublist(boxes.name(it));
    FluidRegion r;
    r.name = boxes.name(it);
    r.path = root + "fluid/" + r.name;
    r.box = true;
    const double xa = b.get<double>("x min"), xb = b.get<double>("x max");
    const double ya = b.get<double>("y min"), yb = b.get<double>("y max");
    r.polygon = {{xa, ya}, {xb, ya}, {xb, yb}, {xa, yb}};
    r.level = infinity;
    g.fluids.push_back(r);
  }
  const auto& polygons = sublistOrEmpty(geometry, "fluid polygons");
  for (auto it = polygons.begin(); it != polygons.end(); ++it) {
    const auto& p = polygons.sublist(polygons.name(it));
    FluidRegion r;
    r.name = polygons.name(it);
    r.path = root + "fluid polygons/" + r.name;
    r.polygon = pointsOf(p);
    r.level = valueOr<double>(p, "still water level", infinity);
    g.fluids.push_back(r);
  }
  return g;
}

void checkCaseGeometry(const Teuchos::ParameterList& c, const std::string& source) {
  const double l0 = c.sublist("particles").get<double>("spacing");
  const auto& geometry = c.sublist("geometry");
  const std::string root = std::string(caseRootName) + "/geometry/";
  for (const auto& [section, minimum] : {std::pair<const char*, size_t>{"walls", 2}, {"obstacles", 3}, {"fluid polygons", 3}}) {
    const auto& items = sublistOrEmpty(geometry, section);
    for (auto it = items.begin(); it != items.end(); ++it) {
      const auto& item = items.sublist(items.name(it));
      const bool closed = std::string(section) != "walls" || valueOr<bool>(item, "closed", false);
      checkPointList(item, root + section + "/" + items.name(it), closed ? 3 : minimum, source);
    }
  }
  const CaseGeometry g = readCaseGeometry(c);
  if (g.shapes.empty()) {
    fail(source, root.substr(0, root.size() - 1),
         "has no wall: enable the tank or give at least one entry under walls or obstacles");
  }
  if (g.fluids.empty()) {
    fail(source, root.substr(0, root.size() - 1),
         "has no fluid: give at least one entry under fluid (boxes) or fluid polygons");
  }
  for (const auto& s : g.shapes) {
    if (s.kind != GeometryShape::Kind::Tank) checkPolyline(s.points, s.closed, s.path, l0, source);
  }
  for (const auto& r : g.fluids) {
    if (!r.box) checkPolyline(r.polygon, true, r.path, l0, source);
  }
  // Obstacles must not overlap each other.
  std::vector<const GeometryShape*> obstacles;
  for (const auto& s : g.shapes)
    if (s.kind == GeometryShape::Kind::Obstacle) obstacles.push_back(&s);
  for (size_t a = 0; a < obstacles.size(); ++a)
    for (size_t b = 0; b < a; ++b)
      if (const std::string where = polygonsOverlap(obstacles[a]->points, obstacles[b]->points, l0); !where.empty())
        fail(source, obstacles[a]->path, "overlaps obstacle '" + obstacles[b]->name + "' (" + where + ")");
  // Fluid regions must not share lattice points with each other. An obstacle inside a fluid region
  // is fine: like the wall behind a wall polyline, it takes the lattice points it covers, and the
  // water fills around it to the still-water level.
  const Lattice lat{l0, g.origin};
  std::vector<std::set<std::pair<long long, long long>>> cells;
  for (size_t r = 0; r < g.fluids.size(); ++r) {
    const auto& region = g.fluids[r];
    const auto points = regionPoints(lat, region);
    cells.emplace_back(points.begin(), points.end());
    for (size_t q = 0; q < r; ++q) {
      for (const auto& ij : points) {
        if (!cells[q].count(ij)) continue;
        const Vec2 p = lat.at(ij.first, ij.second);
        fail(source, region.path,
             "overlaps fluid " + std::string(g.fluids[q].box ? "block" : "polygon") + " '" + g.fluids[q].name +
                 "' (both hold the lattice point " + text(p) + ")");
      }
    }
  }
  const Generated generated = generate(g);
  for (size_t r = 0; r < g.fluids.size(); ++r) {
    if (generated.fluidPerRegion[r] == 0) {
      fail(source, g.fluids[r].path,
           "holds no fluid particle: it lies behind a wall, below its still water level's first row or between "
           "lattice points");
    }
  }
}

std::vector<SeedParticle> generateParticles(const CaseGeometry& geometry) { return generate(geometry).particles; }

std::vector<GeometryFace> geometryFaces(const CaseGeometry& g) {
  std::vector<GeometryFace> faces;
  for (const auto& s : g.shapes) {
    if (s.kind == GeometryShape::Kind::Tank) {
      const Vec2 top0 = s.points[0], bottom0 = s.points[1], bottom1 = s.points[2], top1 = s.points[3];
      faces.push_back({"left", bottom0, top0, {-1.0, 0.0}});
      faces.push_back({"right", bottom1, top1, {1.0, 0.0}});
      faces.push_back({"bottom", bottom0, bottom1, {0.0, -1.0}});
      continue;
    }
    const ShapeData sd = prepare(s, g.spacing);
    const std::string word = s.kind == GeometryShape::Kind::Obstacle ? " edge " : " segment ";
    for (size_t k = 0; k < sd.segments.size(); ++k) {
      faces.push_back({s.name + word + std::to_string(k), sd.segments[k].a, sd.segments[k].b, sd.segments[k].n});
    }
  }
  return faces;
}

}  // namespace trimps
