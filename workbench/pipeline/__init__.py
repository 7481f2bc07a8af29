"""The offline pipeline of Algorithm 1: tuples, ground arguments, noise filter, CDPIs, effects, theory.

Stages, one module each: :mod:`.tuples` (action-context tuples, eq. filter_noise),
:mod:`.arguments` (ground actions from the data), :mod:`.cdpi` (eq. cdpi_exc, one task per
action), :mod:`.effects` (section 3.1.3), :mod:`.theory` (versioned file with provenance) and
:mod:`.offline` (orchestration, per-action learning in parallel processes).
"""

from workbench.pipeline.offline import DEFAULT_OUT, OfflineResult, Prepared, prepare, run_offline

__all__ = ["DEFAULT_OUT", "OfflineResult", "Prepared", "prepare", "run_offline"]
