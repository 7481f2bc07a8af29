"""The refinement's enumerated choices, in a module with no imports so the CLI can list them in
``--help`` without loading clingo (``run.EXPERTS``, ``backends.BACKENDS``,
``session.FEEDBACK``, ``asking.POLICY_MODES`` and ``questions.SELECTIONS`` are these tuples)."""

from __future__ import annotations

__all__ = ["EXPERTS", "BACKENDS", "FEEDBACK", "SCENARIO_FEEDBACK", "POLICY_MODES", "SELECTIONS"]

EXPERTS = ("human", "oracle")
BACKENDS = ("sim", "symbolic")
#: The feedback modes (``session.FEEDBACK``, :attr:`SessionConfig.feedback`).
FEEDBACK = ("action", "state", "query")
#: The feedback modes that run scenarios (``query`` asks the learner's questions instead): ``wb report refine``.
SCENARIO_FEEDBACK = ("action", "state")
#: How the recordings' policy exclusions take part in relearning (``asking.POLICY_MODES``).
POLICY_MODES = ("keep", "prequential")
#: How a label's most disputed pair is measured (``questions.SELECTIONS``; the first is the default).
SELECTIONS = ("split", "impact")
