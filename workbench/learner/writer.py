"""Writing a :class:`~workbench.learner.task.LearningTask` back as an ILASP ``.las`` file.

The output is what ILASP 4 reads (so ``--engine ilasp`` can run it) and what
:func:`~workbench.learner.parser.parse_task` reads back to an equal task.
"""

from __future__ import annotations

from workbench.learner.task import Example, LearningTask, ModeDecl

__all__ = ["write_task", "write_example"]


def write_example(example: Example, ilasp: bool = False) -> str:
    """One example; ``ilasp``: a possible example as ILASP reads it (``#pos``, the same meaning
    under its semantics, which has no constraints on actions)."""
    ident = example.id if example.penalty is None else f"{example.id}@{example.penalty}"
    inclusions = ", ".join(example.inclusions)
    exclusions = ", ".join(example.exclusions)
    if example.possible and not ilasp:
        return f"#possible({ident}, {{{inclusions}}}, {{{example.context}}})."
    return f"#{example.kind}({ident}, {{{inclusions}}}, {{{exclusions}}}, {{{example.context}}})."


def _mode(mode: ModeDecl) -> str:
    args = [] if mode.recall is None else [str(mode.recall)]
    args.append(mode.atom)
    options = [name for name, on in (("positive", mode.positive), ("anti_reflexive", mode.anti_reflexive),
                                     ("symmetric", mode.symmetric)) if on]
    if options:
        args.append(f"({', '.join(options)})")
    return f"#{mode.kind}({', '.join(args)})."


def _bias(program: str) -> str:
    escaped = program.replace("\\", "\\\\").replace('"', '\\"')
    return f'#bias("{escaped}").'


def write_task(task: LearningTask, ilasp: bool = False) -> str:
    """The task in ILASP syntax: background, bias, explicit space, then the examples (``ilasp``:
    possible examples written as ``#pos``, for the ILASP binary)."""
    lines: list[str] = []
    if task.background.strip():
        lines.append(task.background.strip())
    modes = task.modes
    lines.extend(_mode(m) for m in modes.heads)
    lines.extend(_mode(m) for m in modes.bodies)
    lines.extend(f"#constant({kind}, {value})." for kind, value in modes.constants)
    if modes.maxv is not None:
        lines.append(f"#maxv({modes.maxv}).")
    if modes.max_penalty is not None:
        lines.append(f"#max_penalty({modes.max_penalty}).")
    lines.extend(_bias(program) for program in modes.bias)
    for rule in task.space:
        text = rule.text.strip()
        lines.append(f"{rule.length} ~ {text if text.endswith('.') else text + '.'}")
    lines.extend(write_example(e, ilasp) for e in task.examples)
    return "\n".join(lines) + "\n"
