"""``wb plan``: shortest plans from a scenario or a state file, with any theory."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from workbench.cli.common import DomainOption, PlainOption, WideOption, cli_errors, count, domain_of, emit_json
from workbench.numbers import MAX_INTEGER

__all__ = ["plan_command"]


@cli_errors
def plan_command(
    scenario: Annotated[Optional[str], typer.Option("--scenario", "-s", help="Scenario name or number (see --list).")] = None,
    theory: Annotated[Optional[list[Path]], typer.Option("--theory", help="Theory .lp file(s); default: the ground truth.")] = None,
    state: Annotated[Optional[Path], typer.Option("--state", metavar="FILE", help="Initial state as fluent facts (.lp); overrides the scenario's.")] = None,
    max_steps: Annotated[int, typer.Option("--max-steps", parser=count(0, MAX_INTEGER), metavar="N",
                                           help="Longest plan searched (at most 200).")] = 60,
    list_: Annotated[bool, typer.Option("--list", help="List the scenarios and exit.")] = False,
    domain_name: DomainOption = None,
    json_: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
    plain: PlainOption = False,
    wide: WideOption = False,
) -> None:
    """Plan from an initial state to the goal and print a shortest plan."""
    from workbench.errors import BadInputError
    from workbench.planning import plan
    from workbench.scenarios import heldout_scenarios, list_scenarios, load_scenario
    from workbench.states import read_state
    from workbench.cli.tables import Grid, table_output

    output = table_output(plain, wide)
    domain = domain_of(domain_name)
    if list_:
        # Every scenario --scenario accepts, the held-out ones marked (never learned from, docs/refinement.md).
        scenarios = [(s, False) for s in list_scenarios(domain)] + [(s, True) for s in heldout_scenarios(domain)]
        if json_:
            emit_json([{"name": s.name, "number": s.number, "title": s.title, "file": str(s.path), "held_out": held}
                       for s, held in scenarios])
            return
        table = Grid("Scenarios")
        for column in ("number", "name", "description"):
            table.add_column(column)
        for s, held in scenarios:
            table.add_row("" if s.number is None else str(s.number), s.name + (" (held out)" if held else ""), s.title)
        output.table(table)
        return
    if state is None and scenario is None:
        raise BadInputError("give --scenario NAME_OR_NUMBER or --state FILE.lp (wb plan --list names the scenarios)")
    chosen = load_scenario(scenario, domain) if scenario is not None else None
    initial = read_state(state, domain) if state is not None else chosen.state  # type: ignore[union-attr]
    result = plan(initial, theory or None, max_steps=max_steps, domain=domain)
    if json_:
        emit_json({
            "scenario": chosen.name if chosen else None,
            "initial_state": list(initial),
            "plan": result.actions,
            "length": result.length,
            "seconds": round(result.seconds, 4),
        })
        return
    title = f"Plan for {chosen.name if chosen else state}: {result.length} actions in {result.seconds:.2f} s"
    table = Grid(title)
    table.add_column("step", justify="right")
    table.add_column("action", keep=True)
    table.add_column("changes", keep=True)
    for step, action in enumerate(result.actions, start=1):
        before, after = set(result.states[step - 1]), set(result.states[step])
        changes = [f"+{f}" for f in sorted(after - before)] + [f"-{f}" for f in sorted(before - after)]
        table.add_row(str(step), action, " ".join(changes))
    output.table(table)
