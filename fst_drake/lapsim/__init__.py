"""The quasi-steady-state lap-time simulator: the car\x27s g-g-v envelope and a point-mass lap on the racing line."""
