"""Pickled scenarios and objectives: what pickle.loads gives back evaluates as the original did,
so that multiprocessing and SciPy's workers can use them; an objective whose plugin term another
process could not make is refused with a clear error. Its own process (a plugin stays loaded).
Run by CTest with PYTHONPATH at the built module and SPROUT_EXAMPLE_PLUGIN set."""
import multiprocessing
import os
import pickle
import shutil
import tempfile
import unittest

import numpy as np

import sprout

# A detour north of the threats (feasible on the paper scenario), as 5 control points.
DETOUR = np.array([[100, 100, 300], [150, 450, 320], [450, 700, 330], [700, 800, 280],
                   [850, 750, 250]], dtype=float)


def exact_z(objective, path):
    """A worker's task: top-level, so that it pickles by name."""
    return objective.total(path)


def surrogate_of(flat, x):
    return flat(x)


def some_paths(flat, count, seed):
    """Detours around DETOUR's interior, feasible or not."""
    rng = np.random.default_rng(seed)
    x0 = flat.to_vector(DETOUR)
    return [flat.path(x0 + rng.normal(0, 20, x0.shape)) for _ in range(count)]


class PickleTest(unittest.TestCase):
    def setUp(self):
        self.scenario = sprout.load_scenario("paper", samples=60)
        self.objective = sprout.Objective(self.scenario, weights={"threat": 2.5})
        self.flat = sprout.FlatObjective(self.objective, control_points=5)
        self.paths = some_paths(self.flat, 6, seed=4)

    def test_a_scenario_comes_back_whole(self):
        back = pickle.loads(pickle.dumps(self.scenario))
        self.assertEqual(back.to_dict(), self.scenario.to_dict())
        self.assertEqual(back.samples, 60)
        x, y = np.meshgrid(np.linspace(0, 1045, 9), np.linspace(0, 879, 9))
        np.testing.assert_array_equal(back.ground(x, y), self.scenario.ground(x, y))
        mine, theirs = sprout.Objective(self.scenario), sprout.Objective(back)
        for path in self.paths:
            self.assertEqual(mine.evaluate(path), theirs.evaluate(path))

    def test_a_dem_scenario_loaded_by_a_relative_name_comes_back_in_another_folder(self):
        here = os.getcwd()
        with tempfile.TemporaryDirectory() as folder:
            os.makedirs(os.path.join(folder, "maps"))
            with open(os.path.join(folder, "maps", "grid.asc"), "w") as grid:
                grid.write("ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 500\n"
                           "10 20 30\n40 50 60\n")
            try:
                os.chdir(folder)
                dem = sprout.scenario_from_dict(
                    {"bounds": {"x": [250, 1250], "y": [250, 750], "z": [0, 400]},
                     "start": [300, 300, 300], "target": [1200, 700, 300], "threats": [],
                     "terrain": {"type": "dem", "file": "grid.asc"}}, base_dir="maps")
                state = pickle.dumps(dem)
                os.chdir(here)  # elsewhere: the state names the grid absolutely
                back = pickle.loads(state)
            finally:
                os.chdir(here)
            self.assertAlmostEqual(back.ground(500, 500), 30)
            self.assertEqual(back.ground(500, 500), dem.ground(500, 500))

    def test_an_objective_comes_back_with_its_weights(self):
        back = pickle.loads(pickle.dumps(self.objective))
        self.assertEqual(back.weights, self.objective.weights)
        self.assertEqual(back.weight("threat"), 2.5)
        for path in self.paths:
            self.assertEqual(back.evaluate(path), self.objective.evaluate(path))
            self.assertEqual(back.surrogate(path)[0], self.objective.surrogate(path)[0])

    def test_a_flat_objective_comes_back(self):
        back = pickle.loads(pickle.dumps(self.flat))
        self.assertEqual(back.dimension, self.flat.dimension)
        x = self.flat.to_vector(DETOUR)
        self.assertEqual(back(x), self.flat(x))
        np.testing.assert_array_equal(back.gradient(x), self.flat.gradient(x))

    def test_a_state_of_another_kind_is_refused(self):
        with self.assertRaisesRegex(ValueError, "pickle"):
            sprout.Objective.__new__(sprout.Objective).__setstate__((99, "x"))

    def test_a_pool_of_two_fresh_processes_evaluates_as_this_one(self):
        expected = [self.objective.total(p) for p in self.paths]
        # spawn: the workers start empty, so everything they use reaches them pickled.
        with multiprocessing.get_context("spawn").Pool(2) as pool:
            got = pool.starmap(exact_z, [(self.objective, p) for p in self.paths])
            surrogates = pool.starmap(surrogate_of,
                                      [(self.flat, self.flat.to_vector(DETOUR))] * 2)
        self.assertEqual(got, expected)
        self.assertEqual(surrogates, [self.flat(self.flat.to_vector(DETOUR))] * 2)

    def test_scipy_differential_evolution_with_two_workers(self):
        try:
            from scipy.optimize import differential_evolution
        except ImportError:
            self.skipTest("SciPy is not installed")
        lower, upper = self.flat.bounds()
        x0 = self.flat.to_vector(DETOUR)
        # A small box around the detour, so that a few generations stay near feasible paths.
        bounds = list(zip(np.maximum(lower, x0 - 30), np.minimum(upper, x0 + 30)))
        runs = [differential_evolution(self.flat, bounds, workers=workers, updating="deferred",
                                       maxiter=2, popsize=4, seed=7, polish=False)
                for workers in (1, 2)]
        # The workers' values are this process's: the same seed gives the same search.
        np.testing.assert_array_equal(runs[1].x, runs[0].x)
        self.assertEqual(runs[1].fun, runs[0].fun)
        self.assertEqual(runs[1].fun, self.flat(runs[1].x))


class PluginTermPickleTest(unittest.TestCase):
    def test_a_plugin_term_is_pickled_by_its_file_and_refused_once_the_file_is_gone(self):
        with tempfile.TemporaryDirectory() as folder:
            copy = os.path.join(folder, "libmy_plugin.so")
            shutil.copy(os.environ["SPROUT_EXAMPLE_PLUGIN"], copy)
            sprout.load_plugin(copy)
            objective = sprout.Objective(sprout.load_scenario("paper"),
                                         weights={"climb_energy": 3})
            self.assertIn("climb_energy", objective.term_names)
            path = sprout.FlatObjective(objective, 5).path(
                sprout.FlatObjective(objective, 5).to_vector(DETOUR))
            state = pickle.dumps(objective)
            back = pickle.loads(state)
            self.assertEqual(back.weights, objective.weights)
            self.assertEqual(back.evaluate(path), objective.evaluate(path))
            with multiprocessing.get_context("spawn").Pool(1) as pool:
                self.assertEqual(pool.starmap(exact_z, [(objective, path)]),
                                 [objective.total(path)])
        # The file is gone: another process could not load the term, so it is not pickled.
        with self.assertRaisesRegex(TypeError, r"cannot pickle sprout\.Objective.*climb_energy"
                                               r".*libmy_plugin\.so.*no longer exists"):
            pickle.dumps(objective)


if __name__ == "__main__":
    unittest.main()
