"""What the loads commands write: case tables (hardpoint forces, deformation, wheels), the loadcase report, plots."""
