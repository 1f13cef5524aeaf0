# The two sizes of the flip-through case, as trimps options on top of flip_through.yaml; sourced by
# run_all.sh and by the CI check (test/flip_through). The windows hold t~ = -500..2000 around the
# third wave's impact at the wall for every method (pilot runs; examples/flip_through/README.md,
# "The impact window").
# full: the CMPS-HS paper's l0 = 4 mm, the case file as it is.
full_options=()
full_window=(7.15 7.45)
# coarse: l0 = 8 mm (6 particles over the 5 cm at the wall), the window's step l0 / 16 s/m as in
# the full case, few snapshots: a couple of minutes a method on 2 ranks.
coarse_options=(--set particles/spacing=0.008 --set time/end=7.52
                --set "time/fine window/start=7.22" --set "time/fine window/end=7.52"
                --set "time/fine window/dt=5.0e-4"
                --set "time/fine window/snapshot interval=0.004" --set "output/snapshot interval=1.0")
coarse_window=(7.22 7.52)
# CMPS needs dt <= 0.5 ms outside the window: at the case's 1 ms (l0 = 4 mm) one particle jumped
# 6.9 mm in a step at t = 6.10 s and the run stopped (more than half the halo skin); at 0.5 ms it
# completes. Added after a size's options, for CMPS only.
cmps_options=(--set time/dt=5.0e-4)
