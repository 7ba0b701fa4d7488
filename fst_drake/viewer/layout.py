"""The event's layout drawn on the ground in Meshcat.

What is on the ground is the event's own (``Event.layout`` in
:mod:`fst_drake.events.base`), computed from the run's scenario settings, so
the drawing and the simulated path are the same numbers; this module only
draws it: painted lines as flat strips just above the asphalt, cones standing
on it.
"""

from __future__ import annotations

import math

import numpy as np
from pydrake.geometry import Box, Meshcat, MeshcatCone, Rgba
from pydrake.math import RigidTransform, RotationMatrix

from fst_drake.events.base import Band, GroundLayout
from fst_drake.viewer import colors

ROOT = "/fst/layout"

# Painted lines sit just above the asphalt, which sits just below z = 0, so
# neither fights the car's tires or Meshcat's grid for the same depth.
LINE_Z = 0.003
ASPHALT_TOP_Z = -0.004

# The layout's colour names (fst_drake.events.base) as Meshcat colours.
RGBA = {"line": colors.LINE_PAINT, "blue": colors.CONE_BLUE, "yellow": colors.CONE_YELLOW, "orange": colors.CONE_ORANGE}


def rgba(name: str) -> Rgba:
    return RGBA.get(name, colors.LINE_PAINT)


def band_mesh(band: Band, z: float = LINE_Z) -> tuple[np.ndarray, np.ndarray]:
    """Vertices (3, 2n) and faces (3, m) of a flat strip along the band's polyline."""
    p = np.asarray(band.points, float)
    n = len(p)
    # Direction at each vertex: neighbour to neighbour (wrapping when closed).
    if band.closed:
        d = np.roll(p, -1, axis=0) - np.roll(p, 1, axis=0)
    else:
        d = np.gradient(p, axis=0)
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    normal = np.column_stack([-d[:, 1], d[:, 0]]) * (band.width / 2.0)
    left, right = p + normal, p - normal
    verts = np.zeros((3, 2 * n))
    verts[:2, 0::2], verts[:2, 1::2] = left.T, right.T
    verts[2, :] = z
    segs = n if band.closed else n - 1
    faces = []
    for i in range(segs):
        a, b = 2 * i, 2 * ((i + 1) % n)
        faces += [[a, a + 1, b + 1], [a, b + 1, b]]
    return verts, np.array(faces, dtype=np.int32).T


def draw_layout(meshcat: Meshcat, layout: GroundLayout, prefix: str = ROOT) -> None:
    """Send the layout to Meshcat (static objects: the same in every frame)."""
    meshcat.Delete(prefix)
    xmin, xmax, ymin, ymax = layout.pad
    meshcat.SetObject(f"{prefix}/asphalt", Box(xmax - xmin, ymax - ymin, 0.01), colors.ASPHALT)
    meshcat.SetTransform(
        f"{prefix}/asphalt", RigidTransform([0.5 * (xmin + xmax), 0.5 * (ymin + ymax), ASPHALT_TOP_Z - 0.005])
    )
    for band in layout.bands:
        verts, faces = band_mesh(band)
        meshcat.SetTriangleMesh(f"{prefix}/lines/{band.name}", verts, faces, rgba(band.colour))
    # MeshcatCone has its apex at the origin and opens along +z: turned over and
    # lifted by its height it stands on the ground, apex up.
    up = RotationMatrix.MakeXRotation(math.pi)
    for cone in layout.cones:
        h, d = cone.size
        path = f"{prefix}/cones/{cone.name}"
        meshcat.SetObject(path, MeshcatCone(h, d / 2.0, d / 2.0), rgba(cone.colour))
        meshcat.SetTransform(path, RigidTransform(up, [cone.x, cone.y, h]))
