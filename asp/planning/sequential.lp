% Sequential plans: exactly one action per time step, among those the preconditions make possible
% and no constraint blocks (aggregate preconditions, eq. agg_trans).

#program step(t).
1 { occurs(A, t) : action(A) } 1.
:- occurs(A, t), not possible(A, t).
:- occurs(A, t), blocked(A, t).
