"""Loading domains and tasks from files and from texts, and what loading refuses."""

import pathlib

import pytest

import t2r

WASH_DOMAIN = """domain wash
Fruit = {Apple}
Fruit(Wash)
predicate clean(x: Fruit)
operation Wash(x: Fruit)
  requires not clean(x)
  effects clean(x)
"""
WASH_TASK = """task wash_it
domain wash
objects
  Apple
goal
  clean(Apple)
"""


def test_load_native_files(wash):
    assert wash.domain == "kitchen"
    assert wash.task == "wash_lettuce"
    assert "Lettuce" in wash.objects
    assert "in(Lettuce, Fridge)" in wash.init
    assert wash.domain_file == "tasks/domains/kitchen.t2r"
    assert repr(wash) == "Problem(domain='kitchen', task='wash_lettuce')"


def test_load_pddl_files_and_path_objects():
    p = t2r.load(pathlib.Path("tests/fixtures/pddl/blocksworld-domain.pddl"),
                 pathlib.Path("tests/fixtures/pddl/blocksworld-p01.pddl"))
    assert p.goal


def test_loads_from_texts():
    p = t2r.loads(WASH_DOMAIN, WASH_TASK)
    assert (p.domain, p.task, p.objects) == ("wash", "wash_it", ["Apple"])
    assert t2r.validate(p, ["Wash(Apple)"]).valid


def test_interferences_are_listed(apple_fridge):
    names = [i["name"] for i in apple_fridge.interferences]
    assert names == ["orange_into_microwave", "apple_into_open_fridge", "grasp_apple"]
    assert apple_fridge.interferences[0]["label"] == "none-impactful"
    assert apple_fridge.interferences[0]["at_step"] == 2


def test_unreadable_file_raises_error_e001():
    with pytest.raises(t2r.Error) as e:
        t2r.load("tests/python/no-such-domain.t2r", "tasks/kitchen/wash_lettuce.task")
    assert e.value.code == "E001"
    assert "no-such-domain.t2r" in e.value.message
    assert e.value.exit_code == 2
    assert e.value.line is None


def test_parse_error_has_file_line_and_column():
    bad = WASH_DOMAIN.replace("predicate clean(x: Fruit)", "predicate clean(x: Fruit")
    with pytest.raises(t2r.Error) as e:
        t2r.loads(bad, WASH_TASK, domain_name="wash.t2r")
    err = e.value
    assert err.file == "wash.t2r"
    assert (err.line, err.column) == (4, 25)
    assert err.code.startswith("E")
    assert str(err).startswith("wash.t2r:4:25: error[")
    assert err.diagnostics[0].to_dict()["line"] == 4


def test_task_error_after_a_good_domain():
    with pytest.raises(t2r.Error) as e:
        t2r.loads(WASH_DOMAIN, WASH_TASK.replace("clean(Apple)", "clean(Banana)"), problem_name="t.task")
    assert e.value.file == "t.task"
    assert e.value.line == 6


def test_a_wrong_argument_type_is_an_error_too(wash):
    with pytest.raises(t2r.Error) as e:
        t2r.validate(wash, 42)
    assert e.value.code == "usage"
    with pytest.raises(t2r.Error):
        t2r.validate("not a problem", [])
