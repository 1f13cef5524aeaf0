# The Koshizuka & Oka (1996) dam break of koshizuka_oka.yaml in 3D: the same column, 0.146 m (a)
# long and 0.292 m (2a) high, in a narrow box tank four particle layers wide (y) with walls on both
# sides, so that the flow is the 2D one extruded. At l0 = a/20 (7.3 mm): 20 x 4 x 40 = 3200 fluid
# particles, 39 808 in all; the tank is 0.3212 m high (44 l0, the front stays low until it reaches
# the right wall), and the run ends at 0.3 s, after the front has reached the wall (about 3 minutes
# on one core). The 2D case at the same spacing and the front of both against Martin & Moyce:
#   build/src/trimps examples/dam_break/koshizuka_oka_3d.yaml
#   build/src/trimps examples/dam_break/koshizuka_oka.yaml --output output/dam_break/koshizuka_oka_2d_a20 \
#     --set particles/spacing=0.0073 --set time/end=0.3 --set "output/snapshot interval=0.01"
#   examples/dam_break/compare_fronts.py output/dam_break/koshizuka_oka_2d_a20 output/dam_break/koshizuka_oka_3d \
#     --a 0.146 --spacing 0.0073 --png output/dam_break/koshizuka_oka_3d.png
# docs/validation.md has the result: the two fronts agree within 0.034 a.
trimps:
  dimension: 3
  method: CMPS-HS
  physics:
    density: 1000.0
    gravity: -9.81
    kinematic viscosity: 1.0e-6
  particles:
    spacing: 0.0073             # a/20
  time:
    end: 0.3
    step control: courant
    courant number: 0.2
    dt: 5.0e-4
  geometry:
    tank:
      x min: 0.0
      x max: 0.584              # 4a
      y min: 0.0
      y max: 0.0292             # 4 l0
      z min: 0.0
      height: 0.3212            # 44 l0
      wall layers: 2
      dummy layers: 2
    fluid:
      column:
        x min: 0.0
        x max: 0.146            # a
        y min: 0.0
        y max: 0.0292
        z min: 0.0
        z max: 0.292            # 2a
  output:
    directory: output/dam_break/koshizuka_oka_3d
    snapshot interval: 0.01
