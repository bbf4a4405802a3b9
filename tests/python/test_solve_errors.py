"""Malformed input raises ValueError / TypeError naming the argument; a problem without a solution
is a status, never an exception; int and float32 input is converted and gives the float64 answer."""

from __future__ import annotations

import re

import numpy as np
import pytest

import problems as P
import taut

N_DOF, M = 6, 8


def names(argument: str) -> str:
    """A regex for a message that names ``argument`` as a word (A, w, t_min, t_max, cost, …)."""
    return rf"(?<![A-Za-z_]){re.escape(argument)}(?![A-Za-z_])"


@pytest.fixture
def problem():
    """A feasible spatial problem (structure matrix from the independent kinematics)."""
    rng = np.random.default_rng(7)
    A = P.structure_matrix(
        "spatial",
        P._cube_signs() * 0.5 + 0.5,
        P._cube_signs() * np.array([0.15, 0.1, 0.05]),
        [0.5, 0.5, 0.5],
        P.rotation_zyx(0.0349, 0.0524, 0.0175),
    )
    T0 = rng.uniform(20.0, 200.0, M)
    return {"A": A, "w": A @ T0, "t_min": np.full(M, 1.0), "t_max": np.full(M, 540.0), "cost": np.ones(M)}


def call(problem, **changes):
    args = {**problem, **changes}
    method = args.pop("method", "ouyang-shang")
    return taut.solve(args["A"], args["w"], args["t_min"], args["t_max"], args["cost"], method=method)


def call_batch(problem, k=3, **changes):
    args = {"A": np.stack([problem["A"]] * k), "w": np.stack([problem["w"]] * k), "t_min": problem["t_min"],
            "t_max": problem["t_max"], "cost": problem["cost"], **changes}
    threads = args.pop("threads", 1)
    method = args.pop("method", "ouyang-shang")
    warm_start = args.pop("warm_start", False)
    return taut.solve_batch(args["A"], args["w"], args["t_min"], args["t_max"], args["cost"], method=method, threads=threads,
                            warm_start=warm_start)


# --------------------------------------------------------------------------------------------------
# shapes


@pytest.mark.parametrize(
    "argument, value",
    [
        ("A", np.ones(M)),  # 1-D
        ("A", np.ones((1, N_DOF, M))),  # 3-D for solve
        ("A", np.ones((0, 2))),  # no rows
        ("A", np.ones((7, 9))),  # 7 rows: more than 6 DOF
        ("A", np.ones((6, 17))),  # 17 columns: more than 16 cables
        ("A", np.ones((2, 0))),  # no columns
        ("w", np.ones(N_DOF - 1)),
        ("w", np.ones(N_DOF + 1)),
        ("w", np.ones((N_DOF, 1))),
        ("w", np.ones((1, N_DOF))),
        ("t_min", np.ones(M - 1)),
        ("t_min", np.ones(M + 1)),
        ("t_min", np.ones((M, 1))),
        ("t_min", np.ones((1, M))),
        ("t_max", np.full(M - 1, 540.0)),
        ("t_max", np.full((2, M), 540.0)),
        ("cost", np.ones(M - 1)),
        ("cost", np.ones(M + 1)),
        ("cost", np.ones((M, 1))),
        ("cost", np.ones(())),  # a scalar cost is not a vector of m entries
    ],
    ids=lambda v: v if isinstance(v, str) else "x".join(map(str, np.shape(v))) or "scalar",
)
def test_wrong_shape_is_a_value_error_naming_the_argument(problem, argument, value):
    with pytest.raises(ValueError, match=names(argument)):
        call(problem, **{argument: value})


@pytest.mark.parametrize("argument", ["A", "w", "t_min", "t_max", "cost"])
@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_values_are_a_value_error_naming_the_argument(problem, argument, bad):
    value = np.array(problem[argument], dtype=float)
    value.flat[3] = bad
    with pytest.raises(ValueError, match=names(argument)) as info:
        call(problem, **{argument: value})
    assert str(bad).lower().lstrip("-") in str(info.value).lower()
    index = "[3]" if value.ndim == 1 else "[0, 3]"
    assert index in str(info.value), "the message should give the index of the bad entry"


@pytest.mark.parametrize("argument", ["t_min", "t_max"])
def test_non_finite_scalar_limit(problem, argument):
    with pytest.raises(ValueError, match=names(argument)):
        call(problem, **{argument: np.nan})
    with pytest.raises(ValueError, match=names(argument)):
        call(problem, **{argument: np.inf})


@pytest.mark.parametrize("argument", ["A", "w", "t_min", "t_max", "cost"])
@pytest.mark.parametrize("kind", ["complex", "str", "object", "bool", "string-scalar", "ragged", "none"])
def test_non_real_dtypes_are_a_type_error_naming_the_argument(problem, argument, kind):
    good = np.asarray(problem[argument])
    if kind == "complex":
        value = good.astype(complex)
    elif kind == "str":
        value = good.astype(str)
    elif kind == "object":
        value = good.astype(object)
    elif kind == "bool":
        value = np.ones(good.shape, dtype=bool)
    elif kind == "string-scalar":
        value = "1.0"
    elif kind == "ragged":
        value = [[1.0, 2.0], [3.0]]
    else:
        if argument == "cost":
            pytest.skip("cost=None means the default cost (all ones)")
        value = None
    with pytest.raises(TypeError, match=names(argument)):
        call(problem, **{argument: value})


def test_limits_in_the_wrong_order_name_the_cable_and_both_values(problem):
    t_min = np.full(M, 1.0)
    t_max = np.full(M, 540.0)
    t_min[5], t_max[5] = 12.5, 7.25
    with pytest.raises(ValueError) as info:
        call(problem, t_min=t_min, t_max=t_max)
    message = str(info.value)
    assert "t_min[5]" in message and "t_max[5]" in message
    assert "12.5" in message and "7.25" in message
    # scalar limits: the first cable is named
    with pytest.raises(ValueError, match=r"t_min\[0\].*12\.5.*t_max\[0\].*7\.25"):
        call(problem, t_min=12.5, t_max=7.25)
    # equal limits are allowed (a cable held at one tension)
    t_min[5] = t_max[5] = 100.0
    call(problem, t_min=t_min, t_max=t_max)


@pytest.mark.parametrize("method", ["ouyang-shang", "feasible-center"])
@pytest.mark.parametrize("n, m", [(6, 7), (6, 9), (6, 6), (3, 4), (2, 8), (1, 16)])
def test_two_redundant_cables_are_required(method, n, m):
    rng = np.random.default_rng(n * 100 + m)
    A = rng.normal(size=(n, m))
    with pytest.raises(ValueError, match=rf"{method}.*m = n \+ 2.*n = {n}.*m = {m}"):
        taut.solve(A, np.zeros(n), 0.0, 10.0, method=method)
    with pytest.raises(ValueError, match=rf"{method}.*m = n \+ 2"):
        taut.solve_batch(A[None], np.zeros(n), 0.0, 10.0, method=method)


@pytest.mark.parametrize("method", ["no-such-method", "Ouyang-Shang", "", "simplex ", None, 1, taut._core.Method.OUYANG_SHANG])
def test_unknown_method_is_a_value_error(problem, method):
    with pytest.raises(ValueError, match="method"):
        call(problem, method=method)
    with pytest.raises(ValueError, match="method"):
        call_batch(problem, method=method)


# --------------------------------------------------------------------------------------------------
# solve_batch


@pytest.mark.parametrize("threads", [0, -1, 1.5, 2.0, "2", True, False, [2], 2**31, np.int64(2**33)])
def test_bad_thread_counts(problem, threads):
    with pytest.raises(ValueError, match="threads"):  # 2**31 reached the binding, whose TypeError named nothing
        call_batch(problem, threads=threads)


@pytest.mark.parametrize("warm_start", ["no", 2, None, 1.0])
def test_warm_start_is_true_or_false(problem, warm_start):
    with pytest.raises(TypeError, match="warm_start must be True or False"):  # "no" was read as True
        call_batch(problem, warm_start=warm_start)


@pytest.mark.parametrize("threads", [None, 1, 2, 64, np.int64(2), np.int32(3)])
def test_good_thread_counts(problem, threads):
    out = call_batch(problem, threads=threads)
    assert out.ok.all()


@pytest.mark.parametrize("shape", [(4, N_DOF), (2, N_DOF), (3, N_DOF + 1), (N_DOF + 1,), (N_DOF - 1,), (3, N_DOF, 1), (1, N_DOF)])
def test_batch_wrench_shape_must_match(problem, shape):
    with pytest.raises(ValueError, match=names("w")):
        call_batch(problem, k=3, w=np.ones(shape))


def test_batch_needs_a_stack_of_matrices(problem):
    with pytest.raises(ValueError, match=names("A")):
        call_batch(problem, A=problem["A"])  # 2-D
    with pytest.raises(ValueError, match=names("A")):
        call_batch(problem, A=np.ones((3, 7, 9)))
    with pytest.raises(ValueError, match=names("A")):
        call_batch(problem, A=np.ones((3, 6, 17)))


def test_batch_non_finite_entries_name_the_item(problem):
    A = np.stack([problem["A"]] * 3)
    A[2, 4, 1] = np.nan
    with pytest.raises(ValueError, match=r"A\[2, 4, 1\]"):
        call_batch(problem, A=A)
    w = np.stack([problem["w"]] * 3)
    w[1, 0] = np.inf
    with pytest.raises(ValueError, match=r"w\[1, 0\]"):
        call_batch(problem, w=w)


@pytest.mark.parametrize("argument", ["t_min", "t_max", "cost"])
def test_batch_checks_limits_and_cost_like_solve(problem, argument):
    with pytest.raises(ValueError, match=names(argument)):
        call_batch(problem, **{argument: np.ones(M - 1)})
    with pytest.raises(TypeError, match=names(argument)):
        call_batch(problem, **{argument: np.ones(M, dtype=complex)})


def test_empty_batch(problem):
    out = taut.solve_batch(np.zeros((0, N_DOF, M)), problem["w"], 1.0, 540.0)
    assert len(out) == 0 and out.tensions.shape == (0, M) and out.status.shape == (0,)
    w = np.array(problem["w"], dtype=float)
    w[2] = np.nan
    with pytest.raises(ValueError, match=r"w\[2\] is nan"):  # no item, and still the argument is checked
        taut.solve_batch(np.zeros((0, N_DOF, M)), w, 1.0, 540.0)


# --------------------------------------------------------------------------------------------------
# no solution: a status, never an exception


@pytest.mark.parametrize("method", ["ouyang-shang", "feasible-center", "auto"])
def test_infeasible_is_a_status_with_nan_tensions(problem, method):
    r = call(problem, w=problem["w"] * 1e4, method=method)
    assert r.status == taut.Status.INFEASIBLE and not r.ok
    assert r.tensions.shape == (M,) and np.all(np.isnan(r.tensions))
    assert np.isnan(r.objective)
    assert "infeasible" in r.message
    out = call_batch(problem, w=np.stack([problem["w"], problem["w"] * 1e4, problem["w"]]), method=method)
    assert list(out.status) == [int(out.status[0]), int(taut.Status.INFEASIBLE), int(out.status[0])]
    assert out.ok[0] and not out.ok[1] and np.all(np.isnan(out.tensions[1]))


@pytest.mark.parametrize("method", ["ouyang-shang", "feasible-center"])
def test_rank_deficient_is_a_status(problem, method):
    A = problem["A"].copy()
    A[5] = A[4]  # two equal rows: rank 5
    r = call(problem, A=A, method=method)
    assert r.status == taut.Status.RANK_DEFICIENT and np.all(np.isnan(r.tensions))
    r = call(problem, A=np.zeros((N_DOF, M)), method=method)
    assert r.status == taut.Status.RANK_DEFICIENT and np.all(np.isnan(r.tensions))


def test_tight_infeasible_limits_are_a_status(problem):
    # t_min = t_max for every cable at values that do not balance w
    r = call(problem, t_min=np.full(M, 50.0), t_max=np.full(M, 50.0))
    assert r.status == taut.Status.INFEASIBLE and np.all(np.isnan(r.tensions))


# --------------------------------------------------------------------------------------------------
# conversions


def _int_problem():
    # a 2-DOF point mass with 4 cables, every number an integer
    A = np.array([[3, -4, -3, 4], [4, 4, -4, -4]])
    T0 = np.array([20, 30, 25, 40])
    return A, A @ T0, 1, 100, np.array([1, 2, 1, 3])


@pytest.mark.parametrize("dtype", [np.int64, np.int32, np.int16])
@pytest.mark.parametrize("method", ["ouyang-shang", "feasible-center"])
def test_integer_input_gives_the_float64_answer(dtype, method):
    A, w, lo, hi, c = _int_problem()
    want = taut.solve(A.astype(float), w.astype(float), float(lo), float(hi), c.astype(float), method=method)
    assert want.ok
    got = taut.solve(A.astype(dtype), w.astype(dtype), dtype(lo), dtype(hi), c.astype(dtype), method=method)
    assert got.status == want.status
    assert np.array_equal(got.tensions, want.tensions)
    assert got.objective == want.objective
    # plain Python lists and ints
    got = taut.solve(A.tolist(), w.tolist(), int(lo), int(hi), c.tolist(), method=method)
    assert got.status == want.status and np.array_equal(got.tensions, want.tensions)
    batch = taut.solve_batch(np.stack([A, A]).astype(np.int32), w.astype(np.int32), lo, hi, c.astype(np.int32),
                             method=method, warm_start=False)
    assert list(batch.status) == [int(want.status)] * 2
    assert np.array_equal(batch.tensions[1], want.tensions)
    warm = taut.solve_batch(np.stack([A, A]).astype(np.int32), w.astype(np.int32), lo, hi, c.astype(np.int32), method=method,
                            warm_start=True)
    warm64 = taut.solve_batch(np.stack([A, A]).astype(float), w.astype(float), float(lo), float(hi), c.astype(float),
                              method=method, warm_start=True)
    assert np.array_equal(warm.tensions, warm64.tensions) and np.array_equal(warm.status, warm64.status)


@pytest.mark.parametrize("method", ["ouyang-shang", "feasible-center"])
def test_float32_input_gives_the_float64_answer(problem, method):
    args32 = [np.asarray(problem[k], dtype=np.float32) for k in ("A", "w", "t_min", "t_max", "cost")]
    want = taut.solve(*[a.astype(np.float64) for a in args32], method=method)
    assert want.ok
    got = taut.solve(*args32, method=method)
    assert got.status == want.status
    assert np.array_equal(got.tensions, want.tensions)
    batch = taut.solve_batch(np.stack([args32[0]] * 3), np.stack([args32[1]] * 3), *args32[2:], method=method,
                             warm_start=False)
    assert np.array_equal(batch.tensions, np.stack([want.tensions] * 3))
    warm = taut.solve_batch(np.stack([args32[0]] * 3), np.stack([args32[1]] * 3), *args32[2:], method=method, warm_start=True)
    warm64 = taut.solve_batch(np.stack([args32[0]] * 3).astype(np.float64), np.stack([args32[1]] * 3).astype(np.float64),
                              *[a.astype(np.float64) for a in args32[2:]], method=method, warm_start=True)
    assert np.array_equal(warm.tensions, warm64.tensions)


def test_non_contiguous_input_gives_the_same_answer(problem):
    want = call(problem)
    A_f = np.asfortranarray(problem["A"])
    w_strided = np.repeat(problem["w"], 2)[::2]
    cost_reversed = problem["cost"][::-1].copy()[::-1]
    got = taut.solve(A_f, w_strided, problem["t_min"], problem["t_max"], cost_reversed, method="ouyang-shang")
    assert got.status == want.status and np.array_equal(got.tensions, want.tensions)
    A3 = np.stack([problem["A"]] * 4).transpose(0, 2, 1).copy().transpose(0, 2, 1)  # non-C-contiguous view
    assert not A3.flags.c_contiguous
    batch = taut.solve_batch(A3, problem["w"], problem["t_min"], problem["t_max"], problem["cost"], method="ouyang-shang",
                             warm_start=False)
    assert np.array_equal(batch.tensions, np.stack([want.tensions] * 4))
    warm = taut.solve_batch(A3, problem["w"], problem["t_min"], problem["t_max"], problem["cost"], method="ouyang-shang",
                            warm_start=True)
    warm_c = taut.solve_batch(np.ascontiguousarray(A3), problem["w"], problem["t_min"], problem["t_max"], problem["cost"],
                              method="ouyang-shang", warm_start=True)
    assert np.array_equal(warm.tensions, warm_c.tensions)


def test_inputs_are_not_modified(problem):
    copies = {k: np.array(v, copy=True) for k, v in problem.items()}
    call(problem)
    call_batch(problem)
    for k, v in problem.items():
        assert np.array_equal(v, copies[k]), k


def test_result_arrays_are_independent(problem):
    a, b = call(problem), call(problem)
    a.tensions[:] = 0.0
    assert np.all(b.tensions > 0.0)


def test_limits_per_sample_are_checked_and_named_as_solve_names_them():
    A = np.array([[1.0, 0.2, -0.5, 0.3, -0.9], [0.1, 1.0, 0.4, -0.7, 0.2], [0.3, -0.2, 1.0, 0.6, -0.4]])
    As = np.stack([A] * 4)
    w = A @ np.array([5.0, 6.0, 7.0, 8.0, 9.0])
    t_min = np.zeros((4, 5))
    t_min[2, 3] = -1.0
    with pytest.raises(ValueError, match=r"^t_min\[2, 3\] = -1\.0: limits must be non-negative"):
        taut.solve_sequence(As, w, t_min, 20.0)
    for t_max, message in ((-1.0, r"^t_max = -1\.0: limits must be non-negative"),
                           ([20.0, 20.0, -1.0, 20.0, 20.0], r"^t_max\[2\] = -1\.0: limits must be non-negative"),
                           ([20.0, 20.0, 20.0], r"^t_max must be a scalar, \(5,\) or \(4, 5\)"),
                           (np.full((4, 5), np.nan), r"^t_max")):
        with pytest.raises(ValueError, match=message):
            taut.solve_sequence(As, w, np.zeros((4, 5)), t_max)
    robot = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
    with pytest.raises(ValueError, match=r"^t_max = -5\.0"):
        taut.solve_trajectory(robot, np.full((3, 3), 0.5), None, [0, 0, 10, 0, 0, 0], t_min=np.ones((3, 8)), t_max=-5.0)


def test_options_that_must_be_names_or_integers_say_so():
    A = np.array([[1.0, 0.2, -0.5, 0.3, -0.9], [0.1, 1.0, 0.4, -0.7, 0.2], [0.3, -0.2, 1.0, 0.6, -0.4]])
    for mode in (["relax"], {"relax": 1}, None):
        with pytest.raises(ValueError, match=r"^on_infeasible must be one of"):
            taut.Solver((3, 5), 0.0, 20.0, on_infeasible=mode)
        with pytest.raises(ValueError, match=r"^on_infeasible must be one of"):
            taut.solve_sequence(np.stack([A] * 2), np.ones(3), 0.0, 20.0, on_infeasible=mode)
    for sizes in ((3.5, 5), ("3", "5"), (True, 5)):
        with pytest.raises(TypeError, match=r"^robot_or_sizes must be"):
            taut.Solver(sizes, 0.0, 20.0)
    assert repr(taut.Solver((np.int64(3), 5), 0.0, 20.0)).startswith("Solver(n = 3, m = 5")
    with pytest.raises(TypeError, match=r"^prefer_free_cables must be two cable indices"):
        taut.solve(A, np.ones(3), 0.0, 20.0, prefer_free_cables=(0.7, 1.2))
