"""The diagram assembly: the plant and its force systems wired into one Drake diagram.

- :mod:`~fst_drake.assembly.car_diagram`: the whole car (plant, tires, aero,
  powertrain, brakes, suspension forces, the driver's inputs, loggers);
- :mod:`~fst_drake.assembly.settle`: the car lowered onto the road and left
  to come to rest, the start of every dynamic event.
"""
