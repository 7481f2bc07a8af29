% Signature: sorts, fluents F and actions L (at most one action per time step).

hand(hand1).
switch(s1; s2).

fluent(at(A, switch, S))  :- hand(A), switch(S).   % the hand is at switch S
fluent(lit(S))            :- switch(S).            % switch S is lit

action(move(A, switch, S))  :- hand(A), switch(S).
action(press(A, switch, S)) :- hand(A), switch(S).
