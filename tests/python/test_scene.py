"""The 3-D page from Python: sprout.plan(html=FILE) writes what `sprout plan --html` writes, and
sprout.scene_html draws any paths. Run by CTest with PYTHONPATH at the built module and
SPROUT_CLI naming the sprout binary; tests/browser/ opens such pages in chromium."""
import json
import os
import re
import subprocess
import tempfile
import unittest

import numpy as np

import sprout


def scene_of(page):
    """The scene JSON the page was given."""
    m = re.search(r'<script id="sprout-scene" type="application/json">(.*?)</script>', page, re.S)
    return json.loads(m.group(1))


class SceneTest(unittest.TestCase):
    def setUp(self):
        self.scenario = sprout.load_scenario("paper")
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def test_plan_html_is_the_command_lines_page(self):
        mine = os.path.join(self.dir.name, "py.html")
        theirs = os.path.join(self.dir.name, "cli.html")
        sprout.plan(self.scenario, iterations=5, seed=2, html=mine)
        subprocess.run([os.environ["SPROUT_CLI"], "plan", "paper", "--iterations", "5", "--seed",
                        "2", "--quiet", "--out", os.devnull, "--html", theirs], check=True)
        with open(mine) as a, open(theirs) as b:
            self.assertEqual(scene_of(a.read()), scene_of(b.read()))

    def test_scene_html_of_any_paths(self):
        line = np.linspace([100, 100, 300], [850, 750, 250], 50)
        page = sprout.scene_html(self.scenario, {"straight": line}, title="mine")
        scene = scene_of(page)
        self.assertEqual(scene["title"], "mine")
        self.assertEqual([p["label"] for p in scene["paths"]], ["straight"])
        self.assertEqual(len(scene["threats"]), 4)
        self.assertIn("<title>mine</title>", page)

    def test_bad_input_is_refused_naming_the_field(self):
        bad = np.array([[100, 100, 300], [np.nan, 1, 1], [850, 750, 250]])
        with self.assertRaisesRegex(sprout.InputError, r"scene.paths\[0\]"):
            sprout.scene_html(self.scenario, [bad])
        missing = os.path.join(self.dir.name, "no", "such", "page.html")
        with self.assertRaisesRegex(sprout.InputError, "html"):
            sprout.plan(self.scenario, iterations=2, html=missing)
        self.assertFalse(os.path.exists(missing))


if __name__ == "__main__":
    unittest.main()
