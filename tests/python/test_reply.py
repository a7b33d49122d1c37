"""t2r.parse_reply and t2r.feedback: an LLM reply read and judged as `t2r llm parse --json` does, and the repair
message the LLM would be sent."""

import pathlib

import pytest

import t2r
from conftest import KITCHEN, cli_json

TASK = "tasks/kitchen/wash_lettuce.task"
REPLIES = pathlib.Path("tests/fixtures/replies")
OPEN_FRIDGE = ["handempty, in(Lettuce, Fridge), in(Apple, CounterTop)", "dirty(Lettuce)", "near(Fridge)"]


@pytest.mark.parametrize("reply", sorted(p.name for p in (pathlib.Path(__file__).parents[1] / "fixtures" /
                                                          "replies").glob("*.txt")))
def test_every_fixture_reply_gives_the_cli_document(wash, reply):
    path = REPLIES / reply
    rc, doc = cli_json("llm", "parse", KITCHEN, TASK, str(path))
    try:
        r = t2r.parse_reply(wash, path)
    except t2r.Error as e:
        assert (e.exit_code, e.to_dict()) == (rc, doc)
        return
    assert (r.exit_code, r.to_dict()) == (rc, doc)


def test_a_reply_from_a_given_state(wash, tmp_path):
    state = tmp_path / "open.state"
    state.write_text("\n".join(OPEN_FRIDGE) + "\n")
    r = t2r.parse_reply(wash, REPLIES / "terse.txt", from_state=OPEN_FRIDGE)
    assert r.valid and r.plan["source"] == "final_plan_line" and len(r.resolved) == 9
    r2 = t2r.parse_reply(wash, REPLIES / "terse.txt", from_state=state)
    assert r2.to_dict() == cli_json("llm", "parse", KITCHEN, TASK, str(REPLIES / "terse.txt"), "--from-state",
                                    str(state))[1]


def test_a_reply_text(wash):
    r = t2r.parse_reply(wash, "Final Plan: GoTo(Fridge), Open(Fridge)")
    assert not r.valid and r.reply == "<reply>"
    assert r.resolved == ["GoTo(Fridge)", "Open(Fridge)"]


def test_no_plan_in_the_reply_is_an_error(wash):
    with pytest.raises(t2r.Error) as e:
        t2r.parse_reply(wash, "I would rather not.")
    assert e.value.code == "E310"


def test_an_unknown_object_in_a_reply(wash):
    with pytest.raises(t2r.Error) as e:
        t2r.parse_reply(wash, REPLIES / "hallucinated_object.txt")
    assert e.value.code == "E304" and "Colander" in e.value.message
    assert e.value.file.endswith("hallucinated_object.txt") and e.value.line and e.value.column


def test_feedback_is_the_repair_prompt(wash):
    fb = t2r.feedback(wash, REPLIES / "terse.txt")
    assert fb is not None
    assert "Pick(Lettuce, Fridge)" in fb and "near(Fridge)" in fb
    # The verdict inside the feedback is the one the person sees.
    verdict = t2r.parse_reply(wash, REPLIES / "terse.txt").text
    assert verdict in fb


def test_feedback_names_what_does_not_exist(wash):
    fb = t2r.feedback(wash, REPLIES / "hallucinated_object.txt")
    assert fb is not None and "Colander" in fb


def test_an_accepted_reply_needs_no_feedback(wash):
    assert t2r.feedback(wash, REPLIES / "terse.txt", from_state=OPEN_FRIDGE) is None


def test_the_prompt_is_what_t2r_llm_prompt_shows(wash):
    import subprocess
    from conftest import T2R_BIN, SOURCE_DIR

    messages = t2r.prompt(wash)
    assert messages and messages[-1]["role"] == "user" and "Lettuce" in messages[-1]["content"]
    shown = subprocess.run([T2R_BIN, "llm", "prompt", KITCHEN, TASK], cwd=SOURCE_DIR, capture_output=True,
                           text=True).stdout
    assert shown == "\n\n".join(f"[{m['role']}]\n{m['content']}" for m in messages) + "\n"
