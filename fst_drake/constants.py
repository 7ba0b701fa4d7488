"""Physical constants, in one place (SI)."""

# Standard gravity (ISO 80000-3, CGPM 1901), m/s^2. The plant's gravity field
# is set to it too (plant/builder.py), so every hand model agrees with the
# simulation and every result quoted in g divides by the same number.
G = 9.80665
