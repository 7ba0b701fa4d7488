# The quasi-steady-state point-mass lap (fst-drake lapsim) as an event: `fst-drake run` writes it as a
# run folder, `fst-drake sweep` varies it with any --set key (vehicle.PART.KEY, road.friction_scale,
# lapsim.track). No multibody car is simulated: about 0.4 s of computing for a 1 km lap.
event: lapsim
description: "QSS point-mass lap on the project's autocross, the car's own g-g-v envelope"
time_step: 0.002       # s: unused (no plant is stepped); every scenario names one
duration: 60.0         # s: unused (the lap takes what it takes)
road:
  friction_scale: 1.0
lapsim:
  track: ""            # empty: models/tracks/autocross.yaml
  start: auto          # auto (standing on an open track, flying on a closed one), standing, flying
  staging_m: 3.0       # a standing start: the CG this far behind the start line
