% Goal, over one state: every block stands on the block the task wants it on (goal_on/2, stated
% by the scenario as part of the state) and the hand holds no block.

unmet(B, C) :- goal_on(B, C), not on(B, block, C).
held(B)     :- at(A, block, B), closed_gripper(A).
goal        :- not unmet(_, _), not held(_).
