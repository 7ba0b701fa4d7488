"""Loads from runs: link extremes and governing instants over run folders, compliance over a run, two runs compared."""
