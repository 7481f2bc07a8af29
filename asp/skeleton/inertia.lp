% Event-calculus inertia: a fluent holds once initiated, and keeps holding until terminated.

#program step(t).
holds(F, t) :- initiated(F, t).
holds(F, t) :- holds(F, t-1), not terminated(F, t).
