"""The five experiment groups of thesis §4, as data.

An *episode* is one (setting, scale, method, seed); experiments share episodes (the
final setting's Greedy run serves A, D and E), which are computed once.

* ``final`` (A): every method, full horizon, no noise; and the ``tight`` fleet — the
  same days with the first two thirds of the riders — where methods differ most.
* ``runtime`` (B): a short-horizon consistency evaluation — the first half of the
  day only (orders placed in it, then the usual drain), Greedy and Pareto (UETA when
  trained). It checks that the ordering of methods holds on a shorter, cheaper run;
  Table II of the thesis.
* ``noise`` (C): realised times ``τ (1 + ε)`` with δ = 0.1 / 0.25 / 0.5, plus the
  noise-free setting as the paired baseline.
* ``ablation`` (D): Pareto against Pareto without risk terms, same yardstick.
* ``random`` (E): Random against Greedy.
* ``routing`` (F): Pareto, ``reopt`` (re-optimisation every epoch) and ``ortools``
  (OR-Tools' routing solver every epoch), normal and tight fleet.
* ``admission`` (G): Pareto against ``pareto-admit``, Pareto that never takes an insertion
  the outcome yardstick prices below refusing the order; normal and tight fleet.
* ``bound`` (``ueta bound``, not in ``all``): the ``hindsight`` reference in the final and
  tight settings — the day routed at once with every order and the day's travel times
  known (:mod:`ueta_sumo.dispatch.hindsight`). With ``--with-bound`` it joins the final
  and routing groups, and their tables gain each method's gap to it.

``reopt`` also joins A, B and C, tested against Pareto.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from ueta_sumo.errors import ConfigError


@dataclass(frozen=True)
class Setting:
    """How an episode differs from the default environment."""

    name: str
    noise: str = "none"
    horizon_fraction: float = 1.0
    fleet_fraction: float = 1.0  # the first ceil(fraction × riders) riders work


FINAL = Setting("final")
TIGHT = Setting("tight", fleet_fraction=2 / 3)
RUNTIME = Setting("runtime", horizon_fraction=0.5)
NOISE = (Setting("noise_low", noise="low"), Setting("noise_mid", noise="mid"), Setting("noise_high", noise="high"))


@dataclass(frozen=True)
class Experiment:
    name: str
    settings: tuple[Setting, ...]
    methods: tuple[str, ...]
    comparisons: tuple[tuple[str, str], ...]  # (method, baseline) pairs tested within each setting


EXPERIMENTS: tuple[Experiment, ...] = (
    Experiment("final", (FINAL, TIGHT), ("greedy", "pareto", "random", "ablation", "reopt"),
               (("pareto", "greedy"), ("random", "greedy"), ("ablation", "pareto"), ("reopt", "pareto"))),
    Experiment("runtime", (RUNTIME,), ("greedy", "pareto", "reopt"), (("pareto", "greedy"), ("reopt", "pareto"))),
    Experiment("noise", (FINAL, *NOISE), ("greedy", "pareto", "reopt"), (("pareto", "greedy"), ("reopt", "pareto"))),
    Experiment("ablation", (FINAL,), ("pareto", "ablation"), (("ablation", "pareto"),)),
    Experiment("random", (FINAL,), ("greedy", "random"), (("random", "greedy"),)),
    Experiment("routing", (FINAL, TIGHT), ("pareto", "reopt", "ortools"),
               (("reopt", "pareto"), ("ortools", "pareto"), ("reopt", "ortools"))),
    Experiment("admission", (FINAL, TIGHT), ("pareto", "pareto-admit"), (("pareto-admit", "pareto"),)),
)  # fmt: skip


BOUND = Experiment("bound", (FINAL, TIGHT), ("hindsight",), ())  # ``ueta bound``: not in "all"


def with_bound(experiments: Sequence[Experiment]) -> tuple[Experiment, ...]:
    """The final and routing groups with the hindsight reference beside the methods (Table I's gap column)."""
    return tuple(
        Experiment(e.name, e.settings, (*e.methods, "hindsight"), e.comparisons)
        if e.name in ("final", "routing") and "hindsight" not in e.methods
        else e
        for e in experiments
    )


def with_ueta(experiments: Sequence[Experiment]) -> tuple[Experiment, ...]:
    """Every group with the learned dispatcher added, tested against Pareto (and Greedy in the final group,
    and pareto-admit where it runs: the heuristic that refuses as UETA learned to)."""
    out = []
    for exp in experiments:
        tests = [("ueta", "pareto")] + ([("ueta", "greedy")] if exp.name == "final" else [])
        tests += [("ueta", "pareto-admit")] if "pareto-admit" in exp.methods else []
        methods = exp.methods if "ueta" in exp.methods else (*exp.methods, "ueta")
        if "pareto" not in methods:
            methods = (*methods, "pareto")
        comparisons = exp.comparisons + tuple(t for t in tests if t not in exp.comparisons)
        out.append(Experiment(exp.name, exp.settings, methods, comparisons))
    return tuple(out)


SUMO_DISPATCHERS = ("sumo-greedy", "sumo-greedyClosest", "sumo-greedyShared", "sumo-routeExtension")
LIVE_GROUPS = ("final", "runtime", "ablation", "random", "admission")


def for_live_world(experiments: Sequence[Experiment]) -> tuple[Experiment, ...]:
    """The groups as run in the live world (riders in SUMO).

    Methods that move an assigned order to another rider (``reopt``, ``ortools``) are left
    out: SUMO's taxi dispatch cannot take a reservation back from a taxi. The final group
    gains SUMO's four dispatchers and ``pareto@ready`` (Pareto told of each order at its
    ready time, as SUMO's dispatchers are), each tested against Pareto, and Pareto@ready
    against SUMO's. The noise group is refused: SUMO makes the travel times.
    """
    from ueta_sumo.sim.live import REPLAY_ONLY_METHODS

    out = []
    for exp in experiments:
        if exp.name not in LIVE_GROUPS:
            raise ConfigError("--experiment", "experiment", f"in the live world one of {', '.join(LIVE_GROUPS)}",
                              exp.name)  # fmt: skip
        methods = tuple(m for m in exp.methods if m not in REPLAY_ONLY_METHODS)
        comparisons = tuple(c for c in exp.comparisons if not set(c) & set(REPLAY_ONLY_METHODS))
        if exp.name == "final":
            methods = (*methods, "pareto@ready", *SUMO_DISPATCHERS)
            comparisons = (*comparisons, ("pareto@ready", "pareto"),
                           *((m, "pareto") for m in SUMO_DISPATCHERS),
                           *(("pareto@ready", m) for m in SUMO_DISPATCHERS))  # fmt: skip
        out.append(Experiment(exp.name, exp.settings, methods, comparisons))
    return tuple(out)


def select(names: str) -> tuple[Experiment, ...]:
    """``"all"`` or a comma-separated list of experiment names."""
    if names == "all":
        return EXPERIMENTS
    by_name = {e.name: e for e in EXPERIMENTS}
    chosen = []
    for name in names.split(","):
        if name.strip() not in by_name:
            raise ConfigError("--experiment", "experiment", f"'all' or some of {', '.join(by_name)}", name)
        chosen.append(by_name[name.strip()])
    return tuple(chosen)


def _chosen(names: str, offered: Sequence[str], field: str) -> list[str]:
    """The comma-separated ``names``, each one of ``offered`` (``--settings`` or ``--methods``)."""
    wanted = [n.strip() for n in names.split(",") if n.strip()]
    known = list(dict.fromkeys(offered))
    unknown = [n for n in wanted if n not in known]
    if not wanted or unknown:
        raise ConfigError(f"--{field}s", field, f"some of {', '.join(known)} (the chosen groups' {field}s)",
                          unknown[0] if unknown else names)  # fmt: skip
    return wanted


def only_settings(experiments: Sequence[Experiment], names: str) -> tuple[Experiment, ...]:
    """The groups restricted to the settings named (comma-separated); a group with none of them is left out.

    A long run can do one setting first (the final group's normal fleet, say) and the rest
    later into the same folder: episodes are stored per setting, so the second run resumes.
    """
    wanted = _chosen(names, [s.name for e in experiments for s in e.settings], "setting")
    out = []
    for exp in experiments:
        settings = tuple(s for s in exp.settings if s.name in wanted)
        if settings:
            out.append(Experiment(exp.name, settings, exp.methods, exp.comparisons))
    return tuple(out)


def only_methods(experiments: Sequence[Experiment], names: str) -> tuple[Experiment, ...]:
    """The groups restricted to the methods named (comma-separated), with the comparisons among them; a
    group with none of them is left out. The rest can follow into the same folder later, as with settings."""
    wanted = _chosen(names, [m for e in experiments for m in e.methods], "method")
    out = []
    for exp in experiments:
        methods = tuple(m for m in exp.methods if m in wanted)
        if methods:
            comparisons = tuple(c for c in exp.comparisons if set(c) <= set(methods))
            out.append(Experiment(exp.name, exp.settings, methods, comparisons))
    return tuple(out)


def parse_scales(text: str) -> tuple[str, ...]:
    from ueta_sumo.config import SCALES

    scales = tuple(s.strip() for s in text.split(",") if s.strip())
    bad = [s for s in scales if s not in SCALES]
    if bad or not scales:
        raise ConfigError("--scales", "scales", f"a comma-separated list of {', '.join(SCALES)}", text)
    return scales
