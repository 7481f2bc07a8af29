% The cases the planner's breadth-first lower bound (workbench.planning._explore) must agree on with
% transition.lp and the domain's inertia file.  The BFS computes the next state as
%     initiated U (state - terminated),  counting only the effects of the action that occurs.
% The planner grounds these facts with the two files for steps 1 and 2 and uses the BFS only when
% the files give exactly one answer set whose holds/2 atoms are the expected/2 atoms below
% (and the files' rules mention no constant, so every fluent behaves as one of these cases).

#program base.
% Step 0.  f(In, Init, Term): in the initial state? initiated at step 1? terminated at step 1?
init(f(1,0,0)). init(f(1,0,1)). init(f(1,1,0)). init(f(1,1,1)).

% Step 1: action a occurs; the effects of b, which does not occur, must not count.
occurs(a, 1).
init_by(a, f(0,1,0), 1). init_by(a, f(0,1,1), 1). init_by(a, f(1,1,0), 1). init_by(a, f(1,1,1), 1).
term_by(a, f(0,0,1), 1). term_by(a, f(0,1,1), 1). term_by(a, f(1,0,1), 1). term_by(a, f(1,1,1), 1).
init_by(b, g, 1). term_by(b, f(1,0,0), 1).

% Step 2: action c occurs and terminates one fluent; a's effects at step 2 must not count.
occurs(c, 2).
term_by(c, f(0,1,0), 2).
init_by(a, h, 2). term_by(a, f(1,0,0), 2).

expected(f(1,0,0), 0). expected(f(1,0,1), 0). expected(f(1,1,0), 0). expected(f(1,1,1), 0).
expected(f(0,1,0), 1). expected(f(0,1,1), 1). expected(f(1,0,0), 1). expected(f(1,1,0), 1).
expected(f(1,1,1), 1).
expected(f(0,1,1), 2). expected(f(1,0,0), 2). expected(f(1,1,0), 2). expected(f(1,1,1), 2).
