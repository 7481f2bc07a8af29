% Ground-truth effects; terminations only of fluents that hold.

initiated(at(A, switch, S))  :- move(A, switch, S).
terminated(at(A, switch, T)) :- move(A, switch, S), at(A, switch, T), T != S.
initiated(lit(S))            :- press(A, switch, S).
