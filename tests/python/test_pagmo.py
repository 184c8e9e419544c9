"""pagmo's seeders in the Python module: plan() offers the same seeders as `sprout plan`, pagmo:*
included when sprout is built with pagmo2 (skipped otherwise). Run by CTest with PYTHONPATH at the
built module and SPROUT_CLI naming the sprout binary."""
import json
import os
import subprocess
import unittest

import sprout


def command_line_seeders():
    out = subprocess.run([os.environ["SPROUT_CLI"], "list", "--json"], check=True,
                         capture_output=True, text=True).stdout
    return [s["name"] for s in json.loads(out)["seeders"]]


class PagmoSeedersTest(unittest.TestCase):
    def test_the_module_offers_the_command_lines_seeders(self):
        self.assertEqual(sprout.seeders(), command_line_seeders())

    def test_plan_with_a_pagmo_seeder_as_the_command_line_does(self):
        pagmo = [name for name in sprout.seeders() if name.startswith("pagmo:")]
        if not pagmo:
            self.skipTest("sprout is built without pagmo2")
        seeder = "pagmo:de" if "pagmo:de" in pagmo else pagmo[0]
        mine = sprout.plan(sprout.load_scenario("paper"), seeder=seeder, refiner="none", seed=2,
                           iterations=10, candidates=2)
        out = subprocess.run([os.environ["SPROUT_CLI"], "plan", "paper", "--seeder", seeder,
                              "--refine", "none", "--seed", "2", "--iterations", "10",
                              "--candidates", "2", "--quiet"],
                             capture_output=True, text=True).stdout
        cli = json.loads(out)
        for result in (mine, cli):
            del result["timing_ms"]
        self.assertEqual(mine, cli)
        self.assertEqual(mine["seeder"], seeder)
        self.assertEqual(len(mine["history"]), 10)

    def test_plan_takes_pagmo_cmaes_by_name_or_says_pagmo_is_not_built(self):
        scenario = sprout.load_scenario("paper")
        if "pagmo:cmaes" not in sprout.seeders():
            with self.assertRaisesRegex(ValueError, "pagmo:cmaes.*built with pagmo2"):
                sprout.plan(scenario, seeder="pagmo:cmaes", refiner="none", iterations=5)
            return
        result = sprout.plan(scenario, seeder="pagmo:cmaes", refiner="none", seed=4,
                             iterations=8, candidates=1)
        self.assertEqual(result["seeder"], "pagmo:cmaes")
        self.assertEqual(len(result["history"]), 8)
        again = sprout.plan(scenario, seeder="pagmo:cmaes", refiner="none", seed=4,
                            iterations=8, candidates=1)
        self.assertEqual(again["history"], result["history"])  # the seed decides
        with self.assertRaisesRegex(ValueError, "no seeder named 'pagmo:nonesuch'"):
            sprout.plan(scenario, seeder="pagmo:nonesuch", refiner="none", iterations=5)


if __name__ == "__main__":
    unittest.main()
