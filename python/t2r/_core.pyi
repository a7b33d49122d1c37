"""Type hints of t2r._core, the C++ side of the module (python/src/module.cpp). Use the functions of `t2r`."""

from typing import List, Optional, Tuple

# (is_path, path or text, name of the text)
_Source = Tuple[bool, str, str]
# (from_state, prefix, interference names)
_Start = Tuple[Optional[_Source], Optional[_Source], Optional[List[str]]]
# (motion off, scene path or "", budget in ms or None)
_Motion = Tuple[bool, str, Optional[float]]
# (exit code, the command's --json document as text)
_Answer = Tuple[int, str]

# The canonical heuristic names of the engine's table, in its order: what `plan` accepts.
heuristic_names: Tuple[str, ...]

class Problem:
    """A loaded domain and task (immutable)."""

def load_files(domain: str, problem: str) -> Tuple[Optional[Problem], str]:
    """Loads a domain and a task from files: (Problem or None, diagnostics as JSON text)."""

def load_texts(domain: _Source, problem: _Source) -> Tuple[Optional[Problem], str]:
    """Loads a domain and a task from texts: (Problem or None, diagnostics as JSON text)."""

def describe(problem: Problem) -> str:
    """The task's names, objects, facts, goal and interferences as JSON text."""

def validate(problem: Problem, plan: _Source, format: str, start: _Start, allow_undeclared: bool, verbose: bool,
             motion: _Motion) -> _Answer:
    """`t2r validate --json`."""

def parse_reply(problem: Problem, reply: _Source, start: _Start, allow_undeclared: bool, motion: _Motion) -> _Answer:
    """`t2r llm parse --json`."""

def feedback(problem: Problem, reply: _Source, start: _Start, allow_undeclared: bool, motion: _Motion,
             prompts: str) -> _Answer:
    """{"accepted", "message", "note"}: the repair prompt the Text2Reaction method sends after this reply."""

def offline_prompt(problem: Problem, prompts: str) -> _Answer:
    """{"messages": [{"role", "content"}]}: the Off-Planner's prompt (`t2r llm prompt DOMAIN TASK`)."""

def plan(problem: Problem, search: str, heuristics: List[str], weight: Optional[float], time_limit: Optional[float],
         node_limit: Optional[float], memory_limit: Optional[float], symmetry: bool, stubborn_sets: bool,
         incremental: bool, start: _Start, motion: _Motion) -> _Answer:
    """`t2r plan --json`; runs without the GIL."""

def simulate(problem: Problem, steps: _Source, start: _Start, motion: _Motion) -> _Answer:
    """The traced validation of the steps plus "state", where they stopped."""

def classify_change(problem: Problem, name: str, plan: Optional[_Source], start: _Start, time_limit: float) -> _Answer:
    """The impact of one of the task's interferences."""
