# Copyright (c) 2026 The Meshless subdivision authors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
#
# The Python module on a point cloud of the unit sphere: subdivided by the
# fast-marching oracle (as any point cloud) and by the exact sphere oracle,
# simplified, and its geodesic distances.  Run by ctest
# (python_example_subdivide_sphere) with PYTHONPATH=build/python:
#
#   PYTHONPATH=build/python python3 python/examples/subdivide_sphere.py

import math

import numpy as np

import meshless_subdivision as ms

# 500 points of the unit sphere on a golden-angle spiral: an array of shape (500, 3)
n = 500
k = np.arange(n) + 0.5
z = 1.0 - 2.0 * k / n
phi = math.pi * (3.0 - math.sqrt(5.0)) * k
points = np.column_stack([np.sqrt(1.0 - z * z) * np.cos(phi), np.sqrt(1.0 - z * z) * np.sin(phi), z])

# one iteration with the fast-marching oracle (the default): about 4n - 6 points
fine = ms.subdivide(points, iterations=1)
radius = np.linalg.norm(fine, axis=1)
print(f"fast marching: {len(points)} -> {len(fine)} points, |x| from {radius.min():.4f} to {radius.max():.4f}")
assert fine.shape[1] == 3 and 3.5 * n < len(fine) < 4 * n

# two iterations with the exact sphere oracle: the points stay on the sphere
finer = ms.subdivide(points, iterations=2, oracle="sphere")
print(f"sphere oracle: {len(points)} -> {len(finer)} points, "
      f"largest | |x| - 1 | {np.max(np.abs(np.linalg.norm(finer, axis=1) - 1.0)):.2e}")
assert np.allclose(np.linalg.norm(finer, axis=1), 1.0, atol=1e-9)

# 100 of the points by intrinsic farthest point simplification, with their indices
base, indices = ms.simplify(points, 100, return_indices=True)
print(f"simplified to {len(base)} points: the first ones {indices[:5].tolist()}")
assert np.array_equal(base, points[indices])

# geodesic distances from point 0: the farthest point is about pi away
distances = ms.geodesic_distances(points, 0)
far = int(np.argmax(distances))
exact = math.acos(float(np.clip(points[0] @ points[far], -1.0, 1.0)))
print(f"geodesic distances from point 0: the farthest is point {far} at {distances[far]:.4f} "
      f"(great circle {exact:.4f})")
assert abs(distances[far] - exact) < 0.05 * exact
