"""Experiments built on several stages at once: offline learning with the planner and the evaluation.

``truth_labelled``: learning from random legal contexts labelled by the ground truth (the offline
report's "what the bias can express" row, ``wb offline --truth-contexts N``).
"""

__all__: list[str] = []
