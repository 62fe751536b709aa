"""Run-time stage, geometry: poses as 4×4 matrices, shapes, and objects as axis-aligned boxes.

A pose (NIST's ``PoseLocation``: ``Point`` X/Y/Z, ``XAxis`` and ``ZAxis`` I/J/K) is the matrix
``[X Y Z p]`` with Y = Z × X, as the SQL target's ``ComposedPose`` view composes it; the axes are
used as given (NIST's are unit and orthogonal). A child located at local pose L relative to a
parent at world pose P is at P·L.

Shapes follow NIST's kitting.xsd:

- ``BoxyShape`` (Length, Width, Height): the origin is in the middle of the bottom, Length
  along the object's X axis, Width along Y, Height along +Z: the box spans
  [-L/2, L/2] × [-W/2, W/2] × [0, H] in the object's frame;
- ``CylindricalShape`` (Diameter, Height): the origin in the middle of the bottom, the axis
  along +Z: its bounding box is [-D/2, D/2]² × [0, H].

``HasTop`` false marks an open container (a tray, a box): a falling object can land on its
floor. An object's box in workstation coordinates is the axis-aligned bounding box of its
shape's eight corners at its pose — exact for the axis-aligned poses of NIST's cells.
"""

from __future__ import annotations

from dataclasses import dataclass
from decimal import Decimal

import numpy as np

from kdsl.crcl.program import Pose

IDENTITY = np.eye(4)


def pose_matrix(point, x_axis=(1.0, 0.0, 0.0), z_axis=(0.0, 0.0, 1.0)) -> np.ndarray:
    x = np.asarray(x_axis, dtype=float)
    z = np.asarray(z_axis, dtype=float)
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = x, np.cross(z, x), z, np.asarray(point, dtype=float)
    return m


def translation(dx: float = 0.0, dy: float = 0.0, dz: float = 0.0) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = (dx, dy, dz)
    return m


def inverse(m: np.ndarray) -> np.ndarray:
    """Inverse of a pose; a rigid one (orthonormal rotation) inverts exactly by transposition."""
    r = m[:3, :3]
    if np.allclose(r.T @ r, np.eye(3), atol=1e-9):
        out = np.eye(4)
        out[:3, :3] = r.T
        out[:3, 3] = -r.T @ m[:3, 3]
        return out
    return np.linalg.inv(m)


DIGITS = 9  # CRCL poses are written to a nanometre: enough, and stable against float noise


def _decimal(v: float) -> Decimal:
    d = Decimal(f"{round(float(v), DIGITS):.{DIGITS}f}")
    return d if d != 0 else Decimal(0)


def to_crcl(m: np.ndarray) -> Pose:
    """A matrix as a CRCL pose (point, X axis, Z axis) in decimals rounded to ``DIGITS``."""

    def triple(v) -> tuple[Decimal, Decimal, Decimal]:
        return (_decimal(v[0]), _decimal(v[1]), _decimal(v[2]))

    return Pose(triple(m[:3, 3]), triple(m[:3, 0]), triple(m[:3, 2]))


@dataclass(frozen=True)
class Shape:
    """A shape as the box it occupies in its own frame: [lo, hi] corners, and whether it is closed."""

    kind: str  # "box" | "cylinder"
    lo: tuple[float, float, float]
    hi: tuple[float, float, float]
    has_top: bool = True
    name: str = ""  # the shape instance

    @classmethod
    def boxy(cls, length: float, width: float, height: float, has_top: bool = True, name: str = "") -> Shape:
        return cls("box", (-length / 2, -width / 2, 0.0), (length / 2, width / 2, height), has_top, name)

    @classmethod
    def cylinder(cls, diameter: float, height: float, has_top: bool = True, name: str = "") -> Shape:
        r = diameter / 2
        return cls("cylinder", (-r, -r, 0.0), (r, r, height), has_top, name)

    def corners(self) -> np.ndarray:
        """The eight corners, homogeneous, as a 4×8 matrix."""
        xs, ys, zs = zip(self.lo, self.hi)
        pts = [(x, y, z, 1.0) for x in xs for y in ys for z in zs]
        return np.array(pts, dtype=float).T


def box(pose: np.ndarray, shape: Shape) -> tuple[np.ndarray, np.ndarray]:
    """The axis-aligned box (lo, hi) in workstation coordinates of ``shape`` at ``pose``."""
    pts = (pose @ shape.corners())[:3]
    return pts.min(axis=1), pts.max(axis=1)
