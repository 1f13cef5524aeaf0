# General geometry: a 1/10 beach (a wall polyline) and a trapezoidal mound (an obstacle) in a flume,
# water filled to a still-water level of 0.1 m by a fluid polygon, a pressure sensor on the beach
# and a force sensor on the mound's seaward face. Look at it first:
#   build/src/trimps examples/geometry/beach_and_mound.yaml --preview
trimps:
  method: CMPS-HS
  particles: {spacing: 0.005}
  time: {end: 1.0, dt: 5.0e-4, step control: courant}
  geometry:
    tank: {x max: 1.0, height: 0.2}
    walls:
      beach: {points: [0.5, 0.0, 1.0, 0.05]}
    obstacles:
      mound: {points: [0.2, 0.0, 0.3, 0.0, 0.27, 0.03, 0.23, 0.03]}
    fluid polygons:
      water: {points: [0.0, 0.0, 1.0, 0.0, 1.0, 0.2, 0.0, 0.2], still water level: 0.1}
  pressure sensors:
    beach toe: {x: 0.6, y: 0.01, radius: 0.01}
  force sensors:
    mound face: {x0: 0.2, y0: 0.0, x1: 0.23, y1: 0.03}
  wave gauges:
    offshore: {x: 0.1}
    over the beach: {x: 0.8}
  output: {directory: output/beach_and_mound, snapshot interval: 0.1, probe interval: 0.005}
