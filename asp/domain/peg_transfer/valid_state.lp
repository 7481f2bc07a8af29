% Physically legal states of the peg-transfer domain, for random evaluation contexts.
% Solved with random seeds (workbench.evaluation); rings(N) picks how many rings are in the scene.
% Every answer set is one legal state, shown as its fluents.

#external rings(1..4).

% Which rings are in the scene.
{ present(C) : ring_color(C) }.
:- rings(N), #count { C : present(C) } != N.

% Sides: the arm that reaches a peg; a ring on the board lies on one arm's side.
side(P, A) :- reachable_peg(A, P).
reachable_peg(psm1, (red; blue; white1; white4)).
reachable_peg(psm2, (green; yellow; white2; white3)).

% Each arm is in exactly one mode: free (open gripper), closed with nothing in it, or holding a ring.
1 { free(A); closed_empty(A); holds_ring(A, C) : present(C) } 1 :- arm(A).
% Each present ring is on a peg, loose on a side, or in a hand (possibly still on its peg).
1 { on_peg(C, P) : peg_color(P); loose(C, S) : arm(S); in_hand(C) } 1 :- present(C).
in_hand(C) :- holds_ring(A, C).
:- in_hand(C), not holds_ring(_, C).

% A holding arm: grasped on the peg (not yet extracted), lifted, over a free peg it reaches, or at
% the centre for a handover.
1 { grasped_on(A, C, P) : peg_color(P); lifted(A, C); over(A, C, P) : reachable_peg(A, P); centre(A, C) } 1
    :- holds_ring(A, C).
ring_on(P, C) :- on_peg(C, P).
ring_on(P, C) :- grasped_on(A, C, P).
:- ring_on(P, C), ring_on(P, D), C < D.               % a peg holds one ring
:- grasped_on(A, C, P), not reachable_peg(A, P).      % an arm grasps on its side
:- over(A, C, P), ring_on(P, D).                      % no carrying over an occupied peg
:- over(A, C, P), P != C, not grey(P).                % only own or grey pegs are targets
% A ring held by both arms: one arm brought it to the centre; the other holds it too, lifted.
both(C) :- holds_ring(A, C), holds_ring(B, C), A != B.
:- both(C), not centre(_, C).
:- centre(A, C), centre(B, C), A != B.
% Handover: at the centre the other arm is at the ring, open (came to it) or holding it.
1 { partner_open(B, C); partner_holding(B, C) } 1 :- centre(A, C), other(A, B).
:- partner_open(B, C), not free(B).
:- partner_holding(B, C), not holds_ring(B, C).
:- holds_ring(B, C), centre(A, C), other(A, B), centre(B, C).
:- holds_ring(B, C), centre(A, C), other(A, B), not lifted(B, C).

% A free arm is at nothing, a ring, a peg, or the centre (where it stays after a release).
1 { nowhere(A); at_ring(A, C) : present(C); at_peg(A, P) : reachable_peg(A, P); at_centre(A) } 1
    :- free(A), not partner_open(A, _).
:- at_ring(A, C), in_hand(C).                         % an open tip at a held ring only in handover
:- at_ring(A, C), not reachable(A, ring, C).          % an arm works on its side of the board

% Fluents.
at(A, ring, C)      :- holds_ring(A, C).
at(B, ring, C)      :- partner_open(B, C).
at(A, ring, C)      :- at_ring(A, C).
at(A, peg, P)       :- over(A, C, P).
at(A, peg, P)       :- at_peg(A, P).
at(A, center)       :- centre(A, C).
at(A, center)       :- at_centre(A).
closed_gripper(A)   :- holds_ring(A, C).
closed_gripper(A)   :- closed_empty(A).
placed(ring, C, peg, P) :- on_peg(C, P).
placed(ring, C, peg, P) :- grasped_on(A, C, P).
reachable(A, peg, P)    :- reachable_peg(A, P).
% A ring is reachable by the arm on whose side it lies, except on (or over) its own peg.
reachable(A, ring, C)   :- on_peg(C, P), side(P, A), P != C.
reachable(A, ring, C)   :- loose(C, A).
reachable(A, ring, C)   :- grasped_on(A, C, P), P != C.
reachable(A, ring, C)   :- lifted(A, C), not both(C).
reachable(A, ring, C)   :- over(A, C, P), P != C.
reachable(B, ring, C)   :- centre(A, C), other(A, B).
reachable(B, ring, C)   :- lifted(B, C), both(C).

#show.
#show at(A, ring, C) : at(A, ring, C).
#show at(A, peg, P) : at(A, peg, P).
#show at(A, center) : at(A, center).
#show closed_gripper(A) : closed_gripper(A).
#show placed(ring, C, peg, P) : placed(ring, C, peg, P).
#show reachable(A, O, C) : reachable(A, O, C).
