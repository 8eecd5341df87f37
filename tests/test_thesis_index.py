"""docs/THESIS_INDEX.md and the code agree: a reader finds any definition, rule or
theorem of the thesis from its number in one step, and the table cannot drift."""

from __future__ import annotations

import ast
import importlib
import inspect
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
INDEX = ROOT / "docs" / "THESIS_INDEX.md"
ROW = re.compile(r"^\| (?P<thesis>[^|]+?) \| (?P<what>.+?) \| `(?P<where>[\w.]+)` \|$")
CITATION = re.compile(
    r"(?P<kind>Def|Fig|Thm|Theorem|Lemma|Eq)s?\.?\s*(?P<a>[235])\.(?P<b>\d+)(?:\s*[–-]\s*(?P=a)\.(?P<c>\d+))?"
)
KIND = {"Theorem": "Thm"}


def rows() -> list[tuple[str, str]]:
    found = []
    for line in INDEX.read_text(encoding="utf-8").splitlines():
        m = ROW.match(line)
        if m:
            found.append((m["thesis"], m["where"]))
    return found


def citations(text: str) -> set[str]:
    """Every number a text cites, ranges expanded (``Defs 3.5–3.8`` cites 3.5, 3.6, 3.7, 3.8)."""
    found = set()
    for m in CITATION.finditer(text):
        kind = KIND.get(m["kind"], m["kind"])
        last = int(m["c"] or m["b"])
        found |= {f"{kind} {m['a']}.{k}" for k in range(int(m["b"]), last + 1)}
    return found


def resolve(where: str) -> tuple[object, object]:
    """The object a dotted path names, and its module."""
    parts = where.split(".")
    for k in range(len(parts), 0, -1):
        try:
            module = importlib.import_module(".".join(parts[:k]))
        except ImportError:
            continue
        obj: object = module
        for attribute in parts[k:]:
            obj = getattr(obj, attribute)
        return obj, module
    raise ImportError(where)


@pytest.mark.parametrize(("thesis", "where"), rows(), ids=lambda x: x)
def test_each_entry_names_an_object_that_cites_it(thesis: str, where: str):
    obj, module = resolve(where)
    text = (inspect.getdoc(obj) or "") + "\n" + (inspect.getdoc(module) or "")
    number = thesis.split(" ⟨")[0]
    if number.startswith("§"):
        assert number in text, f"{where} does not cite {number}"
    else:
        assert number in citations(text), f"{where} does not cite {number}"


def module_docstrings() -> dict[str, str]:
    found = {}
    for top in ("semantics", "checker/engine"):
        for path in sorted((ROOT / top).rglob("*.py")):
            found[str(path.relative_to(ROOT))] = ast.get_docstring(ast.parse(path.read_text(encoding="utf-8"))) or ""
    return found


def test_every_number_the_semantics_cites_is_in_the_index():
    listed = {thesis.split(" ⟨")[0] for thesis, _ in rows()}
    missing = {f"{n} ({path})" for path, text in module_docstrings().items() for n in citations(text) - listed}
    assert missing == set()


def test_the_index_is_read():
    assert len(rows()) > 60 and citations("Defs 3.5–3.8, Theorem 5.4") == {
        "Def 3.5",
        "Def 3.6",
        "Def 3.7",
        "Def 3.8",
        "Thm 5.4",
    }
