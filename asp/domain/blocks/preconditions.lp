% Ground-truth action preconditions X, over ONE state: `ACTION :- BODY.` (the planner makes each
% a choice); constraints.lp forbids what these alone would allow.

% Bring the tip to a block that stands somewhere and is not yet at the tip.
move(A, block, B)  :- arm(A), on(B, X, Y), not at(A, block, B).

% Close an open gripper on the block at the tip.
grasp(A, block, B) :- at(A, block, B), not closed_gripper(A).

% Lift a grasped block off what it stands on.
lift(A, block, B)  :- at(A, block, B), closed_gripper(A), on(B, X, Y).

% Carry the held block over another block that stands somewhere ...
move(A, over, C)   :- at(A, block, B), closed_gripper(A), on(C, X, Y), not over(A, block, C).
% ... or over a table spot.
move(A, spot, S)   :- at(A, block, B), closed_gripper(A), spot(S), not over(A, spot, S).

% Lower the held block onto the block or spot the arm is over.
place(A, block, B) :- at(A, block, B), closed_gripper(A), over(A, block, C).
place(A, block, B) :- at(A, block, B), closed_gripper(A), over(A, spot, S).

% Open a closed gripper.
release(A)         :- closed_gripper(A).
