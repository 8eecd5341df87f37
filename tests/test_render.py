"""Pictures: the DOT text of bigraphs and configurations, the SVG the layout program makes
of it (well-formed, every node, link and bigActor in it), ``bigactor render``, the
REPL's ``render``, Jupyter's ``_repr_svg_``."""

from __future__ import annotations

import io
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from checker.cli.main import main
from checker.pictures import render
from checker.pictures.drawing import bigraph_dot, configuration_dot
from conftest import paper_model
from semantics.bigraphs.bigraph import is_anonymous
from semantics.bigraphs.signature import Control, Signature
from semantics.bigraphs.terms import parse_term
from specs.language import load_spec

CITY = "paper_examples/fig2_3_city.bgm"
APP = "paper_examples/ex3_5_app2_social2.bas"
SVG = "{http://www.w3.org/2000/svg}"


def texts(svg: str) -> list[str]:
    """Every text of the picture (labels), read as XML: the SVG must be well formed."""
    root = ET.fromstring(svg)
    return [t.text or "" for t in root.iter(f"{SVG}text")]


def test_the_city_of_fig_2_3_is_drawn_with_every_node_and_link():
    city = paper_model("fig2_3_city.bgm").agent
    shown = texts(render.svg(bigraph_dot(city, "city")))
    for v in city.nodes:
        assert f"{v} : {city.control_name(v)}" in shown
    for name in city.outer:
        assert name in shown
    assert "0" in shown  # the region


def test_a_configuration_shows_each_bigactor_on_its_host_and_mu_eta_beside():
    c = load_spec(APP).initial()
    svg = render.svg(configuration_dot(c, "ex3_5"))
    shown = texts(svg)
    assert "app2" in shown and "social2" in shown and "μ: ∅" in shown and "η: ∅" in shown
    # the badge of app2 is drawn inside sp's shape: the cluster of sp contains the actor's node
    dot = configuration_dot(c)
    sp = dot.index('id="node-sp"')
    assert sp < dot.index('id="actor-app2"') < dot.index("}", sp)


def test_anonymous_nodes_sites_inner_names_and_junctions():
    model = paper_model("fig2_3_city.bgm")
    redex = model.instantiate("MOVE_HOST_TO(street1)", host="sp").redex
    dot = bigraph_dot(redex, "redex")
    shown = texts(render.svg(dot))
    anonymous = [v for v in redex.nodes if is_anonymous(v)]
    assert anonymous and all(redex.control_name(v) in shown for v in anonymous)
    assert redex.sites and dot.count('fillcolor="#d9d9d9"') == redex.sites  # one grey box per site
    signature = Signature([Control("A", 1), Control("B", 1)])
    linked = parse_term("a:A[x].b:B[x] | c:A[x]", signature)
    assert 'id="link-x"' in bigraph_dot(linked) and "{rank=min;" in bigraph_dot(linked)
    closed = parse_term("/x (a:A[x] | c:A[x])", signature)
    junction = bigraph_dot(closed)
    assert "shape=point, width=0.1" in junction and "{rank=min;" not in junction
    ET.fromstring(render.svg(junction))


def test_render_writes_svg_or_dot(tmp_path):
    out = tmp_path / "city.svg"
    status = main(["render", CITY, "-o", str(out)], stdout=io.StringIO())
    assert status == 0 and "street1 : Street" in texts(out.read_text())
    dot = tmp_path / "ex.dot"
    assert main(["render", APP, "-o", str(dot)], stdout=io.StringIO()) == 0
    assert dot.read_text().startswith('digraph "ex3_5_app2_social2"')


def test_without_a_layout_program_the_dot_text_is_written_and_the_message_says_so(tmp_path, monkeypatch):
    monkeypatch.setattr(render, "layout_program", lambda: None)
    out, err = io.StringIO(), io.StringIO()
    status = main(["render", CITY, "-o", str(tmp_path / "city.svg")], stdout=out, stderr=err)
    assert status == 2
    assert err.getvalue() == (
        "bigactor: no layout program: install Graphviz's dot (apt install graphviz), or the pictures extra "
        f"(pip install 'bigactor-semantics[pictures]', which brings graphviz-pure); the DOT text is in "
        f"{tmp_path / 'city.dot'}\n"
    )
    assert (tmp_path / "city.dot").read_text().startswith("digraph")
    # and Jupyter falls back to text
    assert load_spec(APP).initial()._repr_svg_() is None


def test_jupyter_draws_bigraphs_and_configurations():
    c = load_spec(APP).initial()
    assert "sp : Smart" in texts(c.bigraph._repr_svg_())
    assert "app2" in texts(c._repr_svg_())


def test_the_repl_renders_where_it_stands(tmp_path):
    picture = tmp_path / "here.svg"
    script = f"step req app2\nstep ctr app2\nrender {picture}\nshow --svg {tmp_path / 'here.dot'}\nrender\n"
    out = io.StringIO()
    status = main(["repl", APP], stdout=out, stderr=out, stdin=io.StringIO(script))
    assert status == 2  # the last render has no file
    assert f"  wrote {picture}" in out.getvalue()
    assert "error: render FILE: one file name (.svg, or .dot for the DOT text)" in out.getvalue()
    assert "app2" in texts(picture.read_text())
    # the nodes the ⟨ctr⟩ matched are outlined
    dot = (tmp_path / "here.dot").read_text()
    assert 'label="sp : Smart"; style=rounded; color="#d62728"' in dot
    assert 'label="street0 : Street"; style=rounded; tooltip' in dot


@pytest.mark.parametrize("spec", ["ex3_1_robots.bas", "ex4_2_oil_spill.bas", "fig6_16_handover.bas"])
def test_every_paper_configuration_renders(spec):
    c = load_spec(f"paper_examples/{spec}").initial()
    shown = texts(render.svg(configuration_dot(c)))
    assert all(a in shown for a, _ in c.actors)


def test_a_state_graph_renders_and_a_large_one_is_drawn_around_its_counterexample(tmp_path, monkeypatch):
    from checker.cli import explore as explore_command

    graph = tmp_path / "states.dot"
    err = io.StringIO()
    assert (
        main(["explore", "paper_examples/ex3_11_grabbers.bas", "--dot", str(graph)], stdout=io.StringIO(), stderr=err)
        == 1
    )
    assert err.getvalue().startswith(f"wrote {graph} (the state graph, ") and "drawn:" not in err.getvalue()
    assert "color=red, penwidth=2" in graph.read_text()
    picture = tmp_path / "states.svg"
    assert main(["render", str(graph), "-o", str(picture)], stdout=io.StringIO()) == 0
    ET.fromstring(picture.read_text())
    # past the limit: the path and its neighbours only, and it says so
    monkeypatch.setattr(explore_command, "DRAWN_STATES", 5)
    err = io.StringIO()
    main(["explore", "paper_examples/ex3_11_grabbers.bas", "--dot", str(graph)], stdout=io.StringIO(), stderr=err)
    text = graph.read_text()
    drawn = text.count('tooltip="state ')
    assert (
        err.getvalue().startswith(f"({graph}: the state graph has ")
        and f"drawn: the counterexample's path and its neighbours, {drawn} states)" in err.getvalue()
    )
    assert f"// {drawn} of " in text and text.count("color=red, penwidth=2") == 9  # the counterexample's 9 steps


def test_the_output_says_what_it_is(tmp_path, monkeypatch):
    """--format dot writes a .dot file by default; -o - writes to the standard output and
    makes no file; a suffix render does not write is refused, and so is one against --format."""
    monkeypatch.chdir(tmp_path)
    city = str(Path(__file__).resolve().parent.parent / "paper_examples" / "fig2_3_city.bgm")
    out = io.StringIO()
    assert main(["render", city, "--format", "dot"], stdout=out) == 0
    assert out.getvalue() == "wrote fig2_3_city.dot (DOT)\n"
    assert (tmp_path / "fig2_3_city.dot").read_text().startswith("digraph")
    out = io.StringIO()
    assert main(["render", city, "-o", "-"], stdout=out) == 0
    assert out.getvalue().startswith("<?xml") and not (tmp_path / "-").exists()
    for argv, words in (
        (["-o", "f.png"], "f.png: render writes SVG (.svg) or DOT (.dot), not .png"),
        (["-o", "x.svg", "--format", "dot"], "x.svg: --format dot writes a .dot file"),
    ):
        err = io.StringIO()
        assert main(["render", city, *argv], stdout=io.StringIO(), stderr=err) == 2
        assert words in err.getvalue()
    assert not (tmp_path / "f.png").exists()
