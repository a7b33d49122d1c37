"""t2r: check, simulate and plan robot task plans from Python with the text2reaction engine.

The same libraries as the `t2r` command line answer every question, so every result's ``to_dict()`` is the JSON
document the matching command prints with ``--json`` (``t2r validate``, ``t2r llm parse``, ``t2r plan``).

    import t2r
    p = t2r.load("tasks/domains/kitchen.t2r", "tasks/kitchen/wash_lettuce.task")
    v = t2r.validate(p, ["GoTo(Sink)", "Wash(Lettuce)"])
    if not v:
        print(v.text)

Arguments that take a text (a plan, a reply, a state, a prefix) accept a ``str`` (the text itself), a list of
strings (one step or atom per item), or an ``os.PathLike`` such as ``pathlib.Path`` (a file, read as the command
line reads it, named by its path in locations). Bad input raises :class:`t2r.Error`, which carries the diagnostics;
an answer "no" (an invalid plan, no plan found) is a result, never an exception. See docs/python.md.
"""

from __future__ import annotations

import json
import os
from typing import Any, Dict, Iterable, Iterator, List, Optional, Sequence, Tuple, Union

from . import _core

__all__ = [
    "ChangeImpact",
    "Diagnostic",
    "Error",
    "PlanResult",
    "Problem",
    "ReplyCheck",
    "Result",
    "Simulation",
    "State",
    "Verification",
    "classify_change",
    "feedback",
    "load",
    "loads",
    "parse_reply",
    "plan",
    "prompt",
    "simulate",
    "validate",
]

PathLike = Union[str, "os.PathLike[str]"]
TextArg = Union[str, Sequence[str], "os.PathLike[str]", "State", "PlanResult"]

EXIT_OK, EXIT_NO, EXIT_USAGE = 0, 1, 2


class Diagnostic:
    """One finding: ``code`` (``"E104"``, or ``"usage"`` for a bad argument), ``severity`` (``"error"``,
    ``"warning"``, ``"note"``), ``message``, and where: ``file``, ``line``, ``column`` (``None`` without a position);
    ``notes`` are further lines as dicts."""

    __slots__ = ("code", "severity", "message", "file", "line", "column", "notes")

    def __init__(self, d: Dict[str, Any]) -> None:
        self.code: str = d.get("code", "")
        self.severity: str = d.get("severity", "error")
        self.message: str = d.get("message", "")
        self.file: Optional[str] = d.get("file")
        self.line: Optional[int] = d.get("line")
        self.column: Optional[int] = d.get("column")
        self.notes: List[Dict[str, Any]] = list(d.get("notes", []))

    def __str__(self) -> str:
        where = ""
        if self.file is not None:
            where = f"{self.file}:{self.line}:{self.column}: " if self.line is not None else f"{self.file}: "
        return f"{where}{self.severity}[{self.code}]: {self.message}"

    def __repr__(self) -> str:
        return f"Diagnostic({str(self)!r})"

    def to_dict(self) -> Dict[str, Any]:
        """The diagnostic as the commands' ``diagnostics`` array holds it."""
        return {
            "code": self.code,
            "severity": self.severity,
            "message": self.message,
            "file": self.file,
            "line": self.line,
            "column": self.column,
            "notes": list(self.notes),
        }


class Error(Exception):
    """Bad input: an unreadable file, a parse error, a name the task does not have, a bad argument.

    ``code``, ``message``, ``file``, ``line`` and ``column`` are those of the first error; ``diagnostics`` holds
    all of them (warnings included), ``exit_code`` is the command line's (2), and ``to_dict()`` the JSON document
    the command prints with ``--json`` (``{}`` when there is no such command, as for loading)."""

    def __init__(self, diagnostics: Iterable[Dict[str, Any]], document: Optional[Dict[str, Any]] = None,
                 exit_code: int = EXIT_USAGE) -> None:
        self.diagnostics: List[Diagnostic] = [Diagnostic(d) for d in diagnostics]
        errors = [d for d in self.diagnostics if d.severity == "error"] or self.diagnostics
        first = errors[0] if errors else Diagnostic({"code": "usage", "message": "bad input"})
        self.code: str = first.code
        self.message: str = first.message
        self.file: Optional[str] = first.file
        self.line: Optional[int] = first.line
        self.column: Optional[int] = first.column
        self.exit_code: int = exit_code
        self._document: Dict[str, Any] = dict(document or {})
        super().__init__("\n".join(str(d) for d in errors) or first.message)

    def to_dict(self) -> Dict[str, Any]:
        """The command's ``--json`` document of this failure."""
        return json.loads(json.dumps(self._document))


class Result:
    """An answer: ``to_dict()`` is the command's ``--json`` document, ``exit_code`` its exit code, ``diagnostics``
    what was found on the way (warnings, the verifier's findings)."""

    def __init__(self, document: Dict[str, Any]) -> None:
        self._doc = document
        self.exit_code: int = int(document.get("exit_code", 0))
        self.diagnostics: List[Diagnostic] = [Diagnostic(d) for d in document.get("diagnostics", [])]

    def to_dict(self) -> Dict[str, Any]:
        """A copy of the JSON document (equal to the command line's with ``--json``)."""
        return json.loads(json.dumps(self._doc))

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self._summary()})"

    def _summary(self) -> str:
        return f"exit_code={self.exit_code}"


class Verification(Result):
    """The verdict on a plan (``t2r validate --json``). True when the plan is valid.

    ``verdict`` is the engine's verdict id (``"valid"``, ``"undeclared"``, ``"step_failed"``,
    ``"goal_not_satisfied"``), ``text`` the sentence a person and an LLM see, ``failure`` the failing step (a dict with ``step``, ``action``, ``unsatisfied``,
    ``repair``, ...), ``unmet_goals`` and ``changes`` (the interferences that fired)."""

    def __init__(self, document: Dict[str, Any]) -> None:
        super().__init__(document)
        self.valid: bool = bool(document.get("valid"))
        self.verdict: Optional[str] = document.get("verdict")
        self.text: Optional[str] = document.get("text")
        self.steps: Optional[int] = document.get("steps")
        self.executed: Optional[int] = document.get("executed")
        self.cost: Optional[int] = document.get("cost")
        self.failure: Optional[Dict[str, Any]] = document.get("failure")
        self.unmet_goals: List[str] = list(document.get("unmet_goals") or [])
        self.changes: List[Dict[str, Any]] = list(document.get("changes") or [])

    def __bool__(self) -> bool:
        return self.valid

    def _summary(self) -> str:
        return f"valid={self.valid}, text={self.text!r}"


class ReplyCheck(Verification):
    """An LLM reply read and judged (``t2r llm parse --json``): ``plan`` is what was extracted (``source``,
    ``steps``), ``resolved`` the steps with the task's names, and the verdict as in :class:`Verification`."""

    def __init__(self, document: Dict[str, Any]) -> None:
        super().__init__(document)
        self.reply: Optional[str] = document.get("reply")
        self.plan: Optional[Dict[str, Any]] = document.get("plan")
        self.resolved: Optional[List[str]] = document.get("resolved")


class State:
    """A world state: the true atoms (``"in(Lettuce, Fridge)"``), static facts aside. Iterable, supports ``in``,
    and can be passed as ``from_state``."""

    def __init__(self, atoms: Iterable[str]) -> None:
        self.atoms: Tuple[str, ...] = tuple(atoms)

    def __contains__(self, atom: object) -> bool:
        return atom in self.atoms

    def __iter__(self) -> Iterator[str]:
        return iter(self.atoms)

    def __len__(self) -> int:
        return len(self.atoms)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, State) and set(self.atoms) == set(other.atoms)

    def __hash__(self) -> int:
        return hash(frozenset(self.atoms))

    def __repr__(self) -> str:
        return f"State({list(self.atoms)!r})"

    def text(self) -> str:
        """The state in the format of ``--from-state`` files: one atom per line."""
        return "".join(a + "\n" for a in self.atoms)

    def to_dict(self) -> Dict[str, Any]:
        """``{"atoms": [...]}``."""
        return {"atoms": list(self.atoms)}


class Simulation(Verification):
    """Steps executed (the validation of ``validate``, traced) and ``state``, the state where they stopped: after
    the last step, or before the step that failed."""

    def __init__(self, document: Dict[str, Any]) -> None:
        super().__init__(document)
        self.state: State = State(document.get("state") or [])
        self.trace: List[Dict[str, Any]] = list(document.get("trace") or [])


class PlanResult(Result):
    """A search's answer (``t2r plan --json``). True when a plan was found.

    ``status`` is ``"solved"``, ``"unsolvable"``, ``"time-limit"``, ``"node-limit"``, ``"memory-limit"``; ``plan``
    the steps as PDDL lines (pass the result itself as a plan to ``validate``), ``cost``, ``optimal``, ``message``,
    ``statistics``."""

    def __init__(self, document: Dict[str, Any]) -> None:
        super().__init__(document)
        self.status: str = document.get("status", "error")
        self.solved: bool = self.status == "solved"
        self.plan: List[str] = list(document.get("plan") or [])
        self.cost: Optional[int] = document.get("cost")
        self.optimal: bool = bool(document.get("optimal"))
        self.message: Optional[str] = document.get("message")
        self.statistics: Optional[Dict[str, Any]] = document.get("statistics")

    def __bool__(self) -> bool:
        return self.solved

    def _summary(self) -> str:
        return f"status={self.status!r}, cost={self.cost}"


class ChangeImpact(Result):
    """How a change affects the task where it happens: ``label`` is ``"none-impactful"`` (the plan still works and
    the optimal cost is the same), ``"facilitative"`` (a shorter plan now suffices) or ``"obstructive"`` (the plan
    breaks or misses the goal and no shorter plan suffices); ``task_label`` is what the task author says,
    ``cost_before``/``cost_after`` the optimal costs to go, ``plan`` the remaining plan judged."""

    def __init__(self, document: Dict[str, Any]) -> None:
        super().__init__(document)
        self.change: str = document.get("change", "")
        self.text: Optional[str] = document.get("text")
        self.label: Optional[str] = document.get("label")
        self.task_label: Optional[str] = document.get("task_label")
        self.cost_before: Optional[int] = document.get("cost_before")
        self.cost_after: Optional[int] = document.get("cost_after")
        self.plan_still_valid: bool = bool(document.get("plan_still_valid"))
        self.plan: List[str] = list(document.get("plan") or [])
        self.state_after: State = State(document.get("state_after") or [])

    def _summary(self) -> str:
        return f"change={self.change!r}, label={self.label!r}"


class Problem:
    """A domain and a task, loaded once and asked many questions (immutable, safe to share between threads).

    ``domain``, ``task``, ``directive``, ``objects``, ``init`` (initial facts), ``goal``, ``interferences`` (dicts
    with ``name``, ``sentence``, ``label``, ``at_step`` or ``when``) and ``warnings`` (of loading). The functions of
    the module are also its methods: ``p.validate(plan)`` is ``t2r.validate(p, plan)``."""

    def __init__(self, handle: Any) -> None:
        self._handle = handle
        info = json.loads(_core.describe(handle))
        self.domain: str = info["domain"]
        self.task: str = info["task"]
        self.directive: str = info["directive"]
        self.objects: List[str] = info["objects"]
        self.init: List[str] = info["init"]
        self.goal: List[str] = info["goal"]
        self.interferences: List[Dict[str, Any]] = info["interferences"]
        self.domain_file: Optional[str] = info["domain_file"]
        self.problem_file: Optional[str] = info["problem_file"]
        self.warnings: List[Diagnostic] = [Diagnostic(d) for d in info["diagnostics"]]

    def __repr__(self) -> str:
        return f"Problem(domain={self.domain!r}, task={self.task!r})"

    def initial_state(self) -> State:
        """The task's initial state (true atoms, static facts aside)."""
        return simulate(self, []).state

    def validate(self, plan: TextArg, **options: Any) -> Verification:
        """``t2r.validate(self, plan, **options)``."""
        return validate(self, plan, **options)

    def parse_reply(self, reply: TextArg, **options: Any) -> ReplyCheck:
        """``t2r.parse_reply(self, reply, **options)``."""
        return parse_reply(self, reply, **options)

    def feedback(self, reply: TextArg, **options: Any) -> Optional[str]:
        """``t2r.feedback(self, reply, **options)``."""
        return feedback(self, reply, **options)

    def prompt(self, **options: Any) -> List[Dict[str, str]]:
        """``t2r.prompt(self, **options)``."""
        return prompt(self, **options)

    def plan(self, **options: Any) -> PlanResult:
        """``t2r.plan(self, **options)``."""
        return plan(self, **options)

    def simulate(self, steps: TextArg, **options: Any) -> Simulation:
        """``t2r.simulate(self, steps, **options)``."""
        return simulate(self, steps, **options)

    def classify_change(self, change: str, **options: Any) -> ChangeImpact:
        """``t2r.classify_change(self, change, **options)``."""
        return classify_change(self, change, **options)


# ---------------------------------------------------------------------------------------------- argument handling


def _source(value: Any, name: str, what: str) -> Tuple[bool, str, str]:
    if isinstance(value, os.PathLike):
        return (True, os.fspath(value), "")
    if isinstance(value, str):
        return (False, value, name)
    if isinstance(value, State):
        return (False, value.text(), name)
    if isinstance(value, PlanResult):
        return (False, "".join(s + "\n" for s in value.plan), name)
    if isinstance(value, (list, tuple)) and all(isinstance(v, str) for v in value):
        return (False, "".join(v + "\n" for v in value), name)
    raise Error([{"code": "usage", "severity": "error",
                  "message": f"{what} must be a str, a list of str or an os.PathLike, got {type(value).__name__}"}])


def _start(from_state: Any, prefix: Any, interferences: Optional[Union[str, Sequence[str]]]) -> Tuple[Any, Any, Any]:
    state = None if from_state is None else _source(from_state, "<state>", "from_state")
    pre = None if prefix is None else _source(prefix, "<prefix>", "prefix")
    names = None
    if interferences is not None:
        names = [interferences] if isinstance(interferences, str) else [str(n) for n in interferences]
    return (state, pre, names)


def _motion(motion: bool, scene: Optional[PathLike], motion_budget_ms: Optional[float]) -> Tuple[bool, str, Any]:
    return (not motion, "" if scene is None else os.fspath(scene),
            None if motion_budget_ms is None else float(motion_budget_ms))


def _problem(problem: Any) -> Any:
    if not isinstance(problem, Problem):
        raise Error([{"code": "usage", "severity": "error",
                      "message": f"expected a t2r.Problem (from t2r.load or t2r.loads), got {type(problem).__name__}"}])
    return problem._handle


def _answer(reply: Tuple[int, str], kind: type) -> Any:
    code, text = reply
    doc = json.loads(text)
    if code == EXIT_USAGE:
        raise Error(doc.get("diagnostics", []), doc, code)
    return kind(doc)


def _call(function: Any, *args: Any) -> Tuple[int, str]:
    try:
        return function(*args)
    except (RuntimeError, MemoryError, OSError, ValueError, TypeError) as e:
        # The environment failed (I/O, memory) or an argument has the wrong type: one exception type all the same.
        raise Error([{"code": "internal" if isinstance(e, (RuntimeError, MemoryError)) else "usage",
                      "severity": "error", "message": str(e)}], exit_code=EXIT_USAGE) from e


# ---------------------------------------------------------------------------------------------- the questions


def load(domain: PathLike, problem: PathLike) -> Problem:
    """Loads a domain and a task (or PDDL problem) from files, native (.t2r/.task) or PDDL, detected as the command
    line does. Raises :class:`Error` (E001 for an unreadable file, the parse errors with line and column)."""
    handle, diagnostics = _call(_core.load_files, os.fspath(domain), os.fspath(problem))
    if handle is None:
        raise Error(json.loads(diagnostics))
    return Problem(handle)


def loads(domain: str, problem: str, *, domain_name: str = "<domain>", problem_name: str = "<problem>") -> Problem:
    """Loads a domain and a task from their texts; ``domain_name``/``problem_name`` name them in diagnostics (an
    extension ``.pddl``, ``.t2r`` or ``.task`` there picks the language, else it is detected by content). Without a
    file there is no default scene: motion is checked only with ``scene=``."""
    handle, diagnostics = _call(_core.load_texts, (False, domain, domain_name), (False, problem, problem_name))
    if handle is None:
        raise Error(json.loads(diagnostics))
    return Problem(handle)


def validate(problem: Problem, plan: TextArg, *, format: str = "auto", from_state: Optional[TextArg] = None,
             prefix: Optional[TextArg] = None, interferences: Optional[Union[str, Sequence[str]]] = None,
             allow_undeclared: bool = False, verbose: bool = False, motion: bool = True,
             scene: Optional[PathLike] = None, motion_budget_ms: Optional[float] = None) -> Verification:
    """Verifies a plan as ``t2r validate --json`` does; ``to_dict()`` is its document.

    ``plan``: steps in PDDL ``(pick apple table)``, the paper's notation ``Pick(Apple, Table)`` or a JSON list;
    ``format`` one of auto, pddl, paper, json. ``from_state``: the true atoms the plan starts from (a
    :class:`State`, a list of atoms, a text or a file; static facts come from the task), ``prefix``: steps executed
    first, ``interferences``: names of the task's interferences applied while the steps run (``--from-state``,
    ``--prefix``, ``--interferences``). ``allow_undeclared`` accepts operations the domain does not declare for
    their object's group (E403); ``verbose`` adds the trace. ``motion``/``scene``/``motion_budget_ms``: the
    motion checks (``--no-motion``, ``--scene``, ``--motion-budget-ms``).

    Returns a :class:`Verification` (false when invalid); raises :class:`Error` on bad input (exit code 2)."""
    return _answer(_call(_core.validate, _problem(problem), _source(plan, "<plan>", "plan"), format,
                         _start(from_state, prefix, interferences), allow_undeclared, verbose,
                         _motion(motion, scene, motion_budget_ms)), Verification)


def parse_reply(problem: Problem, reply: TextArg, *, from_state: Optional[TextArg] = None,
                prefix: Optional[TextArg] = None, interferences: Optional[Union[str, Sequence[str]]] = None,
                allow_undeclared: bool = False, motion: bool = True, scene: Optional[PathLike] = None,
                motion_budget_ms: Optional[float] = None) -> ReplyCheck:
    """Finds the final plan in an LLM reply, resolves its names and verifies it, as ``t2r llm parse --json`` does
    (the same options as :func:`validate`). A reply without a plan, or naming operations or objects the task does
    not have, raises :class:`Error` (E310, E304, ...) whose ``to_dict()`` is the command's document."""
    return _answer(_call(_core.parse_reply, _problem(problem), _source(reply, "<reply>", "reply"),
                         _start(from_state, prefix, interferences), allow_undeclared,
                         _motion(motion, scene, motion_budget_ms)), ReplyCheck)


def feedback(problem: Problem, reply: TextArg, *, from_state: Optional[TextArg] = None,
             prefix: Optional[TextArg] = None, allow_undeclared: bool = False, motion: bool = True,
             scene: Optional[PathLike] = None, motion_budget_ms: Optional[float] = None,
             prompts: Optional[PathLike] = None) -> Optional[str]:
    """The repair message the Text2Reaction method sends to the LLM after this reply (the ``repair`` prompt with
    the verifier's verdict), or ``None`` when the reply's plan is accepted. ``prompts`` is a prompt library folder
    (default: the shipped one). Interferences are not applied: the method judges a reply where it is asked."""
    doc = _answer(_call(_core.feedback, _problem(problem), _source(reply, "<reply>", "reply"),
                        _start(from_state, prefix, None), allow_undeclared, _motion(motion, scene, motion_budget_ms),
                        "" if prompts is None else os.fspath(prompts)), Result).to_dict()
    return doc["message"]


def prompt(problem: Problem, *, prompts: Optional[PathLike] = None) -> List[Dict[str, str]]:
    """The Off-Planner's prompt for the task, the chat messages ``t2r llm prompt DOMAIN TASK`` shows (a list of
    ``{"role": ..., "content": ...}``), ready for any OpenAI-compatible client. ``prompts`` is a
    prompt library folder (default: the shipped one)."""
    doc = _answer(_call(_core.offline_prompt, _problem(problem), "" if prompts is None else os.fspath(prompts)),
                  Result).to_dict()
    return doc["messages"]


def plan(problem: Problem, *, search: str = "astar", heuristic: Optional[Union[str, Sequence[str]]] = None,
         weight: Optional[int] = None, time_limit: Optional[float] = None, node_limit: Optional[int] = None,
         memory_limit: Optional[int] = None, symmetry: bool = True, stubborn_sets: bool = True,
         incremental: bool = True, from_state: Optional[TextArg] = None, prefix: Optional[TextArg] = None,
         motion: bool = True, scene: Optional[PathLike] = None,
         motion_budget_ms: Optional[float] = None) -> PlanResult:
    """Plans as ``t2r plan --json`` does: ``search`` astar (default, with LM-cut: optimal), gbfs or wastar;
    ``heuristic`` {heuristics} (a list alternates under gbfs); ``weight`` for wastar;
    ``time_limit`` (seconds), ``node_limit`` (expansions) and ``memory_limit`` (MB) end the search cleanly
    (status ``"time-limit"`` ...; 0 or None: no limit). The GIL is released while it runs, so other Python threads
    go on. Returns a :class:`PlanResult` (false without a plan); raises :class:`Error` on bad input."""
    heuristics: List[str] = []
    if heuristic is not None:
        heuristics = [heuristic] if isinstance(heuristic, str) else [str(h) for h in heuristic]
    num = (lambda v: None if v is None else float(v))
    return _answer(_call(_core.plan, _problem(problem), search, heuristics, num(weight), num(time_limit),
                         num(node_limit), num(memory_limit), symmetry, stubborn_sets, incremental,
                         _start(from_state, prefix, None), _motion(motion, scene, motion_budget_ms)), PlanResult)


# The heuristics come from the engine's table (t2r._core.heuristic_names), so the docstring lists what plan() accepts.
if plan.__doc__:
    plan.__doc__ = plan.__doc__.replace("{heuristics}", ", ".join(_core.heuristic_names))


def simulate(problem: Problem, steps: TextArg, *, from_state: Optional[TextArg] = None,
             prefix: Optional[TextArg] = None, interferences: Optional[Union[str, Sequence[str]]] = None,
             motion: bool = True, scene: Optional[PathLike] = None,
             motion_budget_ms: Optional[float] = None) -> Simulation:
    """Executes steps from the initial state (or ``from_state``/``prefix``, with ``interferences`` firing as in
    :func:`validate`) and returns a :class:`Simulation`: the traced validation and ``state``, where the steps
    stopped. Operations the domain does not declare for their group are executed (the simulator's business is
    preconditions and effects; :func:`validate` judges the Constraint Statement)."""
    return _answer(_call(_core.simulate, _problem(problem), _source(steps, "<steps>", "steps"),
                         _start(from_state, prefix, interferences), _motion(motion, scene, motion_budget_ms)),
                   Simulation)


def classify_change(problem: Problem, change: str, *, plan: Optional[TextArg] = None,
                    from_state: Optional[TextArg] = None, prefix: Optional[TextArg] = None,
                    time_limit: float = 30.0) -> ChangeImpact:
    """Classifies the task's interference ``change`` happening in the start state (the initial state, or
    ``from_state``/``prefix``) while ``plan`` remains to be executed (default: an optimal plan from there):
    none-impactful, facilitative or obstructive, by the engine's rule (optimal costs to go from A*/LM-cut before and
    after it, each search limited to ``time_limit`` seconds, and whether the plan still works). Symbolic: no motion
    checks. Raises :class:`Error` for a name the task does not have (E411)."""
    return _answer(_call(_core.classify_change, _problem(problem), change,
                         None if plan is None else _source(plan, "<plan>", "plan"), _start(from_state, prefix, None),
                         float(time_limit)), ChangeImpact)
