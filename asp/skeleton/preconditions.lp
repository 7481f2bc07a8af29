% Ground-truth preconditions, over one state: `ACTION :- BODY.`

% Reach a switch the hand is not at.
move(A, switch, S)  :- hand(A), switch(S), not at(A, switch, S).
% Press the switch at the hand.
press(A, switch, S) :- at(A, switch, S).
