"""The layout of the packages (README, *Layout*): each package imports only the ones
below it, so that the semantics never depends on the checker, chapter 2 never on
chapter 3, the engine never on the command line."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

LAYERS = (
    (
        "semantics.errors",
        "semantics.frozen",
        "semantics.transitions",
        "semantics.readings",
        "semantics.budget",
        "semantics.words",
    ),
    ("semantics.bigraphs",),
    ("semantics.bigactors",),
    ("semantics.logical_space",),
    ("specs",),
    ("checker.loading",),
    ("checker.engine",),
    ("checker.bmc",),
    ("checker.traces",),
    ("checker.reports",),
    ("checker.pictures",),
    ("checker.repl",),
    ("checker.cli", "checker.__main__"),
)


def layer_of(module: str) -> int | None:
    """The layer of a module of the project, or None for other modules (and for the
    packages' own ``__init__``, which import nothing)."""
    for k, names in enumerate(LAYERS):
        if any(module == n or module.startswith(n + ".") for n in names):
            return k
    return None


def imports(path: Path) -> list[tuple[int, str]]:
    """(line, module) of every import of the project's modules in a file, relative ones
    resolved.  Those under ``if TYPE_CHECKING:`` are left out: a type named in an
    annotation is no dependency at run time (transitions name the bigraph layer's
    reactions so, which import them)."""
    package = ".".join(path.relative_to(ROOT).with_suffix("").parts[:-1])
    tree = ast.parse(path.read_text(encoding="utf-8"))
    typing_only = {
        id(n)
        for block in ast.walk(tree)
        if isinstance(block, ast.If) and ast.unparse(block.test) == "TYPE_CHECKING"
        for n in ast.walk(block)
    }
    found = []
    for node in ast.walk(tree):
        if id(node) in typing_only:
            continue
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                module = ".".join(base + ([node.module] if node.module else []))
            else:
                module = node.module or ""
            names = [f"{module}.{a.name}" for a in node.names]
            found += [
                (
                    node.lineno,
                    n
                    if layer_of(n) is not None
                    and n.count(".") > module.count(".")
                    and (ROOT / n.replace(".", "/")).with_suffix(".py").exists()
                    else module,
                )
                for n in names
            ]
        elif isinstance(node, ast.Import):
            found += [(node.lineno, a.name) for a in node.names]
    return [(line, m) for line, m in found if layer_of(m) is not None]


MODULES = sorted(p for top in ("semantics", "specs", "checker") for p in (ROOT / top).rglob("*.py"))


def test_every_module_has_a_layer():
    orphans = [
        str(p.relative_to(ROOT))
        for p in MODULES
        if p.name != "__init__.py" and layer_of(".".join(p.relative_to(ROOT).with_suffix("").parts)) is None
    ]
    assert orphans == []


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(ROOT)))
def test_no_module_imports_a_layer_above_its_own(path: Path):
    module = ".".join(path.relative_to(ROOT).with_suffix("").parts)
    own = layer_of(module)
    if own is None:
        return
    above = [f"line {line}: {m}" for line, m in imports(path) if layer_of(m) > own]
    assert above == [], f"{module} (layer {own}) imports from above it"


def test_the_check_can_fail():
    """A module of the engine that imported the command line would be caught."""
    assert layer_of("checker.cli.main") > layer_of("checker.engine.explore")
    assert layer_of("semantics.bigactors.rules") > layer_of("semantics.bigraphs.matching")
