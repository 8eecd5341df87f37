"""Model files and rule templates: what is refused when a file is read, and when a rule
is used, with the place and the values."""

from __future__ import annotations

import traceback

import pytest

from semantics.bigraphs.bgm import read_model
from semantics.errors import RuleError, SourceError

HEAD = "%active A : 0; %active B : 1; %name x;\n"


@pytest.mark.parametrize(
    "text, where, message",
    [
        (HEAD + "A; B[x];", (2, 4), "a second model term (the first is at <string>:2:1)"),
        (HEAD + "%rule r A -> A; %rule r A -> B[x]; A;", (2, 17), "rule r is defined twice"),
        (HEAD + "%inner u; A;", (2, 8), "%inner: the agent of a model is ground"),
        (HEAD + "A.$0;", (2, 1), "the model term must be ground: it has sites"),
        (HEAD + "A; %rule r A.$0 -> A.$1;", (2, 22), "the reactum's site $1 is not a site of the redex"),
        (HEAD + "A; %rule r A.($0 | $0) -> A;", (2, 20), "site $0 occurs twice"),
        (HEAD + "A; %rule r A || A -> A;", (2, 4), "the redex of r has 2 regions but its reactum 1"),
        (
            HEAD + "A; %rule r A -> B[y];",
            (2, 4),
            "the reactum's name y is neither linked in the redex nor a name of the model",
        ),
        (HEAD + "A; %rule r(t) t -> B;", (2, 20), "node B has control B of arity 1: give its 1 link"),
        (HEAD + "A; %rule r(t) t:C -> t;", (2, 15), "control C is not declared"),
        (
            HEAD + "%active A : 1; A;",
            (2, 9),
            "control A is declared as %active A : 1 here but as %active A : 0 at <string>:1:9",
        ),
        (HEAD + "A; %property p !stuck();", (2, 17), "unknown property function stuck()"),
        (HEAD + "A; %property p matches();", (2, 16), "matches() takes a term"),
        (HEAD + "A; %property p matches(Q);", (2, 24), "Q is not a declared control"),
    ],
)
def test_a_model_is_refused_where_it_is_wrong(text, where, message):
    with pytest.raises(SourceError) as refused:
        read_model(text)
    assert (refused.value.position.line, refused.value.position.column) == where
    assert message in refused.value.message


def test_bars_declarations_declare_identities_and_controls():
    m = read_model("%active u0_UAV : 1; %active u1_UAV : 1; %active l0_Loc : 0; %name w; l0_Loc.u0_UAV[w];")
    assert m.signature["UAV"].arity == 1 and m.declared_ids == {"u0": "UAV", "u1": "UAV", "l0": "Loc"}
    # a bare declared id names that node in a rule (D1)
    m = read_model("%active u0_UAV : 1; %active l0_Loc : 0; %name w; %rule up l0.u0[w] -> l0; l0_Loc.u0_UAV[w];")
    assert set(m.instantiate("up").redex.nodes) == {"l0", "u0"}


def test_inconsistent_bars_declarations_are_refused():
    with pytest.raises(SourceError, match="control UAV is declared as %active UAV : 2 here"):
        read_model("%active u0_UAV : 1; %active u1_UAV : 2; l0_Loc;")


@pytest.mark.parametrize(
    "call, host, message",
    [
        ("MOVE_HOST_TO(nowhere)", "sp", "MOVE_HOST_TO(loc): loc is nowhere, which is not a node of the bigraph"),
        ("MOVE_HOST_TO(street1, street2)", "sp", "MOVE_HOST_TO(loc) takes 1 argument, 2 given"),
        ("MOVE_HOST_TO(street1)", None, "MOVE_HOST_TO(loc) uses HOST, but no host is given"),
        ("MOVE_HOST_TO(street1)", "ghost", "the host ghost is not a node of the bigraph"),
        ("TELEPORT(x)", "sp", "has no rule TELEPORT (its rules: MOVE, CONNECT, MOVE_HOST_TO(loc), CONNECT_HOST_TO(w))"),
    ],
)
def test_a_rule_use_is_refused_with_the_values(city_model, call, host, message):
    with pytest.raises(RuleError) as refused:
        city_model.instantiate(call, host=host)
    assert message in str(refused.value)


def test_a_refused_use_is_refused_again_without_the_frames_of_the_last_refusal():
    """Model.use remembers a refusal (RuleError) and raises it again, as a copy: the
    same error raised again would gather every raise's frames in its traceback —
    areas of influence (Def 3.5) meet the same refusal at every state, and each
    frame would keep that state alive."""
    m = read_model("%active S : 0; %active L : 0; %rule GO(l) HOST.$0 || l:L.$1 -> nil || l.(HOST.$0 | $1); s:S | b:S;")
    depths, errors = [], []
    for _ in range(3):
        with pytest.raises(RuleError, match="l is b, a node of control S, not L") as refused:
            m.use("GO", ("b",), m.agent, "s")
        depths.append(len(list(traceback.walk_tb(refused.value.__traceback__))))
        errors.append(refused.value)
    assert depths[0] == depths[1] == depths[2]
    kept = [found for found in m._uses.values() if isinstance(found, RuleError)]
    assert len(kept) == 1 and kept[0].__traceback__ is None and all(e is not kept[0] for e in errors)


def test_typed_parameters_check_the_argument_s_control():
    m = read_model(
        "%active S : 0; %active L : 0; %rule GO(l) HOST.$0 || l:L.$1 -> nil || l.(HOST.$0 | $1); s:S | a:L | b:S;"
    )
    assert m.instantiate("GO(a)", host="s").label == "GO(a)"
    with pytest.raises(RuleError, match="l is b, a node of control S, not L"):
        m.instantiate("GO(b)", host="s")
