% Physically legal states of the blocks domain: random evaluation contexts (solved with random
% seeds) and the check of a given state.  Every answer set is one legal state, shown as its fluents.

% Which blocks are in the scene (at least one).
{ present(B) : block(B) }.
:- not present(_).

% Each present block stands on a table spot, on another block, or is lifted (in the hand).
1 { base(B, S) : spot(S); stacked(B, C) : present(C), C != B; lifted(B) } 1 :- present(B).
:- base(B, S), base(D, S), B < D.                     % a spot holds one block
:- stacked(B, C), stacked(D, C), B < D.               % a block carries one block
% Towers stand on the table: no block stands on a lifted block, no cycles.
grounded(B) :- base(B, S).
grounded(B) :- stacked(B, C), grounded(C).
:- stacked(B, C), not grounded(B).
covered(C)  :- stacked(B, C).

% The arm is open, closed with nothing in it, or holds a block.
1 { open(A); closed_empty(A); grip(A, B) : present(B) } 1 :- arm(A).
:- lifted(B), not grip(_, B).                         % a lifted block is in the hand
:- grip(A, B), covered(B).                            % only a clear block is held
% A lifted block is carried over nothing, over a clear block, or over a free spot; a block still
% standing on its support (grasped, not yet lifted, or just placed) has the arm over nothing.
1 { in_air(A); above_block(A, C) : present(C), C != B; above_spot(A, S) : spot(S) } 1
    :- grip(A, B), lifted(B).
:- above_block(A, C), covered(C).                     % nothing is stacked on a covered block
:- above_spot(A, S), base(_, S).                      % nor on an occupied spot
% An open tip is at no block or at a block that stands somewhere.
{ tip_at(A, B) : present(B), not lifted(B) } 1 :- open(A).

% The task: towers in a given order over the present blocks.
{ goal_on(B, C) : present(B), present(C), B != C }.
:- goal_on(B, C), goal_on(B, D), C < D.               % a block is to stand on one block
:- goal_on(B, C), goal_on(D, C), B < D.               % and to carry one block
goal_below(B, C) :- goal_on(B, C).
goal_below(B, D) :- goal_on(B, C), goal_below(C, D).
:- goal_below(B, B).                                  % towers, not cycles

% Fluents.
on(B, table, S)   :- base(B, S).
on(B, block, C)   :- stacked(B, C).
at(A, block, B)   :- grip(A, B).
at(A, block, B)   :- tip_at(A, B).
closed_gripper(A) :- grip(A, B).
closed_gripper(A) :- closed_empty(A).
over(A, block, C) :- above_block(A, C).
over(A, spot, S)  :- above_spot(A, S).

#show.
#show on/3.
#show at/3.
#show over/3.
#show closed_gripper/1.
#show goal_on/2.
