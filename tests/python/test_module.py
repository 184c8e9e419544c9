"""The sprout Python module: scenarios, exact evaluation, the flat objective and its gradient,
plan() as the same pipeline as `sprout plan`. Run by CTest with PYTHONPATH at the built module
and SPROUT_CLI naming the sprout binary."""
import json
import os
import subprocess
import tempfile
import threading
import time
import unittest

import numpy as np

import sprout


def central_differences(f, x, step=1e-6):
    g = np.zeros_like(x)
    for i in range(len(x)):
        h = step * max(1.0, abs(x[i]))
        up, down = x.copy(), x.copy()
        up[i] += h
        down[i] -= h
        g[i] = (f(up) - f(down)) / (2 * h)
    return g


def sprout_cli(*args):
    """stdout of the sprout command as JSON."""
    out = subprocess.run([os.environ["SPROUT_CLI"], *args], check=True, capture_output=True,
                         text=True).stdout
    return json.loads(out)


# A detour north of the threats (feasible on the paper scenario), as 5 control points.
DETOUR = np.array([[100, 100, 300], [150, 450, 320], [450, 700, 330], [700, 800, 280],
                   [850, 750, 250]], dtype=float)


class ScenarioTest(unittest.TestCase):
    def test_builtin_scenario(self):
        s = sprout.load_scenario("paper")
        self.assertEqual(s.name, "paper")
        self.assertEqual(s.samples, 100)
        np.testing.assert_array_equal(s.start, [100, 100, 300])
        np.testing.assert_array_equal(s.target, [850, 750, 250])
        lower, upper = s.bounds
        np.testing.assert_array_equal(upper, [1045, 879, 400])
        self.assertIn("paper", sprout.builtin_scenarios())
        self.assertEqual(s.to_dict()["threats"][0]["center"], [400, 450, 300])
        self.assertGreater(s.ground(500, 400), 0)  # generated hills
        self.assertEqual(sprout.load_scenario("paper", samples=40).samples, 40)

    def test_dem_scenario(self):
        # The module loads sprout's GDAL module beside the core on first use, as the CLI does.
        with tempfile.TemporaryDirectory() as folder:
            with open(os.path.join(folder, "grid.asc"), "w") as grid:
                grid.write("ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 500\n"
                           "10 20 30\n40 50 60\n")
            s = sprout.scenario_from_dict(
                {"bounds": {"x": [250, 1250], "y": [250, 750], "z": [0, 400]},
                 "start": [300, 300, 300], "target": [1200, 700, 300], "threats": [],
                 "terrain": {"type": "dem", "file": "grid.asc"}}, base_dir=folder)
        # Node centres at x = 250, 750, 1250 and y = 250 (the southern row, 40 50 60), 750.
        self.assertAlmostEqual(s.ground(250, 250), 40)
        self.assertAlmostEqual(s.ground(1250, 750), 30)
        self.assertAlmostEqual(s.ground(500, 500), 30)  # bilinear: (10 + 20 + 40 + 50) / 4

    def test_ground_takes_arrays_as_well_as_scalars(self):
        s = sprout.load_scenario("paper")
        x, y = np.meshgrid(np.linspace(0, 1045, 7), np.linspace(0, 879, 5))
        heights = s.ground(x, y)
        self.assertEqual(heights.shape, (5, 7))
        for i in range(5):
            for j in range(7):
                self.assertEqual(heights[i, j], s.ground(float(x[i, j]), float(y[i, j])))
        self.assertIsInstance(s.ground(500, 400), float)
        np.testing.assert_array_equal(s.ground(np.array([500.0, 600.0]), 400),  # broadcast
                                      [s.ground(500, 400), s.ground(600, 400)])
        self.assertEqual(s.ground([[500.0]], [[400.0]]).shape, (1, 1))
        with self.assertRaisesRegex(ValueError, r"x, y: shapes \(3,\) and \(4,\) do not broadcast"):
            s.ground(np.zeros(3), np.zeros(4))
        with self.assertRaisesRegex(ValueError, "x: must be a number or an array of numbers"):
            s.ground("east", 400)

    def test_bad_input_is_a_value_error_naming_the_field(self):
        with self.assertRaises(ValueError) as caught:
            sprout.scenario_from_dict({"uav": {"sped": 20}})
        self.assertIn("uav.sped", str(caught.exception))
        self.assertIsInstance(caught.exception, sprout.InputError)
        with self.assertRaisesRegex(ValueError, "samples"):
            sprout.load_scenario("paper", samples=1)
        with self.assertRaisesRegex(ValueError, "no-such-scenario"):
            sprout.load_scenario("no-such-scenario")


class ObjectiveTest(unittest.TestCase):
    def setUp(self):
        self.scenario = sprout.load_scenario("paper")
        self.objective = sprout.Objective(self.scenario)

    def test_evaluate_matches_sprout_eval(self):
        straight = self.scenario.straight_path()
        self.assertEqual(straight.shape, (100, 3))
        e = self.objective.evaluate(straight)
        cli = sprout_cli("eval", "paper", "--straight")
        self.assertFalse(e["feasible"])
        self.assertEqual(e["total"], float("inf"))
        self.assertEqual(e["infeasible"][0]["reason"], "threat_collision")
        for name in ("length", "altitude", "threat", "maneuver"):
            self.assertAlmostEqual(e["terms"][name], cli["cost"][name], places=9)
        self.assertEqual(e["safety"], cli["safety"])
        self.assertAlmostEqual(e["terms"]["length"], np.linalg.norm(
            self.scenario.target - self.scenario.start), places=6)

    def test_weights_change_the_total_by_the_weighted_term(self):
        f = sprout.FlatObjective(self.objective, len(DETOUR))
        path = f.path(f.to_vector(DETOUR))
        e = self.objective.evaluate(path)
        self.assertTrue(e["feasible"])
        self.objective.set_weight("threat", 3.0)
        self.assertEqual(self.objective.weight("threat"), 3.0)
        self.assertEqual(self.objective.weights["threat"], 3.0)
        self.assertAlmostEqual(self.objective.total(path), e["total"] + 2.0 * e["terms"]["threat"],
                               places=6)
        mine = sprout.Objective(self.scenario, weights={"length": 2})
        self.assertAlmostEqual(mine.total(path), e["total"] + e["terms"]["length"], places=6)
        with self.assertRaisesRegex(ValueError, "no cost term"):
            self.objective.set_weight("lenght", 1)

    def test_bad_paths_are_refused(self):
        with self.assertRaisesRegex(ValueError, r"path.*\(n, 3\).*\(4,\)"):
            self.objective.evaluate(np.zeros(4))
        with self.assertRaisesRegex(ValueError, "at least 2"):
            self.objective.evaluate(np.zeros((1, 3)))

    def test_a_path_must_run_from_the_start_to_the_target_as_in_sprout_eval(self):
        f = sprout.FlatObjective(self.objective, len(DETOUR))
        path = f.path(f.to_vector(DETOUR))
        with tempfile.TemporaryDirectory() as folder:
            for part, word in ((path[10:90], "first"), (path[:90], "last")):
                csv = os.path.join(folder, "part.csv")
                np.savetxt(csv, part, delimiter=",", header="x,y,z", comments="")
                cli = subprocess.run([os.environ["SPROUT_CLI"], "eval", "paper", "--path", csv],
                                     capture_output=True, text=True)
                self.assertEqual(cli.returncode, 2)
                for call in (self.objective.evaluate, self.objective.total,
                             self.objective.surrogate):
                    with self.assertRaises(ValueError) as caught:
                        call(part)
                    self.assertIn("the " + word + " point", str(caught.exception))
                    # The same check in the same words: the CLI's line is "sprout: error: "
                    # followed by the module's message.
                    self.assertIn(str(caught.exception), cli.stderr)
        self.assertTrue(self.objective.evaluate(path)["feasible"])

    def test_surrogate_gradient_in_the_waypoints(self):
        f = sprout.FlatObjective(self.objective, len(DETOUR))
        path = f.path(f.to_vector(DETOUR))
        value, grad = self.objective.surrogate(path)
        self.assertEqual(grad.shape, path.shape)
        e = self.objective.evaluate(path)
        self.assertLess(abs(value - e["total"]) / e["total"], 0.01)  # within 1 % when feasible
        j = 37
        numeric = central_differences(
            lambda p: self.objective.surrogate(np.vstack([path[:j], p, path[j + 1:]]))[0],
            path[j].copy())
        np.testing.assert_allclose(grad[j], numeric, rtol=1e-4, atol=1e-6)


class FlatObjectiveTest(unittest.TestCase):
    def setUp(self):
        self.objective = sprout.Objective(sprout.load_scenario("paper"))
        self.f = sprout.FlatObjective(self.objective, control_points=5, degree=3)
        self.x = self.f.to_vector(DETOUR)

    def test_shape_of_things(self):
        f = self.f
        self.assertEqual(f.dimension, 9)
        self.assertEqual((f.control_point_count, f.degree, f.samples), (5, 3, 100))
        np.testing.assert_array_equal(self.x, DETOUR[1:-1].ravel())
        np.testing.assert_array_equal(f.control_points(self.x), DETOUR)
        path = f.path(self.x)
        self.assertEqual(path.shape, (100, 3))
        np.testing.assert_array_equal(path[0], DETOUR[0])
        np.testing.assert_array_equal(path[-1], DETOUR[-1])
        lower, upper = f.bounds()
        self.assertEqual(lower.shape, (9,))
        self.assertTrue(np.all(lower <= self.x) and np.all(self.x <= upper))
        with self.assertRaisesRegex(ValueError, "x: must be a 1-D array of 9"):
            f.value(np.zeros(8))
        with self.assertRaisesRegex(ValueError, "control_points"):
            f.to_vector(DETOUR[:4])
        with self.assertRaises(ValueError):
            sprout.FlatObjective(self.objective, control_points=2)

    def test_value_gradient_and_exact(self):
        value, grad = self.f.value_and_gradient(self.x)
        self.assertEqual(value, self.f.value(self.x))
        self.assertEqual(value, self.f(self.x))
        np.testing.assert_array_equal(grad, self.f.gradient(self.x))
        numeric = central_differences(self.f.value, self.x)
        self.assertLess(np.linalg.norm(grad - numeric) / np.linalg.norm(numeric), 1e-5)
        e = self.f.evaluate(self.x)
        self.assertTrue(e["feasible"])
        self.assertEqual(e["total"], self.objective.total(self.f.path(self.x)))

    def test_constraints_and_their_jacobian(self):
        g, jac = self.f.constraints(self.x)
        self.assertEqual(jac.shape, (len(g), 9))
        self.assertTrue(np.all(g <= 0))  # the detour is feasible
        numeric = central_differences(lambda x: self.f.constraints(x)[0][0], self.x)
        np.testing.assert_allclose(jac[0], numeric, rtol=1e-4, atol=1e-6)
        # A margin moves the threat and terrain rows up by itself, and no row down.
        tighter, _ = self.f.constraints(self.x, margin=5.0)
        self.assertAlmostEqual((tighter - g).max(), 5.0, places=6)
        self.assertGreaterEqual((tighter - g).min(), 0.0)


class PlanTest(unittest.TestCase):
    def test_plan_is_the_command_lines_pipeline(self):
        scenario = sprout.load_scenario("paper")
        mine = sprout.plan(scenario, seeder="mspgpp", refiner="nlopt", seed=2, iterations=25,
                           candidates=2)
        cli = sprout_cli("plan", "paper", "--seed", "2", "--iterations", "25", "--candidates",
                         "2", "--quiet")
        for result in (mine, cli):
            del result["timing_ms"]
        self.assertEqual(mine, cli)
        self.assertEqual(mine["status"], "feasible")
        self.assertEqual(mine["refiner"], "nlopt:LD_SLSQP")
        self.assertLessEqual(mine["stages"][1]["cost"], mine["stages"][0]["cost"])

    def test_plan_threads_change_nothing_but_the_time(self):
        scenario = sprout.load_scenario("paper")
        results = [sprout.plan(scenario, seed=4, iterations=20, candidates=3, threads=t)
                   for t in (1, 2)]
        for result in results:
            del result["timing_ms"]
        self.assertEqual(results[0], results[1])
        with self.assertRaisesRegex(ValueError, "threads.*256"):
            sprout.plan(scenario, threads=257)

    def test_plan_refine_within_and_polish_as_the_command_line(self):
        scenario = sprout.load_scenario("paper")
        every = sprout.plan(scenario, seed=2, iterations=25, refine_within=0, polish_evaluations=0)
        cli = sprout_cli("plan", "paper", "--seed", "2", "--iterations", "25", "--refine-within",
                         "0", "--polish-evaluations", "0", "--quiet")
        for result in (every, cli):
            del result["timing_ms"]
        self.assertEqual(every, cli)
        refine = every["stages"][1]
        self.assertNotIn("skipped", [c["status"] for c in refine["candidates"]])
        self.assertNotIn("polish", refine)  # 0: not tried
        # By default it is tried, and says why it does not run on paper's 100 waypoints.
        default = sprout.plan(scenario, seed=2, iterations=25)
        self.assertEqual(default["stages"][1]["polish"]["status"], "skipped")
        with self.assertRaisesRegex(ValueError, "refine_within"):
            sprout.plan(scenario, refine_within=-1)

    def test_plan_with_own_weights_and_options(self):
        objective = sprout.Objective(sprout.load_scenario("paper"), weights={"threat": 2})
        r = sprout.plan(objective, seeder="pso", refiner="none", seed=3, iterations=15,
                        options={"swarm": 20})
        self.assertEqual(r["weights"]["threat"], 2)
        self.assertEqual(r["options"]["swarm"], 20)
        self.assertEqual(r["refiner"], "none")
        self.assertEqual(len(r["history"]), 15)
        with self.assertRaisesRegex(ValueError, "^seeder: .*mspgpp"):
            sprout.plan(objective, seeder="nope")
        with self.assertRaisesRegex(ValueError, "options.swarm"):
            sprout.plan(objective, seeder="pso", options={"swarm": -1})
        with self.assertRaisesRegex(ValueError, "iterations"):
            sprout.plan(objective, iterations=0)
        self.assertIn("mspgpp", sprout.seeders())
        self.assertIn("ipopt", sprout.refiners())

    def test_plan_lets_other_python_threads_run(self):
        scenario = sprout.load_scenario("paper")
        state = {"in_plan": False}
        entered = threading.Event()

        def planner():
            state["in_plan"] = True
            entered.set()
            sprout.plan(scenario, refiner="none", iterations=300)
            state["in_plan"] = False

        # This thread wakes every 5 ms and needs the GIL to look: it sees the planner still
        # inside plan() again and again only if plan() released the GIL. (Had it not, this thread
        # would run only once plan() returned, and see it there at most once or twice.)
        worker = threading.Thread(target=planner)
        worker.start()
        entered.wait()
        seen = 0
        while worker.is_alive():
            time.sleep(0.005)
            seen += state["in_plan"]
        worker.join()
        self.assertGreaterEqual(seen, 5)

if __name__ == "__main__":
    unittest.main()
