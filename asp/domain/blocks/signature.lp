% Signature of the blocks domain: one arm stacks coloured cubes on a table with three spots.
% Sorts, fluents F and actions L (at most one action per time step).

arm(arm1).
block(red; green; blue; yellow).
spot(left; middle; right).

% Environmental fluents F.
fluent(at(A, block, B))     :- arm(A), block(B).        % the open or closed tip is at block B
fluent(over(A, block, C))   :- arm(A), block(C).        % the arm carries its block over block C
fluent(over(A, spot, S))    :- arm(A), spot(S).         % ... or over table spot S
fluent(closed_gripper(A))   :- arm(A).
fluent(on(B, block, C))     :- block(B), block(C), B != C.
fluent(on(B, table, S))     :- block(B), spot(S).
% The task: block B is to stand on block C (towers in a given order). Stated by each scenario,
% never changed by an action, so it travels with the state through planning and execution.
fluent(goal_on(B, C))       :- block(B), block(C), B != C.

% Actions L.
action(move(A, block, B))   :- arm(A), block(B).        % bring the tip to block B
action(grasp(A, block, B))  :- arm(A), block(B).        % close the jaws on it
action(lift(A, block, B))   :- arm(A), block(B).        % lift it off what it stands on
action(move(A, over, C))    :- arm(A), block(C).        % carry it over block C
action(move(A, spot, S))    :- arm(A), spot(S).         % carry it over table spot S
action(place(A, block, B))  :- arm(A), block(B).        % lower it onto what it is over
action(release(A))          :- arm(A).                  % open the jaws
