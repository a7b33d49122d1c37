"""t2r.simulate (steps executed, the state read back) and t2r.classify_change (none-impactful, facilitative,
obstructive)."""

import pytest

import t2r


def test_the_initial_state(wash):
    s = wash.initial_state()
    assert "in(Lettuce, Fridge)" in s and "closed(Fridge)" in s and "dirty(Lettuce)" in s
    assert "feeds(Faucet, SinkBasin)" not in s  # a static fact: it comes from the task
    assert s == t2r.State(s.atoms) and len(s) == len(list(s))


def test_simulated_steps_change_the_state(wash):
    sim = t2r.simulate(wash, ["(goto fridge)", "(open fridge)", "(pick lettuce fridge)"])
    assert sim.valid is False and sim.verdict == "goal_not_satisfied"
    assert "holding(Lettuce)" in sim.state and "in(Lettuce, Fridge)" not in sim.state
    assert "closed(Fridge)" not in sim.state
    assert [t["action"] for t in sim.trace] == ["GoTo(Fridge)", "Open(Fridge)", "Pick(Lettuce, Fridge)"]
    assert sim.to_dict()["state"] == list(sim.state.atoms)


def test_a_simulation_stops_before_the_failing_step(wash):
    sim = t2r.simulate(wash, ["(goto fridge)", "(pick lettuce fridge)"])
    assert sim.failure["step"] == 2
    assert "near(Fridge)" in sim.state and "in(Lettuce, Fridge)" in sim.state


def test_a_state_goes_on_where_it_was(wash):
    s = t2r.simulate(wash, ["(goto fridge)", "(open fridge)"]).state
    sim = t2r.simulate(wash, ["(pick lettuce fridge)"], from_state=s)
    assert "holding(Lettuce)" in sim.state


def test_interferences_change_the_simulated_world(apple_fridge):
    plan = t2r.plan(apple_fridge)
    sim = t2r.simulate(apple_fridge, plan.plan[:2], interferences=["grasp_apple"])
    assert "in(Apple, CounterTop)" in sim.state
    assert sim.changes[0]["name"] == "grasp_apple"


@pytest.mark.parametrize("change,label", [("orange_into_microwave", "none-impactful"),
                                          ("apple_into_open_fridge", "facilitative"),
                                          ("grasp_apple", "obstructive")])
def test_classify_change_where_the_task_schedules_it(apple_fridge, change, label):
    at = next(i["at_step"] for i in apple_fridge.interferences if i["name"] == change)
    plan = t2r.plan(apple_fridge).plan
    c = t2r.classify_change(apple_fridge, change, prefix=plan[:at], plan=plan[at:])
    assert c.label == label == c.task_label
    assert c.to_dict()["label"] == label
    if label == "facilitative":
        assert c.cost_after < c.cost_before
    if label == "none-impactful":
        assert c.plan_still_valid and c.cost_after == c.cost_before


def test_classify_change_defaults_to_an_optimal_plan(apple_fridge):
    c = t2r.classify_change(apple_fridge, "grasp_apple")
    assert c.plan and c.label in ("none-impactful", "facilitative", "obstructive")
    assert "in(Apple, CounterTop)" in c.state_after


def test_an_unknown_change_is_an_error(apple_fridge):
    with pytest.raises(t2r.Error) as e:
        t2r.classify_change(apple_fridge, "grasp_aple")
    assert e.value.code == "E411" and "grasp_apple" in e.value.message
