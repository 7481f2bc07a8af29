% The goal (added to check(t) by workbench.planning) must hold at the horizon being queried.
% The planner grounds check(t) only for the horizons it solves: below a lower bound proven by its
% breadth-first search (no state reachable in fewer actions satisfies the goal) no horizon can have a
% plan, so skipping them never loses a shortest plan (see docs/planning.md).

#program check(t).
#external query(t).
:- query(t), not goal(t).
