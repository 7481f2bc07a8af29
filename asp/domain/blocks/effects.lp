% Ground-truth effects E: initiating and terminating conditions of every fluent, over one state
% and the action executed in it.  Terminations are stated only for fluents that hold, so the
% effects of an action are exactly the changes it makes (what the offline learner observes).

% move(A,block,B): the tip reaches block B and leaves wherever it was.
initiated(at(A, block, B))    :- move(A, block, B).
terminated(at(A, block, D))   :- move(A, block, B), at(A, block, D), D != B.
terminated(over(A, block, C)) :- move(A, block, B), over(A, block, C).
terminated(over(A, spot, S))  :- move(A, block, B), over(A, spot, S).

% grasp(A,block,B): the jaws close on the block.
initiated(closed_gripper(A))  :- grasp(A, block, B).

% lift(A,block,B): the block leaves what it stood on (and stays in the hand).
terminated(on(B, block, C))   :- lift(A, block, B), on(B, block, C).
terminated(on(B, table, S))   :- lift(A, block, B), on(B, table, S).

% move(A,over,C): the arm carries its block over block C; the tip stays at the block it holds.
initiated(over(A, block, C))  :- move(A, over, C).
terminated(over(A, block, D)) :- move(A, over, C), over(A, block, D), D != C.
terminated(over(A, spot, S))  :- move(A, over, C), over(A, spot, S).

% move(A,spot,S): the same over table spot S.
initiated(over(A, spot, S))   :- move(A, spot, S).
terminated(over(A, spot, T))  :- move(A, spot, S), over(A, spot, T), T != S.
terminated(over(A, block, C)) :- move(A, spot, S), over(A, block, C).

% place(A,block,B): the block comes to stand on what the arm was over; the arm is at it, no
% longer over anything.
initiated(on(B, block, C))    :- place(A, block, B), over(A, block, C).
initiated(on(B, table, S))    :- place(A, block, B), over(A, spot, S).
terminated(over(A, block, C)) :- place(A, block, B), over(A, block, C).
terminated(over(A, spot, S))  :- place(A, block, B), over(A, spot, S).

% release(A): the jaws open and the tip lets go of the block.
terminated(closed_gripper(A)) :- release(A), closed_gripper(A).
terminated(at(A, block, B))   :- release(A), at(A, block, B).
terminated(over(A, block, C)) :- release(A), over(A, block, C).
terminated(over(A, spot, S))  :- release(A), over(A, spot, S).
