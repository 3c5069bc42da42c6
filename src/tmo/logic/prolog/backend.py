"""Overlay rules evaluated by SWI-Prolog, as the paper did (§3.2, §4.3.2).

Why pyswip: it runs SWI-Prolog in this process through its C interface, so a rule reaches Prolog
as a term built cell by cell from the parsed rule — atoms are put as atoms, numbers as numbers,
and no text is ever parsed by Prolog. (SWI's machine query interface takes query text only, and
janus needs a newer SWI-Prolog than Debian's 9.0.)

Each knowledge base is a Prolog module of its own, so two stacks (two agents, two sessions) never
see each other's facts. SWI-Prolog runs in one engine for the process and pyswip is not safe to
call from several threads at once: every call into Prolog is serialized by one lock.
"""

from __future__ import annotations

import atexit
import ctypes
import itertools
import subprocess
import sys
import threading
import weakref
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from functools import cache
from importlib.resources import files
from pathlib import Path
from typing import Any

import numpy as np

from tmo.errors import TmoError
from tmo.logic.ast import And, Const, Formula, Implies, Not, Or, Pred, Rule, predicates_of
from tmo.logic.compiled import CompiledRule
from tmo.logic.grounding import Grounding, PredicateKind

_LOCK = threading.RLock()


class PrologError(TmoError, RuntimeError):
    """SWI-Prolog is missing, or a query failed where it cannot."""


class _Engine:
    """The process's SWI-Prolog, with the overlay program loaded."""

    def __init__(self) -> None:
        _probe()
        try:
            import pyswip
            import pyswip.core as core
            import pyswip.easy as easy
        except Exception as error:  # ImportError, or pyswip failing to find libswipl
            raise PrologError(_unavailable(str(error))) from None
        put_float = core._lib.PL_put_float  # SWI's own C function; pyswip does not wrap it
        put_float.argtypes = [core.term_t, ctypes.c_double]
        put_float.restype = ctypes.c_int
        original = easy.putTerm

        def put_term(term, value):  # pyswip puts ints, atoms and lists; degrees are floats
            if isinstance(value, float):
                put_float(term, value)
            else:
                original(term, value)

        easy.putTerm = put_term
        # pyswip's atoms unregister themselves when collected, which fails noisily once the
        # interpreter is shutting down and SWI-Prolog is gone: stop that at exit.
        atexit.register(setattr, easy.Atom, "__del__", lambda _self: None)
        self.easy, self._core = easy, core
        self.prolog = pyswip.Prolog()
        self._functors = cache(lambda name, arity: easy.Functor(name, arity))
        program = files("tmo.logic.prolog").joinpath("overlays.pl")
        if not self.call(self.functor("consult", 1)(str(program))):
            raise PrologError(f"SWI-Prolog could not load {program}")
        self._modules = itertools.count()
        self._free_modules: list[str] = []  # emptied, ready for a new knowledge base
        self._retired: list[str] = []  # given back, to be emptied at the next safe moment
        self._depth = 0  # frames open (in the thread holding the lock)

    def new_module(self) -> str:
        """A module for a new knowledge base: a closed one's, emptied, before a fresh name (SWI-Prolog
        never destroys a module, so fresh names alone would grow the process without bound)."""
        with self.frame():  # empties what was retired
            return self._free_modules.pop() if self._free_modules else f"tmo_kb_{next(self._modules)}"

    def retire(self, module: str) -> None:
        """Give a module back. Only noted here: this runs from garbage collection, in any thread and
        possibly in the middle of a query, where calling Prolog could deadlock or nest a query; the
        next frame opened at the top level empties it."""
        self._retired.append(module)  # list.append is atomic

    @contextmanager
    def frame(self) -> Iterator[None]:
        """Hold the lock, in a foreign frame: every term built inside is freed on leaving (terms
        built outside one live as long as the thread, and a long session would grow without end)."""
        with _LOCK:
            self.attach()
            frame = self._core.PL_open_foreign_frame()
            self._depth += 1
            try:
                if self._depth == 1:
                    while self._retired:
                        module = self._retired.pop()
                        self.call(self.functor("close_kb", 1)(module))
                        self._free_modules.append(module)
                yield
            finally:
                self._depth -= 1
                self._core.PL_discard_foreign_frame(frame)

    def functor(self, name: str, arity: int):
        """A Prolog functor (global in SWI-Prolog); the calling thread gets an engine first."""
        with _LOCK:
            self.attach()
            return self._functors(name, arity)

    def attach(self) -> None:
        """SWI-Prolog answers only threads that have an engine of their own: attach one."""
        if self._core.PL_thread_self() == -1 and self._core.PL_thread_attach_engine(None) == -1:
            raise PrologError("SWI-Prolog could not attach an engine to this thread")

    def release_thread(self) -> None:
        """Give back this thread's engine (call it before a worker thread ends)."""
        with _LOCK:
            if (
                self._core.PL_thread_self() != -1
                and threading.current_thread() is not threading.main_thread()
            ):
                self._core._lib.PL_thread_destroy_engine()

    def call(self, goal) -> bool:
        with _LOCK:
            self.attach()
            query = self._open(goal)
            try:
                return bool(self._core.PL_next_solution(query))
            finally:
                self._core.PL_close_query(query)

    def solve(self, goal, variable) -> Any:
        with _LOCK:
            self.attach()
            query = self._open(goal)
            try:
                if not self._core.PL_next_solution(query):
                    raise PrologError("a query that always succeeds failed")
                return variable.value
            finally:
                self._core.PL_close_query(query)

    def _open(self, goal):
        """Open a query of `goal` (a term built by a functor). pyswip's own Query reads the whole
        goal back into Python first — every fact of a state, every term of a rule — which cost
        more than the query itself: here the goal's arguments are only referenced."""
        core = self._core
        functor = core.functor_t()
        if not core.PL_get_functor(goal.handle, ctypes.byref(functor)):
            raise PrologError("a goal must be a compound term")
        arity = core.PL_functor_arity(functor.value)
        arguments = core.PL_new_term_refs(arity)
        for i in range(arity):
            core.PL_get_arg(i + 1, goal.handle, arguments + i)
        flags = core.PL_Q_NODEBUG | core.PL_Q_CATCH_EXCEPTION
        return core.PL_open_query(None, flags, core.PL_pred(functor.value, None), arguments)


INSTALL = "install SWI-Prolog (Debian: apt-get install swi-prolog-nox) or use --backend compiled"


def _unavailable(reason: str) -> str:
    return f"the Prolog backend needs SWI-Prolog, which {reason}; {INSTALL}"


def _probe() -> None:
    """Start SWI-Prolog once in a child process first: a broken installation aborts the process
    that starts it (SIGABRT, "could not find system resources"), and this one must survive to
    say so."""
    probe = "import pyswip; pyswip.Prolog(); print('ok')"
    try:
        child = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, timeout=120)
    except (OSError, subprocess.TimeoutExpired) as error:
        raise PrologError(_unavailable(f"could not be started ({error})")) from None
    if child.returncode == 0 and child.stdout.strip() == "ok":
        return
    said = [line.strip(" []\t") for line in child.stderr.splitlines() if line.strip(" []\t")]
    if any("No module named 'pyswip'" in line for line in said):
        reason = "is not reachable: the pyswip package is not installed"
    elif any("cannot open shared object" in line or "SWI-Prolog not found" in line for line in said):
        reason = f"is not installed or not found ({said[-1]})"
    else:
        reason = f"is installed but does not start ({said[-1] if said else f'exit {child.returncode}'})"
    raise PrologError(_unavailable(reason))


@cache
def _started() -> _Engine:
    return _Engine()


def engine() -> _Engine:
    """The process's SWI-Prolog, started on first use — which must be in the main thread."""
    if _started.cache_info().currsize == 0 and threading.current_thread() is not threading.main_thread():
        raise PrologError(
            "SWI-Prolog must be started from the main thread: call tmo.logic.prolog.backend.engine() "
            "there before using the Prolog backend in other threads"
        )
    return _started()


class KnowledgeBase:
    """The facts of one domain in one Prolog module: its actions' predicates, asserted once, and
    the current state's, asserted again whenever the state changes."""

    def __init__(
        self,
        domain: Grounding,
        clauses: str | Path | None = None,
        declare: dict[str, PredicateKind] | None = None,
    ):
        self.engine = engine()
        self.domain = domain
        self.module = self.engine.new_module()
        self.declared: dict[str, PredicateKind] = dict(declare or {})
        self._state_key: tuple | None = None
        self._memo: dict[int, tuple[Any, tuple]] | None = None  # within a decision: by state
        self._state_predicates = [
            predicate
            for name in domain.predicate_names()
            if (predicate := domain.predicate(name)) is not None
            and predicate.name == name  # an alias: the same facts
            and predicate.kind in (PredicateKind.STATE, PredicateKind.STATE_ACTION)
        ]
        self._remember_all = self.engine.functor("remember_all", 4)
        with self.engine.frame():
            self.engine.call(self.engine.functor("open_kb", 1)(self.module))
        # The module's clauses are retracted when the knowledge base is closed or collected (a
        # console reset, a finished session), so a process that makes many keeps its memory flat.
        self._finalizer = weakref.finalize(self, self.engine.retire, self.module)
        self._finalizer.atexit = False  # at exit SWI-Prolog goes with the process
        facts = []
        for name in domain.predicate_names():
            predicate = domain.predicate(name)
            if predicate is None or predicate.name != name:  # an alias: the same facts
                continue
            if predicate.kind is PredicateKind.ACTION:
                for i in np.flatnonzero(predicate.values):
                    facts.append((name, [int(i)], float(predicate.values[i])))
            elif predicate.kind is PredicateKind.RELATION:  # by key: its pairs, from its groups
                for i, j in predicate.related_pairs():
                    degree = 1.0 if predicate.keyed else float(predicate.values[i, j])
                    facts.append((name, [int(i), int(j)], degree))
        self._facts(facts)
        if clauses is not None:
            self.consult(clauses)

    def close(self) -> None:
        """Give the knowledge base's clauses back (it is unusable afterwards); they are retracted
        before the next query."""
        self._finalizer()
        with self.engine.frame():
            pass

    @property
    def closed(self) -> bool:
        return not self._finalizer.alive

    def check_open(self) -> None:
        """A closed knowledge base's module may already hold another's facts: never read it."""
        if self.closed:
            raise PrologError(f"this knowledge base ({self.module}) was closed")

    def consult(self, path: str | Path) -> None:
        """Load a user's Prolog file of holds/3 clauses into this knowledge base (a trusted file,
        like any program; directives from people never come here)."""
        path = Path(path)
        if not path.is_file():
            raise PrologError(f"no Prolog file at {path}")
        f = self.engine.functor
        with self.engine.frame():
            if not self.engine.call(f("add_clauses", 2)(self.module, str(path.resolve()))):
                raise PrologError(f"SWI-Prolog could not load {path}")

    @contextmanager
    def decision(self) -> Iterator[None]:
        """Within it (one decision, or one batch), each state's degrees are computed once and
        reused by every query about that state: a state is read, never changed, while the
        overlays shape its decision."""
        outermost = self._memo is None
        if outermost:
            self._memo = {}
        try:
            yield
        finally:
            if outermost:
                self._memo = None

    def state_degrees(self, state: Any) -> tuple:
        """The degrees of every state and state-action predicate in `state` (once per state
        within a decision; see `decision`)."""
        memo = self._memo
        if memo is not None:
            found = memo.get(id(state))
            if found is not None and found[0] is state:
                return found[1]
        out = []
        for predicate in self._state_predicates:
            if predicate.kind is PredicateKind.STATE:
                out.append((predicate.name, float(predicate.at(state))))
            else:
                out.append((predicate.name, tuple(predicate.at(state).tolist())))
        degrees = tuple(out)
        if memo is not None:
            memo[id(state)] = (state, degrees)  # the state held, so that its id is not reused
        return degrees

    def sync(self, state: Any) -> tuple:
        """Make the knowledge base hold this state's facts; returns them (a key for caching)."""
        self.check_open()
        degrees = self.state_degrees(state)
        if degrees == self._state_key:
            return degrees
        with self.engine.frame():
            self.engine.call(self.engine.functor("forget_state", 1)(self.module))
            facts = []
            for name, value in degrees:
                if isinstance(value, tuple):
                    facts.extend((name, ["s", i], v) for i, v in enumerate(value) if v > 0)
                elif value > 0:
                    facts.append((name, ["s"], value))
            self._facts(facts)
            self._state_key = degrees
        return degrees

    def _facts(self, facts: list[tuple[str, list, float]]) -> None:
        """Assert many facts in one query (one query per fact costs ~50 µs each)."""
        if not facts:
            return
        self.check_open()
        names, args, degrees = zip(*facts, strict=True)
        with self.engine.frame():
            goal = self._remember_all(self.module, list(names), list(args), [float(d) for d in degrees])
            if not self.engine.call(goal):
                raise PrologError(f"could not record {len(facts)} facts in {self.module}")

    def compile(self, rule: Rule) -> PrologRule:
        return PrologRule(rule, self)


class PrologRule:
    """The same interface as CompiledRule, every degree computed by a Prolog query."""

    def __init__(self, rule: Rule, kb: KnowledgeBase):
        CompiledRule(rule, _Checking(kb.domain, kb.declared))  # the same checks, the same messages
        self.rule, self.kb = rule, kb
        self.n_actions = int(kb.domain.n_actions)
        self.rank = 2 if rule.relational else 1
        # Terms are built afresh for each query, under the lock, in the calling thread: a term
        # reference belongs to the engine (thread) that made it.
        self._pre = rule.pre
        self._post = rule.post
        self.pre_const: float | None = 1.0 if rule.pre is None else None
        self._post_states = any(_reads_state(p, kb) for p in predicates_of(rule.post))
        self.post_const: np.ndarray | None = None
        if not self._post_states:
            self.post_const = self._query_post()
            self.post_const.setflags(write=False)

    @property
    def post_depends_on_state(self) -> bool:
        return self.post_const is None

    def pre(self, state: Any) -> float:
        if self._pre is None:
            return 1.0
        engine, f = self.kb.engine, self.kb.engine.functor
        with engine.frame():
            self.kb.sync(state)
            degree = engine.easy.Variable()
            goal = f("degree", 4)(
                self.kb.module, _term(self._pre, engine), f("env", 2)("none", "none"), degree
            )
            return float(engine.solve(goal, degree))

    def pre_many(self, states: Sequence[Any]) -> np.ndarray:
        return np.array([self.pre(s) for s in states], dtype=float)

    def post(self, state: Any) -> np.ndarray:
        if self.post_const is not None:
            return self.post_const
        with self.kb.engine.frame():
            self.kb.sync(state)
            return self._query_post()

    def pairs(self, state: Any) -> np.ndarray:
        """A relational l_post as the engine reads it: Prolog answers with the (A, A) matrix."""
        return self.post(state)

    def post_many(self, states: Sequence[Any]) -> np.ndarray:
        return (
            np.stack([self.post(s) for s in states])
            if len(states)
            else np.zeros((0,) + (self.n_actions,) * self.rank)
        )

    def post_key(self, state: Any) -> tuple | None:
        return () if self.post_const is not None else self.kb.state_degrees(state)

    def _query_post(self) -> np.ndarray:
        self.kb.check_open()
        engine, f = self.kb.engine, self.kb.engine.functor
        with engine.frame():
            out = engine.easy.Variable()
            name = "post_vector" if self.rank == 1 else "post_matrix"
            goal = f(name, 4)(self.kb.module, _term(self._post, engine), self.n_actions, out)
            return np.array(engine.solve(goal, out), dtype=float)


def _term(formula: Formula, engine: _Engine):
    """The Prolog term of a formula, built from the parsed rule (names become atoms, never text)."""
    f = engine.functor
    if isinstance(formula, Const):
        return "true" if formula.value else "false"
    if isinstance(formula, Pred):
        return f("pred", 2)(formula.name, list(formula.args))
    if isinstance(formula, Not):
        return f("not", 1)(_term(formula.child, engine))
    if isinstance(formula, Implies):
        return f("implies", 2)(_term(formula.antecedent, engine), _term(formula.consequent, engine))
    assert isinstance(formula, And | Or)
    # n-ary as a list: a chain of binary terms would be as deep as the formula is wide
    return f("and" if isinstance(formula, And) else "or", 1)([_term(c, engine) for c in formula.children])


def _reads_state(pred: Pred, kb: KnowledgeBase) -> bool:
    if pred.name in kb.declared:
        return kb.declared[pred.name] in (PredicateKind.STATE, PredicateKind.STATE_ACTION)
    grounded = kb.domain.predicate(pred.name)
    return grounded is not None and grounded.kind in (PredicateKind.STATE, PredicateKind.STATE_ACTION)


class _Declared:
    """A predicate the user defines in Prolog, as the compile-time checks see it."""

    def __init__(self, name: str, kind: PredicateKind, n_actions: int):
        self.name, self.kind = name, kind
        self.values = np.zeros((n_actions,) * (2 if kind is PredicateKind.RELATION else 1))
        self.at = lambda _state: 0.0 if kind is PredicateKind.STATE else np.zeros(n_actions)
        self.over = lambda states: np.zeros(len(states))


class _Checking:
    """The domain plus the user's Prolog predicates, for CompiledRule's checks."""

    def __init__(self, domain: Grounding, declared: dict[str, PredicateKind]):
        self.domain, self.declared = domain, declared
        self.n_actions = domain.n_actions

    def predicate(self, name: str):
        if name in self.declared:
            return _Declared(name, self.declared[name], self.domain.n_actions)
        return self.domain.predicate(name)

    def predicate_names(self) -> list[str]:
        return sorted({*self.domain.predicate_names(), *self.declared})
