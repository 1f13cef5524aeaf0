# The classic MPS dam break (Koshizuka & Oka 1996, Nucl. Sci. Eng. 123, 421-434): a water column
# 0.146 m wide and 0.292 m high (the same 1:2 shape as Martin & Moyce's n^2 = 2 column, 2.55 times
# larger) at the left of a square tank 0.584 m long and high; the same tank as test/benchmark/.
# The front reaches the right wall (Z = 4) at T = t sqrt(2g/a) ~ 2.95 (t ~ 0.25 s; measured with
# CMPS-HS), so the last data point of plot_front.py's T <= 3 statistics compares with a front held
# at the wall; the run goes on through the run-up on the right wall and the wave that falls back
# (t = 0.6 s, about 85 s on one core). Compare the front with Martin & Moyce's, scaled with this
# column's width:
#   build/src/trimps examples/dam_break/koshizuka_oka.yaml --output output/dam_break/koshizuka_oka
#   examples/dam_break/plot_front.py output/dam_break/koshizuka_oka --a 0.146 --x-wall 0 \
#     --png output/dam_break/koshizuka_oka.png
trimps:
  method: CMPS-HS
  physics:
    density: 1000.0
    gravity: -9.81
    kinematic viscosity: 1.0e-6
  particles:
    spacing: 0.00365            # a/40, 3200 fluid particles
  time:
    end: 0.6
    # Courant control as in martin_moyce.yaml; the cap holds the first steps, while the column
    # is still at rest.
    step control: courant
    courant number: 0.2
    dt: 5.0e-4
  geometry:
    tank:
      x min: 0.0
      x max: 0.584              # 4a
      y min: 0.0
      height: 0.584             # 4a
      wall layers: 2
      dummy layers: 2
    fluid:
      column:
        x min: 0.0
        x max: 0.146            # a
        y min: 0.0
        y max: 0.292            # 2a
  surge front:
    enabled: true
  output:
    directory: output/dam_break/koshizuka_oka
    probe interval: 1.0e-3
    snapshot interval: 0.02
