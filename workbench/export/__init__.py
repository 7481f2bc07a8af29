"""Knowledge that leaves the workbench: a theory as JSON (and back), as ILASP hypothesis text, as PDDL.

``json_export`` writes each rule with its head, body literals, role and provenance, and reads such a
file back into the same :class:`~workbench.theory.Theory`; ``ilasp_export`` prints the rules as ILASP
prints a hypothesis; ``pddl_export`` writes a PDDL domain and one problem per scenario, naming what
PDDL cannot express. ``wb export`` (workbench/cli/export.py) is the command.
"""

from __future__ import annotations

from workbench.export.ilasp_export import ilasp_hypothesis
from workbench.export.json_export import FORMAT, read_json_theory, theory_from_json, theory_to_json

__all__ = ["FORMAT", "ilasp_hypothesis", "read_json_theory", "theory_from_json", "theory_to_json"]
