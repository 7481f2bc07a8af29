"""``ILASP`` (and ``wb-ilasp``): the builtin learner behind ILASP 4's command line, as a drop-in.

A lab's scripts call ``ILASP --version=4 [-q] [-ml=N] [-nc] task.las`` and read what it prints; this
entry point takes that command line and prints ILASP's final block to the byte (``%% Final
Hypothesis:`` and the rules as ILASP writes them, or ``UNSATISFIABLE``), so those scripts run
unchanged. It is not a ``wb`` command group: ILASP's options (``-ml=8``, ``-nc``) are not Click's, so
the few it takes are read here, and anything else is one error line, exit 2.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass

from workbench.errors import BadInputError, WorkbenchError
from workbench.learner.task import DEFAULT_MAX_RULE_LENGTH

__all__ = ["main", "DropinOptions", "parse_arguments", "run"]

#: ``--version=V``: every ILASP version returns an optimal hypothesis, and so does this learner.
VERSIONS = ("1", "2", "2i", "3", "4")
USAGE = ("usage: ILASP [--version=4] [-q] [-ml=N | --max-rule-length=N] [-nc] [-na] [--timeout=S] TASK.las\n"
         "The workbench's drop-in for ILASP 4: the builtin clingo learner (an optimal hypothesis, as ILASP).\n"
         "  -q, --quiet             print only the hypothesis (or UNSATISFIABLE)\n"
         "  -ml=N                   longest rule of a mode-declared space, head included (default "
         f"{DEFAULT_MAX_RULE_LENGTH})\n"
         "  -nc, --no-constraints   learn no constraints (this learner generates none)\n"
         "  -na, --no-aggregates    learn no aggregates (this learner generates none)\n"
         "  --timeout=S             give up after S seconds (exit 1)\n")


@dataclass(frozen=True)
class DropinOptions:
    """ILASP's command line, read."""

    task: str
    quiet: bool = False
    max_rule_length: int = DEFAULT_MAX_RULE_LENGTH
    time_limit: float | None = None


def _value(option: str, value: str | None, rest: list[str]) -> str:
    if value is not None:
        return value
    if not rest or rest[0].startswith("-"):
        raise BadInputError(f"option {option} needs a value ({option}=VALUE)")
    return rest.pop(0)


def _number(option: str, text: str, kind: type) -> float:
    try:
        number = kind(text)
    except ValueError:
        raise BadInputError(f"option {option} needs a number, not {text!r}") from None
    if number <= 0:
        raise BadInputError(f"option {option} needs a positive number, not {text!r}")
    return float(number)


def parse_arguments(arguments: Sequence[str]) -> DropinOptions | None:
    """The options of ILASP's command line; ``None`` for ``-h``/``--help``.

    Raises :class:`BadInputError` (one line) for an unknown option, a bad value or not one task file.
    """
    rest = list(arguments)
    files: list[str] = []
    quiet, length, limit = False, DEFAULT_MAX_RULE_LENGTH, None
    while rest:
        argument = rest.pop(0)
        if argument == "--":
            files += rest
            break
        if not argument.startswith("-") or argument == "-":
            files.append(argument)
            continue
        option, equals, given = argument.partition("=")
        value = given if equals else None
        if option in ("-h", "--help"):
            return None
        if option in ("-q", "--quiet", "-nc", "--no-constraints", "-na", "--no-aggregates") and value is not None:
            raise BadInputError(f"option {option} takes no value")
        if option in ("-q", "--quiet"):
            quiet = True
        elif option in ("-nc", "--no-constraints", "-na", "--no-aggregates"):
            continue  # the space generator makes neither constraints nor aggregates
        elif option == "--version":
            version = _value(option, value, rest)
            if version not in VERSIONS:
                raise BadInputError(f"unknown ILASP version {version!r} (one of {', '.join(VERSIONS)})")
        elif option in ("-ml", "--max-rule-length"):
            length = int(_number(option, _value(option, value, rest), int))
        elif option == "--timeout":
            limit = _number(option, _value(option, value, rest), float)
        else:
            raise BadInputError(f"unknown option {option} (ILASP --help lists the options this drop-in takes)")
    if len(files) != 1:
        raise BadInputError("give one task file (ILASP --version=4 TASK.las)" if not files else
                            f"give one task file, not {len(files)}: {' '.join(files)}")
    return DropinOptions(files[0], quiet, length, limit)


def _learn(options: DropinOptions) -> str:
    """Read, learn and render (in the deadline's child process when there is a time limit)."""
    from pathlib import Path

    from workbench.grounding import check_task
    from workbench.learner import learn, parse_task
    from workbench.learner.ilasp import render_ilasp_output
    from workbench.learner.space import generate_space
    from workbench.solving import check_text_limits
    from workbench.textio import read_text

    started = time.perf_counter()
    path = Path(options.task)
    if not path.is_file():
        raise BadInputError.missing_file(path, "task file")
    text = read_text(path, "task file")
    check_text_limits(text, str(path), integers=False)
    task = parse_task(text, str(path))
    check_task(task)
    if not task.space:  # generated here, so the result's indices name rules of this space
        task = generate_space(task, max_rule_length=options.max_rule_length)
    prepared = time.perf_counter()
    result = learn(task, max_rule_length=options.max_rule_length)
    timings = {"Pre-processing": prepared - started}
    timings.update({"Coverage": result.timings.get("coverage", 0.0),
                    "Hypothesis Search": result.timings.get("search", 0.0),
                    "Total": time.perf_counter() - started})
    return render_ilasp_output(result, task, options.quiet, timings)


def run(options: DropinOptions) -> str:
    """ILASP's output for ``options``; :class:`~workbench.errors.NoResultError` past the time limit."""
    if options.time_limit is None:
        return _learn(options)
    from workbench.limits import run_with_deadline

    return run_with_deadline(_learn, (options,), options.time_limit)


def main(argv: Sequence[str] | None = None) -> int:
    """The console entry point: exit 0 with a hypothesis or UNSATISFIABLE (as ILASP), 1 past the time
    limit, 2 for bad input (one ``FILE:LINE:COL: message`` line on stderr)."""
    arguments = sys.argv[1:] if argv is None else list(argv)
    try:
        options = parse_arguments(arguments)
        if options is None:
            sys.stdout.write(USAGE)
            return 0
        output = run(options)
    except WorkbenchError as error:
        sys.stderr.write(f"ILASP: {error.render()}\n")
        return error.exit_code
    except KeyboardInterrupt:
        sys.stderr.write("interrupted\n")
        return 130
    sys.stdout.write(output)
    sys.stdout.flush()
    return 0


if __name__ == "__main__":  # python -m workbench.cli.ilasp
    raise SystemExit(main())
