"""sprout.load_plugin: a plugin's cost term and seeder reach Python's objectives and plan(); a
plugin for another sprout version is refused. Its own process, since a plugin stays loaded.
Run by CTest with SPROUT_EXAMPLE_PLUGIN and SPROUT_TEST_PLUGIN_DIR set."""
import os
import unittest

import numpy as np

import sprout


class PluginTest(unittest.TestCase):
    def test_the_example_plugin(self):
        scenario = sprout.load_scenario("paper")
        self.assertNotIn("climb_energy", sprout.Objective(scenario).term_names)
        loaded = sprout.load_plugin(os.environ["SPROUT_EXAMPLE_PLUGIN"])
        self.assertEqual(loaded["name"], "example")
        self.assertEqual(loaded["cost_terms"], ["climb_energy"])
        self.assertEqual(loaded["seeders"], ["detour"])
        self.assertIn("detour", sprout.seeders())
        objective = sprout.Objective(scenario, weights={"climb_energy": 3})
        self.assertEqual(objective.term_names[-1], "climb_energy")
        # Up 50 m above the start, then down to the target: climbs 50 m.
        climb = np.array([scenario.start, scenario.start + [0, 0, 50], scenario.target])
        self.assertAlmostEqual(objective.evaluate(climb)["terms"]["climb_energy"],
                               2 * 9.81 * 50 / 1000, places=9)
        r = sprout.plan(objective, seeder="detour", refiner="nlopt", seed=5, iterations=60,
                        candidates=2)
        self.assertEqual(r["seeder"], "detour")
        self.assertTrue(r["feasible"])
        self.assertEqual(r["weights"]["climb_energy"], 3)

    def test_with_a_scenario_that_names_its_plugin_and_weighs_its_term(self):
        document = sprout.load_scenario("paper").to_dict()
        document["plugins"] = [os.environ["SPROUT_EXAMPLE_PLUGIN"]]
        document["weights"]["climb_energy"] = 2.5
        scenario = sprout.scenario_from_dict(document)
        objective = sprout.Objective(scenario)  # the scenario's plugin (loaded once per process)
        self.assertIn("climb_energy", objective.term_names)
        self.assertEqual(objective.weights["climb_energy"], 2.5)
        # Heights above the terrain made absolute with the cost model's lookup.
        path = scenario.straight_path(5)
        above = path.copy()
        above[:, 2] -= [scenario.ground(x, y) for x, y in path[:, :2]]
        self.assertTrue((abs(scenario.absolute_path(above) - path) < 1e-9).all())

    def test_refusals(self):
        wrong = os.path.join(os.environ["SPROUT_TEST_PLUGIN_DIR"],
                             "libsprout_test_plugin_wrong_version.so")
        with self.assertRaisesRegex(ValueError, "^plugin: .*built for sprout 0.0.1, this is sprout "
                                    + sprout.__version__.replace(".", r"\.")):
            sprout.load_plugin(wrong)
        with self.assertRaisesRegex(ValueError, "does not exist"):
            sprout.load_plugin("/no/such/plugin.so")


if __name__ == "__main__":
    unittest.main()
