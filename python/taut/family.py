"""Robot families: named design parameters mapped to robots, for design studies (``taut.study``).

A family is a base robot and a list of transforms whose amounts are expressions of the
parameters. In a study file (YAML) or as a dict::

    base: caroca-pulleys             # a shipped model, a robot file (relative to the study file) or
                                     # a robot dict
    parameters:                      # each: a range (continuous) and/or a grid of values
      frame_scale: {range: [0.8, 1.4], count: 4}     # count points, ends included
      platform_scale: {values: [0.5, 1.0, 1.5]}      # a list: a grid, and the only values drawn
      dx: {range: [-0.5, 0.5], step: 0.25}
    transforms:                      # applied in order to the base robot
      - scale_frame: frame_scale                     # anchors scaled about the centre of their box
      - scale_platform: [platform_scale, platform_scale, 1]   # one factor, or one per axis
      - move_anchors: {cables: [0, 4], by: [dx, 0, 0]}        # translate the frame anchors of cables
      - move_attachments: {cables: [1], by: [0, 0, 0.01 * dx]}
      - tension_limits: {min: 1, max: 500 * frame_scale}      # a scalar or one per cable
      - pulley_radius: 0.02 + 0.01 * frame_scale             # every pulley of the base robot
      - mass: 25 * platform_scale ** 3

An amount is a number or an expression: numbers, parameter names, + − * / ** and parentheses,
and the functions ``sqrt``, ``sin``, ``cos``, ``tan``, ``radians``, ``abs``, ``min``, ``max``
(the constant ``pi`` too); ``min`` and ``max`` take two or more arguments, the others one (another
count, or a function's name used as a value, is a FamilyError). ``**`` is a float power
(``math.pow``): a negative number to a fractional power (as ``sqrt`` of a negative), a power too
large for a float or a division by zero is an error of the design that meets it (``InvalidDesign``:
an invalid row of a study; a FamilyError from ``Family.check`` at the nominal design or a range's
end). A family may also be a Python callable: ``Family.from_callable(build,
parameters)`` with ``build(**values)`` returning a ``Robot`` or a robot dict (it must be picklable
to run on a cluster: a module-level function).

``scale_frame: s`` maps every frame anchor b to c + s·(b − c), c the centre of the box of the
base anchors (``{factor: s, about: [x, y, z]}`` for another centre). ``scale_platform: s`` maps
every platform attachment r to s·r (about the platform reference point), and the centre of mass
and the vertices of the platform's body (``platform_shape``) with it; mass and inertia are left as
they are (``mass`` sets the mass).

Errors (``FamilyError``, a ``ValueError``, naming the field and the value) come before any work:
an unknown parameter (in an expression or a design), a parameter without a range or values, an
expression that does not parse, a base that is not a robot (fewer cables than DOF, ...), and a
range whose end makes the robot invalid (``Family.check``: each range end with the other
parameters at their nominal values). A design inside the ranges whose robot is invalid (a winch
moved onto another one halfway) is no error: ``Family.robot`` raises ``InvalidDesign`` with the
reason, and the study keeps a row marked invalid with it.

Frame anchors that differ in the base must differ in every design (two cables on one winch
position would make a degenerate robot); anchors that the base already shares (two cables from
one pulley) may stay shared.
"""

from __future__ import annotations

import ast
import copy
import math
import operator
import pathlib
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from .robot import Robot, RobotFileError, _suggest, model_path, shipped_models

__all__ = ["Family", "FamilyError", "InvalidDesign", "Parameter", "TRANSFORMS"]

#: Frame anchors closer than this (m) coincide.
SAME_ANCHOR = 1e-9


class FamilyError(ValueError):
    """A family, a parameter or a design that cannot be used: raised before any work."""


class InvalidDesign(ValueError):
    """One design's robot is not a valid robot; the message is the reason, kept in the study's row."""


def checked_mapping(where: str, value, keys, required=(), error=FamilyError) -> Mapping:
    """value, when it is a mapping whose keys are among ``keys`` and include ``required``; else ``error`` naming where."""
    # where == "": the file's top level, whose keys are named alone
    if not isinstance(value, Mapping):
        raise error(f"{where or 'the file'} = {value!r}: must be a mapping with keys {', '.join(keys)}")
    for key in value:
        if key not in keys:
            raise error(f"unknown key '{f'{where}.{key}' if where else key}'{_suggest(str(key), keys)}; "
                        f"{where or 'the file'} has {', '.join(keys)}")
    for key in required:
        if key not in value:
            raise error(f"missing key '{f'{where}.{key}' if where else key}'")
    return value


# --- expressions -----------------------------------------------------------------------------------

# ** is math.pow: a float or an error (a negative number to a fractional power is a math domain
# error, as sqrt of a negative, not a complex number; a result too large for a float a range error),
# never an exact integer power that takes forever (9 ** 9 ** 9)
_BINARY = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv,
           ast.Pow: math.pow}
_UNARY = {ast.USub: operator.neg, ast.UAdd: operator.pos}
_FUNCTIONS = {"sqrt": math.sqrt, "sin": math.sin, "cos": math.cos, "tan": math.tan, "radians": math.radians,
              "abs": abs, "min": min, "max": max}
_CONSTANTS = {"pi": math.pi}
#: functions of two or more arguments; the others take one
_MANY = ("min", "max")


@dataclass(frozen=True)
class Expression:
    """An amount of a transform: a number or an arithmetic expression of the parameters."""

    text: str
    names: frozenset
    tree: ast.AST = field(compare=False, repr=False)

    @classmethod
    def parse(cls, where: str, value) -> "Expression":
        if isinstance(value, bool) or not isinstance(value, (int, float, str)):
            raise FamilyError(f"{where} = {value!r}: an amount is a number or an expression of the parameters")
        text = str(value)
        try:
            tree = ast.parse(text, mode="eval").body
        except SyntaxError:
            raise FamilyError(f"{where} = {text!r}: not an expression") from None
        names, called = set(), set()
        for node in ast.walk(tree):  # (breadth first: a call before the name it calls)
            if isinstance(node, ast.Name):
                if node.id in _FUNCTIONS and id(node) not in called:
                    raise FamilyError(f"{where} = {text!r}: {node.id} is a function: call it, {node.id}(...)")
                names.add(node.id)
            elif isinstance(node, ast.Call):
                if not isinstance(node.func, ast.Name) or node.func.id not in _FUNCTIONS or node.keywords:
                    shown = ast.unparse(node.func)
                    raise FamilyError(f"{where} = {text!r}: {shown}() is not a function of expressions "
                                      f"({', '.join(_FUNCTIONS)})")
                name = node.func.id
                if (len(node.args) < 2) if name in _MANY else (len(node.args) != 1):
                    raise FamilyError(f"{where} = {text!r}: {name}() takes "
                                      f"{'two or more arguments' if name in _MANY else 'one argument'}, "
                                      f"got {len(node.args)}")
                called.add(id(node.func))
            elif not isinstance(node, (ast.Constant, ast.BinOp, ast.UnaryOp, ast.Load, ast.Call, ast.Name,
                                       *_BINARY, *_UNARY)):
                raise FamilyError(f"{where} = {text!r}: {type(node).__name__} is not allowed in an expression "
                                  f"(numbers, parameters, + - * / ** and {', '.join(_FUNCTIONS)})")
            if isinstance(node, ast.Constant) and (isinstance(node.value, bool) or not isinstance(node.value, (int, float))):
                raise FamilyError(f"{where} = {text!r}: {node.value!r} is not a number")
        return cls(text, frozenset(names - set(_CONSTANTS) - set(_FUNCTIONS)), tree)

    def __call__(self, values: Mapping) -> float:
        return float(self._eval(self.tree, values))

    def _eval(self, node, values):
        if isinstance(node, ast.Constant):
            return node.value
        if isinstance(node, ast.Name):
            return values[node.id] if node.id in values else _CONSTANTS[node.id]
        if isinstance(node, ast.BinOp):
            return _BINARY[type(node.op)](self._eval(node.left, values), self._eval(node.right, values))
        if isinstance(node, ast.UnaryOp):
            return _UNARY[type(node.op)](self._eval(node.operand, values))
        return _FUNCTIONS[node.func.id](*(self._eval(a, values) for a in node.args))


def _amounts(where: str, value, count: int | None = None) -> list[Expression]:
    """One expression, or a list of them (of ``count`` entries when given)."""
    if isinstance(value, (list, tuple)):
        if count is not None and len(value) != count:
            raise FamilyError(f"{where} = {value!r}: give {count} amounts (one per coordinate)")
        return [Expression.parse(f"{where}[{i}]", v) for i, v in enumerate(value)]
    return [Expression.parse(where, value)]


# --- parameters ------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Parameter:
    """A design parameter: a continuous range [lower, upper] (for samples and optimisers), and the
    grid of values a full-grid study takes (``values``; from ``count`` or ``step`` over the range, or
    given). A parameter given by ``values`` alone is discrete: samples and optimisers draw among them."""

    name: str
    lower: float
    upper: float
    values: tuple | None  # the grid; None: continuous only
    discrete: bool = False
    nominal: float | None = None  # the value of the checks; default the middle of the range

    @classmethod
    def parse(cls, name: str, spec) -> "Parameter":
        where = f"parameters.{name}"
        if not isinstance(name, str) or not name.isidentifier() or name in _FUNCTIONS or name in _CONSTANTS:
            raise FamilyError(f"parameter name {name!r}: must be an identifier, not a function or constant name")
        if not isinstance(spec, Mapping):
            raise FamilyError(f"{where} = {spec!r}: a parameter is a mapping: range: [lo, hi] with count or step, "
                              f"or values: [...]")
        keys = ("range", "count", "step", "values", "nominal")
        for key in spec:
            if key not in keys:
                raise FamilyError(f"unknown key '{where}.{key}'{_suggest(key, keys)}; a parameter has {', '.join(keys)}")

        def number(label, x):
            if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
                raise FamilyError(f"{where}.{label} = {x!r}: must be a finite number")
            return float(x)

        values = None
        if "values" in spec:
            if "range" in spec or "count" in spec or "step" in spec:
                raise FamilyError(f"{where}: give values, or a range (with count or step), not both")
            raw = spec["values"]
            if not isinstance(raw, (list, tuple)) or not raw:
                raise FamilyError(f"{where}.values = {raw!r}: must be a non-empty list of numbers")
            values = tuple(number(f"values[{i}]", v) for i, v in enumerate(raw))
            lower, upper, discrete = min(values), max(values), True
        else:
            if "range" not in spec:
                raise FamilyError(f"{where}: give a range: [lower, upper] (with count or step for a grid) or values")
            rng = spec["range"]
            if not isinstance(rng, (list, tuple)) or len(rng) != 2:
                raise FamilyError(f"{where}.range = {rng!r}: must be [lower, upper]")
            lower, upper = number("range[0]", rng[0]), number("range[1]", rng[1])
            if upper < lower:
                raise FamilyError(f"{where}.range = {list(rng)}: the upper end is below the lower one")
            discrete = False
            if "count" in spec and "step" in spec:
                raise FamilyError(f"{where}: give count or step, not both")
            if "count" in spec:
                count = spec["count"]
                if isinstance(count, bool) or not isinstance(count, int) or count < 1 or (count == 1) != (upper == lower):
                    want = f"1 (the range {lower:g} … {upper:g} is one value)" if upper == lower else "an integer ≥ 2"
                    raise FamilyError(f"{where}.count = {count!r}: must be {want}")
                values = tuple(float(v) for v in np.linspace(lower, upper, count))
            elif "step" in spec:
                step = number("step", spec["step"])
                span = (upper - lower) / step if step > 0 else -1.0
                if not step > 0 or abs(span - round(span)) > 1e-9 * max(1.0, span):
                    raise FamilyError(f"{where}.step = {step!r}: must be positive and divide the range "
                                      f"{lower:g} … {upper:g} into whole steps")
                values = tuple(float(v) for v in np.linspace(lower, upper, int(round(span)) + 1))
        nominal = None
        if "nominal" in spec:
            nominal = number("nominal", spec["nominal"])
            if not lower <= nominal <= upper:
                raise FamilyError(f"{where}.nominal = {nominal:g}: outside the range {lower:g} … {upper:g}")
            if discrete and nominal not in values:
                raise FamilyError(f"{where}.nominal = {nominal:g}: not one of its values {list(values)}")
        return cls(name, lower, upper, values, discrete, nominal)

    @property
    def middle(self) -> float:
        """The nominal value: given, else the grid value nearest the middle of the range."""
        if self.nominal is not None:
            return self.nominal
        centre = 0.5 * (self.lower + self.upper)
        if self.values is None:
            return centre
        return min(self.values, key=lambda v: (abs(v - centre), v))

    def from_unit(self, u: float) -> float:
        """The value at u ∈ [0, 1] of the range (a discrete parameter: the value of that quantile)."""
        if self.discrete:
            ordered = sorted(self.values)
            return ordered[min(int(u * len(ordered)), len(ordered) - 1)]
        return self.lower + u * (self.upper - self.lower)

    def check(self, value, where: str = "") -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)) or not math.isfinite(value):
            raise FamilyError(f"{where}{self.name} = {value!r}: must be a finite number")
        value = float(value)
        span = 1e-12 * max(1.0, abs(self.lower), abs(self.upper))
        if self.discrete and not any(abs(value - v) <= span for v in self.values):
            raise FamilyError(f"{where}{self.name} = {value:g}: not one of its values {list(self.values)}")
        if not self.lower - span <= value <= self.upper + span:
            raise FamilyError(f"{where}{self.name} = {value:g}: outside its range {self.lower:g} … {self.upper:g}")
        return value

    def describe(self) -> dict:
        out = {"range": [self.lower, self.upper]}
        if self.values is not None:
            out["values"] = list(self.values)
        if self.discrete:
            out["discrete"] = True
        return out


# --- transforms ------------------------------------------------------------------------------------

def _cables(where: str, value, m: int) -> list[int]:
    if value == "all":
        return list(range(m))
    if not isinstance(value, (list, tuple)) or not value:
        raise FamilyError(f"{where} = {value!r}: a list of cable indices (from 0) or 'all'")
    for c in value:
        if isinstance(c, bool) or not isinstance(c, int) or not 0 <= c < m:
            raise FamilyError(f"{where}: cable {c!r} is not a cable index of the base robot (0 … {m - 1})")
    return list(value)


class _Transform:
    """One step of the family: parsed once, applied to a robot dict for each design."""

    def __init__(self, where: str, spec, base: dict, dim: int):
        self.where, self.dim, self.m = where, dim, len(base["frame_anchors"])
        self.names: set = set()
        self.setup(spec, base)

    def amounts(self, where, value, count=None):
        found = _amounts(where, value, count)
        for e in found:
            self.names |= e.names
        return found

    def vector(self, expressions, values) -> np.ndarray:
        numbers = np.array([e(values) for e in expressions])
        return np.broadcast_to(numbers, (self.dim,)) if len(numbers) == 1 else numbers

    def mapping(self, spec, keys, required):
        return checked_mapping(self.where, spec, keys, required, FamilyError)


class _ScaleFrame(_Transform):
    def setup(self, spec, base):
        if isinstance(spec, Mapping):
            spec = self.mapping(spec, ("factor", "about"), ("factor",))
            about = spec.get("about")
            self.factor = self.amounts(f"{self.where}.factor", spec["factor"], None)
        else:
            about, self.factor = None, self.amounts(self.where, spec)
        if len(self.factor) not in (1, self.dim):
            raise FamilyError(f"{self.where}: give one factor or {self.dim} (one per axis)")
        anchors = np.asarray(base["frame_anchors"], dtype=float)
        if about is None:
            self.about = 0.5 * (anchors.min(axis=0) + anchors.max(axis=0))
        else:
            numbers = isinstance(about, (list, tuple)) and all(
                isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in about)
            if not numbers or len(about) != self.dim:
                raise FamilyError(f"{self.where}.about = {about!r}: a point of {self.dim} numbers (m)")
            self.about = np.array(about, dtype=float)

    def apply(self, d, values):
        s = self.vector(self.factor, values)
        d["frame_anchors"] = (self.about + s * (np.asarray(d["frame_anchors"]) - self.about)).tolist()


class _ScalePlatform(_Transform):
    def setup(self, spec, base):
        self.factor = self.amounts(self.where, spec)
        if len(self.factor) not in (1, self.dim):
            raise FamilyError(f"{self.where}: give one factor or {self.dim} (one per axis)")

    def apply(self, d, values):
        s = self.vector(self.factor, values)
        if d.get("platform_attachments") is not None:
            d["platform_attachments"] = (s * np.asarray(d["platform_attachments"], dtype=float)).tolist()
        if d.get("center_of_mass") is not None:
            d["center_of_mass"] = (s * np.asarray(d["center_of_mass"], dtype=float)).tolist()
        if d.get("platform_shape") is not None:
            shape = d["platform_shape"]
            d["platform_shape"] = {**shape, "vertices": (s * np.asarray(shape["vertices"], dtype=float)).tolist()}


class _Move(_Transform):
    key = "frame_anchors"

    def setup(self, spec, base):
        spec = self.mapping(spec, ("cables", "by"), ("cables", "by"))
        self.cables = _cables(f"{self.where}.cables", spec["cables"], self.m)
        self.by = self.amounts(f"{self.where}.by", spec["by"], self.dim)
        if not isinstance(spec["by"], (list, tuple)):
            raise FamilyError(f"{self.where}.by = {spec['by']!r}: a vector of {self.dim} amounts")

    def apply(self, d, values):
        points = np.asarray(d[self.key], dtype=float)
        points[self.cables] += self.vector(self.by, values)
        d[self.key] = points.tolist()


class _MoveAttachments(_Move):
    key = "platform_attachments"


class _Limits(_Transform):
    def setup(self, spec, base):
        spec = self.mapping(spec, ("min", "max"), ())
        self.limits = {}
        for key in ("min", "max"):
            if key in spec:
                found = self.amounts(f"{self.where}.{key}", spec[key])
                if isinstance(spec[key], (list, tuple)) and len(found) != self.m:
                    raise FamilyError(f"{self.where}.{key}: give one limit or {self.m} (one per cable)")
                self.limits[key] = (found, isinstance(spec[key], (list, tuple)))

    def apply(self, d, values):
        tl = dict(d["tension_limits"])
        for key, (found, per_cable) in self.limits.items():
            tl[key] = [e(values) for e in found] if per_cable else found[0](values)
        d["tension_limits"] = tl


class _PulleyRadius(_Transform):
    def setup(self, spec, base):
        if not base.get("pulleys") or all(p is None for p in base["pulleys"]):
            raise FamilyError(f"{self.where}: the base robot {base['name']!r} has no pulleys to resize")
        self.radius = self.amounts(self.where, spec)
        if len(self.radius) != 1:
            raise FamilyError(f"{self.where}: one radius for every pulley")

    def apply(self, d, values):
        r = self.radius[0](values)
        d["pulleys"] = [None if p is None else {**p, "radius": r} for p in d["pulleys"]]


class _Mass(_Transform):
    def setup(self, spec, base):
        self.mass = self.amounts(self.where, spec)
        if len(self.mass) != 1:
            raise FamilyError(f"{self.where}: one mass, kg")

    def apply(self, d, values):
        d["mass"] = self.mass[0](values)


#: transform name → what it does (the module docstring has the details)
TRANSFORMS = {
    "scale_frame": _ScaleFrame,
    "scale_platform": _ScalePlatform,
    "move_anchors": _Move,
    "move_attachments": _MoveAttachments,
    "tension_limits": _Limits,
    "pulley_radius": _PulleyRadius,
    "mass": _Mass,
}


# --- the family --------------------------------------------------------------------------------------

def _base_robot(base, relative_to: pathlib.Path | None) -> Robot:
    if isinstance(base, Robot):
        return base
    if isinstance(base, Mapping):
        try:
            return Robot.from_dict(base)
        except RobotFileError as exc:
            raise FamilyError(f"base: {exc}") from None
    if not isinstance(base, (str, pathlib.Path)):
        raise FamilyError(f"base = {base!r}: a shipped model name, a robot file or a robot mapping")
    if str(base) in shipped_models():
        return Robot.load(model_path(str(base)))
    path = pathlib.Path(base)
    if not path.is_absolute() and relative_to is not None:
        path = relative_to / path
    if not path.exists():
        raise FamilyError(f"base = {str(base)!r}: no such robot file, and not a shipped model "
                          f"({', '.join(shipped_models())})")
    try:
        return Robot.load(path)
    except RobotFileError as exc:
        raise FamilyError(f"base: {exc}") from None


class Family:
    """Named parameters → robots. Make one with ``Family.from_dict`` (the study file's ``family``),
    ``Family.load`` (a YAML file) or ``Family.from_callable``; ``family.robot(values)`` builds one
    design's robot. Picklable (to send to Dask workers)."""

    def __init__(self, name: str, parameters: list[Parameter], spec: dict | None, base: Robot | None,
                 build: Callable | None = None):
        self.name = name
        self.parameters = {p.name: p for p in parameters}
        self.spec, self.base, self.build = spec, base, build
        self._transforms = None
        if build is None:
            self._compile()
        if not self.parameters:
            raise FamilyError("parameters: a family needs at least one parameter")

    def __reduce__(self):
        return (Family, (self.name, list(self.parameters.values()), self.spec, self.base, self.build))

    def _compile(self):
        base = self.base.to_dict()
        transforms = self.spec.get("transforms") or []
        if not isinstance(transforms, list):
            raise FamilyError(f"transforms = {transforms!r}: a list of transforms, each a mapping of one key")
        self._transforms = []
        used = set()
        for i, entry in enumerate(transforms):
            where = f"transforms[{i}]"
            if not isinstance(entry, Mapping) or len(entry) != 1:
                raise FamilyError(f"{where} = {entry!r}: a mapping of one transform name to its amount "
                                  f"({', '.join(TRANSFORMS)})")
            (key, value), = entry.items()
            if key not in TRANSFORMS:
                raise FamilyError(f"{where}: unknown transform {key!r}{_suggest(key, TRANSFORMS)}; the transforms "
                                  f"are {', '.join(TRANSFORMS)}")
            step = TRANSFORMS[key](f"{where}.{key}", value, base, self.base.dim)
            unknown = sorted(step.names - set(self.parameters))
            if unknown:
                raise FamilyError(f"{where}.{key}: unknown parameter {unknown[0]!r}{_suggest(unknown[0], self.parameters)}; "
                                  f"the parameters are {', '.join(self.parameters)}")
            used |= step.names
            self._transforms.append(step)
        unused = [p for p in self.parameters if p not in used]
        if unused:
            raise FamilyError(f"parameters.{unused[0]}: no transform uses it (a parameter that changes nothing)")

    @classmethod
    def from_dict(cls, spec: Mapping, relative_to=None) -> "Family":
        """The family of a mapping (see the module docstring); ``relative_to``: the folder a base robot
        file is relative to."""
        if not isinstance(spec, Mapping):
            raise FamilyError(f"family = {spec!r}: a mapping with base, parameters and transforms")
        keys = ("name", "base", "parameters", "transforms")
        for key in spec:
            if key not in keys:
                raise FamilyError(f"unknown key 'family.{key}'{_suggest(key, keys)}; a family has {', '.join(keys)}")
        for key in ("base", "parameters"):
            if key not in spec:
                raise FamilyError(f"missing key 'family.{key}'")
        if not isinstance(spec["parameters"], Mapping):
            raise FamilyError(f"parameters = {spec['parameters']!r}: a mapping of parameter names")
        base = _base_robot(spec["base"], None if relative_to is None else pathlib.Path(relative_to))
        parameters = [Parameter.parse(k, v) for k, v in spec["parameters"].items()]
        plain = {k: (v if k != "base" or not isinstance(v, (str, pathlib.Path)) else str(v)) for k, v in spec.items()}
        name = str(spec.get("name") or f"{base.name} family")
        return cls(name, parameters, copy.deepcopy(dict(plain)), base)

    @classmethod
    def load(cls, path) -> "Family":
        import yaml

        path = pathlib.Path(path)
        return cls.from_dict(yaml.safe_load(path.read_text(encoding="utf-8")), relative_to=path.parent)

    @classmethod
    def from_callable(cls, build: Callable, parameters: Mapping, name: str | None = None) -> "Family":
        """A family from ``build(**values)`` → ``Robot`` (or a robot dict); ``parameters``: name → the
        parameter's mapping (range / count / step / values), as in a family file."""
        if not callable(build):
            raise FamilyError(f"build = {build!r}: must be callable")
        found = [Parameter.parse(k, v) for k, v in parameters.items()]
        return cls(name or getattr(build, "__name__", "family"), found, None, None, build)

    # --- designs ---

    @property
    def names(self) -> list[str]:
        return list(self.parameters)

    def nominal(self) -> dict:
        return {name: p.middle for name, p in self.parameters.items()}

    def design(self, values: Mapping, where: str = "") -> dict:
        """The checked values of one design: every parameter, each in its range; FamilyError otherwise."""
        if not isinstance(values, Mapping):
            raise FamilyError(f"{where}design {values!r}: a mapping of parameter names to values")
        for name in values:
            if name not in self.parameters:
                raise FamilyError(f"{where}unknown parameter {name!r}{_suggest(name, self.parameters)}; the parameters "
                                  f"of {self.name} are {', '.join(self.parameters)}")
        missing = [n for n in self.parameters if n not in values]
        if missing:
            raise FamilyError(f"{where}design {dict(values)}: no value for parameter {missing[0]!r}")
        return {name: self.parameters[name].check(values[name], where) for name in self.parameters}

    def robot(self, values: Mapping) -> Robot:
        """The robot of one design (values checked by ``design`` first: FamilyError for a missing,
        unknown or out-of-range value). Raises InvalidDesign with the reason when the design's robot is
        not valid."""
        values = self.design(values)
        if self.build is not None:
            try:
                made = self.build(**values)
                robot = made if isinstance(made, Robot) else Robot.from_dict(made)
            except (RobotFileError, ValueError) as exc:
                raise InvalidDesign(str(exc)) from None
            return robot
        d = self.base.to_dict()
        for step in self._transforms:
            try:
                step.apply(d, values)
            except (ArithmeticError, ValueError) as exc:
                raise InvalidDesign(f"{step.where}: {exc}") from None
        shown = ", ".join(f"{k} = {v:g}" for k, v in values.items())
        d["name"] = f"{self.base.name} ({shown})"
        try:
            robot = Robot.from_dict(d)
        except RobotFileError as exc:
            raise InvalidDesign(str(exc)) from None
        self._check_anchors(robot)
        return robot

    def _check_anchors(self, robot: Robot) -> None:
        base, now = self.base.anchors, robot.anchors
        m = len(now)
        for i in range(m):
            for j in range(i + 1, m):
                if (np.abs(now[i] - now[j]).max() <= SAME_ANCHOR
                        and np.abs(base[i] - base[j]).max() > SAME_ANCHOR):
                    point = ", ".join(f"{v:g}" for v in now[i])
                    raise InvalidDesign(f"frame anchors {i} and {j} coincide at ({point}): two winches in one place")

    def check(self) -> None:
        """Builds the nominal design and, for each parameter, the ends of its range with the others
        nominal; raises FamilyError naming the parameter, the value and the reason for the first that
        is not a valid robot. Designs between the ends are checked as they are evaluated."""
        nominal = self.nominal()
        trials = [("", nominal)]
        for name, p in self.parameters.items():
            for end in (p.lower, p.upper):
                trials.append((name, {**nominal, name: end}))
        for name, values in trials:
            try:
                self.robot(values)
            except InvalidDesign as exc:
                if not name:
                    shown = ", ".join(f"{k} = {v:g}" for k, v in values.items())
                    raise FamilyError(f"{self.name}: the nominal design ({shown}) is not a valid robot: {exc}") from None
                p = self.parameters[name]
                raise FamilyError(f"parameters.{name}: the range {p.lower:g} … {p.upper:g} makes an invalid robot at "
                                  f"{name} = {values[name]:g} (the others nominal): {exc}") from None

    def describe(self) -> dict:
        """What the study's metadata keeps of the family."""
        out = {"name": self.name, "parameters": {k: p.describe() for k, p in self.parameters.items()}}
        if self.build is not None:
            out["callable"] = f"{getattr(self.build, '__module__', '?')}.{getattr(self.build, '__qualname__', '?')}"
        else:
            out["base"] = self.base.name
            out["transforms"] = self.spec.get("transforms") or []
        return out

    def __repr__(self) -> str:
        return f"Family({self.name!r}, parameters {', '.join(self.parameters)})"
