"""plan()'s progress callback and KeyboardInterrupt (issue 16, part 3): the callback sees the
stages in order, Ctrl-C stops the plan and returns the best path so far marked interrupted, and
an exception the callback raises stops the plan and reaches the caller. Run by CTest with
PYTHONPATH at the built module."""
import os
import signal
import threading
import unittest

import sprout


class ProgressTest(unittest.TestCase):
    def setUp(self):
        self.scenario = sprout.load_scenario("paper")

    def test_the_callback_sees_seeding_then_refinement(self):
        news = []
        result = sprout.plan(self.scenario, seed=1, iterations=1000, progress=news.append)
        self.assertFalse(result["interrupted"])
        self.assertGreater(len(news), 1)
        stages = [n["stage"] for n in news]
        # Stages only move forward: seed, then shortcut, then refine.
        order = {"seed": 0, "shortcut": 1, "refine": 2}
        self.assertEqual([order[s] for s in stages], sorted(order[s] for s in stages))
        self.assertEqual(news[-1]["stage"], "refine")
        self.assertEqual(news[-1]["step"], news[-1]["steps"])
        # The last news carries the plan's final Z; elapsed never runs backwards.
        self.assertEqual(news[-1]["best"], result["cost"]["total"])
        elapsed = [n["elapsed"] for n in news]
        self.assertEqual(elapsed, sorted(elapsed))
        # The same seed gives the same plan, watched or not.
        self.assertEqual(sprout.plan(self.scenario, seed=1, iterations=1000)["cost"]["total"],
                         result["cost"]["total"])

    def test_ctrl_c_returns_the_best_path_so_far(self):
        started = threading.Event()

        def interrupt_once_seeding_runs(news):
            if news["stage"] == "seed" and news["step"] >= 20 and not started.is_set():
                started.set()
                os.kill(os.getpid(), signal.SIGINT)  # what Ctrl-C sends

        result = sprout.plan(self.scenario, seed=1, iterations=10**7,
                             progress=interrupt_once_seeding_runs)
        self.assertTrue(started.is_set())
        self.assertTrue(result["interrupted"])
        self.assertEqual(result["status"], "feasible")
        self.assertEqual(result["stop_reason"], "interrupted")
        self.assertLess(result["iterations"], 10**7)
        self.assertEqual(len(result["path"]), 100)

    def test_an_exception_in_the_callback_stops_the_plan_and_is_raised(self):
        calls = []

        def fail(news):
            calls.append(news)
            raise ValueError("the caller's own error")

        with self.assertRaisesRegex(ValueError, "the caller's own error"):
            sprout.plan(self.scenario, seed=1, iterations=10**7, progress=fail)
        self.assertEqual(len(calls), 1)  # stopped at once, not called again


if __name__ == "__main__":
    unittest.main()
