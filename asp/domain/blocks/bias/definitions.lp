% Concepts over one state that learned rules may use (also negated): background of every
% precondition task, and copied into every learned theory. The domain's static facts (arm/1,
% block/1, spot/1) are added to the tasks by wb offline from the signature.

% Block B stands on a block or on the table (it is not lifted).
supported(B)  :- on(B, X, Y).
% Some block stands on block C.
covered(C)    :- on(B, block, C).
% Block C stands somewhere and nothing stands on it.
clear(C)      :- supported(C), not covered(C).
% Some block stands on table spot S.
occupied(S)   :- on(B, table, S).
% Arm A holds block B (at it, gripper closed).
holding(A, B) :- at(A, block, B), closed_gripper(A).
% Arm A carries its block over something.
carrying(A)   :- over(A, block, C).
carrying(A)   :- over(A, spot, S).
