"""Exact visual meshes for pybullet's tiny renderer, which draws primitive capsules and cylinders
about 1 mm too large at millimetre scale while it draws meshes exactly (perception reads depth from
the visuals)."""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["Mesh", "torus_mesh", "cylinder_mesh"]


@dataclass(frozen=True)
class Mesh:
    """Vertices, triangle indices and normals, as createVisualShape(GEOM_MESH) takes them."""

    vertices: list[list[float]]
    indices: list[int]
    normals: list[list[float]]


def torus_mesh(radius: float, tube: float, nu: int = 32, nv: int = 12) -> Mesh:
    """An exact torus of centre-line ``radius`` and ``tube`` radius, in the xy plane."""
    vertices: list[list[float]] = []
    normals: list[list[float]] = []
    for i in range(nu):
        u = 2 * math.pi * i / nu
        for j in range(nv):
            v = 2 * math.pi * j / nv
            n = (math.cos(v) * math.cos(u), math.cos(v) * math.sin(u), math.sin(v))
            vertices.append([radius * math.cos(u) + tube * n[0], radius * math.sin(u) + tube * n[1], tube * n[2]])
            normals.append(list(n))
    indices: list[int] = []
    for i in range(nu):
        for j in range(nv):
            a, b = i * nv + j, ((i + 1) % nu) * nv + j
            c, d = ((i + 1) % nu) * nv + (j + 1) % nv, i * nv + (j + 1) % nv
            indices += [a, b, c, a, c, d]
    return Mesh(vertices, indices, normals)


def cylinder_mesh(radius: float, height: float, n: int = 16) -> Mesh:
    """A closed cylinder centred on its axis at the origin, from -height/2 to +height/2."""
    vertices: list[list[float]] = []
    normals: list[list[float]] = []
    indices: list[int] = []
    h = height / 2
    for k in range(n):  # side: two vertices per angle, radial normals
        a = 2 * math.pi * k / n
        c, s = math.cos(a), math.sin(a)
        vertices += [[radius * c, radius * s, -h], [radius * c, radius * s, h]]
        normals += [[c, s, 0.0], [c, s, 0.0]]
    for k in range(n):
        a, b = 2 * k, 2 * ((k + 1) % n)
        indices += [a, b, b + 1, a, b + 1, a + 1]
    for z, nz in ((h, 1.0), (-h, -1.0)):  # caps: a centre vertex and a ring with axial normals
        centre = len(vertices)
        vertices.append([0.0, 0.0, z])
        normals.append([0.0, 0.0, nz])
        for k in range(n):
            a = 2 * math.pi * k / n
            vertices.append([radius * math.cos(a), radius * math.sin(a), z])
            normals.append([0.0, 0.0, nz])
        for k in range(n):
            a, b = centre + 1 + k, centre + 1 + (k + 1) % n
            indices += [centre, a, b] if nz > 0 else [centre, b, a]
    return Mesh(vertices, indices, normals)
