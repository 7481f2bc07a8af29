% One transition from a given state: at most one action, possible and not blocked.
% The feasible actions are the brave consequences of occurs/2 over all answer sets.

#program step(t).
{ occurs(A, t) : action(A) } 1.
:- occurs(A, t), not possible(A, t).
:- occurs(A, t), blocked(A, t).
