% The ground-truth preconditions with the constraints folded in (eq. ext_pre): each negated
% constraint body becomes negative literals.  A negated conjunction (the other arm holds the ring:
% at(B,ring,C) and closed_gripper(B)) becomes two rules, one per negated conjunct.
% Feasible actions are the same as with preconditions.lp + constraints.lp (tested).

move(A, ring, C)    :- reachable(A, ring, C), not at(A, ring, C), not closed_gripper(A).

grasp(A, ring, C)   :- at(A, ring, C), not closed_gripper(A).

release(A)          :- closed_gripper(A), not at(A, ring, _).
release(A)          :- closed_gripper(A), at(A, ring, C), at(A, peg, P).
release(A)          :- closed_gripper(A), at(A, ring, C), other(A, B), closed_gripper(B), at(B, ring, C).

extract(A, ring, C) :- at(A, ring, C), closed_gripper(A), placed(ring, C, peg, P).

move(A, peg, C)     :- at(A, ring, C), closed_gripper(A), reachable(A, peg, C), not at(A, peg, C),
                       not placed(ring, _, peg, C), not placed(ring, C, peg, _),
                       other(A, B), not closed_gripper(B).
move(A, peg, C)     :- at(A, ring, C), closed_gripper(A), reachable(A, peg, C), not at(A, peg, C),
                       not placed(ring, _, peg, C), not placed(ring, C, peg, _),
                       other(A, B), not at(B, ring, C).
move(A, peg, G)     :- at(A, ring, C), closed_gripper(A), reachable(A, peg, G), grey(G),
                       placed(ring, D, peg, C), not at(A, peg, G),
                       not placed(ring, _, peg, G), not placed(ring, C, peg, _),
                       other(A, B), not closed_gripper(B).
move(A, peg, G)     :- at(A, ring, C), closed_gripper(A), reachable(A, peg, G), grey(G),
                       placed(ring, D, peg, C), not at(A, peg, G),
                       not placed(ring, _, peg, G), not placed(ring, C, peg, _),
                       other(A, B), not at(B, ring, C).

move(A, center, C)  :- at(A, ring, C), closed_gripper(A), ring_color(C), not reachable(A, peg, C),
                       not at(A, center), not placed(ring, C, peg, _),
                       other(A, B), not closed_gripper(B).
