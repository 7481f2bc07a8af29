% One layer of the planner's breadth-first lower-bound search (workbench.planning._explore).
% The states of layer k have ids S, given as facts state(k, S) and holds(F, S).  The planner adds the
% theory's step(t) rules and the goal's check(t) rules with the time replaced by the state
% (holds(F, t-1) and the heads' t both become S) and guarded by state(k, S), and effect rules
% guarded by feasible(A, S).  Everything is stratified over facts, so grounding alone decides it.

#program explore(k).
% sequential.lp: an action can occur when it is possible and no constraint blocks it.  Effects of
% other actions are not needed (transition.lp uses those of the action that occurs).
feasible(A, S) :- possible(A, S), action(A), not blocked(A, S), state(k, S).

#show feasible/2.
#show init_by/3.
#show term_by/3.
#show goal/1.
