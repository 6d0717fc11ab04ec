"""Every import points down the rooms table of DESIGN.md, and nothing imports in a circle.

perception/ sees images and numbers only (numpy, OpenCV); actuation/ is the pybullet world
and the arm (pybullet, numpy); eli_kg/ is the agent and may use both. No two modules import
each other in a circle, and neither do the folders of eli_kg/ (dialog/, memory/, ... and the
top-level modules such as embodiment.py): a circle between folders means neither can be
read, or moved, without the other. Imports made only for type checking
(`if TYPE_CHECKING:`) do not count: they never run.
"""

from __future__ import annotations

import ast
import sys
from pathlib import Path

import networkx as nx
import pytest

ROOT = Path(__file__).resolve().parent.parent
ROOMS = ("perception", "actuation", "eli_kg")
# What each room may import besides the standard library and itself.
MAY_IMPORT: dict[str, frozenset[str]] = {
    "perception": frozenset({"numpy", "cv2"}),
    "actuation": frozenset({"numpy", "pybullet", "pybullet_data"}),
    "eli_kg": frozenset(),  # everything: it is the top room
}


def module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def modules() -> dict[str, Path]:
    return {module_name(p): p for room in ROOMS for p in sorted((ROOT / room).rglob("*.py"))}


def _runtime_imports(tree: ast.Module) -> list[ast.stmt]:
    """Import statements that run: not those under `if TYPE_CHECKING:`."""
    found: list[ast.stmt] = []

    def visit(nodes: list[ast.stmt]) -> None:
        for node in nodes:
            if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
                visit(node.orelse)
                continue
            if isinstance(node, (ast.Import, ast.ImportFrom)):
                found.append(node)
            for field in ("body", "orelse", "finalbody", "handlers"):
                visit([n for n in getattr(node, field, []) if isinstance(n, ast.stmt)])

    visit(tree.body)
    return found


def imported(name: str, path: Path, known: dict[str, Path]) -> set[str]:
    """The modules (project modules by full name, others by top-level name) this one imports."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    out: set[str] = set()
    for node in _runtime_imports(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            out.update(alias.name for alias in node.names)
            continue
        base = node.module or ""
        if node.level:
            anchor = package.split(".")[: len(package.split(".")) - (node.level - 1)]
            base = ".".join(anchor + ([base] if base else []))
        for alias in node.names:
            full = f"{base}.{alias.name}"
            out.add(full if full in known else base)
    return out


def room_of(module: str) -> str | None:
    top = module.split(".")[0]
    return top if top in ROOMS else None


def test_every_import_points_down_the_rooms_table():
    known = modules()
    wrong: list[str] = []
    for name, path in known.items():
        room = room_of(name)
        assert room is not None
        for target in imported(name, path, known):
            top = target.split(".")[0]
            if top in sys.stdlib_module_names or top == "__future__" or room == "eli_kg":
                continue
            if room_of(target) == room or top in MAY_IMPORT[room]:
                continue
            wrong.append(f"{path.relative_to(ROOT)} imports {target}")
    assert not wrong, "imports that point up or out of the room:\n" + "\n".join(sorted(wrong))


def test_no_modules_import_each_other_in_a_circle():
    known = modules()
    graph = nx.DiGraph()
    for name, path in known.items():
        graph.add_node(name)
        for target in imported(name, path, known):
            if target in known and target != name:
                # a package's __init__ importing its own submodules is how a package is built
                if not target.startswith(name + ".") or known[name].name != "__init__.py":
                    graph.add_edge(name, target)
    cycles = [c for c in nx.simple_cycles(graph) if len(c) > 1]
    assert not cycles, "import cycles:\n" + "\n".join(" -> ".join(c + [c[0]]) for c in sorted(cycles)[:20])


def folder_of(module: str) -> str:
    """The folder a module belongs to for the folder-level circle check: eli_kg's subpackages
    and top-level modules each count as one; perception/ and actuation/ as a whole."""
    parts = module.split(".")
    return ".".join(parts[:2]) if parts[0] == "eli_kg" and len(parts) > 1 else parts[0]


def test_no_folders_import_each_other_in_a_circle():
    known = modules()
    graph = nx.DiGraph()
    why: dict[tuple[str, str], str] = {}
    for name, path in known.items():
        for target in imported(name, path, known):
            a, b = folder_of(name), folder_of(target)
            if target in known and a != b:
                graph.add_edge(a, b)
                why.setdefault((a, b), f"{path.relative_to(ROOT)} imports {target}")
    cycles = sorted(nx.simple_cycles(graph))
    assert not cycles, "folders that import each other in a circle:\n" + "\n".join(
        " -> ".join(c + [c[0]]) + "\n" + "\n".join(f"    {why[(a, b)]}" for a, b in zip(c, c[1:] + c[:1]))
        for c in cycles[:20])


@pytest.mark.parametrize("source,expected", [
    ("import numpy\n", {"numpy"}),
    ("from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    import rdflib\n", {"typing"}),
    ("def f():\n    import pybullet\n", {"pybullet"}),
])
def test_the_import_reader_sees_what_runs(tmp_path, source, expected):
    path = tmp_path / "m.py"
    path.write_text(source, encoding="utf-8")
    assert imported("m", path, {}) == expected
