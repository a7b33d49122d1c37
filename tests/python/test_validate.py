"""t2r.validate: plans as lists, PDDL text or paper notation, from the initial state or a given one, with a prefix
and interferences; each answer's to_dict() is `t2r validate --json`'s document."""

import pathlib

import pytest

import t2r
from conftest import KITCHEN, cli_json

TASK = "tasks/kitchen/wash_lettuce.task"
PLAN = pathlib.Path("tasks/kitchen/wash_lettuce.plan")


def steps():
    return [l for l in PLAN.read_text().splitlines() if l and not l.startswith(";")]


def test_a_plan_file_gives_the_cli_document(wash):
    v = t2r.validate(wash, PLAN)
    assert v and v.valid and v.verdict == "valid"
    rc, doc = cli_json("validate", KITCHEN, TASK, str(PLAN))
    assert (v.exit_code, v.to_dict()) == (rc, doc)


def test_a_list_of_pddl_steps(wash):
    v = t2r.validate(wash, steps())
    assert v.valid and v.steps == 11 and v.cost == 11


def test_paper_notation_text(wash):
    paper = "GoTo(Fridge), Open(Fridge), Pick(Lettuce, Fridge), GoTo(SinkBasin)"
    v = t2r.validate(wash, paper, format="paper")
    assert not v
    assert v.verdict == "goal_not_satisfied"
    assert v.exit_code == 1
    assert "clean(Lettuce)" in " ".join(v.unmet_goals)


def test_a_failing_step_is_located(wash):
    v = t2r.validate(wash, ["(goto fridge)", "(pick lettuce fridge)"])
    assert v.failure["step"] == 2
    assert v.failure["location"] == "<plan>:2:1"
    assert v.text == v.to_dict()["text"]


def test_unknown_object_raises_with_its_position(wash):
    with pytest.raises(t2r.Error) as e:
        t2r.validate(wash, ["(goto fridge)", "(pick banana fridge)"])
    err = e.value
    assert err.code == "E304"
    assert "banana" in err.message.lower()
    assert (err.file, err.line, err.column) == ("<plan>", 2, 7)
    rc, doc = cli_json("validate", KITCHEN, TASK, "tests/fixtures/validate/unknown_object.plan")
    assert rc == 2 and doc["diagnostics"][0]["code"] == err.code
    with pytest.raises(t2r.Error) as e2:
        t2r.validate(wash, pathlib.Path("tests/fixtures/validate/unknown_object.plan"))
    assert e2.value.to_dict() == doc


def test_bad_format_is_a_usage_error_like_the_cli(wash):
    with pytest.raises(t2r.Error) as e:
        t2r.validate(wash, PLAN, format="yaml")
    rc, doc = cli_json("validate", KITCHEN, TASK, str(PLAN), "--format", "yaml")
    assert e.value.to_dict() == doc
    assert e.value.code == "usage" and "plan format" in e.value.message


def test_from_a_given_state_and_a_prefix(wash, tmp_path):
    prefix = steps()[:3]
    after = t2r.simulate(wash, prefix).state
    assert "holding(Lettuce)" in after
    rest = steps()[3:]
    v = t2r.validate(wash, rest, from_state=after)
    assert v.valid
    assert v.to_dict()["start"]["from_state"] == "<state>"
    # The same question from files, through the command line.
    (tmp_path / "s.state").write_text(after.text())
    (tmp_path / "rest.plan").write_text("\n".join(rest) + "\n")
    (tmp_path / "prefix.plan").write_text("\n".join(prefix) + "\n")
    v2 = t2r.validate(wash, tmp_path / "rest.plan", from_state=tmp_path / "s.state")
    assert v2.to_dict() == cli_json("validate", KITCHEN, TASK, str(tmp_path / "rest.plan"), "--from-state",
                                    str(tmp_path / "s.state"))[1]
    v3 = t2r.validate(wash, tmp_path / "rest.plan", prefix=tmp_path / "prefix.plan")
    assert v3.valid
    assert v3.to_dict() == cli_json("validate", KITCHEN, TASK, str(tmp_path / "rest.plan"), "--prefix",
                                    str(tmp_path / "prefix.plan"))[1]


def test_interferences_fire_as_in_the_cli(apple_fridge):
    task = "tasks/alfred20/apple_fridge.task"
    plan = t2r.plan(apple_fridge)
    v = t2r.validate(apple_fridge, plan, interferences=["grasp_apple"])
    assert not v.valid
    assert v.changes and v.changes[0]["name"] == "grasp_apple"
    with pytest.raises(t2r.Error) as e:
        t2r.validate(apple_fridge, plan, interferences="grasp_pear")
    assert e.value.code == "E411"
    assert "grasp_apple" in e.value.message


def test_interferences_document_equals_the_cli(apple_fridge, tmp_path):
    task = "tasks/alfred20/apple_fridge.task"
    path = tmp_path / "apple.plan"
    path.write_text("".join(s + "\n" for s in t2r.plan(apple_fridge).plan))
    for names in (["grasp_apple"], ["apple_into_open_fridge", "orange_into_microwave"]):
        v = t2r.validate(apple_fridge, path, interferences=names)
        rc, doc = cli_json("validate", KITCHEN, task, str(path), "--interferences", ",".join(names))
        assert (v.exit_code, v.to_dict()) == (rc, doc)


def test_verbose_adds_the_trace_like_the_cli(wash):
    v = t2r.validate(wash, PLAN, verbose=True)
    assert v.to_dict()["trace"][0]["action"]
    assert v.to_dict() == cli_json("validate", KITCHEN, TASK, str(PLAN), "--verbose")[1]


def test_an_empty_plan_is_a_plan(wash):
    v = t2r.validate(wash, [])
    assert v.verdict == "goal_not_satisfied" and v.steps == 0


def test_allow_undeclared_relaxes_e403():
    p = t2r.load("tests/fixtures/validate/wash.t2r", "tests/fixtures/validate/wash.task")
    plan = pathlib.Path("tests/fixtures/validate/wash_apple.plan")
    strict, relaxed = t2r.validate(p, plan), t2r.validate(p, plan, allow_undeclared=True)
    assert not strict and relaxed
    assert strict.to_dict() == cli_json("validate", "tests/fixtures/validate/wash.t2r",
                                        "tests/fixtures/validate/wash.task", str(plan))[1]


def test_motion_options(wash):
    v = t2r.validate(wash, PLAN, motion=False)
    assert v.to_dict()["motion"] is None
    with pytest.raises(t2r.Error) as e:
        t2r.validate(wash, PLAN, motion_budget_ms=-1)
    assert e.value.code == "usage" and "--motion-budget-ms" in e.value.message


def test_help_is_readable():
    assert "t2r validate" in t2r.validate.__doc__
    for f in (t2r.load, t2r.loads, t2r.validate, t2r.parse_reply, t2r.feedback, t2r.plan, t2r.simulate,
              t2r.classify_change):
        assert f.__doc__ and f.__annotations__
    for c in (t2r.Error, t2r.Problem, t2r.Verification, t2r.ReplyCheck, t2r.PlanResult, t2r.State, t2r.Simulation,
              t2r.ChangeImpact, t2r.Diagnostic, t2r.Result):
        assert c.__doc__


def test_an_unreadable_plan_file_is_e001_like_the_cli(wash):
    with pytest.raises(t2r.Error) as e:
        t2r.validate(wash, pathlib.Path("tests/python/no-such.plan"))
    assert e.value.code == "E001" and "no-such.plan" in e.value.message
    assert e.value.to_dict() == cli_json("validate", KITCHEN, TASK, "tests/python/no-such.plan")[1]
    with pytest.raises(t2r.Error) as e:
        t2r.validate(wash, PLAN, from_state=pathlib.Path("tests/python"))
    assert e.value.code == "E001" and "directory" in e.value.message
