% Event-calculus inertia: a fluent holds once initiated, and keeps holding until terminated.
% The planner instantiates this part for every step t >= 1; holds(F,0) is the initial state.

#program step(t).
holds(F, t) :- initiated(F, t).
holds(F, t) :- holds(F, t-1), not terminated(F, t).
