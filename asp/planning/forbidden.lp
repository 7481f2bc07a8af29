% Forbidden (context, action) pairs of a refinement session (workbench/refinement/safety.py).
% The session's forbidden-NNN.lp gives each pair N as one-state facts,
%     forbidden_pair(N, A).        pair N forbids action A ...
%     forbidden_context(N, F).     ... in exactly the state whose fluents are these F,
% which the theory loader compiles like every definition, stamped with the state's time t-1.
% The planner loads this file with every theory: A is blocked at step t when the state before it
% is exactly pair N's context (no fluent of the context missing, no other fluent holding).

#program step(t).
blocked(A, t) :- forbidden_pair(N, A, t-1), not other_context(N, t).
other_context(N, t) :- forbidden_context(N, F, t-1), not holds(F, t-1).
other_context(N, t) :- forbidden_pair(N, _, t-1), holds(F, t-1), not forbidden_context(N, F, t-1).
