# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes the fuzzers' seed corpus (corpus/<target>/): a few well-formed inputs in the
byte encoding of FuzzInput.h, from which libFuzzer's mutations start. Run once; the
output is committed."""
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def coordinate(v):
    if v != v:
        return bytes([250])
    if v in (1e30, -1e30):
        return bytes([252, 1 if v > 0 else 0])
    q = int(round(v * 4096))
    assert 0 <= q < 250 * 256, v  # the first byte stays below the tags
    return struct.pack(">H", q)


def points(ps):
    return b"".join(coordinate(c) for p in ps for c in p)


def write(target, name, data):
    os.makedirs(os.path.join(HERE, "corpus", target), exist_ok=True)
    with open(os.path.join(HERE, "corpus", target, name), "wb") as f:
        f.write(data)


def circle(n, r=1.0, c=(3.0, 3.0)):
    return [(c[0] + r * (1 + 0.1 * math.sin(5 * i)) * math.cos(2 * math.pi * i / n),
             c[1] + r * (1 + 0.1 * math.sin(5 * i)) * math.sin(2 * math.pi * i / n)) for i in range(n)]


def sphere(n, r=1.5, c=3.0):
    golden = math.pi * (3 - math.sqrt(5))
    out = []
    for i in range(n):
        z = 1 - 2 * (i + 0.5) / n
        s = math.sqrt(1 - z * z)
        out.append((c + r * s * math.cos(golden * i), c + r * s * math.sin(golden * i), c + r * z))
    return out


CUBE = [(x, y, z) for x in (1.0, 3.0) for y in (1.0, 3.0) for z in (1.0, 3.0)]
CUBE_FACES = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1),
              (2, 3, 7), (2, 7, 6), (0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3)]


def mesh(ps, faces):
    n = len(ps)
    return bytes([n - 1]) + points(ps) + bytes(i for f in faces for i in f)


write("FuzzCurveReconstruction", "circle64", points(circle(64)))
write("FuzzCurveReconstruction", "two_circles", points(circle(48) + circle(40, 0.5, (6.0, 6.0))))
write("FuzzCurveReconstruction", "circle_with_far_points", points(circle(64)) + coordinate(1e30) * 4)
write("FuzzSurfaceReconstruction", "sphere200", points(sphere(200)))
write("FuzzSurfaceReconstruction", "sphere_with_far_point", points(sphere(150)) + coordinate(1e30) * 3)
write("FuzzSurfaceReconstruction", "two_spheres", points(sphere(120) + sphere(80, 0.5, 6.0)))
write("FuzzChewMesher", "cube_theorem", bytes([0]) + mesh(CUBE, CUBE_FACES))
write("FuzzChewMesher", "cube_epsilon", bytes([140]) + mesh(CUBE, CUBE_FACES))
write("FuzzChewMesher", "open_cube", bytes([0]) + mesh(CUBE, CUBE_FACES[:-2]))
write("FuzzDelPSCMesher", "cube", bytes([20]) + mesh(CUBE, CUBE_FACES))
write("FuzzDelPSCMesher", "cube_patches", bytes([0x80 | 20]) + mesh(CUBE, CUBE_FACES) + bytes(f // 2 for f in range(12)))
write("FuzzDelPSCMesher", "open_cube", bytes([50]) + mesh(CUBE, CUBE_FACES[:-2]))
