"""PNG figures of the load analyses (matplotlib, Agg backend: no display needed)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from fst_drake.output import save_figure  # noqa: E402
from fst_drake.plant.geometry import LINK_NAMES, link_label  # noqa: E402
from fst_drake.plant.layout import CORNERS  # noqa: E402


def envelope_plot(
    path: Path, corner: str, per_run: list[tuple[str, np.ndarray, np.ndarray]], euler: np.ndarray
) -> None:
    """One corner's link load envelopes: a bar from the largest compression to the largest
    tension over all runs, each run's own range as a marker, and the buckling safety factor.

    ``per_run``: (run name, max (6,), min (6,)) in LINK_NAMES order; ``euler``: the six Euler loads.
    """
    fig, ax = plt.subplots(figsize=(8, 4.5))
    y = np.arange(len(LINK_NAMES))
    hi = np.max([r[1] for r in per_run], axis=0)
    lo = np.min([r[2] for r in per_run], axis=0)
    ax.barh(y, np.maximum(hi, 0), color="C0", alpha=0.35, label="tension envelope")
    ax.barh(y, np.minimum(lo, 0), color="C3", alpha=0.35, label="compression envelope")
    for i, (name, mx, mn) in enumerate(per_run):
        off = (i - (len(per_run) - 1) / 2) * 0.12
        ax.plot(mx, y + off, "|", color=f"C{i % 10}", ms=12, mew=2, label=name)
        ax.plot(mn, y + off, "|", color=f"C{i % 10}", ms=12, mew=2)
    span = max(np.max(np.abs(hi)), np.max(np.abs(lo)), 1.0)
    for j in range(len(LINK_NAMES)):
        if lo[j] < 0:
            ax.text(lo[j] - 0.02 * span, y[j], f"SF {euler[j] / -lo[j]:.1f}", va="center", ha="right", fontsize=8)
    ax.axvline(0.0, color="k", lw=0.8)
    ax.set_yticks(y, [link_label(corner, n) for n in LINK_NAMES])
    ax.set_xlim(-1.35 * span, 1.15 * span)
    ax.set_xlabel("axial force [N] (+ tension; SF: Euler buckling load / compression)")
    ax.set_title(f"{corner}: link load envelopes")
    ax.legend(fontsize=7, loc="lower right")
    ax.grid(axis="x", alpha=0.3)
    save_figure(fig, path)


def case_bars(path: Path, names: list[str], tensions: dict[str, dict[str, np.ndarray]], title: str) -> None:
    """Link forces of several load cases, one panel per corner; ``tensions[case][corner]``."""
    fig, axes = plt.subplots(2, 2, figsize=(11, 7.5))
    width = 0.8 / max(len(names), 1)
    x = np.arange(len(LINK_NAMES))
    for ax, c in zip(axes.flat, CORNERS):
        for i, n in enumerate(names):
            ax.bar(x + (i - (len(names) - 1) / 2) * width, tensions[n][c], width, label=n)
        ax.set_xticks(x, [link_label(c, n) for n in LINK_NAMES], rotation=30, fontsize=8)
        ax.axhline(0.0, color="k", lw=0.8)
        ax.set_title(c)
        ax.set_ylabel("axial force [N]")
        ax.grid(axis="y", alpha=0.3)
    handles, labels = axes.flat[0].get_legend_handles_labels()
    fig.suptitle(title)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    fig.legend(handles, labels, loc="lower center", ncol=min(len(names), 5), fontsize=8)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def compare_plot(
    path: Path,
    x: np.ndarray,
    xlabel: str,
    panels: list[tuple[str, np.ndarray, np.ndarray]],
    labels: tuple[str, str],
    ncols: int = 4,
    scale: float = 1.0,
    unit: str = "",
) -> None:
    """A and B overlaid (upper row of each pair) and B - A (lower row), one panel per channel."""
    n = len(panels)
    rows = 2 * int(np.ceil(n / ncols))
    fig, axes = plt.subplots(rows, ncols, figsize=(3.2 * ncols, 2.0 * rows), sharex=True, squeeze=False)
    for i, (name, a, b) in enumerate(panels):
        r, col = 2 * (i // ncols), i % ncols
        ax, axd = axes[r, col], axes[r + 1, col]
        ax.plot(x, a * scale, lw=0.8, label=labels[0])
        ax.plot(x, b * scale, lw=0.8, label=labels[1])
        ax.set_title(name.replace("_rad", " [deg]") if unit == "deg" else name, fontsize=8)
        axd.plot(x, (b - a) * scale, lw=0.8, color="C2")
        axd.axhline(0.0, color="k", lw=0.5)
        axd.set_ylabel(f"B - A {unit}", fontsize=7)
        ax.grid(alpha=0.3)
        axd.grid(alpha=0.3)
    for j in range(n, (rows // 2) * ncols):
        r, col = 2 * (j // ncols), j % ncols
        axes[r, col].axis("off")
        axes[r + 1, col].axis("off")
    axes[0, 0].legend(fontsize=7)
    for ax in axes[-1]:
        ax.set_xlabel(xlabel)
    save_figure(fig, path)
