% How a theory's per-action effects become the effects of the action that occurs.
% With the domain's inertia file this gives the next state.

#program base.
% The initial state, given as init(F) facts.
holds(F, 0) :- init(F).

#program step(t).
initiated(F, t)  :- occurs(A, t), init_by(A, F, t).
terminated(F, t) :- occurs(A, t), term_by(A, F, t).
