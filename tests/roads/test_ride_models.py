"""The linear reference models of tests/roads/ride_models.py against each other: the complete model (the
9-DOF model with the car's lateral side) is the 9-DOF model when the pads let the tires slide sideways."""

from __future__ import annotations

import dataclasses as dc

import numpy as np

from tests.roads import ride_models


def test_the_complete_model_is_the_nine_dof_model_on_sliding_pads():
    """With no lateral tire stiffness or damping the body's sway is free and the complete model's heave,
    pitch and roll responses are the 9-DOF model's within 5 % (what is left: the unsprung masses'
    lateral and roll inertia, the roll-yaw product of inertia); with the standing tires' 90 kN/m they
    are not (roll differs by more than a third above the sway mode)."""
    p = ride_models.parameters()
    sliding = dc.replace(p, k_y={c: 0.0 for c in p.k_y}, c_y={c: 0.0 for c in p.c_y})
    f = np.arange(1.0, 15.0, 0.1)
    nine = ride_models.nine_dof_matrices(p)
    pads = {"heave": (np.ones(4), 0), "pitch": (np.array([-1, -1, 1, 1.0]), 1), "roll": (np.array([1, -1, 1, -1.0]), 2)}
    for mode, (pattern, q) in pads.items():
        ref = np.abs(ride_models.frf(nine, f, pattern)[q])
        free = np.abs(ride_models.frf(ride_models.complete_matrices(sliding), f, pattern)[q])
        held = np.abs(ride_models.frf(ride_models.complete_matrices(p), f, pattern)[q])
        np.testing.assert_allclose(free, ref, rtol=0.05, err_msg=mode)
        if mode == "roll":
            assert np.max(np.abs(held / ref - 1.0)) > 0.33
    # Free sway: two rigid-body modes (lateral, yaw) at zero frequency, the rest the 9-DOF model's.
    fn = ride_models.undamped_frequencies(ride_models.complete_matrices(sliding))
    assert np.all(fn[:2] < 1e-3)
    np.testing.assert_allclose(fn[2:], ride_models.undamped_frequencies(nine), rtol=0.03)
