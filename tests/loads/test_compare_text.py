"""What ``compare`` and ``run`` print: units that match the names, figures an engineer reads,
and a warning when two different events are compared (issue 13 items 11, 13). Constructed runs."""

from __future__ import annotations

import math
import re
from types import SimpleNamespace

import numpy as np

from fst_drake.events.result_format import format_value, result_lines
from fst_drake.loads.runs.compare import event_mismatch, summary_lines


def _folder(name, event, results):
    return SimpleNamespace(name=name, compliant=True, summary={"event": event, "status": "ok", "results": results})


def _row(ch, a, b):
    return {
        "window": "all",
        "t0_s": 0.0,
        "t1_s": 5.0,
        "channel": ch,
        "mean_A": a,
        "mean_B": b,
        "mean_diff": b - a,
        "max_abs_diff": abs(b - a),
        "at_time_s": 1.0,
        "mean_diff_rel": 0.0,
    }


def _lines(event_b="skidpad"):
    a = _folder("A", "skidpad", {"mean_lap_s": 5.159031990841099, "in_lane": True, "wheel_lock": None})
    b = _folder("B", event_b, {"mean_lap_s": 5.140000000000001, "in_lane": False, "wheel_lock": None})
    cmp = SimpleNamespace(a=a, b=b, base=np.arange(10.0), base_name="time_s")
    rows = [
        _row("steering_wheel_rad", math.radians(-70.4), math.radians(-70.0)),
        _row("fl_camber_rad", math.radians(-1.5), math.radians(-1.4)),
        _row("fl_Fz_N", 800.0, 810.0),
    ]
    return summary_lines(cmp, rows)


def test_angles_are_printed_in_degrees_under_degree_names():
    text = "\n".join(_lines())
    assert "steering_wheel_rad" not in text and "fl_camber_rad" not in text
    line = next(l for l in text.splitlines() if "steering_wheel_deg" in l)
    assert "-70.400" in line
    assert "fl_camber_deg" in text and "fl_Fz_N" in text


def test_results_are_printed_to_a_few_digits_with_words_for_none_and_flags():
    text = "\n".join(_lines())
    assert not re.search(r"\d\.\d{6,}", text), text  # no 16-digit floats
    assert "5.159" in text and "None" not in text
    lap = next(l for l in text.splitlines() if "mean_lap_s" in l)
    assert "B - A -0.01903" in lap
    assert format_value(None) == "none" and format_value(True) == "yes" and format_value(12345.678) == "12346"
    assert result_lines({"wheel_lock": None, "mean_lap_s": 5.159031990841099, "crossings": [1.0] * 20}) == [
        "  wheel_lock: none",
        "  mean_lap_s: 5.159",
    ]


def test_comparing_different_events_warns():
    assert event_mismatch(_folder("A", "skidpad", {}), _folder("B", "skidpad", {})) is None
    warning = event_mismatch(_folder("A", "skidpad", {}), _folder("B", "braking", {}))
    assert warning and "skidpad" in warning and "braking" in warning
    assert any(l.startswith("warning: comparing different events") for l in _lines("braking"))
