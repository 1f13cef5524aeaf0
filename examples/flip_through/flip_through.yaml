# Flip-through wave impact on a vertical wall: the CMPS-HS paper's set-up after Hattori, Arami & Yui (1994).
# See examples/flip_through/README.md for the dimensions chosen, the calibration and the analysis.
#
#   y [m]                                                            seawall (tank's right wall)
#   0.15 ~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~|  still water level
#                                                         mound 1/10 ___ |  <- sensor 2 cm below SWL
#        paddle |                         slope 1/20   ______-----     | |  crest 5 cm wide,
#   0.00        |________________________------------                   |  depth 5 cm at the wall
#               x = 0     0.60                       1.80        2.20 2.25
#
# Full resolution (the CMPS-HS paper's l0 = 4 mm) is this file; the coarse CI version overrides the spacing and
# the windows from the command line (run_all.sh, test/flip_through).
trimps:
  method: CMPS-HS
  particles: {spacing: 0.004}
  time:
    end: 7.45
    dt: 1.0e-3
    step control: courant
    courant number: 0.2
    # The impact analysed is the third wave's at the wall: the water at the wall rises fastest at
    # t = 7.34-7.37 s with MPS, CMPS and CMPS-HS and at 7.24 s with enhanced, whose waves keep their
    # height and speed (l0 = 4 mm); the window holds t~ = -500..2000 around each. Its step,
    # l0 / 16 s/m, is the smallest standard MPS stands: at l0 = 8 mm, 2.5e-4 s splashes and 1e-4 s
    # scatters its fluid (examples/flip_through/README.md, "The impact window").
    fine window: {enabled: true, start: 7.15, end: 7.45, dt: 2.5e-4, probe interval: 0.0, snapshot interval: 0.002}
  geometry:
    tank: {x max: 2.248, height: 0.352}
    walls:
      # seaward toe of the 1/20 slope -> toe of the mound -> its crest -> the seawall
      bed: {points: [0.598, 0.0, 1.798, 0.06, 2.198, 0.102, 2.248, 0.102]}
    fluid polygons:
      flume: {points: [0.0, 0.0, 2.248, 0.0, 2.248, 0.352, 0.0, 0.352], still water level: 0.152}
  wavemaker:
    enabled: true
    height: 0.047
    period: 1.7
    depth: 0.152
    ramp periods: 1.0
    stroke: 0.0
  pressure sensors:
    wall: {x: 2.248, y: 0.132, radius: 0.008}
  wave gauges:
    offshore: {x: 0.45}
    slope: {x: 1.5}
    mound toe: {x: 1.8}
    crest: {x: 2.208}
    wall: {x: 2.244}
  output: {directory: output/flip_through, snapshot interval: 0.1, probe interval: 0.005}
