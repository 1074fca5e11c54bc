"""ocplab from Python: solve, sweep, bench and reproduce, results as Python values and NumPy.

    import ocplab
    result = ocplab.solve("bryson-denham", transcription="lgr", nodes=10, segments=4)
    result.status, result.objective, result.verification    # as `ocplab solve --json` gives
    x, u = result.interpolate(numpy.linspace(0.0, 1.0, 201))  # the method's interpolation

Problems are C++ models (exact derivatives); Python chooses them by name and drives them.
The keywords are the options of `ocplab solve` (``max_iter`` for ``--max-iter``), read by the
same code, so that bad input raises ValueError with the command line's one-line message and a
solver failure is a status.  A problem compiled into a shared library that registers it with
``ocplab::RegisterProblem`` becomes solvable once the library is loaded (load_library).
"""

import numbers

import numpy

from . import _ocplab

__all__ = ["Result", "bench", "load_library", "papers", "problems", "reproduce", "solve",
           "solvers", "sweep", "transcriptions"]

# Keyword -> option of `ocplab solve`.
_OPTIONS = {
    "transcription": "--transcription", "nodes": "--nodes", "segments": "--segments",
    "solver": "--solver", "tol": "--tol", "max_iter": "--max-iter",
    "max_seconds": "--max-seconds", "hessian": "--hessian", "verbose": "--verbose",
    "warm_start": "--warm-start", "mesh_tol": "--mesh-tol",
    "mesh_iterations": "--mesh-iterations", "verify_tol": "--verify-tol",
}
_FLAGS = {"accept_acceptable": "--accept-acceptable"}
# The solver options that bench() takes beside its lists (those of `ocplab bench`).
_BENCH_OPTIONS = ("tol", "max_iter", "max_seconds", "hessian", "warm_start")


def _text(value):
    """A value as the command line would be given it: integers in decimal, reals in Python's
    shortest round-trip form (the same double when read back), text unchanged."""
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        return repr(float(value))
    return str(value)


def _assignments(params):
    return ["%s=%s" % (name, _text(value)) for name, value in (params or {}).items()]


def _words(options, params=None):
    words = []
    for keyword, value in options.items():
        if keyword in _FLAGS:
            if value:
                words.append(_FLAGS[keyword])
        elif keyword in _OPTIONS:
            if value is not None:
                words.append("%s=%s" % (_OPTIONS[keyword], _text(value)))
        else:
            raise TypeError("unexpected keyword argument '%s' (allowed: %s)"
                            % (keyword, ", ".join(sorted(list(_OPTIONS) + list(_FLAGS)))))
    words += ["--set=" + assignment for assignment in _assignments(params)]
    return words


def _frame(rows, frame):
    if not frame:
        return rows
    import pandas  # only when asked for: pandas is optional
    return pandas.json_normalize(rows)


class Result:
    """One solve: the fields of `ocplab solve --json` and the trajectory as NumPy arrays.

    status, message, verdict, objective, reference, iterations, kkt_factorisations, time
    (`time_s`), nlp, verification, derived, parameters: Python values equal to the command
    line's JSON.
    t (n,), x (n, nx), u (n, nu): the transcription's nodes; costates (n, nx) when the
    method estimates them, else None.
    """

    def __init__(self, handle):
        self._handle = handle
        self.json = handle.json()
        self.t = numpy.asarray(handle.t)
        self.x = numpy.asarray(handle.x)
        self.u = numpy.asarray(handle.u)
        costates = numpy.asarray(handle.costates)
        self.costates = costates if costates.size else None
        self.state_names = list(handle.state_names)
        self.control_names = list(handle.control_names)

    def __getattr__(self, name):
        fields = self.__dict__.get("json", {})
        key = "time_s" if name == "time" else name
        if key in fields:
            return fields[key]
        raise AttributeError(name)

    def interpolate(self, t):
        """State and control at the times t (a number or an array) by the method's own
        interpolation: arrays (len(t), nx) and (len(t), nu), or (nx,) and (nu,) for a number."""
        times = numpy.asarray(t, dtype=float)
        x, u = self._handle.interpolate(numpy.atleast_1d(times).ravel())
        if times.ndim == 0:
            return x[0], u[0]
        return x, u

    def __repr__(self):
        return "<ocplab.Result %s %s objective=%r verified=%r>" % (
            self.json["problem"], self.json["status"], self.json["objective"],
            self.json["verdict"]["verified"])


def problems():
    """Every problem: name, description, parameters (name, default, range or choices, unit,
    description, allowed)."""
    return _ocplab.problems()


def transcriptions():
    """Every transcription: name, description and the --nodes / --segments it accepts."""
    return _ocplab.transcriptions()


def solvers():
    """The NLP solver names."""
    return _ocplab.solvers()


def papers():
    """The names of the papers that reproduce() runs."""
    return _ocplab.papers()


def solve(problem, params=None, **options):
    """Solves `problem` (a name of problems()) with parameters `params` ({name: value}) and the
    options of `ocplab solve` as keywords: transcription, nodes, segments, solver, tol,
    max_iter, max_seconds, hessian, verbose, warm_start, mesh_tol, mesh_iterations, verify_tol,
    accept_acceptable.  Returns a Result; raises ValueError for bad input."""
    return Result(_ocplab.solve(str(problem), _words(options, params)))


def sweep(problem, grid=None, cases=None, params=None, frame=False, **options):
    """Solves `problem` once per case: the product of `grid` ({parameter: [values]}, the first
    parameter outermost) or each of `cases` ([{parameter: value}]), with `params` and the
    options of solve() for all.  Returns one dict per case: "case" (the setting, as text) and
    the fields of `ocplab solve --json`; a pandas DataFrame with frame=True."""
    axes = [(name, [_text(v) for v in values]) for name, values in (grid or {}).items()]
    settings = [_assignments(case) for case in (cases or [])]
    return _frame(_ocplab.sweep(str(problem), axes, settings, _words(options, params)), frame)


def bench(problems, transcriptions=("hermite-simpson",), solvers=("ipopt",), nodes=(100, 1000),
          segments=1, repeats=7, params=None, frame=False, **options):
    """The matrix of `ocplab bench`: one dict per cell (problem, transcription, solver, nodes,
    refused, succeeded, reason, median_time_s, runs); keywords tol, max_iter, max_seconds,
    hessian and warm_start as in solve()."""
    if isinstance(problems, str):
        problems = [problems]
    for keyword in options:
        if keyword not in _BENCH_OPTIONS:
            raise TypeError("unexpected keyword argument '%s' (allowed: %s)"
                            % (keyword, ", ".join(_BENCH_OPTIONS)))
    return _frame(_ocplab.bench(list(problems), list(transcriptions), list(solvers),
                                [int(n) for n in nodes], int(segments), int(repeats),
                                _words(options, params)), frame)


def reproduce(paper, frame=False):
    """The rows of `ocplab reproduce PAPER --json` (paper, table, case, quantity, paper value,
    ours, rel_diff, verification_error, verified, kind, cause, note); "all" for every paper."""
    return _frame(_ocplab.reproduce(str(paper)), frame)


def load_library(path):
    """Loads a shared library whose static initialisers register problems
    (ocplab::RegisterProblem); they are in problems() and solvable from then on."""
    _ocplab.load_library(str(path))
