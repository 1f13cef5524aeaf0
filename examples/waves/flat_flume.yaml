# Regular waves from the piston in a flat flume, against first-order wavemaker theory.
# Still water depth h = 0.2 m, target H = 2 cm, T = 0.8 s: kh = 1.42 (intermediate depth),
# L = 0.89 m, H/L = 0.022, Ursell 2 (linear); first-order stroke S = 1.50 cm. The flume is 3 m
# long so that gauges 1 to 5 depths out see two to three periods of the full-height train before
# the reflection from the far wall returns (group velocity 0.74 m/s); gauges every half depth from
# 2 to 5 depths, for the fits along the flume, and at 0.75, 1 and 1.25 depths for the generated
# height (one gauge alone scatters by 5 % between realisations). l0 = h/20, dt = T/1600: at
# dt = 1 ms (T/800) MPS's waves read 0.84-0.86 of the height one depth out instead of 0.90-0.91,
# and its standing wave oscillates 4.7 % fast instead of 2.0 % (docs/waves.md, "MPS, CMPS and
# CMPS-HS in the H = 2 cm flume and the a = 1 cm tank").
trimps:
  method: MPS
  particles: {spacing: 0.01}
  time: {end: 5.0, dt: 5.0e-4}
  geometry:
    tank: {x max: 3.0, height: 0.3}
    fluid:
      water: {x min: 0.0, x max: 3.0, y min: 0.0, y max: 0.2}
  wavemaker: {enabled: true, height: 0.02, period: 0.8, depth: 0.2, ramp periods: 1.0}
  wave gauges:
    g015: {x: 0.15}
    g020: {x: 0.2}
    g025: {x: 0.25}
    g040: {x: 0.4}
    g050: {x: 0.5}
    g060: {x: 0.6}
    g070: {x: 0.7}
    g080: {x: 0.8}
    g090: {x: 0.9}
    g100: {x: 1.0}
  output: {snapshot interval: 0.1, probe interval: 0.005}
