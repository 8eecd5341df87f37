"""The spec language (.bas): what it reads, its sugar, and every name checked at load."""

from __future__ import annotations

from pathlib import Path

import pytest

from semantics.bigactors.behaviour import If, Migrate, New, Ready, While
from semantics.bigactors.host_language import EvalError, evaluate
from semantics.bigactors.values import Atom, ListV, MapV, NodeName, TupleV
from semantics.errors import SourceError
from specs.language import parse_expression, read_spec

MODEL = """model {
  %active Room : 0; %active Bot : 1; %name w;
  %rule GO(r) HOST.$0 || r.$1 -> nil || r.(HOST.$0 | $1);
  %rule JOIN(link, x) x[a].$0 -> x[link].$0;
  r0:Room.b0:Bot[w] | r1:Room.b1:Bot[w];
}
"""


def spec(body: str):
    return read_spec(MODEL + body, "t.bas")


@pytest.mark.parametrize(
    "body, where, message",
    [
        ("bigactor a hosted_at b0 { control(FLY(r1)); }", (7, 35), "unknown rule FLY (rules: GO(r), JOIN(link, x))"),
        ("bigactor a hosted_at b0 { control(GO(r1, r0)); }", (7, 35), "GO(r) takes 1 argument, 2 given"),
        (
            "bigactor a hosted_at b0 { control(GO(nowhere)); }",
            (7, 38),
            "unknown name nowhere: not a variable, bigActor, node or control",
        ),
        ("bigactor a hosted_at b0 { send(nobody, 1); }", (7, 32), "unknown name nobody"),
        ("bigactor a hosted_at b0 { x = y + 1; }", (7, 31), "unknown name y"),
        ("bigactor a hosted_at b0 { x = sizes(1); }", (7, 31), "unknown function sizes()"),
        ("bigactor a hosted_at b0 { x = size(1, 2); }", (7, 31), "size() takes 1 argument, 2 given"),
        (
            "bigactor a hosted_at b0 { x = filter([1], 2); }",
            (7, 43),
            "filter()'s second argument is a function: x => …",
        ),
        ("bigactor a hosted_at b0 { x = y => 1; }", (7, 31), "a function x => … can only be the second argument"),
        ("bigactor a hosted_at b0 { walk(1); }", (7, 27), "unknown behaviour walk() (defined: none)"),
        ("def walk(n) { nil; } bigactor a hosted_at b0 { walk(); }", (7, 48), "walk takes 1 argument, 0 given"),
        (
            "bigactor a hosted_at nowhere { nil; }",
            (7, 1),
            "a is hosted at nowhere, which is not a node of the initial bigraph",
        ),
        ("bigactor a { nil; }", (7, 1), "bigActor a needs a host"),
        ("actor a { nil; }", (7, 1), "in semantics bigactor, a must be a `bigactor … hosted_at NODE`"),
        ("bigactor a hosted_at b0 { nil; } bigactor a hosted_at b1 { nil; }", (7, 34), "bigActor a is declared twice"),
        ("bigactor a hosted_at b0 { loop { loop { } } }", (7, 34), "a loop needs a statement in its body"),
        ("bigactor a hosted_at b0 with x = 1 / 0 { nil; }", (7, 34), "(1 / 0): 1 / 0 has no value"),
        ('bigactor a hosted_at b0 { print("a" + 1); }', (7, 33), '("a" + 1): + needs two numbers, got "a" and 1'),
        ("bigactor a hosted_at b0 { if !3 { nil; } }", (7, 30), "!3: "),
        (
            "bigactor a hosted_at b0 { receive m { case _ => nil; case 1 => nil; } }",
            (7, 39),
            "case _ matches every message",
        ),
        ("bigactor a hosted_at b0 { observe(CHILDREN(CHILDREN(HOST))); }", (7, 44), "unexpected 'CHILDREN'"),
        ("bigactor a hosted_at b0 { ready(x) }", (7, 36), "unexpected '}'; expected ';'"),
        ("physical { p: point (0, 0); }", (7, 1), "physical { … } is for semantics logical-space"),
        ("rules nope;", (7, 1), "unknown rule library nope (known: bars)"),
        ("bigraph { r0:Room.$0 }", (7, 1), "the initial bigraph must be ground"),
        ("sorting { Room: r; }", (7, 1), "sorting: no sort for Bot"),
        ("sorting { Room, Nope: r; Bot: b; }", (7, 11), "sorting: Nope is not a control of the model"),
    ],
)
def test_errors_are_found_when_the_spec_is_read(body, where, message):
    with pytest.raises(SourceError) as refused:
        spec(body)
    assert message in refused.value.message
    assert (refused.value.position.line, refused.value.position.column) == where
    assert str(refused.value).startswith(f"t.bas:{where[0]}:{where[1]}: ")


def test_a_model_error_points_into_the_model():
    with pytest.raises(SourceError) as refused:
        read_spec("model { %active A : 0;\n  A.nope; }\nbigactor a hosted_at x { nil; }", "m.bas")
    assert str(refused.value).startswith("m.bas:2:5: nope is not a declared control")


def test_a_missing_model_file_is_named(tmp_path):
    with pytest.raises(SourceError, match="nowhere.bgm: no such file"):
        read_spec('model "nowhere.bgm";', "x.bas", base=tmp_path)


def test_sugar_becomes_the_statements_of_fig_3_12():
    system = spec("""
      bigactor a hosted_at b0 {
        receive m { case m == 1 => nil; case _ => print(m); }
        for x in [1, 2] { print(x); }
        other = spawn at b1 { observe(HOST); }
      }""")
    body = system.actors[0].body
    assert isinstance(body[0], Ready) and isinstance(body[1], If) and str(body[1].otherwise[0]) == "print(m)"
    assert str(body[2]).startswith("_for") and isinstance(body[3], While)
    spawn = body[4]
    assert isinstance(spawn, New) and spawn.bind == "other" and isinstance(spawn.body[0], Migrate)
    assert str(spawn.body[0]) == "migrate(b1)" and str(spawn.body[1]) == "observe(HOST)"


def test_names_resolve_to_variables_actors_nodes_controls():
    system = spec("""
      bigactor a hosted_at b0 with k = Bot, n = r1, me = b, l = [1, 'ok, "s", (1, 2)] { nil; }
      bigactor b hosted_at b1 { nil; }""")
    env = dict(system.actors[0].env)
    assert env["n"] == NodeName("r1") and str(env["k"]) == "ControlName(name='Bot')"
    assert env["l"] == ListV((1, Atom("ok"), "s", TupleV((1, 2))))
    assert str(env["me"]) == "ActorName(name='b')"


def test_link_parameters_take_link_names():
    system = spec("bigactor a hosted_at b0 { control(JOIN(lan, b1)); }")
    assert str(system.actors[0].body[0]) == "control(JOIN(lan, b1))"


@pytest.mark.parametrize(
    "text, value",
    [
        ("1 + 2 * 3", 7),
        ("(1 + 2) * 3", 9),
        ("-3 + 1", -2),
        ("7 / 2", 3),
        ("[1, 2] + [3]", ListV((1, 2, 3))),
        ("0 :: [1]", ListV((0, 1))),
        ('"a" + "b"', "ab"),
        ("1 < 2 && !(2 < 1) || false", True),
        ("size(filter([1, 2, 3], x => x > 1))", 2),
        ("map([1, 2], x => x * 10)", ListV((10, 20))),
        ("any([1, 2], x => x == 2)", True),
        ("all([1, 2], x => x == 2)", False),
        ("first([4, 5])", 4),
        ("rest([4, 5])", ListV((5,))),
        ("[4, 5][1]", 5),
        ("empty([])", True),
        ("get(put({1: 2}, 3, 4), 3)", 4),
        ("keys({2: 0, 1: 0})", ListV((1, 2))),
        ("contains([1, 2], 2)", True),
        ("str(12)", "12"),
        ("{1: 2} == {1: 2}", True),
        ("reverse([1, 2])", ListV((2, 1))),
        ('kind("x") + kind(1) + kind([1]) + kind(true)', "stringnumberlistboolean"),
    ],
)
def test_the_host_language_evaluates(text, value):
    assert evaluate(parse_expression(text), {}, "a") == value


@pytest.mark.parametrize(
    "text, message, when",
    [
        ("1 + true", "+ needs two numbers, got 1 and true", "read"),
        ("first([])", "first() of an empty collection, []", "run"),
        ("[1][3]", "index 3 is outside [1] (1 elements)", "read"),
        ("1 :: 2", ":: needs a list on its right, got a number 2", "read"),
        ("!3", "! needs a boolean, got a number 3", "read"),
        ("get({1: 2}, 5)", "5 is not a key of {1: 2}", "run"),
        ("size(3)", "size() needs a list or an observation, got a number 3", "run"),
    ],
)
def test_the_host_language_says_why_an_expression_has_no_value(text, message, when):
    """An operator on written-out values is judged when the spec is read (issue 18); a
    function's value is the run's."""
    if when == "read":
        with pytest.raises(SourceError) as refused:
            parse_expression(text)
        assert refused.value.message.endswith(f": {message}")
        return
    with pytest.raises(EvalError) as refused:
        evaluate(parse_expression(text), {}, "a")
    assert str(refused.value) == message


def test_maps_are_values():
    assert MapV.of([(1, "a"), (0, "b")]) == MapV.of([(0, "b"), (1, "a")])


def test_a_sorting_in_a_spec_is_def_2_2():
    system = spec("sorting { Room: r; Bot: b; atomic b; parents b: r; roots r; }")
    assert system.sorting.violations(system.initial().bigraph) == []
    broken = read_spec(
        MODEL.replace("r1:Room.b1:Bot[w]", "b1:Bot[w].r2:Room") + "sorting { Room: r; Bot: b; atomic b; roots r; }"
    )
    assert broken.sorting.violations(broken.initial().bigraph) == [
        "node b1 (sort b) breaks 'a b-node is atomic': it has the child r2",
        "node b1 (sort b) breaks 'all children of a r-root have sort r': it is in region 0",
    ]


@pytest.mark.parametrize(
    "body, where, words",
    [
        ("x = 1;\n  if x = 1 { print(x); }", "4:8", "unexpected '=': to compare, write =="),
        (
            "ready(m);\n  receive m { case 1 => print(1); print(2); }",
            "4:35",
            "a case with more than one statement takes braces",
        ),
        ("x = 1\n  print(x);", "4:3", "is a ; missing at the end of line 3?"),
    ],
)
def test_the_common_mistakes_are_named(body, where, words):
    """Issue 18: the parser's refusal is said as the mistake it usually is, not as the
    grammar's list of what could come next."""
    text = f'model "../paper_examples/fig3_20_tokens.bgm";\nbigactor a hosted_at bag0 {{\n  {body}\n}}\n'
    with pytest.raises(SourceError) as e:
        read_spec(text, "mistake.bas", base=Path(__file__).parent)
    assert f"mistake.bas:{where}: " in str(e.value) and words in str(e.value)
    assert "ADD" not in str(e.value) and "; expected" not in str(e.value)
