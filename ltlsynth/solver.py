"""The GR(1) game solver: the nested fixpoint of Piterman, Pnueli & Sa'ar.

N. Piterman, A. Pnueli and Y. Sa'ar, "Synthesis of Reactive(1) Designs",
VMCAI 2006; R. Bloem, B. Jobstmann, N. Piterman, A. Pnueli and Y. Sa'ar,
"Synthesis of Reactive(1) Designs", JCSS 78(3), 2012.

Semantics are those of slugs. The game is Mealy: from a state ``(x, y)`` the
environment picks next inputs ``x'`` with ``env_trans``, then the system,
having seen them, picks next outputs ``y'`` with ``sys_trans``. A player
without a legal move loses. Liveness goals are evaluated on transitions (they
may mention primed variables). With the controllable predecessor

    cpre(T) = forall x'. env_trans -> exists y'. sys_trans & T

of a set ``T`` of transitions, the winning region is

    Z = nu Z. /\\_j mu Y. \\/_i nu X. cpre((g_j & Z') | Y' | (!a_i & X'))

for system goals ``g_j`` and environment assumptions ``a_i``. How the initial
conditions enter is the typed choice :class:`~ltlsynth.spec.InitSemantics`.

The computation implements, each switchable in :class:`Options` so that a
benchmark can measure it, the speed-ups of the fastest tools (Bloem et al.
2012; Firman, Maoz & Ringert, "Performance heuristics for GR(1) synthesis and
related algorithms", Acta Informatica 57, 2020):

* early exit: the outer fixpoint only shrinks, so as soon as an initial
  condition fails on it the spec is unrealizable (sound for every
  :class:`~ltlsynth.spec.InitSemantics`, all monotone in the winning set);
* fixpoint recycling: each inner greatest fixpoint ``X`` starts from its value
  at the same goal, ``Y`` step and assumption in the previous outer iteration
  (an upper bound, since ``Z`` and thus every ``Y`` step only shrink), instead
  of from ``Z``;
* the controllable predecessor by relational products (``and_exists`` for the
  system, ``or_forall`` for the environment), and by a conjunctively
  partitioned ``sys_trans`` with early quantification of each next output bit
  after the last cluster that mentions it; the parts of the target that do not
  change inside the ``X`` fixpoint (goal, ``Y``) are quantified once per ``Y``
  step (``exists`` distributes over ``|``);
* the outer fixpoint is iterated goal by goal (chaotic iteration), so each
  goal sees the latest ``Z``; it stops after a full round of goals without
  change, which also leaves the strategy layers of the final ``Z``;
* a good variable order (see :mod:`ltlsynth.compile`): interleaved current and
  next bits, grouped per variable for sifting, starting from the FORCE order
  (Aloul, Markov & Sakallah 2003); dynamic reordering is paused once it has
  taken half the CPU time of a solve, when the order has settled and sifting a
  manager full of fixpoint layers costs more than it saves.
"""

from __future__ import annotations

import dataclasses
import enum
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import IO, TYPE_CHECKING, Any

from ltlsynth.bdd import Backend, Function, Manager
from ltlsynth.compile import Compiled, VarOrder, compile_spec, greedy_order
from ltlsynth.spec import InitSemantics, Section, Spec

if TYPE_CHECKING:
    from ltlsynth.strategy import Strategy


class CpreMethod(enum.Enum):
    """How the controllable predecessor is computed."""

    #: conjoin, then quantify (omega's way)
    MONOLITHIC = "monolithic"
    #: relational products on the whole ``sys_trans`` and ``env_trans``
    AND_EXISTS = "and-exists"
    #: relational products over clusters of ``sys_trans``, with early quantification
    PARTITIONED = "partitioned"


@dataclass(frozen=True)
class Options:
    """Switches of the solver (defaults: everything that makes it fast)."""

    early_exit: bool = True
    recycle: bool = True
    cpre: CpreMethod = CpreMethod.PARTITIONED
    #: a cluster of sys_trans conjuncts grows up to this many BDD nodes (20,000 halves
    #: amba 7-8, genbuf 48-56 and vmcai08 amba 4 against 5,000; see benchmarks/gr1_series.py)
    cluster_nodes: int = 20000
    #: quantify the parts of the target that stay fixed in the X loops (goal, Y) once per Y
    #: step, and only the X part in each X step (exists distributes over or)
    split: bool = True
    #: the initial variable order (FORCE is more robust than declaration order: see
    #: benchmarks/), then refined by dynamic reordering
    order: VarOrder = VarOrder.FORCE
    group: bool = True
    reordering: bool | None = None  # None: on for CUDD
    #: dynamic reordering is switched off for the rest of a solve once it has taken more
    #: than this share of the solve's time (the order has settled by then); None: never
    reorder_budget: float | None = 0.5
    backend: Backend | None = None
    #: keep the fixpoint layers for strategy construction
    strategy: bool = True


@dataclass
class Iterations:
    """How much fixpoint work a solve did."""

    passes: int = 0  # rounds of the outer (Z) fixpoint, the last possibly partial
    goal_fixpoints: int = 0  # Y fixpoints computed (one per goal per round)
    y_steps: int = 0
    x_steps: int = 0
    cpre: int = 0  # controllable predecessors computed


@dataclass
class BddSizes:
    """BDD node counts (each including the terminal)."""

    variables: int = 0
    env_init: int = 0
    sys_init: int = 0
    env_trans: int = 0
    sys_trans: int = 0
    sys_trans_clusters: list[int] = field(default_factory=list)
    winning: int = 0
    live_nodes: int = 0
    peak_nodes: int = 0
    reorderings: int = 0
    reordering_paused: bool = False  # by Options.reorder_budget


@dataclass
class Timing:
    """Seconds: wall clock for compile and solve; CUDD's CPU time spent reordering."""

    compile: float = 0.0
    solve: float = 0.0
    reordering: float = 0.0


@dataclass
class Result:
    """The answer of a solve. JSON-serializable (the BDD handles are left out).

    ``exact`` is False when the solve stopped early: ``winning`` is then an
    over-approximation of the winning region that already violates the initial
    condition. ``states`` is the size of the explicit automaton, when one was
    enumerated.
    """

    realizable: bool
    semantics: InitSemantics
    exact: bool
    iterations: Iterations
    bdd: BddSizes
    timing: Timing
    backend: str
    options: Options
    file: str | None = None
    winning_states: int | None = None  # number of winning (x, y) valuations, over the bits
    states: int | None = None
    winning: Function = field(default=None, repr=False, compare=False)
    strategy: Strategy | None = field(default=None, repr=False, compare=False)
    compiled: Compiled | None = field(default=None, repr=False, compare=False)

    def to_json(self) -> dict[str, Any]:
        skip = {"winning", "strategy", "compiled"}
        out = {f.name: getattr(self, f.name) for f in dataclasses.fields(self)
               if f.name not in skip}
        out["options"] = {f.name: getattr(self.options, f.name)
                          for f in dataclasses.fields(self.options)}
        return out


# --------------------------------------------------------------------------- progress


@dataclass(frozen=True)
class Progress:
    """A snapshot of a running solve, for progress reports."""

    elapsed: float
    passes: int
    goal: int
    goals: int
    y_step: int
    winning_nodes: int
    live_nodes: int


class StderrProgress:
    """Prints a progress line on a stream for solves that run longer than ``delay`` seconds."""

    def __init__(self, stream: IO[str] | None = None, delay: float = 2.0, every: float = 1.0):
        self.stream = stream if stream is not None else sys.stderr
        self.delay = delay
        self.every = every
        self._last = -1e9

    def __call__(self, p: Progress) -> None:
        if p.elapsed < self.delay or p.elapsed - self._last < self.every:
            return
        self._last = p.elapsed
        print(f"ltlsynth: {p.elapsed:7.1f} s  iteration {p.passes}  goal {p.goal + 1}/{p.goals}"
              f"  Y step {p.y_step}  |Z| {p.winning_nodes} nodes  (live {p.live_nodes})",
              file=self.stream, flush=True)


ProgressFn = Callable[[Progress], None]


def default_progress() -> ProgressFn | None:
    """A stderr reporter when stderr is a terminal, else None."""
    try:
        tty = sys.stderr.isatty()
    except (AttributeError, ValueError):
        tty = False
    return StderrProgress() if tty else None


# --------------------------------------------------------------------------- cpre


class ControllablePredecessor:
    """``cpre(T) = forall x'. env_trans -> exists y'. sys_trans & T``, in two halves.

    :meth:`exists_sys` is the system's half (``exists y'. sys_trans & T``),
    :meth:`forall_env` the environment's (``forall x'. env_trans -> E``).
    """

    def __init__(self, c: Compiled, method: CpreMethod,
                 cluster_nodes: int = Options.cluster_nodes):
        self.c = c
        self.m: Manager = c.manager
        self.method = method
        self.ynext = set(c.sys_next)
        self.xnext = set(c.env_next)
        self.env_trans = c.env_trans
        self.not_env_trans = ~c.env_trans
        self.sys_trans = c.sys_trans
        self.calls = 0
        self.clusters: list[Function] = []
        self.schedule: list[set[str]] = []
        self.first: set[str] = set()
        if method is CpreMethod.PARTITIONED:
            self._partition([cc.bdd for cc in c.clauses[Section.SYS_TRANS]], cluster_nodes)

    def _partition(self, parts: list[Function], limit: int) -> None:
        """Clusters of ``sys_trans`` and, for each, the next output bits to quantify after it.

        Parts are ordered greedily: next comes the part that lets the most
        next-output bits be quantified (bits no other remaining part mentions),
        then conjoined in that order into clusters of at most ``limit`` nodes.
        """
        m = self.m
        parts = [p for p in parts if p != m.true]
        sup = [m.support(p) & self.ynext for p in parts]
        order = greedy_order(sup)
        clusters: list[Function] = []
        cur: Function | None = None
        for k in order:
            if cur is None:
                cur = parts[k]
                continue
            joined = cur & parts[k]
            if m.size(joined) <= limit:
                cur = joined
            else:
                clusters.append(cur)
                cur = parts[k]
        if cur is not None:
            clusters.append(cur)
        csup = [m.support(cl) & self.ynext for cl in clusters]
        later: set[str] = set()
        schedule: list[set[str]] = [set() for _ in clusters]
        for k in range(len(clusters) - 1, -1, -1):
            schedule[k] = csup[k] - later
            later |= csup[k]
        self.first = self.ynext - later  # in no cluster: quantified from T right away
        self.clusters = clusters
        self.schedule = schedule

    def exists_sys(self, target: Function) -> Function:
        """``exists y'. sys_trans & target``."""
        m = self.m
        if self.method is CpreMethod.MONOLITHIC:
            return m.exists(self.ynext, self.sys_trans & target)
        if self.method is CpreMethod.AND_EXISTS:
            return m.and_exists(self.sys_trans, target, self.ynext)
        r = m.exists(self.first, target) if self.first else target
        for cl, q in zip(self.clusters, self.schedule, strict=True):
            if r == m.false:
                return r
            r = m.and_exists(r, cl, q)
        return r

    def forall_env(self, e: Function) -> Function:
        """``forall x'. env_trans -> e``."""
        self.calls += 1
        m = self.m
        if self.method is CpreMethod.MONOLITHIC:
            return m.forall(self.xnext, self.not_env_trans | e)
        return m.or_forall(self.not_env_trans, e, self.xnext)

    def __call__(self, target: Function) -> Function:
        return self.forall_env(self.exists_sys(target))


# --------------------------------------------------------------------------- init conditions


def init_holds(c: Compiled, semantics: InitSemantics, win: Function) -> bool:
    """Whether the initial condition of ``semantics`` holds for the winning set ``win``."""
    m = c.manager
    ei, si = c.env_init, c.sys_init
    x, y = c.env_bits, c.sys_bits
    if semantics is InitSemantics.DEFAULT:
        # forall x. env_init -> exists y. sys_init & win
        return m.forall(x, ~ei | m.exists(y, si & win)) == m.true
    if semantics is InitSemantics.FORALL:
        return (ei & si & ~win) == m.false
    if semantics is InitSemantics.ROBOTICS:
        both = ei & si
        return both != m.false and (both & ~win) == m.false
    if semantics is InitSemantics.EXISTS_FORALL:
        # exists y. forall x. env_init -> sys_init & win
        return m.exists(y, m.forall(x, ~ei | (si & win))) == m.true
    raise ValueError(semantics)


# --------------------------------------------------------------------------- the fixpoint


@dataclass
class GoalLayers:
    """The fixpoint layers of one system goal for the final ``Z``.

    ``ys[r]`` is ``Y_{r+1}`` (``ys[-1] == Z``); ``xs[r][i]`` is the ``X`` of
    assumption ``i`` at that step. Bloem et al. (2012) build the strategy
    from them.
    """

    ys: list[Function]
    xs: list[list[Function]]


class _Solver:
    def __init__(self, c: Compiled, semantics: InitSemantics, options: Options,
                 progress: ProgressFn | None):
        self.c = c
        self.m = c.manager
        self.semantics = semantics
        self.options = options
        self.progress = progress
        self.cpre = ControllablePredecessor(c, options.cpre, options.cluster_nodes)
        self.it = Iterations()
        self.t0 = time.perf_counter()
        m = self.m
        self.goals = c.sys_goals
        self.goal_is_state = [not (m.support(g) & (self.cpre.xnext | self.cpre.ynext))
                              for g in self.goals]
        self.not_assumptions = [~a for a in c.env_goals]
        self.trivial_assumption = [a == m.true for a in c.env_goals]
        self._to_z: tuple[Function, Function] | None = None
        stats = self.m.statistics()
        self.reorder0 = stats["reordering_time"]
        self._live = int(stats["nodes"])
        self._polled = time.perf_counter()
        self.cpu0 = time.process_time()
        self.reordering_paused = False

    def _poll(self) -> None:
        """Every half second: the manager's counters (reading them scans CUDD's tables)."""
        now = time.perf_counter()
        if now - self._polled < 0.5:
            return
        self._polled = now
        stats = self.m.statistics()
        self._live = int(stats["nodes"])
        share = self.options.reorder_budget
        if share is None or not self.m.reordering:
            return
        # switch reordering off once it has used up its share of the (CPU) time
        elapsed = time.process_time() - self.cpu0
        spent = stats["reordering_time"] - self.reorder0
        if elapsed > 2.0 and spent > share * elapsed:
            self.m.reordering = False
            self.reordering_paused = True

    def _report(self, goal: int, y_step: int, z: Function) -> None:
        self._poll()
        if self.progress is None:
            return
        self.progress(Progress(time.perf_counter() - self.t0, self.it.passes, goal,
                               len(self.goals), y_step, self.m.size(z), self._live))

    def run(self) -> tuple[bool, bool, Function, list[GoalLayers | None]]:
        """``(realizable, exact, Z, layers)``."""
        m, c, opt = self.m, self.c, self.options
        z = m.true
        n = len(self.goals)
        layers: list[GoalLayers | None] = [None] * n
        keep_layers = opt.strategy or opt.recycle
        unchanged = 0  # goal fixpoints in a row that left Z unchanged
        j = 0
        self.it.passes = 1
        if opt.early_exit and not init_holds(c, self.semantics, z):
            return False, False, z, layers
        while unchanged < n:
            y, goal_layers = self._goal(j, z, layers[j])
            layers[j] = goal_layers if keep_layers else None
            if y == z:
                unchanged += 1
            else:
                # y is a subset of z; goal j itself must be recomputed with the new Z
                unchanged = 0
                z = y
                if opt.early_exit and not init_holds(c, self.semantics, z):
                    self._report(j, 0, z)
                    return False, False, z, layers
            j = (j + 1) % n
            if j == 0 and unchanged < n:
                self.it.passes += 1
        realizable = init_holds(c, self.semantics, z)
        if not opt.strategy:
            layers = [None] * n
        return realizable, True, z, layers

    def _goal(self, j: int, z: Function, previous: GoalLayers | None
              ) -> tuple[Function, GoalLayers]:
        """``mu Y. \\/_i nu X. cpre((g_j & Z') | Y' | (!a_i & X'))`` in ``Z``, with layers.

        With ``Options.split`` the parts of the target that stay fixed in the X loops
        (goal, Y) are quantified once per Y step and joined to the environment's half;
        without it the whole target is quantified in every X step."""
        m, c, cp, opt = self.m, self.c, self.cpre, self.options
        self.it.goal_fixpoints += 1
        zp = c.prime(z)
        g = self.goals[j]
        if not opt.split:
            to_goal = g & zp
        elif self.goal_is_state[j]:
            if self._to_z is None or self._to_z[0] != z:
                self._to_z = (z, cp.exists_sys(zp))  # shared by the state goals while Z stays
            to_goal = g & self._to_z[1]
        else:
            to_goal = cp.exists_sys(g & zp)
        y = m.false
        ys: list[Function] = []
        xs: list[list[Function]] = []
        r = 0
        while True:
            self.it.y_steps += 1
            self._report(j, r, z)
            if opt.split:
                base = to_goal if r == 0 else to_goal | cp.exists_sys(c.prime(y))
                # the environment's half applied to the part that stays fixed in the X loops
                not_env_or_base, target = cp.not_env_trans | base, None
            else:
                not_env_or_base = cp.not_env_trans
                target = to_goal if r == 0 else to_goal | c.prime(y)
            new_y = y
            xs_r: list[Function] = []
            for i, na in enumerate(self.not_assumptions):
                if self.trivial_assumption[i]:
                    e = m.false if target is None else cp.exists_sys(target)
                    x = z & self._forall_env(not_env_or_base, e)
                else:
                    start = z
                    if opt.recycle and previous is not None and previous.xs:
                        start = z & previous.xs[min(r, len(previous.xs) - 1)][i]
                    x = self._nu_x(start, z, na, not_env_or_base, target)
                xs_r.append(x)
                new_y = new_y | x
            r += 1
            xs.append(xs_r)
            if new_y == y:
                break
            y = new_y
            ys.append(y)
        # xs has one more entry than ys: the X values of the step that found the fixpoint;
        # they seed the recycling of later steps
        return y, GoalLayers(ys, xs)

    def _forall_env(self, not_env_or_base: Function, e: Function) -> Function:
        """``forall x'. !env_trans | base | e``."""
        self.it.x_steps += 1
        self.cpre.calls += 1
        if self.cpre.method is CpreMethod.MONOLITHIC:
            return self.m.forall(self.cpre.xnext, not_env_or_base | e)
        return self.m.or_forall(not_env_or_base, e, self.cpre.xnext)

    def _nu_x(self, start: Function, z: Function, not_a: Function,
              not_env_or_base: Function, target: Function | None = None) -> Function:
        """``nu X. Z & cpre(base | target | (!a & X'))`` from ``start`` (an upper bound);
        ``target`` (unsplit) is quantified with ``X'``, ``base`` is already joined."""
        c, cp = self.c, self.cpre
        x = start
        while True:
            step = not_a & c.prime(x)
            e = cp.exists_sys(step if target is None else target | step)
            new = z & self._forall_env(not_env_or_base, e)
            if new == x:
                return x
            x = new

def solve(
    compiled: Compiled,
    semantics: InitSemantics = InitSemantics.DEFAULT,
    options: Options | None = None,
    progress: ProgressFn | bool | None = None,
) -> Result:
    """Solve the GR(1) game of a compiled specification.

    ``progress``: a callback, ``False`` for none, or ``None`` for a stderr
    reporter when stderr is a terminal.
    """
    options = options or Options()
    if progress is None:
        progress = default_progress()
    elif progress is False:
        progress = None
    m = compiled.manager
    stats0 = m.statistics()
    t0 = time.perf_counter()
    solver = _Solver(compiled, semantics, options, progress if callable(progress) else None)
    realizable, exact, z, layers = solver.run()
    if solver.reordering_paused:
        m.reordering = True
    t1 = time.perf_counter()
    stats = m.statistics()
    it = solver.it
    it.cpre = solver.cpre.calls
    sizes = BddSizes(
        variables=len(m.variables),
        env_init=m.size(compiled.env_init),
        sys_init=m.size(compiled.sys_init),
        env_trans=m.size(compiled.env_trans),
        sys_trans=m.size(compiled.sys_trans),
        sys_trans_clusters=[m.size(cl) for cl in solver.cpre.clusters],
        winning=m.size(z),
        live_nodes=int(stats["nodes"]),
        peak_nodes=int(stats["peak_nodes"]),
        reorderings=int(stats["reorderings"]),
        reordering_paused=solver.reordering_paused,
    )
    nbits = len(compiled.bits)
    result = Result(
        realizable=realizable,
        semantics=semantics,
        exact=exact,
        iterations=it,
        bdd=sizes,
        timing=Timing(solve=t1 - t0,
                      reordering=float(stats["reordering_time"] - stats0["reordering_time"])),
        backend=m.backend.value,
        options=options,
        file=compiled.source.file,
        winning_states=m.count(z, nbits) if exact and nbits <= 1024 else None,
        winning=z,
        compiled=compiled,
    )
    if realizable and options.strategy:
        from ltlsynth.strategy import Strategy

        result.strategy = Strategy(compiled, semantics, z, [lay for lay in layers if lay])
    return result


def synthesize(
    spec: Spec,
    semantics: InitSemantics = InitSemantics.DEFAULT,
    options: Options | None = None,
    progress: ProgressFn | bool | None = None,
) -> Result:
    """Compile ``spec`` in a fresh BDD manager and solve its GR(1) game."""
    options = options or Options()
    t0 = time.perf_counter()
    compiled = compile_spec(spec, backend=options.backend, reordering=options.reordering,
                            order=options.order, group=options.group)
    t1 = time.perf_counter()
    result = solve(compiled, semantics, options, progress)
    result.timing.compile = t1 - t0
    return result


def realizable(spec: Spec, semantics: InitSemantics = InitSemantics.DEFAULT,
               options: Options | None = None) -> bool:
    """Whether ``spec`` is realizable (no strategy is kept)."""
    options = dataclasses.replace(options or Options(), strategy=False)
    return synthesize(spec, semantics, options, progress=False).realizable


__all__: Sequence[str] = [
    "BddSizes",
    "ControllablePredecessor",
    "CpreMethod",
    "GoalLayers",
    "Iterations",
    "Options",
    "Progress",
    "Result",
    "StderrProgress",
    "Timing",
    "init_holds",
    "realizable",
    "solve",
    "synthesize",
]
