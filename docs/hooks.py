"""MkDocs hooks: the pages take their text from where it is written once — sections of the README,
the headers' opening comments, docstrings, the CLI's own help — and the pictures are drawn by the
build from taut's code. Nothing generated is stored in the repository.

Directives, each alone on a line of a page:
    <!-- readme: TITLE -->       the README section "## TITLE", up to the next "## "
    <!-- docstring: MODULE -->   the module's docstring, as text
    <!-- headers -->             every header of include/taut/ with its opening comment
    <!-- paper-figures -->       the paper's Figs. 9-11, drawn by taut.figures.paper_figures
Generated pages: methods/index.md and one page per method (methods/NAME.md), cli.md.
"""

from __future__ import annotations

import argparse
import importlib
import re
import tempfile
from pathlib import Path

from mkdocs.structure.files import File

ROOT = Path(__file__).resolve().parents[1]
HEADERS = ROOT / "include" / "taut"

#: method: (the header that implements it, when to use it)
METHOD_PAGES = {
    "auto": ("solve.hpp", "The default: the exact optimum of cᵀT for any redundancy, by the method that fits it."),
    "ouyang-shang": ("ouyang_shang.hpp", "Two redundant cables (r = 2) and a linear objective: the paper's method, "
                     "the fastest exact one for that size."),
    "feasible-center": ("ouyang_shang.hpp", "r = 2, when any tensions within the limits will do: the paper's "
                        "Theorem 1 point, cheap, feasible whenever the polygon is non-empty (possibly on its boundary)."),
    "simplex": ("simplex.hpp", "Three or more redundant cables, and any r when solves follow each other (warm start)."),
    "interval": ("interval.hpp", "One redundant cable (r = 1): the feasible set is an interval of one line."),
    "closed-form": ("closed_form.hpp", "A fast estimate without guarantee: it reports METHOD_FAILED where it misses "
                    "a feasible pose; compare with an exact method before relying on it."),
    "improved-closed-form": ("closed_form.hpp", "As closed-form, covering more poses; still no guarantee."),
    "min-norm": ("qp.hpp", "Tensions close to a reference (default zero), weighted per cable: a strictly convex QP "
                 "with a unique answer, which keeps trajectories smooth."),
    "centroid": ("polygon.hpp", "r = 2, tensions in the middle of the feasible polygon (its area centroid), away "
                 "from the limits in the polygon's sense."),
    "max-margin": ("margin.hpp", "The largest distance from every limit (optimally safe): tensions that tolerate "
                   "the most model error."),
}


def _readme_section(title: str) -> str:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    found = re.search(rf"^## {re.escape(title)}\n(.*?)(?=^## |\Z)", text, flags=re.S | re.M)
    if not found:
        raise ValueError(f"README.md has no section '## {title}'")
    # The README links the docs' own files from the repository root (docs/figures/…); a page links them
    # from docs/.
    body = re.sub(r"\]\(docs/", "](", found.group(1).rstrip())
    return f"## {title}\n{body}\n"


def _header_comment(name: str) -> str:
    lines = []
    for line in (HEADERS / name).read_text(encoding="utf-8").splitlines():
        if not line.startswith("//"):
            if lines:
                break
            continue
        lines.append(line[3:] if line.startswith("// ") else line[2:])
    return "\n".join(lines).strip("\n")


def _text_block(text: str) -> str:
    return "```text\n" + text.rstrip() + "\n```\n"


def _headers() -> str:
    parts = []
    for path in sorted(HEADERS.glob("*.hpp")):
        comment = _header_comment(path.name)
        parts.append(f"### `taut/{path.name}`\n\n" + (_text_block(comment) if comment else "(no opening comment)\n"))
    return "\n".join(parts)


def _methods_pages() -> dict[str, str]:
    import taut

    listed = {m["name"]: m for m in taut.methods()}
    missing = set(listed) ^ set(METHOD_PAGES)
    if missing:
        raise ValueError(f"docs/hooks.py METHOD_PAGES and taut.methods() differ: {sorted(missing)}")
    pages = {}
    rows = []
    for name, (header, use) in METHOD_PAGES.items():
        m = listed[name]
        rows.append(f"| [`{name}`]({name}.md) | {m['objective']} | {m['redundancy']} | {'yes' if m['exact'] else 'no'} |")
        pages[f"methods/{name}.md"] = (
            f"# `{name}`\n\n{m['description']}.\n\n"
            f"- objective: {m['objective']}\n- redundancy: {m['redundancy']} (r = m − n)\n"
            f"- exact: {'yes' if m['exact'] else 'no'}\n- call: `taut.solve(A, w, t_min, t_max, method=\"{name}\")`, "
            f"`taut solve --method {name}`\n\n"
            f"## When to use it\n\n{use}\n\n"
            f"## The maths, as `include/taut/{header}` states it\n\n" + _text_block(_header_comment(header))
        )
    pages["methods/index.md"] = (
        "# Methods\n\nOne page per method, with its maths as its header states it and when to use it.\n\n"
        "| method | objective | redundancy | exact |\n|---|---|---|---|\n" + "\n".join(rows) + "\n\n"
        + _readme_section("Methods").replace("## Methods", "## In the README", 1)
    )
    return pages


def _cli_page() -> str:
    from taut.cli import _parser

    parser = _parser()
    parts = ["# Command line\n", "`taut COMMAND --help` prints each of these.\n", _text_block(parser.format_help())]
    import taut.cli

    parts.append(taut.cli.__doc__.split("\n\n", 1)[1].replace("``", "`") + "\n")
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                parts.append(f"## `taut {name}`\n\n" + _text_block(sub.format_help()))
    return "\n".join(parts)


def _draw_figures(out: Path) -> list[str]:
    """The pictures of the pages, drawn into out; their names."""
    import numpy as np

    import taut

    robot = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
    R = taut.rotation_zyx(*np.radians([2.0, 3.0, 1.0]))
    w = [5.0, 5.5, 5.0, 0.5, 0.4, 0.5]
    A = robot.structure_matrix([0.5, 0.5, 0.5], R)
    result = taut.solve(A, w, robot.t_min, robot.t_max)
    taut.figures.plot_robot(robot, ([0.5, 0.5, 0.5], R), result.tensions, wrench=w, ax=out / "robot.png",
                            status=f"{result.status.name} ({result.method})")
    taut.figures.plot_polygon(A, w, robot.t_min, robot.t_max, out / "polygon.png")
    figures = taut.figures.paper_figures(out / "paper")
    drawn = ["robot.png", "polygon.png"] + [f"paper/{f['file']}" for f in figures.values()]
    # interference: IPAnema 2 turned ±15° about z, 10 mm cables
    ipanema = taut.Robot.load(taut.model_path("ipanema-2"))
    turns = np.stack([taut.rotation_zyx(np.radians(a), 0.0, 0.0) for a in (-15.0, 0.0, 15.0)])
    grid = taut.Grid.from_count([-3.5, -2.5, 1.5], [3.5, 2.5, 4.5], [57, 41, 6])
    sweep = taut.workspace(ipanema, grid, turns, interference=True, diameter=0.01)
    taut.plot_workspace(sweep, out / "interference.png", ipanema)
    return drawn + ["interference.png"]


_state: dict = {}


def on_files(files, config):
    pages = _methods_pages()
    pages["cli.md"] = _cli_page()
    for uri, content in pages.items():
        files.append(File.generated(config, uri, content=content))
    _state["tmp"] = tempfile.TemporaryDirectory()
    out = Path(_state["tmp"].name)
    (out / "paper").mkdir()
    _state["figures"] = _draw_figures(out)
    for name in _state["figures"]:
        files.append(File.generated(config, f"generated/{name}", abs_src_path=str(out / name)))
    return files


def on_page_markdown(markdown, page, config, files):
    def replace(match):
        kind, arg = match.group(1), (match.group(2) or "").strip()
        if kind == "readme":
            return _readme_section(arg)
        if kind == "docstring":
            return _text_block(importlib.import_module(arg).__doc__)
        if kind == "headers":
            return _headers()
        if kind == "paper-figures":
            return "\n\n".join(f"![{name}](generated/{name})" for name in _state["figures"] if name.startswith("paper/"))
        raise ValueError(f"{page.file.src_uri}: unknown directive {kind!r}")

    return re.sub(r"^<!-- (readme|docstring|headers|paper-figures):?([^>]*?)-->$", replace, markdown, flags=re.M)


def on_post_build(config):
    if "tmp" in _state:
        _state.pop("tmp").cleanup()
