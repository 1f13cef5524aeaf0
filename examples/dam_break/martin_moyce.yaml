# Martin & Moyce (1952) dam break: a water column of width a = 2.25 in = 0.05715 m and height
# 2a (their n^2 = 2) collapses onto a dry bed against the left wall of the tank. sensors.csv
# records the surge front, which plot_front.py compares with their measured front
# (martin_moyce_1952.csv) as Z = z/a against T = t sqrt(2g/a). Run all three methods with
#   examples/dam_break/run_all.sh
# and the three methods at l0 = a/10, a/20, a/40 with examples/dam_break/resolution_study.sh.
#
# Every length is a whole multiple of a/40 (= 1.42875 mm), so l0 = a/10, a/20 or a/40 fits with
# --set particles/spacing=... alone. The tank is 6a long, so the front (Z ~ 4.8 at T = 3.5) never
# reaches the right wall during the run, and 3a high, above anything the collapsing column throws up.
trimps:
  method: CMPS-HS
  physics:
    density: 1000.0
    gravity: -9.81
    kinematic viscosity: 1.0e-6
  particles:
    spacing: 0.0028575          # a/20
  time:
    # T = 3.5 is t = 3.5 / sqrt(2 g / a) = 0.1889 s; the last data point is T = 3.33.
    end: 0.19
    # The front moves at up to ~1.5 m/s: the Courant limit (C l0/u_max) sets the step once the
    # column moves; the cap holds the first steps, while the column is still at rest.
    step control: courant
    courant number: 0.2
    dt: 5.0e-4
  geometry:
    tank:
      x min: 0.0
      x max: 0.3429             # 6a
      y min: 0.0
      height: 0.17145           # 3a
      wall layers: 2
      dummy layers: 2
    fluid:
      column:
        x min: 0.0
        x max: 0.05715          # a
        y min: 0.0
        y max: 0.1143           # 2a
  surge front:
    enabled: true
  output:
    directory: output/dam_break/martin_moyce
    # 1 ms is 0.0185 in T: about 25 front samples between consecutive data points.
    probe interval: 1.0e-3
    snapshot interval: 0.01
