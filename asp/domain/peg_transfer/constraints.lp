% Ground-truth constraints (paper, section 2.3): executions the preconditions alone would allow.

% No move to an occupied peg.
:- move(A, peg, P), placed(ring, C, peg, P).
% No move to a ring with a closed gripper.
:- move(A, ring, C), closed_gripper(A).
% A ring still on a peg must be extracted before it is carried to a peg or to the centre.
:- move(A, peg, P), at(A, ring, C), placed(ring, C, peg, Q).
:- move(A, center, C), placed(ring, C, peg, P).
% No handover to an arm whose gripper is closed.
:- move(A, center, C), other(A, B), closed_gripper(B).
% While both arms hold the ring, neither carries it away.
:- move(A, peg, P), at(A, ring, C), other(A, B), at(B, ring, C), closed_gripper(B).
:- move(A, center, C), other(A, B), at(B, ring, C), closed_gripper(B).
% A held ring is released only over a peg or once the other arm holds it.
:- release(A), at(A, ring, C), not at(A, peg, _), other(A, B), not closed_gripper(B).
:- release(A), at(A, ring, C), not at(A, peg, _), other(A, B), not at(B, ring, C).
