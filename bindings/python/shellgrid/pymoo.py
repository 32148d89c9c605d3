"""pymoo adapter: :class:`GridshellProblem` wraps a :class:`shellgrid.Problem` as a ``pymoo.core.problem.Problem``.

pymoo is imported when the class is first used (``shellgrid.pymoo`` itself imports without it).
``_evaluate`` is vectorised through :meth:`shellgrid.Problem.evaluate_batch`; rows the library rejects (a design
that cannot be generated or analysed) get ``penalty`` in every objective and ``penalty`` as constraint violation,
so pymoo's constraint domination ranks them below every feasible design.

    from pymoo.algorithms.moo.nsga2 import NSGA2
    from pymoo.optimize import minimize
    res = minimize(GridshellProblem(problem), NSGA2(pop_size=20), ("n_gen", 5), seed=1)
"""

from __future__ import annotations

from .problem import Problem

#: Objective value and constraint violation given to rows that failed.
DEFAULT_PENALTY = 1e30

_class = None


def _make_class():
    import numpy as np
    from pymoo.core.problem import Problem as PymooProblem

    class GridshellProblem(PymooProblem):
        """A shellgrid problem for pymoo: ``n_var`` genes with the library's bounds, ``n_obj`` objectives
        (minimised), ``n_ieq_constr`` constraints (``g <= 0`` feasible, pymoo's convention too).

        Attributes after each ``_evaluate``: ``last_status`` (int32 per row, 0 = evaluated).
        """

        def __init__(self, problem: Problem, penalty: float = DEFAULT_PENALTY, **kwargs):
            if not isinstance(problem, Problem):
                raise TypeError(f"GridshellProblem needs a shellgrid.Problem, not {type(problem).__name__}")
            self.problem = problem
            self.penalty = float(penalty)
            self.last_status = np.zeros(0, dtype=np.int32)
            super().__init__(
                n_var=problem.n_genes,
                n_obj=problem.n_objectives,
                n_ieq_constr=problem.n_constraints,
                xl=np.array([g.min for g in problem.genes]),
                xu=np.array([g.max for g in problem.genes]),
                vtype=float,
                **kwargs,
            )

        def _evaluate(self, x, out, *args, **kwargs):
            obj, con, status = self.problem.evaluate_batch(np.clip(np.atleast_2d(x), self.xl, self.xu))
            bad = status != 0
            obj[bad] = self.penalty
            con[bad] = self.penalty
            self.last_status = status
            out["F"] = obj
            if self.n_ieq_constr:
                out["G"] = con

    return GridshellProblem


def __getattr__(name):
    global _class
    if name == "GridshellProblem":
        if _class is None:
            _class = _make_class()
        return _class
    raise AttributeError(f"module 'shellgrid.pymoo' has no attribute {name!r}")
