% How a recorded segment's change grounds each action kind: ground(K, Action) from actor(A),
% before(F), after(F) and last.
ground(move_switch, move(A, switch, S))  :- actor(A), after(at(A, switch, S)), not before(at(A, switch, S)).
ground(press, press(A, switch, S))       :- actor(A), before(at(A, switch, S)), after(lit(S)), not before(lit(S)).
ground(press, press(A, switch, S))       :- actor(A), before(at(A, switch, S)), not before(lit(S)), last.
