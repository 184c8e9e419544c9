"""sprout's objective in scipy.optimize.minimize, from an MSPGPP seed: the exact Z must drop and
the path must be feasible. This is the example of docs/python.md. Run by CTest with PYTHONPATH
at the built module."""
import unittest

import numpy as np
from scipy.optimize import Bounds, minimize

import sprout


class Seeded:
    """The paper scenario, MSPGPP's best seed, and the flat objective over the seed's spline."""

    def __init__(self, seed):
        self.scenario = sprout.load_scenario("paper")
        result = sprout.plan(self.scenario, seeder="mspgpp", refiner="none", seed=seed,
                             iterations=100)
        assert result["feasible"], result["message"]
        self.z_seed = result["cost"]["total"]  # the exact Z of the seed's path
        # The seed carries its own spline (12 control points or more): x0 is the seed's path.
        controls = np.array(result["control_points"])
        self.f = sprout.FlatObjective(sprout.Objective(self.scenario), control_points=len(controls))
        self.x0 = self.f.to_vector(controls)
        self.bounds = Bounds(*self.f.bounds())


class ScipyTest(unittest.TestCase):
    def test_lbfgsb_with_the_gradient_keeping_the_best_feasible_iterate(self):
        s = Seeded(seed=3)
        f = s.f
        # L-BFGS-B sees only the smooth surrogate, whose penalty lets its optimum graze the
        # terrain by centimetres; sprout's rule (a path counts when it is feasible and better by
        # the exact Z) is kept by scoring each iterate exactly and keeping the best feasible one.
        best = {"z": s.z_seed, "x": None}

        def keep_best(x):
            e = f.evaluate(x)
            if e["feasible"] and e["total"] < best["z"]:
                best.update(z=e["total"], x=x.copy())

        res = minimize(f.value_and_gradient, s.x0, jac=True, method="L-BFGS-B", bounds=s.bounds,
                       callback=keep_best, options={"maxiter": 300})
        self.assertLess(res.fun, f.value(s.x0))
        self.assertIsNotNone(best["x"], "no feasible iterate beat the seed")
        e = f.evaluate(best["x"])
        self.assertTrue(e["feasible"])
        self.assertLess(e["total"], 0.97 * s.z_seed)  # the seed's Z drops by more than 3 %
        path = f.path(best["x"])
        np.testing.assert_array_equal(path[0], s.scenario.start)
        np.testing.assert_array_equal(path[-1], s.scenario.target)

    def test_slsqp_with_the_feasibility_constraints(self):
        for seed in (1, 3):
            s = Seeded(seed=seed)
            f = s.f
            # g(x) <= 0 with 1 m of margin; scipy wants fun(x) >= 0.
            constraint = {"type": "ineq", "fun": lambda x: -f.constraints(x, 1.0)[0],
                          "jac": lambda x: -f.constraints(x, 1.0)[1]}
            res = minimize(f.value_and_gradient, s.x0, jac=True, method="SLSQP", bounds=s.bounds,
                           constraints=[constraint], options={"maxiter": 100})
            e = f.evaluate(res.x)  # the solver's own answer, no selection
            self.assertTrue(e["feasible"], e["infeasible"])
            self.assertLess(e["total"], 0.97 * s.z_seed)
            self.assertLessEqual(f.constraints(res.x)[0].max(), 0.0)


if __name__ == "__main__":
    unittest.main()
