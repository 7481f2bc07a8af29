% The goal (added to check(t) by workbench.planning) must hold at the horizon being queried.

#program check(t).
#external query(t).
:- query(t), not goal(t).
