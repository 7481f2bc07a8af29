"""Online supervised refinement (paper section 3.2): an expert approves or forbids each planned
action, every answer becomes an example, and the learner reruns when the theory proves wrong.

Modules: ``examples`` (CDPIs from answers and changes), ``session`` (folder and durable log),
``experts`` / ``terminal`` (oracle, scripted, human), ``backends`` (sim, symbolic), ``safety``
(forbidden pairs as hard constraints), ``relearning``, ``loop``, ``summary``, ``report``, ``run``.
See docs/refinement.md.
"""

__all__: list[str] = []
