"""The planner's breadth-first lower bound is used exactly when the transition files give its semantics.

``_event_calculus`` reads transition.lp and the domain's inertia file and checks them on the cases of
asp/planning/event_calculus_probe.lp.  The shipped files must pass (otherwise ``full`` silently goes
back to plain incremental solving); a rewrite with other variable names must pass too; inertia that
changes the semantics must turn the bound off.
"""

from __future__ import annotations

import dataclasses
import shutil
from pathlib import Path

import pytest

from workbench.domain import Domain, load_domain
from workbench.planning import EXPLORE_BUDGET, _event_calculus, _explore, ground_truth
from workbench.scenarios import load_scenario


def _with_inertia(tmp_path: Path, text: str) -> Domain:
    """The shipped domain, copied, with another inertia file."""
    domain = load_domain()
    folder = shutil.copytree(domain.folder, tmp_path / "domain")
    (folder / "inertia.lp").write_text(text)
    return dataclasses.replace(domain, folder=folder)


def test_shipped_files_give_the_bound() -> None:
    domain = load_domain()
    assert _event_calculus(domain)
    state = load_scenario("scenario1").state
    exploration = _explore(domain, ground_truth(domain), state, 60, EXPLORE_BUDGET)
    assert exploration.bound > 0 and exploration.witness is not None
    assert len(exploration.witness) == exploration.bound


def test_equivalent_rewrite_keeps_the_bound(tmp_path: Path) -> None:
    domain = _with_inertia(tmp_path, """
        % the same inertia, other names and order
        #program step(n).
        holds(Fluent, n) :- holds(Fluent, n-1), not terminated(Fluent, n).
        holds(X, n) :- initiated(X, n).
    """)
    assert _event_calculus(domain)
    state = load_scenario("scenario1").state
    assert _explore(domain, ground_truth(domain), state, 60, EXPLORE_BUDGET).bound > 0


@pytest.mark.parametrize("text", [
    # fluents are never terminated
    "#program step(t). holds(F,t) :- initiated(F,t). holds(F,t) :- holds(F,t-1).",
    # nothing persists
    "#program step(t). holds(F,t) :- initiated(F,t).",
    # inertia that names one fluent kind: not the same for every fluent
    "#program step(t). holds(F,t) :- initiated(F,t). "
    "holds(F,t) :- holds(F,t-1), not terminated(F,t), F != placed(ring,red,peg,red).",
    # a part the planner never grounds
    "#program step(t). holds(F,t) :- initiated(F,t). holds(F,t) :- holds(F,t-1), not terminated(F,t). "
    "#program check(t). holds(F,t) :- holds(F,t).",
    # a constraint on states: the BFS would not apply it
    "#program step(t). holds(F,t) :- initiated(F,t). holds(F,t) :- holds(F,t-1), not terminated(F,t). "
    ":- holds(F,t), holds(G,t), F != G.",
    # not ASP
    "#program step(t). holds(F,t) :- ",
])
def test_other_semantics_turn_the_bound_off(tmp_path: Path, text: str) -> None:
    domain = _with_inertia(tmp_path, text)
    assert not _event_calculus(domain)
    state = load_scenario("scenario1").state
    assert _explore(domain, ground_truth(domain), state, 60, EXPLORE_BUDGET).bound == 0
