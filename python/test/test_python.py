# Copyright (c) 2026 The Meshless subdivision authors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
#
# The tests of the Python module meshless_subdivision, run by ctest with
# PYTHONPATH set to the module's build folder (python/CMakeLists.txt): one
# ctest test per class below (python_matches_tools, python_errors,
# python_releases_gil, python_arguments).  The comparisons with the
# command-line tools find them in MESHLESS_TOOLS_DIR (skipped without it).

import math
import os
import re
import subprocess
import tempfile
import threading
import time
import unittest
import warnings

import numpy as np

import meshless_subdivision as ms


def sphere_points(n, m=3):
    """n points of the unit sphere S^{m-1}: a golden-angle spiral for m = 3,
    normalised Gaussian samples (seeded) otherwise."""
    if m == 3:
        k = np.arange(n) + 0.5
        z = 1.0 - 2.0 * k / n
        r = np.sqrt(1.0 - z * z)
        phi = math.pi * (3.0 - math.sqrt(5.0)) * k
        p = np.column_stack([r * np.cos(phi), r * np.sin(phi), z])
    else:
        p = np.random.default_rng(20260101).normal(size=(n, m))
    return p / np.linalg.norm(p, axis=1, keepdims=True)


TOOLS = os.environ.get("MESHLESS_TOOLS_DIR", "")


def write_columns(path, points):
    np.savetxt(path, np.atleast_2d(points), fmt="%.17g")


def run_tool(name, *args):
    """runs the tool `name` of MESHLESS_TOOLS_DIR; returns its wall-clock time."""
    start = time.perf_counter()
    done = subprocess.run([os.path.join(TOOLS, name), *args, "--quiet"], capture_output=True, text=True)
    if done.returncode != 0:
        raise AssertionError(f"{name} {' '.join(args)} failed ({done.returncode}): {done.stderr}")
    return time.perf_counter() - start


@unittest.skipUnless(TOOLS and os.path.exists(os.path.join(TOOLS, "meshless_subdivide")),
                     "MESHLESS_TOOLS_DIR does not hold the command-line tools")
class Matches_the_tools(unittest.TestCase):
    """The module gives the command-line tools' output on the same points:
    the tools write every coordinate with max_digits10 digits, which read back
    exactly, so the arrays must be equal, not merely close."""

    def setUp(self):
        self.work = tempfile.TemporaryDirectory()
        self.input = os.path.join(self.work.name, "in.xyz")
        self.output = os.path.join(self.work.name, "out.xyz")

    def tearDown(self):
        self.work.cleanup()

    def assert_same_points(self, from_python, from_tool):
        self.assertEqual(from_python.dtype, np.float64)
        self.assertEqual(from_python.shape, from_tool.shape)
        self.assertTrue(np.array_equal(from_python, from_tool),
                        f"largest difference {np.max(np.abs(from_python - from_tool))}")

    def subdivide_both(self, points, python_args, tool_args):
        write_columns(self.input, points)
        tool_seconds = run_tool("meshless_subdivide", self.input, self.output, *tool_args)
        start = time.perf_counter()
        result = ms.subdivide(points, **python_args)
        python_seconds = time.perf_counter() - start
        print(f"\n  {len(points)} -> {len(result)} points: Python {python_seconds:.2f} s, "
              f"meshless_subdivide {tool_seconds:.2f} s", end=" ")
        m = points.shape[1]
        self.assert_same_points(result, np.loadtxt(self.output, ndmin=2).reshape(-1, m))

    def test_sphere_oracle(self):
        self.subdivide_both(sphere_points(200), dict(iterations=2, oracle="sphere"),
                            ["--iterations", "2", "--oracle", "sphere"])

    def test_sphere_oracle_in_r4(self):
        self.subdivide_both(sphere_points(100, 4), dict(oracle="sphere"),
                            ["--oracle", "sphere", "--dimension", "4"])

    def test_fast_marching_oracle(self):
        points = sphere_points(400)
        self.subdivide_both(points, dict(iterations=1, threads=2), ["--threads", "2"])

    def test_two_parts(self):
        points = sphere_points(400)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            self.subdivide_both(np.vstack([points, points + [3.0, 0.0, 0.0]]), dict(threads=2), ["--threads", "2"])

    def subdivide_nested_spheres(self, n, scale, python_args, tool_args, said):
        # n sphere points and a turned copy `scale` times as large, subdivided
        # by the module and the tool alike: a warning holds `said`, and no
        # output point lies between the spheres (all within 0.01 of radius 1
        # or `scale`)
        points = sphere_points(n)
        nested = np.vstack([points, scale * points[:, [1, 2, 0]]])
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            self.subdivide_both(nested, python_args, tool_args)
        self.assertTrue(any(said in str(w.message) for w in caught))
        radii = np.linalg.norm(np.loadtxt(self.output), axis=1)
        self.assertTrue(np.all((np.abs(radii - 1.0) < 0.01) | (np.abs(radii - scale) < 0.01)))

    def test_nested_surfaces(self):
        # close sheets two spacings apart, each subdivided on its own as the tool does
        self.subdivide_nested_spheres(400, 1.5, dict(threads=2), ["--threads", "2"],
                                      "separates the points into 2 surfaces")

    def test_nested_surfaces_simplified(self):
        # close sheets with simplify=300: the simplification's band holds them
        # apart, each sphere simplified and subdivided on its own
        self.subdivide_nested_spheres(2000, 1.3, dict(simplify=300), ["--simplify", "300"],
                                      "separates it into 2 surfaces")

    def test_coarse_base_set(self):
        # a thin torus (tube radius 0.06): 60 base points cannot hold the
        # tube, and the module warns as the tool does, naming simplify=
        a, b = np.meshgrid(np.arange(200), np.arange(12), indexing="ij")
        u = 2 * np.pi * (a + 0.5 * (b % 2)) / 200
        v = 2 * np.pi * b / 12
        r = 1 + 0.06 * np.cos(v)
        torus = np.column_stack([(r * np.cos(u)).ravel(), (r * np.sin(u)).ravel(), (0.06 * np.sin(v)).ravel()])
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            ms.subdivide(torus, simplify=60)
        self.assertTrue(any("base set of 60 points is too coarse" in str(w.message) and "simplify=" in str(w.message)
                            for w in caught), [str(w.message)[:200] for w in caught])

    def test_extrinsic_oracle_reciprocal_weights(self):
        self.subdivide_both(sphere_points(400), dict(oracle="extrinsic", weights="reciprocal"),
                            ["--oracle", "extrinsic", "--weights", "reciprocal"])

    def test_simplified_input(self):
        self.subdivide_both(sphere_points(1000), dict(simplify=200), ["--simplify", "200"])

    def test_simplify(self):
        points = sphere_points(1000)
        write_columns(self.input, points)
        indices_file = os.path.join(self.work.name, "indices.txt")
        run_tool("meshless_simplify", self.input, self.output, "--size", "150", "--first", "7",
                 "--indices", indices_file)
        chosen, indices = ms.simplify(points, 150, first=7, return_indices=True)
        self.assert_same_points(chosen, np.loadtxt(self.output))
        self.assertTrue(np.array_equal(indices, np.loadtxt(indices_file).astype(np.int64)))
        self.assertTrue(np.array_equal(chosen, points[indices]))
        self.assertEqual(indices[0], 7)

    def test_geodesic_distances(self):
        points = sphere_points(800)
        write_columns(self.input, points)
        run_tool("meshless_geodesics", self.input, self.output, "--source", "5")
        distances = ms.geodesic_distances(points, 5)
        self.assertEqual(distances.shape, (800,))
        self.assertTrue(np.array_equal(distances, np.loadtxt(self.output)))
        self.assertEqual(distances[5], 0.0)
        exact = np.arccos(np.clip(points @ points[5], -1.0, 1.0))
        self.assertLess(np.mean(np.abs(distances - exact)[exact > 0.5] / exact[exact > 0.5]), 0.05)


class Errors(unittest.TestCase):
    """The library's exceptions become Python exceptions with its messages."""

    def assert_value_error(self, message, call, *args, **kwargs):
        with self.assertRaises(ValueError) as caught:
            call(*args, **kwargs)
        self.assertEqual(str(caught.exception), message)

    def test_too_few_points(self):
        few = sphere_points(200)[:3]
        self.assert_value_error("the fast-marching oracle needs at least 4 points, got 3", ms.subdivide, few)
        self.assert_value_error("the sphere oracle needs at least 4 points on S^2, got 3", ms.subdivide, few,
                                oracle="sphere")

    def test_nan(self):
        points = sphere_points(200)
        points[4, 1] = np.nan
        self.assert_value_error("point 4 has a NaN or infinite coordinate", ms.subdivide, points)
        self.assert_value_error("point 4 has a NaN or infinite coordinate", ms.subdivide, points, oracle="sphere")
        points[4, 1] = np.inf
        self.assert_value_error("point 4 has a NaN or infinite coordinate", ms.geodesic_distances, points, 0)

    def test_duplicates(self):
        points = sphere_points(200)
        points = np.vstack([points, points[9]])
        self.assert_value_error("points 9 and 200 are the same point; remove duplicate points from the input",
                                ms.subdivide, points, oracle="sphere")
        with self.assertRaisesRegex(ValueError, r"^points 9 and 200 are the same point"):
            ms.geodesic_distances(points, 0)

    def test_off_the_sphere(self):
        points = sphere_points(200)
        points[3] *= 2.0
        self.assert_value_error("point 3 is at distance 2 from the origin, not on the unit sphere; project the "
                                "input onto the sphere, or use an oracle for general point clouds",
                                ms.subdivide, points, oracle="sphere")

    def test_negative_iterations(self):
        self.assert_value_error("the number of iterations must be >= 0", ms.subdivide, sphere_points(200), -1,
                                "sphere")

    def test_simplification_too_large(self):
        self.assert_value_error("farthest point simplification: asked for 300 points out of 200", ms.simplify,
                                sphere_points(200), 300)
        self.assert_value_error("farthest point simplification: give the number of points wanted (size) or the "
                                "spacing wanted (the covering radius), or both; both are 0", ms.simplify,
                                sphere_points(200))

    def test_memory_budget(self):
        with self.assertRaisesRegex(ValueError, "GiB, more than the budget .* GiB; increase grid_spacing"):
            ms.subdivide(sphere_points(200), grid_spacing=1e-4)

    def test_arguments(self):
        points = sphere_points(200)
        with self.assertRaisesRegex(ValueError, r"^points must be an array of shape \(n, m\).*got shape \(200, 2\)$"):
            ms.subdivide(points[:, :2])
        with self.assertRaisesRegex(ValueError, r"got shape \(600,\)$"):
            ms.subdivide(points.ravel())
        with self.assertRaisesRegex(ValueError, "^unknown oracle 'exact'"):
            ms.subdivide(points, oracle="exact")
        with self.assertRaisesRegex(ValueError, "^unknown rule"):
            ms.subdivide(points, rule="loop")
        with self.assertRaisesRegex(ValueError, "^band_radius applies to the fast-marching and extrinsic oracles"):
            ms.subdivide(points, oracle="sphere", band_radius=0.3)
        with self.assertRaisesRegex(ValueError, "^project_to_sphere applies to oracle=\"sphere\" only"):
            ms.subdivide(points, project_to_sphere=True)
        with self.assertRaisesRegex(ValueError, "^manifold_dimension must be a whole number from 1 to 2"):
            ms.subdivide(points, manifold_dimension=3)
        with self.assertRaisesRegex(ValueError, "^grid_spacing must be a length > 0; got -1"):
            ms.subdivide(points, grid_spacing=-1.0)
        with self.assertRaisesRegex(ValueError, "^give grid_spacing .* not both"):
            ms.geodesic_distances(points, 0, grid_spacing=0.01, grid_spacing_factor=0.5)
        with self.assertRaisesRegex(ValueError, "^source 200 is out of range: the 200 points are numbered 0 to 199$"):
            ms.geodesic_distances(points, 200)
        with self.assertRaisesRegex(ValueError, "^threads must be a whole number >= 0"):
            ms.subdivide(points, oracle="sphere", threads=-2)
        with self.assertRaisesRegex(ValueError, "^simplify=300 asks for more points than the 200 given"):
            ms.subdivide(points, simplify=300)
        with self.assertRaises(TypeError):
            ms.subdivide(points, 1, "sphere", "paper")  # (the options after oracle are keyword-only)


class Releases_the_gil(unittest.TestCase):
    """subdivide() releases the GIL while it computes: a Python thread keeps
    counting while it runs on two threads in another thread."""

    @staticmethod
    def ticks_during(call):
        """runs `call` in a thread while this one counts (pure Python work,
        which needs the GIL); returns the seconds `call` took, the counts in
        the middle half of them, and its result."""
        span = {}

        def work():
            span["start"] = time.perf_counter()
            span["result"] = call()
            span["end"] = time.perf_counter()

        worker = threading.Thread(target=work)
        ticks = []
        worker.start()
        while worker.is_alive():
            ticks.append(time.perf_counter())
            for _ in range(1000):
                pass
        worker.join()
        start, end = span["start"], span["end"]
        seconds = end - start
        middle = [t for t in ticks if start + 0.25 * seconds < t < end - 0.25 * seconds]
        return seconds, len(middle), span["result"]

    def test_python_thread_runs_during_subdivide(self):
        points = sphere_points(800)  # (two iterations: long enough to tell, 0.7-1.5 s here)
        seconds, ticks, result = self.ticks_during(lambda: ms.subdivide(points, 2, threads=2))
        print(f"\n  subdivide took {seconds:.2f} s; the counting thread ticked {ticks} times in its middle half",
              end=" ")
        self.assertGreater(seconds, 0.2, "the subdivision is too short to tell")
        self.assertGreater(ticks, 50)
        self.assertEqual(result.shape[1], 3)

    def test_the_counting_tells(self):
        # the control: a C call that holds the GIL (the regular expression
        # engine backtracking) leaves the counting thread no tick
        # (each more "a" doubles the backtracking: longer until it lasts)
        for length in range(23, 32):
            seconds, ticks, _ = self.ticks_during(lambda: re.match(r"(a+)+b", "a" * length))
            if seconds > 0.3:
                break
        print(f"\n  a regular expression holding the GIL took {seconds:.2f} s; {ticks} ticks in its middle half",
              end=" ")
        self.assertGreater(seconds, 0.2, "the control is too short to tell")
        self.assertEqual(ticks, 0)

    def test_concurrent_calls_agree(self):
        points = sphere_points(500)
        alone = ms.subdivide(points, 2, "sphere")
        results = [None, None]

        def work(k):
            results[k] = ms.subdivide(points, 2, "sphere", threads=1 + k)

        threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        for r in results:
            self.assertTrue(np.array_equal(r, alone))


class Arguments(unittest.TestCase):
    """NumPy arrays in and out, the options, the warnings."""

    def test_arrays(self):
        points = sphere_points(200)
        out = ms.subdivide(points, 1, "sphere")
        self.assertEqual(out.dtype, np.float64)
        self.assertEqual(out.ndim, 2)
        self.assertEqual(out.shape[1], 3)
        self.assertGreater(out.shape[0], 3.5 * 200)
        self.assertTrue(out.flags.c_contiguous)
        self.assertLess(np.max(np.abs(np.linalg.norm(out, axis=1) - 1.0)), 1e-9)
        # other layouts are converted: Fortran order, lists
        self.assertTrue(np.array_equal(ms.subdivide(np.asfortranarray(points), 1, "sphere"), out))
        self.assertTrue(np.array_equal(ms.subdivide(points.tolist(), 1, "sphere"), out))
        self.assertEqual(ms.subdivide(points, 0, "sphere").shape, points.shape)
        self.assertTrue(np.array_equal(ms.subdivide(points, 0, "sphere"), points))
        self.assertIsInstance(ms.__version__, str)

    def test_output_size_and_normals(self):
        points = sphere_points(600)
        out = ms.subdivide(points, oracle="sphere", output_size=5000)
        self.assertEqual(out.shape, (5000, 3))  # whole iterations to 2394, then 2606 pairs of the next
        self.assertLess(np.max(np.abs(np.linalg.norm(out, axis=1) - 1.0)), 1e-9)
        fine, normals = ms.subdivide(points, 1, normals=True)
        self.assertEqual(normals.shape, fine.shape)
        self.assertLess(np.max(np.abs(np.linalg.norm(normals, axis=1) - 1.0)), 1e-9)
        # outward on the sphere: along the points' directions, within a few degrees
        cosines = np.sum(normals * fine, axis=1) / np.linalg.norm(fine, axis=1)
        self.assertGreater(np.min(cosines), math.cos(math.radians(5.0)))
        # the same points as without normals
        self.assertTrue(np.array_equal(fine, ms.subdivide(points, 1)))
        with self.assertRaisesRegex(ValueError, "output_size=100 is below the 600 input points"):
            ms.subdivide(points, oracle="sphere", output_size=100)
        with self.assertRaisesRegex(ValueError, "output_size must be a whole number >= 0"):
            ms.subdivide(points, oracle="sphere", output_size=-1)
        with self.assertRaisesRegex(ValueError, "normals are defined on hypersurfaces only"):
            ms.subdivide(sphere_points(400, 4), 1, manifold_dimension=2, normals=True)

    def test_outliers(self):
        points = sphere_points(800)
        rng = np.random.default_rng(20261218)
        far = rng.normal(size=(8, 3))
        far *= (10.0 + 90.0 * rng.random((8, 1))) / np.linalg.norm(far, axis=1, keepdims=True)
        dirty = np.insert(points, [100 * k + 50 for k in range(8)], far, axis=0)
        clean = ms.subdivide(points, 1)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            out = ms.subdivide(dirty, 1)
        # the sphere as without them, the outliers copied unchanged after it
        self.assertTrue(np.array_equal(out[:len(clean)], clean))
        self.assertTrue(np.array_equal(out[len(clean):], far))
        self.assertTrue(any("set aside 8 isolated points (outliers; the first is point 50" in str(w.message)
                            for w in caught))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            self.assertTrue(np.array_equal(ms.subdivide(dirty, 1, outliers="drop"), clean))
            fine, normals = ms.subdivide(dirty, 1, normals=True)
        self.assertTrue(np.array_equal(normals[len(clean):], np.zeros((8, 3))))
        with self.assertRaisesRegex(ValueError, "band"):
            ms.subdivide(dirty, 1, outliers="keep")
        with self.assertRaisesRegex(ValueError, "unknown outliers 'some'"):
            ms.subdivide(dirty, 1, outliers="some")

    def test_two_parts(self):
        # two spheres 3 apart: each subdivided on its own, as if alone
        points = sphere_points(400)
        one = ms.subdivide(points, 1)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            two = ms.subdivide(np.vstack([points, points + [3.0, 0.0, 0.0]]), 1)
        self.assertTrue(any("2 separate parts" in str(w.message) for w in caught))
        self.assertEqual(two.shape, (2 * len(one), 3))
        self.assertTrue(np.array_equal(two[:len(one)], one))
        self.assertLess(np.max(np.abs(two[len(one):] - [3.0, 0.0, 0.0] - one)), 1e-12)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            self.assertEqual(len(ms.subdivide(np.vstack([points, points + [3.0, 0.0, 0.0]]), output_size=3000)),
                             3000)

    def test_threads_do_not_change_the_result(self):
        points = sphere_points(300)
        self.assertTrue(np.array_equal(ms.subdivide(points, oracle="extrinsic", threads=1),
                                       ms.subdivide(points, oracle="extrinsic", threads=2)))

    def test_rules(self):
        points = sphere_points(200)
        paper = ms.subdivide(points, 1, "sphere")
        midpoint = ms.subdivide(points, 1, "sphere", rule="midpoint")
        reciprocal = ms.subdivide(points, 1, "sphere", weights="reciprocal")
        self.assertFalse(np.array_equal(paper, midpoint))
        self.assertFalse(np.array_equal(paper, reciprocal))
        self.assertEqual(len(ms.subdivide(points, 1, "sphere", averaging_steps=0)), len(paper))

    def test_sphere_in_r5_and_r6(self):
        for m in (5, 6):
            points = sphere_points(60, m)
            out = ms.subdivide(points, 1, "sphere")
            self.assertEqual(out.shape[1], m)
            self.assertGreater(len(out), len(points))

    def test_project_and_merge_with_warnings(self):
        points = sphere_points(200)
        points[0] *= 1.5
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            projected = ms.subdivide(np.vstack([points, points[10]]), 1, "sphere", project_to_sphere=True,
                                     merge_duplicates=True)
        messages = [str(w.message) for w in caught]
        self.assertIn("projected 1 of 201 points onto the unit sphere (project_to_sphere)", messages)
        self.assertIn("merged 1 duplicate point (kept the first of each): 201 -> 200 points", messages)
        points[0] /= 1.5
        self.assertEqual(projected.shape, ms.subdivide(points, 1, "sphere").shape)

    def test_simplify_spacing(self):
        points = sphere_points(1000)
        chosen = ms.simplify(points, spacing=0.3)
        self.assertEqual(chosen.shape[1], 3)
        self.assertGreater(len(chosen), 20)
        self.assertLess(len(chosen), 1000)


if __name__ == "__main__":
    unittest.main()
