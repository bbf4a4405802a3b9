"""Robot families (taut.family) alone: expressions, parameters and transforms, without a study."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

import taut
from taut.family import Family, FamilyError, InvalidDesign

BASE = "ouyang-shang-2016"


def frame_family(expression, parameter=None):
    return Family.from_dict({"base": BASE, "parameters": {"s": parameter or {"range": [0.8, 1.2]}},
                             "transforms": [{"scale_frame": expression}]})


def test_a_negative_number_to_a_fractional_power_is_an_invalid_design_as_sqrt():
    """(s−0.9)(s−1.1) < 0 at s = 1: ** gave a complex number and a raw TypeError that killed the study."""
    for expression in ("1 + ((s-0.9)*(s-1.1)) ** 0.5", "1 + sqrt((s-0.9)*(s-1.1))"):
        family = frame_family(expression, {"range": [0.8, 1.2], "nominal": 0.8})
        family.check()  # the nominal design and both ends are robots
        with pytest.raises(InvalidDesign, match=r"transforms\[0\].scale_frame: math domain error"):
            family.robot({"s": 1.0})
        with pytest.raises(FamilyError, match=r"nominal design \(s = 1\) .*math domain error"):
            frame_family(expression).check()


def test_a_huge_power_fails_at_once():
    """9 ** 9 ** 9 was an exact integer power that ran for hours (run apart, so that it cannot hang the tests)."""
    code = ("from taut.family import Family\n"
            f"family = Family.from_dict({{'base': {BASE!r}, 'parameters': {{'s': {{'range': [0.8, 1.2]}}}}, "
            "'transforms': [{'scale_frame': 's + 0 * 9 ** 9 ** 9'}]})\n"
            "try:\n    family.check()\nexcept Exception as exc:\n    print(type(exc).__name__, exc)\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert done.stdout.startswith("FamilyError") and "math range error" in done.stdout, done.stderr


@pytest.mark.parametrize("expression, message", [
    ("max(s)", r"max\(\) takes two or more arguments, got 1"),
    ("min() + s", r"min\(\) takes two or more arguments, got 0"),
    ("sqrt(s, 2)", r"sqrt\(\) takes one argument, got 2"),
    ("s + 0*sqrt", r"sqrt is a function: call it"),
])
def test_a_function_called_wrongly_is_refused_when_parsed(expression, message):
    with pytest.raises(FamilyError, match=r"transforms\[0\].scale_frame = .*" + message):
        frame_family(expression)
    assert frame_family("max(s, 0.9) + 0 * sqrt(abs(s))").robot({"s": 1.0})  # called rightly: fine


def test_scale_platform_scales_the_platforms_body_with_its_attachments():
    """platform_shape stayed as it was: a larger platform's attachments left its body, a smaller one's
    went inside it (an invalid robot)."""
    base = taut.Robot.load(taut.model_path(BASE)).to_dict()
    body = 0.999 * np.asarray(base["platform_attachments"])  # the attachments just outside its corners
    base["platform_shape"] = {"vertices": body.tolist()}
    family = Family.from_dict({"base": base, "parameters": {"p": {"range": [0.5, 2.0]}},
                               "transforms": [{"scale_platform": ["p", "p", 1]}]})
    family.check()
    robot = family.robot({"p": 0.5})
    np.testing.assert_allclose(robot.platform_shape, body * [0.5, 0.5, 1])
    np.testing.assert_allclose(robot.attachments, np.asarray(base["platform_attachments"]) * [0.5, 0.5, 1])
    assert robot.mass == taut.Robot.from_dict(base).mass  # geometry alone


def test_parameters_and_designs_are_checked_where_the_docstrings_say():
    """A discrete nominal off its values (design() refused it), count 3 on a range of one value (three
    equal values), and Family.robot on a value outside its range (built) or no value (KeyError)."""
    def family(parameter):
        return Family.from_dict({"base": BASE, "parameters": {"p": parameter}, "transforms": [{"scale_platform": "p"}]})

    with pytest.raises(FamilyError, match=r"parameters.p.nominal = 0.7: not one of its values \[0.5, 1.0, 1.5\]"):
        family({"values": [0.5, 1, 1.5], "nominal": 0.7})
    assert family({"values": [0.5, 1, 1.5], "nominal": 1.5}).nominal() == {"p": 1.5}
    with pytest.raises(FamilyError, match=r"parameters.p.count = 3: must be 1 \(the range 1 … 1 is one value\)"):
        family({"range": [1, 1], "count": 3})
    assert family({"range": [1, 1], "count": 1}).parameters["p"].values == (1.0,)
    moved = Family.from_dict({"base": BASE, "parameters": {"d": {"range": [0, 0.1]}},
                              "transforms": [{"move_anchors": {"cables": [0], "by": ["d", 0, 0]}}]})
    with pytest.raises(FamilyError, match="d = 50: outside its range 0 … 0.1"):
        moved.robot({"d": 50})
    with pytest.raises(FamilyError, match="no value for parameter 'd'"):
        moved.robot({})


def test_the_module_docstrings_example_is_a_family_that_checks():
    # The example of taut.family's docstring (shown in docs/studies.md): its pulley_radius transform
    # needs a base with pulleys (on ouyang-shang-2016 it was a FamilyError).
    import yaml

    import taut.family

    block = taut.family.__doc__.split("In a study file (YAML) or as a dict::\n\n", 1)[1].split("\n\n", 1)[0]
    family = Family.from_dict(yaml.safe_load("\n".join(line[4:] for line in block.splitlines())))
    family.check()
    robot = family.robot(family.nominal())
    assert robot.has_pulleys and robot.n_cables == 8
