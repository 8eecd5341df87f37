"""A trace as a self-contained HTML page: for each step its label, the configuration
before and after it drawn side by side (what the step touched outlined in red), and
what changed, in words; buttons and the arrow keys go back and forth.

Written by ``bigactor render SPEC --trace FILE -o page.html`` and by ``explore --html``
for a counterexample.


    >>> from specs.language import load_spec
    >>> from semantics.bigactors.executions import successors
    >>> from semantics.transitions import Path
    >>> system = load_spec("paper_examples/ex3_5_app2_social2.bas")
    >>> page = trace_page("first step", Path(system.initial(), tuple(successors(system, system.initial()))))
    >>> page.splitlines()[0], "⟨req : app2, control(MOVE_HOST_TO(street1))⟩" in page
    ('<!DOCTYPE html>', True)
"""

from __future__ import annotations

import json
from html import escape

from checker.pictures.drawing import configuration_dot
from checker.pictures.render import svg
from checker.reports.configuration_diff import changed_nodes, configuration_diff
from semantics.transitions import Path

MAX_STEPS = 200
"""The most steps a page draws (each is a picture laid out on its own)."""


def _inline(picture: str) -> str:
    """An SVG document as an element to put in HTML (its XML prologue dropped)."""
    return picture[picture.index("<svg") :]


def trace_page(title: str, path: Path, note: str = "") -> str:
    start, steps = path.start, path.steps
    shown = steps[:MAX_STEPS]
    if len(steps) > MAX_STEPS:
        note = (note + " " if note else "") + f"Only the first {MAX_STEPS} of its {len(steps)} steps are drawn."
    configurations = [start, *(t.target for t in shown)]
    pictures = [_inline(svg(configuration_dot(configurations[0], "start")))]
    data = []
    for k, t in enumerate(shown, 1):
        before, after = configurations[k - 1], configurations[k]
        touched = changed_nodes(before, after) | (t.matched or frozenset())
        pictures.append(_inline(svg(configuration_dot(after, f"after step {k}", touched))))
        data.append({"label": str(t.label), "diff": configuration_diff(before, after), "printed": t.output})
    templates = "\n".join(f'<template id="picture-{k}">{p}</template>' for k, p in enumerate(pictures))
    return PAGE.format(
        title=escape(title),
        note=escape(note),
        templates=templates,
        steps=json.dumps(data, ensure_ascii=False).replace("</", "<\\/"),
    )


PAGE = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{title}</title>
<style>
  body {{ font-family: Helvetica, Arial, sans-serif; margin: 1.5em; color: #222; }}
  header {{ display: flex; gap: 1em; align-items: center; flex-wrap: wrap; }}
  button {{ font-size: 1em; padding: 0.3em 0.9em; }}
  #label {{ font-size: 1.25em; font-family: "DejaVu Sans Mono", monospace; margin: 0.6em 0; }}
  .panes {{ display: flex; flex-direction: column; gap: 1em; }}
  .pane {{ border: 1px solid #ddd; padding: 0.5em; overflow: auto; }}
  .pane h2 {{ font-size: 1em; margin: 0 0 0.4em 0; color: #555; }}
  .pane svg {{ max-width: 100%; height: auto; }}
  #diff li {{ font-family: "DejaVu Sans Mono", monospace; }}
  #diff li.plus {{ color: #1a7f37; }} #diff li.minus {{ color: #b42318; }}
  .note {{ color: #8a6d00; }}
</style>
</head>
<body>
<header>
  <h1 style="font-size:1.3em;margin:0">{title}</h1>
  <button id="prev" title="previous step (←)">◀ previous</button>
  <button id="next" title="next step (→)">next ▶</button>
  <span id="position"></span>
</header>
<p class="note">{note}</p>
<div id="label"></div>
<div class="panes">
  <div class="pane"><h2 id="before-title">before</h2><div id="before"></div></div>
  <div class="pane"><h2 id="after-title">after</h2><div id="after"></div></div>
</div>
<h2 style="font-size:1em">What changed</h2>
<ul id="diff"></ul>
{templates}
<script>
const steps = {steps};
let k = steps.length ? 1 : 0;
function picture(n) {{ return document.getElementById("picture-" + n).innerHTML; }}
function show() {{
  document.getElementById("position").textContent = steps.length ? "step " + k + " of " + steps.length : "no step";
  document.getElementById("before").innerHTML = picture(Math.max(k - 1, 0));
  document.getElementById("after").innerHTML = k ? picture(k) : "";
  document.getElementById("before-title").textContent = k > 1 ? "before: after step " + (k - 1) : "before: the start";
  document.getElementById("after-title").textContent = k ? "after step " + k : "";
  const step = steps[k - 1];
  document.getElementById("label").textContent = step ? k + ". " + step.label + (step.printed !== null ? "   printed: " + step.printed : "") : "the start";
  const list = document.getElementById("diff");
  list.innerHTML = "";
  for (const line of step ? step.diff : []) {{
    const item = document.createElement("li");
    item.textContent = line;
    if (line.includes(": + ") || line.includes("added") || line.includes("created")) item.className = "plus";
    if (line.includes(": − ") || line.includes("removed") || line.includes("ended")) item.className = "minus";
    list.appendChild(item);
  }}
  document.getElementById("prev").disabled = k <= 1;
  document.getElementById("next").disabled = k >= steps.length;
}}
document.getElementById("prev").onclick = () => {{ if (k > 1) {{ k -= 1; show(); }} }};
document.getElementById("next").onclick = () => {{ if (k < steps.length) {{ k += 1; show(); }} }};
document.addEventListener("keydown", (e) => {{
  if (e.key === "ArrowLeft") document.getElementById("prev").click();
  if (e.key === "ArrowRight") document.getElementById("next").click();
}});
show();
</script>
</body>
</html>
"""
