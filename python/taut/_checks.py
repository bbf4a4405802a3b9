"""Input checks shared by every public function: one place for the wording of errors.

Every check names the argument, and where it helps the index and the value, so that a wrong call
fails with a message that says what to fix. Integers and float32 are converted to float64 (exactly,
for the values a robot has); anything else that is not a real number is a TypeError.
"""

from __future__ import annotations

import numbers
import os

import numpy as np


def real_array(name: str, value, *, ndim: int | None = None, shape: tuple | None = None,
               finite: bool = True) -> np.ndarray:
    """``value`` as a C-contiguous float64 array, checked for dtype, shape and (unless finite is
    False, for a caller whose C++ core checks it) finiteness."""
    if type(value) is np.ndarray and value.dtype == np.float64 and value.flags.c_contiguous:
        arr = value  # the common case, already what the core takes
    else:
        arr = _converted(name, value)
    if ndim is not None and arr.ndim != ndim:
        raise ValueError(f"{name} must have {ndim} dimension(s), got shape {arr.shape}")
    if shape is not None and arr.shape != shape and (  # (the exact shape, without the scan below)
        arr.ndim != len(shape) or any(s is not None and s != a for s, a in zip(shape, arr.shape))
    ):
        want = "(" + ", ".join("any" if s is None else str(s) for s in shape) + ("," if len(shape) == 1 else "") + ")"
        raise ValueError(f"{name} must have shape {want}, got {arr.shape}")
    if finite:
        is_finite = np.isfinite(arr)
        if not is_finite.all():
            index = tuple(int(i) for i in np.argwhere(~is_finite)[0])
            where = "[" + ", ".join(map(str, index)) + "]" if index else ""
            raise ValueError(f"{name}{where} is {arr[index]}: values must be finite")
    return arr


def _converted(name: str, value) -> np.ndarray:
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{name} must be an array of real numbers, got a string: {value!r}")
    try:
        arr = np.asarray(value)
    except Exception as exc:  # ragged lists and the like
        raise TypeError(f"{name} must be an array of real numbers: {exc}") from None
    if arr.dtype == object:
        raise TypeError(f"{name} must be an array of real numbers, got {value!r}")
    if arr.dtype.kind == "b" or arr.dtype.kind not in "iuf":
        raise TypeError(f"{name} must hold real numbers, got dtype {arr.dtype}")
    return np.asarray(arr, dtype=np.float64, order="C")  # keeps 0-d values 0-d


def real_scalar(name: str, value) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {value!r}")
    value = float(value)
    if not np.isfinite(value):
        raise ValueError(f"{name} is {value}: it must be finite")
    return value


#: The one rule for tension limits, in robot files and in every solver call: a cable can only pull.
NON_NEGATIVE = "limits must be non-negative"  # the wording of the robot files' check


def whole_numbers(name: str, value, what: str) -> list[int]:
    """The items of value as Python ints: each an integer (int, numpy's; not a bool, a float or a
    string, which int() would truncate or parse), else a TypeError naming the argument."""
    try:
        items = list(value)
    except TypeError:
        raise TypeError(f"{name} must be {what}, got {value!r}") from None
    if not all(isinstance(x, numbers.Integral) and not isinstance(x, (bool, np.bool_)) for x in items):
        raise TypeError(f"{name} must be {what} (integers), got {value!r}")
    return [int(x) for x in items]


def limit(name: str, value, m: int, *, checked: bool = True) -> np.ndarray:
    """One tension limit (t_min or t_max) as an array of length m (a scalar applies to every
    cable), non-negative."""
    arr = real_array(name, value, finite=checked)
    if arr.ndim == 0:
        x = float(arr)
        if x < 0.0:
            raise ValueError(f"{name} = {x!r}: {NON_NEGATIVE}")
        return np.full(m, x)
    if arr.shape != (m,):
        raise ValueError(f"{name} must be a scalar or have shape ({m},), got {arr.shape}")
    # As arr.min() < 0.0: an array with a NaN is left to the finiteness check. For a robot's
    # few cables a Python list is cheaper to scan than a numpy reduction (~3 µs a call).
    values = arr.tolist()
    if any(x < 0.0 for x in values) and not any(x != x for x in values):
        i = int(np.flatnonzero(arr < 0.0)[0])
        raise ValueError(f"{name}[{i}] = {float(arr[i])!r}: {NON_NEGATIVE}")
    return arr


def limits(t_min, t_max, m: int, *, checked: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Tension limits as two arrays of length m (a scalar applies to every cable), each
    non-negative (``NON_NEGATIVE``; t_max ≥ t_min then makes t_max non-negative too). With checked
    False, finiteness and order are left to the C++ core (which reports them as INVALID_INPUT)."""
    lo, hi = limit("t_min", t_min, m, checked=checked), limit("t_max", t_max, m, checked=checked)
    if not checked:
        return lo, hi
    bad = np.flatnonzero(lo > hi)
    if bad.size:
        i = int(bad[0])
        raise ValueError(f"t_min[{i}] = {lo[i]} is greater than t_max[{i}] = {hi[i]}")
    return lo, hi


#: The most threads a call takes (the C++ core counts them in an int).
MAX_THREADS = 2**31 - 1


def thread_count(threads) -> int:
    """threads: None (one per core) or a whole number in 1 … MAX_THREADS."""
    if threads is None:
        return os.cpu_count() or 1
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or not 1 <= threads <= MAX_THREADS:
        raise ValueError(f"threads must be a positive integer (at most {MAX_THREADS}) or None, got {threads!r}")
    return int(threads)


def flag(name: str, value) -> bool:
    """A True/False argument: anything else (1, "no", None) is a TypeError naming it."""
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be True or False, got {value!r}")
    return bool(value)
