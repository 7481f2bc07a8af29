"""Starting or resuming a session from the command line's choices (shared by ``wb refine`` and the report)."""

from __future__ import annotations

import datetime as _dt
from collections.abc import Callable, Sequence
from pathlib import Path

from workbench.domain import DEFAULT_DOMAIN, Domain, load_domain
from workbench.errors import BadInputError
from workbench.planning import check_theory
from workbench.refinement.asking import QUESTIONS, QuestionLoop
from workbench.refinement.backends import BACKENDS, make_backend
from workbench.refinement.choices import EXPERTS
from workbench.refinement.examples import ONLINE_PENALTY
from workbench.refinement.experts import Expert, OracleExpert
from workbench.refinement.loop import Observer, RefinementLoop, SessionResult
from workbench.refinement.session import (SessionConfig, check_feedback, config_position, create_session,
                                          default_session_dir, open_session, session_domain)
from workbench.refinement.starting import newest_offline_theory
from workbench.refinement.summary import offline_run_of
from workbench.scenarios import load_scenario
from workbench.theory import load_theory

__all__ = ["EXPERTS", "make_expert", "session_scenarios", "start_session", "resume_session", "loop_of"]



def make_expert(name: str, domain: Domain | None = None) -> Expert:
    if name == "oracle":
        return OracleExpert(domain=domain)
    if name == "human":
        from workbench.refinement.terminal import HumanExpert

        return HumanExpert(domain=domain)
    raise BadInputError(f"unknown expert {name!r} (choose one of {', '.join(EXPERTS)})")


def session_scenarios(scenarios: Sequence[str], domain: Domain, feedback: str = "action") -> tuple[str, ...]:
    """The scenario names a new session runs, in order (an unknown one is bad input, exit 2); with
    ``feedback == "query"`` no scenario runs, the learner's questions do (:data:`QUESTIONS`)."""
    return (QUESTIONS,) if feedback == "query" else tuple(load_scenario(s, domain).name for s in scenarios)


def start_session(scenarios: Sequence[str], expert: str | Expert, backend: str, theory: Path | None,
                  session: Path | None, root: Path, max_actions: int = 60,
                  progress: Callable[[str], None] | None = None,
                  observer: Observer | None = None, domain: Domain | None = None,
                  feedback: str = "action", queries: int = 0, seed: int = 0,
                  extra: dict[str, object] | None = None) -> SessionResult:
    """A new session over ``scenarios`` from ``theory`` (default: the newest complete offline A_sem run of
    ``domain``, :func:`~workbench.refinement.starting.newest_offline_theory`); ``feedback`` is the
    expert's protocol (:data:`~workbench.refinement.session.FEEDBACK`); with ``query`` the learner
    asks ``queries`` questions (``seed``: its pool and draws) and no scenario runs."""
    check_feedback(feedback, queries)
    if feedback == "query" and "practice" not in (extra or {}):
        # The robot tries the questions in a practice simulator first, when the domain has a scene.
        extra = {**(extra or {}), "practice": _has_scene(domain or load_domain())}
    if backend not in BACKENDS:
        raise BadInputError(f"unknown backend {backend!r} (choose one of {', '.join(BACKENDS)})")
    domain = domain or load_domain()
    names = session_scenarios(scenarios, domain, feedback)
    start = theory.resolve() if theory is not None else newest_offline_theory(root, domain)
    if not start.is_file():
        raise BadInputError.missing_file(start, "theory file")
    check_theory(load_theory([start], domain))  # a bad theory is refused before the session folder is made
    live = make_expert(expert, domain) if isinstance(expert, str) else expert
    created = _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    run = offline_run_of(start)
    config = SessionConfig(names, live.name, backend, str(start), str(run) if run else None, ONLINE_PENALTY,
                           max_actions, created, domain=None if domain.reference == DEFAULT_DOMAIN else domain.reference,
                           feedback=feedback, queries=queries, seed=seed, extra=dict(extra or {}))
    world = make_backend(backend, domain)  # a backend that cannot serve the domain: before the folder is made
    folder = session or default_session_dir(root)
    handle = create_session(folder, config)
    return loop_of(handle.config)(handle, live, world, progress, observer).run()


def loop_of(config: SessionConfig) -> type[RefinementLoop]:
    """The loop a session runs: the learner's questions, or the scenarios."""
    return QuestionLoop if config.feedback == "query" else RefinementLoop


def resume_session(folder: Path, expert: str | Expert | None = None,
                   progress: Callable[[str], None] | None = None,
                   observer: Observer | None = None) -> SessionResult:
    """Continue an interrupted session: replay its log, then go on with the live expert."""
    handle = open_session(folder)
    if handle.config.backend not in BACKENDS:
        raise BadInputError(f"bad session config: unknown backend {handle.config.backend!r} "
                            f"(choose one of {', '.join(BACKENDS)})", config_position(folder / "config.json", "backend"))
    if expert is None and handle.config.expert not in EXPERTS:
        raise BadInputError(f"bad session config: unknown expert {handle.config.expert!r} "
                            f"(choose one of {', '.join(EXPERTS)})", config_position(folder / "config.json", "expert"))
    domain = session_domain(handle.config)
    if expert is None or isinstance(expert, str):
        live = make_expert(expert or handle.config.expert, domain)
    else:
        live = expert
    return loop_of(handle.config)(handle, live, make_backend(handle.config.backend, domain), progress, observer).run()


def _has_scene(domain: Domain) -> bool:
    """Whether the domain names a pybullet scene (``[sim] scene``): where its robot can practise."""
    from sim.domain_scene import scene_file

    try:
        scene_file(domain.folder)
    except BadInputError:
        return False
    return True
