//! \file SensorLayout.cpp
#include "trimps/case/SensorLayout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "trimps/case/CaseError.hpp"
#include "trimps/case/CaseSchema.hpp"

namespace trimps {

namespace {

struct FacePosition {
  double distance;  //!< to the face segment
  double behind;    //!< signed distance along the normal: > 0 behind the face, in the wall
  double along;     //!< projection along the face from its first end
};

FacePosition locate(const WallFace& f, double x, double y) {
  const double tx = f.bx - f.ax, ty = f.by - f.ay;
  const double length = std::hypot(tx, ty);
  const double along = ((x - f.ax) * tx + (y - f.ay) * ty) / length;
  const double clamped = std::min(std::max(along, 0.0), length);
  const double cx = f.ax + clamped * tx / length, cy = f.ay + clamped * ty / length;
  return {std::hypot(x - cx, y - cy), (x - f.ax) * f.nx + (y - f.ay) * f.ny, along};
}

//! The face a point lies on (within l0/2), or a CaseError saying how far off or inside it is.
const WallFace& faceUnder(const std::vector<WallFace>& faces, double x, double y, double l0, const std::string& source,
                          const std::string& path) {
  const WallFace* nearest = nullptr;
  FacePosition where{};
  for (const auto& f : faces) {
    const FacePosition p = locate(f, x, y);
    if (nearest == nullptr || p.distance < where.distance) {
      nearest = &f;
      where = p;
    }
  }
  const double tolerance = 0.5 * l0 * (1.0 + 1.0e-9);
  if (where.distance <= tolerance) return *nearest;
  std::ostringstream msg;
  msg << source << ": " << path << ": (" << x << ", " << y << ") ";
  if (where.behind > 0.0 && where.along >= 0.0) {
    msg << "lies " << where.behind << " m inside the wall behind the " << nearest->name << " face";
  } else {
    msg << "is off any wall: " << where.distance << " m from the nearest wall surface (the " << nearest->name
        << " face)";
  }
  msg << "; a sensor must lie within l0/2 = " << 0.5 * l0 << " m of a wall's inner face";
  throw CaseError(msg.str());
}

//! A pressure sensor: within l0/2 of a wall face, radius at least l0; its raw column's particle is
//! the nearest wall particle (ties: the lowest id).
PressureSensor placePressureSensor(const std::string& name, const Teuchos::ParameterList& item, const std::string& path,
                                   const std::vector<WallFace>& faces, const std::vector<SeedParticle>& initial,
                                   double l0, const std::string& source) {
  PressureSensor s{name, item.get<double>("x"), item.get<double>("y"), item.get<double>("radius"), -1, ""};
  if (s.radius < l0 * (1.0 - 1.0e-9)) {
    std::ostringstream msg;
    msg << source << ": " << path << "/radius: " << s.radius << " m is smaller than the spacing " << l0
        << " m: the average would hold at most the nearest particle";
    throw CaseError(msg.str());
  }
  s.face = faceUnder(faces, s.x, s.y, l0, source, path).name;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < initial.size(); ++i) {
    if (initial[i].kind != ParticleKind::Wall) continue;
    const double d = std::hypot(initial[i].x - s.x, initial[i].y - s.y);
    if (d < best - 1.0e-12 * l0 || (std::abs(d - best) <= 1.0e-12 * l0 && static_cast<long long>(i) < s.wallParticle)) {
      best = d;
      s.wallParticle = static_cast<long long>(i);
    }
  }
  return s;
}

//! A force sensor: both ends on one wall face; the surface-layer wall particles it sums.
ForceSensor placeForceSensor(const std::string& name, const Teuchos::ParameterList& item, const std::string& path,
                             const std::vector<WallFace>& faces, const std::vector<SeedParticle>& initial, double l0,
                             const std::string& source) {
  ForceSensor s{
      name, item.get<double>("x0"), item.get<double>("y0"), item.get<double>("x1"), item.get<double>("y1"), "", {}};
  const WallFace& nearFirst = faceUnder(faces, s.x0, s.y0, l0, source, path + " (first end)");
  const WallFace& nearSecond = faceUnder(faces, s.x1, s.y1, l0, source, path + " (second end)");
  // An end at a corner is on two faces: take the face both ends lie on.
  const WallFace* common = nullptr;
  for (const auto& f : faces) {
    const double tolerance = 0.5 * l0 * (1.0 + 1.0e-9);
    if (locate(f, s.x0, s.y0).distance <= tolerance && locate(f, s.x1, s.y1).distance <= tolerance) {
      common = &f;
      break;
    }
  }
  if (common == nullptr) {
    throw CaseError(source + ": " + path + ": the ends lie on different wall faces (" + nearFirst.name + " and " +
                    nearSecond.name + "); a force sensor covers a segment of one face");
  }
  const WallFace& first = *common;
  s.face = first.name;
  const double a = locate(first, s.x0, s.y0).along, b = locate(first, s.x1, s.y1).along;
  const double from = std::min(a, b), to = std::max(a, b);
  // The surface layer: wall particles within l0 behind the face (l0/2 behind on a horizontal or
  // vertical face: one per l0) whose projection lies on the segment. On a slope they form a
  // staircase whose count per length depends on how the lattice meets the line (at 45 degrees two
  // diagonal rows, one particle per 0.71 l0), so the force is their mean pressure times the length.
  for (size_t i = 0; i < initial.size(); ++i) {
    if (initial[i].kind != ParticleKind::Wall) continue;
    const FacePosition p = locate(first, initial[i].x, initial[i].y);
    const double length = std::hypot(first.bx - first.ax, first.by - first.ay);
    if (p.behind < -1.0e-9 * l0 || p.behind >= l0 * (1.0 - 1.0e-9)) continue;
    if (p.along < 0.0 || p.along > length || p.along < from || p.along > to) continue;
    s.wallParticles.push_back(static_cast<long long>(i));
  }
  if (s.wallParticles.empty()) {
    throw CaseError(source + ": " + path + ": the segment covers no wall particle (it is shorter than l0)");
  }
  std::sort(s.wallParticles.begin(), s.wallParticles.end());
  s.lengthPerParticle = std::hypot(s.x1 - s.x0, s.y1 - s.y0) / static_cast<double>(s.wallParticles.size());
  return s;
}

}  // namespace

std::vector<WallFace> wallFaces(const CaseGeometry& geometry) {
  // Every wall face of the geometry: the tank's left, right and bottom, wall segments, obstacle edges.
  std::vector<WallFace> faces;
  for (const auto& f : geometryFaces(geometry)) {
    faces.push_back({f.name, f.a.x, f.a.y, f.b.x, f.b.y, f.normal.x, f.normal.y});
  }
  return faces;
}

SensorLayout placeSensors(const Teuchos::ParameterList& c, const CaseGeometry& geometry,
                          const std::vector<SeedParticle>& initial, const std::string& source) {
  SensorLayout layout;
  layout.spacing = c.sublist("particles").get<double>("spacing");
  const double l0 = layout.spacing;
  const auto faces = wallFaces(geometry);
  // The x range of gauges and of the front's columns: the tank's interior, or without a tank the
  // extent of the wall particles.
  const auto& tank = c.sublist("geometry").sublist("tank");
  const bool withTank = tank.get<bool>("enabled");
  if (withTank) {
    layout.xMin = tank.get<double>("x min");
    layout.xMax = tank.get<double>("x max");
  } else {
    layout.xMin = std::numeric_limits<double>::infinity();
    layout.xMax = -std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < initial.size(); ++i) {
      if (initial[i].kind != ParticleKind::Wall) continue;
      layout.xMin = std::min(layout.xMin, initial[i].x);
      layout.xMax = std::max(layout.xMax, initial[i].x);
    }
  }
  const std::string rangeName = withTank ? "the tank interior" : "the walls' x range";
  const std::string root = caseRootName;

  const auto& pressure = c.sublist("pressure sensors");
  for (auto it = pressure.begin(); it != pressure.end(); ++it) {
    const auto& item = pressure.sublist(pressure.name(it));
    const std::string path = root + "/pressure sensors/" + pressure.name(it);
    const PressureSensor s = placePressureSensor(pressure.name(it), item, path, faces, initial, l0, source);
    layout.pressure.push_back(s);
    layout.columns.push_back(s.name + " raw");
    layout.columns.push_back(s.name + " average");
  }

  const auto& force = c.sublist("force sensors");
  for (auto it = force.begin(); it != force.end(); ++it) {
    const auto& item = force.sublist(force.name(it));
    const std::string path = root + "/force sensors/" + force.name(it);
    const ForceSensor s = placeForceSensor(force.name(it), item, path, faces, initial, l0, source);
    layout.force.push_back(s);
    layout.columns.push_back(s.name);
  }

  const auto& gauges = c.sublist("wave gauges");
  for (auto it = gauges.begin(); it != gauges.end(); ++it) {
    const std::string path = root + "/wave gauges/" + gauges.name(it);
    const auto& spec = gauges.sublist(gauges.name(it));
    WaveGauge g{gauges.name(it), spec.get<double>("x"), spec.get<std::string>("measure") == "volume",
                spec.get<double>("floor")};
    if (!(g.x > layout.xMin && g.x < layout.xMax)) {
      std::ostringstream msg;
      msg << source << ": " << path << "/x: " << g.x << " m is outside " << rangeName << " (" << layout.xMin << ", "
          << layout.xMax << ")";
      throw CaseError(msg.str());
    }
    // A strip that reaches the face exactly is whole: allow the round-off of x and the spacing.
    const double slack = 1.0e-9 * layout.spacing;
    if (g.volume &&
        (g.x - 2.0 * layout.spacing < layout.xMin - slack || g.x + 2.0 * layout.spacing > layout.xMax + slack)) {
      std::ostringstream msg;
      msg << source << ": " << path << ": a volume gauge at x = " << g.x << " m is within 2 l0 ("
          << 2.0 * layout.spacing << " m) of " << rangeName << "'s ends (" << layout.xMin << ", " << layout.xMax
          << "): its strip would be cut and read low; move it or use measure: top";
      throw CaseError(msg.str());
    }
    layout.gauges.push_back(g);
    layout.columns.push_back(g.name);
  }

  layout.surgeFront = c.sublist("surge front").get<bool>("enabled");
  if (layout.surgeFront) layout.columns.push_back("surge front");

  std::set<std::string> seen;
  for (const auto& name : layout.columns) {
    if (!seen.insert(name).second) {
      throw CaseError(source + ": " + root + ": two sensors give sensors.csv the column '" + name +
                      "': rename one (a pressure sensor 'p' writes 'p raw' and 'p average')");
    }
  }
  return layout;
}

namespace {

// What differs between 2D and 3D probes: the point read from the case, its distance to a seed, the
// seed's place, and the point in a message.
void readPoint(const Teuchos::ParameterList& entry, Probe& probe, const SeedParticle&) {
  probe.x = entry.get<double>("x");
  probe.y = entry.get<double>("y");
}
void readPoint(const Teuchos::ParameterList& entry, Probe& probe, const SeedParticle3D&) {
  probe.x = entry.get<double>("x");
  probe.y = entry.get<double>("y");
  probe.z = entry.get<double>("z");
}
double distanceTo(const Probe& probe, const SeedParticle& p) { return std::hypot(p.x - probe.x, p.y - probe.y); }
double distanceTo(const Probe& probe, const SeedParticle3D& p) {
  return std::hypot(p.x - probe.x, p.y - probe.y, p.z - probe.z);
}
void placeAt(Probe& probe, const SeedParticle& p) {
  probe.particleX = p.x;
  probe.particleY = p.y;
}
void placeAt(Probe& probe, const SeedParticle3D& p) {
  probe.particleX = p.x;
  probe.particleY = p.y;
  probe.particleZ = p.z;
}
std::string pointText(const Probe& probe, const SeedParticle&) {
  std::ostringstream text;
  text << "(" << probe.x << ", " << probe.y << ")";
  return text.str();
}
std::string pointText(const Probe& probe, const SeedParticle3D&) {
  std::ostringstream text;
  text << "(" << probe.x << ", " << probe.y << ", " << probe.z << ")";
  return text.str();
}

//! Each probe follows the particle (of the kind asked for) nearest its point; on a tie, the lowest id.
template <class Seed>
std::vector<Probe> chooseNearestParticles(const Teuchos::ParameterList& c, const std::vector<Seed>& particles,
                                          const std::string& source) {
  std::vector<Probe> probes;
  const double l0 = c.sublist("particles").get<double>("spacing");
  const auto& list = c.sublist("probes");
  for (auto it = list.begin(); it != list.end(); ++it) {
    const auto& entry = list.sublist(list.name(it));
    Probe probe;
    probe.name = list.name(it);
    readPoint(entry, probe, Seed{});
    const std::string wanted = entry.get<std::string>("kind");
    double best = std::numeric_limits<double>::infinity();
    size_t index = 0;
    for (size_t i = 0; i < particles.size(); ++i) {
      const int kind = kindCode(particles[i].kind);
      if (wanted == "fluid" && kind != kindCode(ParticleKind::Fluid)) continue;
      if (wanted == "wall" && kind != kindCode(ParticleKind::Wall)) continue;
      const double d = distanceTo(probe, particles[i]);
      if (d < best - 1.0e-12 * l0 ||
          (std::abs(d - best) <= 1.0e-12 * l0 && static_cast<long long>(i) < probe.globalId)) {
        best = d;
        probe.globalId = static_cast<long long>(i);
        index = i;
      }
    }
    if (!(best <= l0)) {
      std::ostringstream msg;
      msg << source << ": " << caseRootName << "/probes/" << probe.name << ": no "
          << (wanted == "any" ? "" : wanted + " ") << "particle within one spacing (" << l0 << " m) of "
          << pointText(probe, Seed{});
      throw CaseError(msg.str());
    }
    probe.distance = best;
    placeAt(probe, particles[index]);
    probes.push_back(probe);
  }
  return probes;
}

}  // namespace

std::vector<Probe> chooseProbes(const Teuchos::ParameterList& c, const std::vector<SeedParticle>& particles,
                                const std::string& source) {
  return chooseNearestParticles(c, particles, source);
}

std::vector<Probe> chooseProbes3D(const Teuchos::ParameterList& c, const std::vector<SeedParticle3D>& particles,
                                  const std::string& source) {
  return chooseNearestParticles(c, particles, source);
}

}  // namespace trimps
