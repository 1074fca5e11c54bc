"""Bad input raises ValueError with the command line's one-line message, before any work."""

import pytest

import ocplab


@pytest.mark.parametrize("problem, options, words", [
    ("no-such-problem", {}, []),
    ("lq-scalar", {"nodes": 0}, ["--nodes", "0"]),
    ("lq-scalar", {"nodes": 2.5}, ["--nodes", "2.5"]),
    ("lq-scalar", {"transcription": "lgr", "nodes": 5, "segments": 0},
     ["--transcription", "lgr", "--nodes", "5", "--segments", "0"]),
    ("lq-scalar", {"segments": 3}, ["--segments", "3"]),
    ("lq-scalar", {"transcription": "simpson"}, ["--transcription", "simpson"]),
    ("lq-scalar", {"transcription": "multiple-shooting:substeps=0"},
     ["--transcription", "multiple-shooting:substeps=0"]),
    ("lq-scalar", {"solver": "snopt"}, ["--solver", "snopt"]),
    ("lq-scalar", {"tol": 2.0}, ["--tol", "2.0"]),
    ("lq-scalar", {"tol": 0}, ["--tol", "0"]),
    ("lq-scalar", {"max_iter": -1}, ["--max-iter", "-1"]),
    ("lq-scalar", {"max_seconds": float("inf")}, ["--max-seconds", "inf"]),
    ("lq-scalar", {"hessian": "bfgs"}, ["--hessian", "bfgs"]),
    ("lq-scalar", {"mesh_tol": 1.5}, ["--mesh-tol", "1.5"]),
    ("lq-scalar", {"verify_tol": -1e-3}, ["--verify-tol", "-0.001"]),
    ("lq-scalar", {"params": {"x1": 1}}, ["--set", "x1=1"]),
    ("lq-scalar", {"params": {"x0": 1000}}, ["--set", "x0=1000"]),
    ("leo-altitude", {"params": {"solar": "high"}}, ["--set", "solar=high"]),
    ("lq-scalar", {"nodes": 100000, "transcription": "lgr", "segments": 100000},
     ["--nodes", "100000", "--transcription", "lgr", "--segments", "100000"]),
])
def test_value_error_carries_the_cli_message(cli_error, problem, options, words):
    expected = cli_error("solve", problem, *words)
    with pytest.raises(ValueError) as raised:
        ocplab.solve(problem, **options)
    assert str(raised.value) == expected


def test_an_unknown_keyword_is_a_type_error():
    with pytest.raises(TypeError, match="unexpected keyword argument 'node'"):
        ocplab.solve("lq-scalar", node=10)


def test_sweep_and_reproduce_refuse_bad_input(cli_error):
    with pytest.raises(ValueError, match=r"^--grid x0: invalid value '' \(allowed: one or more values\)$"):
        ocplab.sweep("lq-scalar", grid={"x0": []})
    with pytest.raises(ValueError) as raised:
        ocplab.sweep("lq-scalar", grid={"x0": [1, 1000]})
    assert str(raised.value) == cli_error("solve", "lq-scalar", "--set", "x0=1000")
    with pytest.raises(ValueError, match="^--grid: "):
        ocplab.sweep("lq-scalar")
    with pytest.raises(ValueError) as raised:
        ocplab.reproduce("no-such-paper")
    assert str(raised.value) == cli_error("reproduce", "no-such-paper")
    with pytest.raises(ValueError) as raised:
        ocplab.bench(["lq-scalar"], solvers=["snopt"], repeats=1)
    assert str(raised.value) == cli_error("bench", "lq-scalar", "--solvers", "snopt")
    with pytest.raises(ValueError) as raised:
        ocplab.bench(["lq-scalar"], nodes=[5, 0], repeats=1)
    assert str(raised.value) == cli_error("bench", "lq-scalar", "--nodes", "5,0")
