% Concepts over one state that learned rules may use (also negated).

% The hand is at some switch.
somewhere(A) :- at(A, switch, S).
