# A small dam break for the rank-agreement test: about 1000 particles, 200 steps. The water front
# runs across the tank, so on 2 and 3 ranks particles cross rank boundaries every few steps and
# the load balance shifts (summary.json counts migrations and rebalances).
trimps:
  method: CMPS-HS
  particles: {spacing: 0.008}
  time: {end: 0.2, dt: 1.0e-3}
  geometry:
    tank: {x max: 0.4, height: 0.24}
    fluid:
      water: {x min: 0.0, x max: 0.16, y min: 0.0, y max: 0.2}
  probes:
    left wall: {x: -0.004, y: 0.02, kind: wall}
    right wall: {x: 0.404, y: 0.02, kind: wall}
  pressure sensors:
    right low: {x: 0.4, y: 0.02, radius: 0.016}
  force sensors:
    right wall: {x0: 0.4, y0: 0.0, x1: 0.4, y1: 0.24}
  wave gauges:
    middle: {x: 0.2}
  surge front: {enabled: true}
  output: {snapshot interval: 0.05}
