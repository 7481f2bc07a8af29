"""``wb sim show|run|record`` and ``wb bench sim``: the pybullet simulation of a domain's scene.

``--domain NAME|DIR`` picks the domain (its ``[sim] scene``); the default domain by default.
pybullet, Pillow and Rich are imported inside the commands so that ``wb --help`` stays instant.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, Optional

import typer

from workbench.cli.common import (HELP_SETTINGS, DomainOption, cli_errors, count, domain_of, emit_json, real, spaced_list,
                                  stderr, stdout)
from workbench.errors import BadInputError, NoResultError, Position
from workbench.limits import MAX_EXECUTIONS, MAX_REPEAT, MAX_SEED

if TYPE_CHECKING:
    from sim.dataset import Job
    from workbench.domain import Domain

__all__ = ["sim_app"]

#: The most panels ``wb sim show --steps`` draws in one figure.
MAX_PANELS = 12

sim_app = typer.Typer(help="The pybullet scene of the domain: render, execute plans, record datasets.",
                      no_args_is_help=True, context_settings=HELP_SETTINGS)

ScenarioOption = Annotated[
    str, typer.Option("--scenario", "-s", help="Scenario name or number (`wb plan --list` lists them).")
]
NoiseOption = Annotated[float, typer.Option(parser=real(0.0, 1.0), metavar="X",
                                            help="Teleoperation-like noise, 0 (none) to 1.")]
SeedOption = Annotated[int, typer.Option(parser=count(0, MAX_SEED), metavar="N", help="Seed of the noise generator.")]
JsonOption = Annotated[bool, typer.Option("--json", help="Print one JSON object instead of tables.")]


def _job(name: str, domain: "Domain", with_plan: bool = True) -> "Job":
    """A scenario's initial state and its ground-truth plan with the theory's predicted states."""
    from sim.dataset import Job
    from workbench.scenarios import load_scenario

    scenario = load_scenario(name, domain)
    if not with_plan:
        return Job(scenario.name, tuple(scenario.state), ())
    from workbench.planning import plan

    found = plan(scenario.state, domain=domain)
    return Job(scenario.name, tuple(scenario.state), tuple(found.actions), tuple(tuple(s) for s in found.states))


def _new_file(path: Path) -> Path:
    if path.exists():
        raise BadInputError("output file exists; choose another name or remove it", Position(str(path)))
    return path


@sim_app.command("show")
@cli_errors
def show(
    scenario: ScenarioOption,
    out: Annotated[Path, typer.Option("--out", "-o", metavar="FILE", help="PNG file to write (must not exist).")],
    width: Annotated[int, typer.Option(parser=count(64, 1920), metavar="N", help="Image width in pixels (64 to 1920).")] = 960,
    height: Annotated[int, typer.Option(parser=count(48, 1440), metavar="N",
                                        help="Image height in pixels (48 to 1440).")] = 720,
    labels: Annotated[bool, typer.Option("--labels/--no-labels", help=(
        "Mark the arms and name the objects on the image."))] = True,
    steps: Annotated[Optional[list[str]], typer.Option("--steps", help=(
        "Play the scenario's ground-truth plan and show the camera after these steps, space-separated: "
        f"--steps 0 3 10 18 (0 the start; at most {MAX_PANELS}; one titled panel each, the image size per panel)."))] = None,
    domain_name: DomainOption = None,
    as_json: JsonOption = False,
) -> None:
    """Lay out a scenario, render the camera image and print the fluents perceived in it.

    Perception runs on the unlabelled image; the labels are drawn on the saved copy only. With `--steps` the plan is executed (no noise) and the PNG is one figure of the frames after those steps.
    """
    import dataclasses

    from sim.domain_scene import scene_of
    from sim.images import save_png
    from sim.run import Observation, observe

    _new_file(out)
    domain = domain_of(domain_name)
    chosen = _steps(spaced_list(steps)) if steps is not None else None
    job = _job(scenario, domain, with_plan=chosen is not None)
    if chosen is not None and chosen[-1] > len(job.actions):
        raise BadInputError(f"--steps {chosen[-1]}: the plan of scenario {job.name} has {len(job.actions)} "
                            f"actions (steps 0 to {len(job.actions)})")
    camera_size: dict[str, int] = {"width": width, "height": height}
    shots: list[tuple[int, Observation, Any]] = []  # (step, what the camera saw, the image to show)

    def shoot(scene: Any, step: int) -> None:
        seen = observe(scene, dataclasses.replace(scene.camera, **camera_size))
        if labels:
            from sim.labels import label_frame

            shots.append((step, seen, label_frame(seen.frame, scene.labels())))
        else:
            shots.append((step, seen, seen.frame.rgb))

    with scene_of(domain).open_scene() as scene:
        scene.set_state(job.state)
        if chosen is None:
            shoot(scene, 0)
        else:
            import numpy as np

            executor = scene.executor(0.0, np.random.default_rng(0))
            if 0 in chosen:
                shoot(scene, 0)
            for index, action in enumerate(job.actions[:chosen[-1]], start=1):
                executor.execute(action)
                if index in chosen:
                    shoot(scene, index)
    if chosen is None:
        save_png(out, shots[0][2])
    else:
        from workbench.figures import scene_frames_figure

        panels = [(f"step {k}: " + (f"after {job.actions[k - 1]}" if k else "start"), image) for k, _, image in shots]
        scene_frames_figure(panels, f"The {domain.name} scene, scenario {job.name}:\nthe camera along its "
                            f"ground-truth plan ({len(job.actions)} actions)", out)

    def fluents(seen: Observation) -> dict[str, Any]:
        return {"fluents": sorted(seen.camera), "state_fluents": sorted(seen.state), "unseen": sorted(seen.unseen),
                "agree": seen.camera == seen.state}

    payload: dict[str, Any] = {"scenario": job.name, "image": str(out)}
    if chosen is None:
        payload.update(fluents(shots[0][1]))
    else:
        payload["steps"] = [{"step": k, "action": job.actions[k - 1] if k else None, **fluents(seen)}
                            for k, seen, _ in shots]
    if as_json:
        emit_json(payload)
        return
    console = stdout()
    if chosen is not None:
        console.print(f"wrote {out} ({len(shots)} panels of {width}x{height}); scenario {job.name}, perceived "
                      "fluents after each step:", markup=False)
    else:
        console.print(f"wrote {out} ({width}x{height}); perceived fluents of scenario {job.name}:", markup=False)
    for k, seen, _ in shots:
        shown = fluents(seen)
        if chosen is not None:
            console.print(f"step {k}" + (f" ({job.actions[k - 1]})" if k else " (start)"), markup=False)
        for atom in shown["fluents"]:
            console.print(f"  {atom}", markup=False)
        if shown["unseen"]:
            console.print("not seen: " + ", ".join(shown["unseen"]), markup=False)
        if not shown["agree"]:
            console.print("camera and state grounding differ on: "
                          + ", ".join(sorted(seen.camera ^ seen.state)), markup=False)


def _steps(values: list[str]) -> list[int]:
    """``--steps``: whole numbers from 0, in increasing order (each once)."""
    from workbench.numbers import read_integer

    if not values:
        raise BadInputError("--steps names no step (e.g. --steps 0 3 10 18)")
    if len(values) > MAX_PANELS:
        raise BadInputError(f"--steps takes at most {MAX_PANELS} steps, found {len(values)}")
    numbers = [read_integer(value, "--steps", low=0) for value in values]
    if any(b <= a for a, b in zip(numbers, numbers[1:])):
        raise BadInputError(f"--steps must increase, each step once: {' '.join(values)}")
    return numbers


def _progress(total: int, label: str, enabled: bool) -> Any:
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    return Progress(TextColumn(label), BarColumn(), MofNCompleteColumn(), TextColumn("{task.description}"),
                    TimeElapsedColumn(), console=stderr(), disable=not enabled, transient=True)


@sim_app.command("run")
@cli_errors
def run(
    scenario: ScenarioOption,
    noise: NoiseOption = 0.0,
    seed: SeedOption = 0,
    record: Annotated[Path | None, typer.Option(metavar="DIR", help="Record the execution into this new folder.")] = None,
    domain_name: DomainOption = None,
    as_json: JsonOption = False,
) -> None:
    """Execute a scenario's ground-truth plan with perception after every action; check the goal."""
    from sim.dataset import check_new_folder, record_dataset
    from sim.run import RunResult, execute_plan

    if record is not None:
        check_new_folder(record)
    domain = domain_of(domain_name)
    planned = time.perf_counter()
    job = _job(scenario, domain)
    planning_seconds = time.perf_counter() - planned
    with _progress(len(job.actions), f"scenario {job.name}", enabled=not as_json) as bar:
        task = bar.add_task("", total=len(job.actions))

        def advance(index: int, action: str) -> None:
            bar.update(task, completed=index, description=action)

        if record is None:
            result = execute_plan(job.state, job.actions, noise=noise, seed=seed, predicted=job.predicted,
                                  progress=advance, domain=domain)
        else:
            results: list[RunResult] = []
            manifest = record_dataset([job], 1, noise, seed, record, step_progress=advance, results=results,
                                      domain=domain)
            result = results[0]
    matching = sum(1 for s in result.steps if s.matches_prediction)
    payload: dict[str, Any] = {
        "scenario": job.name,
        "goal_reached": result.goal_reached,
        "steps": len(job.actions),
        "perception_agreement": round(result.perception_agreement, 6),
        "seconds": round(result.seconds, 3),
        "planning_seconds": round(planning_seconds, 3),
        "states_matching_theory": f"{matching}/{len(result.steps)}",
        "perception_ms_mean": round(sum(result.perception_ms) / max(len(result.perception_ms), 1), 2),
        "noise": noise,
        "seed": seed,
    }
    if record is not None:
        payload["recorded"] = str(record)
        payload["segments"] = manifest["traces"][0]["segments"]
    if as_json:
        emit_json(payload)
    else:
        console = stdout()
        for key, value in payload.items():
            console.print(f"{key:24} {value}", markup=False)
        for k in result.prediction_mismatches:
            step = result.steps[k]
            predicted = step.predicted or frozenset()
            console.print(f"step {k} ({step.action}): perceived but not predicted "
                          f"{sorted(step.camera - predicted)}, predicted but not perceived "
                          f"{sorted(predicted - step.camera)}", markup=False)
    if not result.goal_reached:
        raise typer.Exit(code=NoResultError.exit_code)


@sim_app.command("record")
@cli_errors
def record(
    scenarios: Annotated[list[str], typer.Option("--scenarios", "-s", help=(
        "Scenario names or numbers, space-separated: --scenarios full blue_red 1."))],
    out: Annotated[Path, typer.Option("--out", "-o", metavar="DIR", help="New folder for the dataset.")],
    executions: Annotated[int, typer.Option(parser=count(1, MAX_EXECUTIONS), metavar="N",
                                            help=f"Executions per scenario (at most {MAX_EXECUTIONS}).")] = 1,
    noise: NoiseOption = 0.5,
    seed: SeedOption = 0,
    streams: Annotated[bool, typer.Option("--streams/--no-streams", help=(
        "Keep the raw video-kinematic streams (streams/) beside the traces; --no-streams keeps the traces "
        "only (a small folder, e.g. to ship)."))] = True,
    domain_name: DomainOption = None,
    as_json: JsonOption = False,
) -> None:
    """Record noisy executions of ground-truth plans as a dataset in the real recordings' layout."""
    from sim.dataset import check_new_folder, record_dataset

    check_new_folder(out)
    domain = domain_of(domain_name)
    names = spaced_list(scenarios)
    if not names:
        raise BadInputError("--scenarios names no scenario")
    jobs: list[Job] = []
    for name in names:
        job = _job(name, domain)
        if all(job.name != known.name for known in jobs):  # "1,scenario1" is one scenario
            jobs.append(job)
    with _progress(len(jobs) * executions, "recording", enabled=not as_json) as bar:
        task = bar.add_task("", total=len(jobs) * executions)
        manifest = record_dataset(jobs, executions, noise, seed, out, domain=domain, streams=streams,
                                  progress=lambda name: bar.update(task, advance=1, description=name))
    summary = {"out": str(out), "traces": len(manifest["traces"]),
               "segments": sum(t["segments"] for t in manifest["traces"]),
               "goal_reached": all(t["goal_reached"] for t in manifest["traces"])}
    if as_json:
        emit_json(summary)
    else:
        stdout().print(f"wrote {summary['traces']} traces ({summary['segments']} segments) to {out}", markup=False)


@cli_errors
def bench_sim(
    scenarios: Annotated[Optional[list[str]], typer.Option("--scenarios", "-s", help=(
        "Scenarios, space-separated (default: all)."))] = None,
    frames: Annotated[int, typer.Option(parser=count(1, MAX_REPEAT), metavar="N",
                                        help="Frames for the perception timing.")] = 30,
    domain_name: DomainOption = None,
    as_json: JsonOption = False,
) -> None:
    """Seconds per scenario (plan execution with perception at every step, planning excluded) and milliseconds per camera frame.

    A frame is render + segmentation + back-projection + grounding at the scene's camera size; both in wall clock and CPU time (the CPU figure does not grow when other processes share the cores)."""
    import statistics

    from sim.domain_scene import scene_of
    from sim.run import execute_plan
    from workbench.scenarios import list_scenarios

    domain = domain_of(domain_name)
    names = spaced_list(scenarios) or [s.name for s in list_scenarios(domain)]
    rows = []
    for name in names:
        job = _job(name, domain)
        result = execute_plan(job.state, job.actions, predicted=job.predicted, domain=domain)
        rows.append({"scenario": job.name, "steps": len(job.actions), "seconds": round(result.seconds, 3),
                     "goal_reached": result.goal_reached,
                     "perception_agreement": round(result.perception_agreement, 6)})
    wall: list[float] = []
    cpu: list[float] = []
    render_ms: list[float] = []
    with scene_of(domain).open_scene() as scene:
        camera = scene.camera
        scene.set_state(_job(names[0], domain, with_plan=False).state)
        scene.perceived_fluents(scene.capture())  # warm the colour table
        for _ in range(frames):
            t0, c0 = time.perf_counter(), time.process_time()
            frame = scene.capture()
            t1 = time.perf_counter()
            scene.perceived_fluents(frame)
            t2, c2 = time.perf_counter(), time.process_time()
            wall.append((t2 - t0) * 1000)
            cpu.append((c2 - c0) * 1000)
            render_ms.append((t1 - t0) * 1000)
    payload = {"scenarios": rows, "frame": f"{camera.width}x{camera.height}",
               "perception_ms_per_frame": round(statistics.median(wall), 2),
               "perception_cpu_ms_per_frame": round(statistics.median(cpu), 2),
               "render_ms": round(statistics.median(render_ms), 2)}
    if as_json:
        emit_json(payload)
        return
    console = stdout()
    for row in rows:
        console.print(f"{row['scenario']:12} {row['steps']:3d} steps {row['seconds']:8.2f} s  "
                      f"goal {row['goal_reached']}  agreement {row['perception_agreement']:.4f}", markup=False)
    console.print(f"perception {payload['perception_ms_per_frame']} ms/frame at {payload['frame']} "
                  f"(render {payload['render_ms']} ms of it; {payload['perception_cpu_ms_per_frame']} ms of CPU)",
                  markup=False)
