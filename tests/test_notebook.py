"""docs/tour.ipynb, executed (issue 18): a notebook that loads a spec, steps it, explores
it, draws configurations inline as SVG, checks a trace and asks z3 — run here, from
docs/ as a user opens it, so that it cannot go stale."""

from __future__ import annotations

from pathlib import Path

import nbclient
import nbformat

NOTEBOOK = Path(__file__).resolve().parent.parent / "docs" / "tour.ipynb"


def outputs(cell) -> list[str]:
    found = []
    for output in cell.get("outputs", []):
        if output.output_type == "stream":
            found.append(output.text)
        elif output.output_type in ("execute_result", "display_data"):
            found += [f"{kind}: {value}" for kind, value in output.data.items()]
    return found


def test_the_tour_notebook_runs_and_shows_what_the_thesis_says():
    notebook = nbformat.read(NOTEBOOK, as_version=4)
    client = nbclient.NotebookClient(
        notebook, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(NOTEBOOK.parent)}}
    )
    client.execute()  # raises CellExecutionError, with the cell, if one fails
    code = [c for c in notebook.cells if c.cell_type == "code"]
    shown = [outputs(c) for c in code]
    assert any(text.startswith("image/svg+xml: <?xml") or text.startswith("image/svg+xml: <svg") for text in shown[0])
    assert "'⟨req : grabberBA0, control(GRAB(t0))⟩'" in shown[1][-1]
    assert "progress violated in 9 steps" in shown[3][0]  # Ex 3.11: the race leaves a request for ever
    assert any(text.startswith("image/svg+xml") for text in shown[4])  # the stuck configuration, drawn
    assert shown[5] == ["text/plain: ('accepted', 9)"]
    assert shown[6] == ["text/plain: ('violated', 9)"]
