% Ground-truth effects E: initiating and terminating conditions of every fluent, over one state
% and the action executed in it.  Terminations are stated only for fluents that hold, so the
% effects of an action are exactly the changes it makes (what the offline learner observes).

% move(A,ring,C): the tip reaches ring C and leaves wherever it was.
initiated(at(A, ring, C))    :- move(A, ring, C).
terminated(at(A, ring, D))   :- move(A, ring, C), at(A, ring, D), D != C.
terminated(at(A, peg, P))    :- move(A, ring, C), at(A, peg, P).
terminated(at(A, center))    :- move(A, ring, C), at(A, center).

% grasp(A,ring,C): the jaws close on the ring.
initiated(closed_gripper(A)) :- grasp(A, ring, C).

% extract(A,ring,C): the ring leaves its peg (and stays in the hand).
terminated(placed(ring, C, peg, P)) :- extract(A, ring, C), placed(ring, C, peg, P).

% move(A,peg,P): the arm carries the ring it holds over peg P; it stays at the ring.
initiated(at(A, peg, P))     :- move(A, peg, P).
terminated(at(A, peg, Q))    :- move(A, peg, P), at(A, peg, Q), Q != P.
terminated(at(A, center))    :- move(A, peg, P), at(A, center).
% Over the peg of its own colour a ring is no longer reported reachable (as in the recordings);
% anywhere else on the arm's side it is.
terminated(reachable(A, ring, C)) :- move(A, peg, C), at(A, ring, C), reachable(A, ring, C).
initiated(reachable(A, ring, C))  :- move(A, peg, P), at(A, ring, C), P != C, not reachable(A, ring, C).

% move(A,center,C): A brings ring C to the centre and the other arm B comes to it there;
% the ring is now on B's side.
initiated(at(A, center))     :- move(A, center, C).
terminated(at(A, peg, P))    :- move(A, center, C), at(A, peg, P).
initiated(at(B, ring, C))    :- move(A, center, C), other(A, B).
terminated(at(B, ring, D))   :- move(A, center, C), other(A, B), at(B, ring, D), D != C.
terminated(at(B, peg, P))    :- move(A, center, C), other(A, B), at(B, peg, P).
terminated(at(B, center))    :- move(A, center, C), other(A, B), at(B, center).
terminated(reachable(A, ring, C)) :- move(A, center, C), reachable(A, ring, C).
initiated(reachable(B, ring, C))  :- move(A, center, C), other(A, B), not reachable(B, ring, C).

% release(A): the jaws open and the tip lets go of the ring.
terminated(closed_gripper(A)) :- release(A), closed_gripper(A).
terminated(at(A, ring, C))    :- release(A), at(A, ring, C).
% Released over a peg, a held ring drops onto it.
initiated(placed(ring, C, peg, P)) :- release(A), at(A, ring, C), closed_gripper(A), at(A, peg, P).
% Released away from a peg and not held by the other arm, it falls to the board: the other
% arm's tip, if it was at the ring, is no longer at it.
terminated(at(B, ring, C)) :- release(A), at(A, ring, C), not at(A, peg, _), other(A, B),
                              at(B, ring, C), not closed_gripper(B).
