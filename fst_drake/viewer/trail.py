"""The trail of the car's centre of mass, drawn on the ground as the replay plays.

The trail is cut into short pieces, each a flat strip under the CG's path; a
piece appears once the car has passed its end (a Meshcat animation can switch
an object's visibility but cannot create one), so the trail grows behind the
car in steps of ``piece_s`` seconds.
"""

from __future__ import annotations

import numpy as np
from pydrake.geometry import Meshcat

from fst_drake.events.base import Band
from fst_drake.viewer import colors
from fst_drake.viewer.layout import band_mesh

ROOT = "/fst/cg_trail"
TRAIL_WIDTH = 0.08
TRAIL_Z = 0.006  # above the painted lines


def trail_pieces(points: np.ndarray, frames_per_piece: int) -> list[tuple[int, np.ndarray]]:
    """(frame from which the piece shows, its (k, 2) ground points) for a CG path of one point per frame.

    Consecutive pieces share their end point so the trail has no gaps; points
    closer than a millimetre are dropped (a car at rest draws nothing).
    """
    pts = np.asarray(points, float)[:, :2]
    n = len(pts)
    m = max(int(frames_per_piece), 1)
    pieces = []
    for start in range(0, n - 1, m):
        end = min(start + m, n - 1)
        seg = pts[start : end + 1]
        keep = [0] + [i for i in range(1, len(seg)) if np.linalg.norm(seg[i] - seg[i - 1]) > 1e-3]
        seg = seg[keep]
        if len(seg) >= 2 and np.linalg.norm(seg[-1] - seg[0]) > 1e-3:
            pieces.append((end, seg))
    return pieces


def draw_trail(
    meshcat: Meshcat, points: np.ndarray, fps: float, piece_s: float = 0.2, prefix: str = ROOT, record: bool = True
) -> int:
    """Draw the trail of ``points`` (one per animation frame); returns the number of pieces.

    With ``record`` (Meshcat recording), each piece is hidden until its frame;
    without, the whole trail is shown at once.
    """
    meshcat.Delete(prefix)
    pieces = trail_pieces(points, int(round(piece_s * fps)))
    for j, (frame, seg) in enumerate(pieces):
        path = draw_piece(meshcat, j, seg, prefix)
        if record:
            meshcat.SetProperty(path, "visible", False)
            # Recorded at the middle of frame 0 and of the piece's frame (the
            # recording floors time * fps to a frame number).
            meshcat.SetProperty(path, "visible", False, 0.5 / fps)
            meshcat.SetProperty(path, "visible", True, (frame + 0.5) / fps)
    return len(pieces)


def draw_piece(meshcat: Meshcat, j: int, points: np.ndarray, prefix: str = ROOT) -> str:
    """Draw trail piece ``j`` along the ground points ``points`` ((k, 2) or (k, 3)); returns its path."""
    path = f"{prefix}/piece_{j:04d}"
    verts, faces = band_mesh(Band(path, np.asarray(points, float)[:, :2], width=TRAIL_WIDTH), z=TRAIL_Z)
    meshcat.SetTriangleMesh(path, verts, faces, colors.CG_TRAIL)
    return path
