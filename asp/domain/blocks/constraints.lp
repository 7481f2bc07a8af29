% Ground-truth constraints: what the preconditions alone would allow but the task forbids.

% One block in the hand: no move to a block with a closed gripper.
:- move(A, block, B), closed_gripper(A).
% Only a clear block is grasped.
:- grasp(A, block, B), on(C, block, B).
% A block is carried only once it is lifted off its support.
:- move(A, over, C), at(A, block, B), on(B, X, Y).
:- move(A, spot, S), at(A, block, B), on(B, X, Y).
% Nothing is stacked on a block that is not clear.
:- move(A, over, C), on(D, block, C).
:- place(A, block, B), over(A, block, C), on(D, block, C).
% A table spot holds one block.
:- move(A, spot, S), on(D, table, S).
% A placed block is not placed again.
:- place(A, block, B), on(B, X, Y).
% A held block is released only once it stands on something (never in mid-air).
:- release(A), at(A, block, B), not on(B, _, _).
