% Goal, over one state: every coloured ring in the scene (reachable by some arm, at a tip, or on
% a peg) sits on the peg of its colour.

present(C)   :- reachable(_, ring, C).
present(C)   :- at(_, ring, C).
present(C)   :- placed(ring, C, peg, _).
unplaced(C)  :- present(C), not placed(ring, C, peg, C).
goal         :- not unplaced(_).
