"""Quasi-static load cases: the named cases file, the design method and the steady turn (its numerics shared), and the check against a run."""
