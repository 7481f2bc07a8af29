% Concepts over one state that learned rules may use (also negated): background of every
% precondition task, and copied into every learned theory. The domain's static facts (other/2,
% grey/1, ...) are added to the tasks by wb offline from the signature.

% Some ring sits on peg P.
occupied(P)      :- placed(ring, C, peg, P).
% Ring C sits on some peg.
on_peg(C)        :- placed(ring, C, peg, P).
% Arm A is over some peg.
over_peg(A)      :- at(A, peg, P).
% The other arm's gripper is closed.
other_closed(A)  :- other(A, B), closed_gripper(B).
% The other arm holds ring C (at it, gripper closed).
other_holds(A, C) :- other(A, B), at(B, ring, C), closed_gripper(B).
