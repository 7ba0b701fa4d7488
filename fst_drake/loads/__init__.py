"""Suspension loads: link forces from runs and from quasi-static cases, and what they deform.

Grouped by what each part does:

- ``mechanics/``: the upright's statics (``upright_statics``: the six link lines' Pluecker matrix J,
  ``J^T T = W`` and ``J dX = dL``; ``corner_wrench``), the free body of a simulated upright
  (``free_body``), the run's states posed in chassis axes (``pose``), the design contact patch
  (``contact``), weight transfer (``weight_transfer``), installation ratios and roll stiffness
  (``roll_stiffness``), camber/toe per unit load (``compliance_matrix``), link stretch, stress and
  buckling (``deformation``);
- ``cases/``: quasi-static load cases: the cases file (``load_case_file``), the car and the design
  method (``quasi_static``), the steady turn (``steady_turn``) and their shared Newton solver
  (``numerics``), the check of the statics against a run's steady instants (``statics_check``);
- ``runs/``: loads from run folders: link extremes and the governing instants (``envelopes``),
  the analysis the ``loads`` command runs (``run_loads``), the compliance's camber/toe over a run
  (``compliance_series``), two runs compared (``compare``);
- ``reports/``: case tables (``case_tables``), the ``loadcase`` report (``loadcase_report``), plots.

The link forces a run records are the plant's (:mod:`fst_drake.plant.link_forces`).
"""
