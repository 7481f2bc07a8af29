% How a recorded segment's change grounds each action kind (docs: the domain folder format).
% Input per segment: actor(A), before(F) at its start, after(F) at the next segment's start, and
% `last` when there is no next segment.  ground(K, Action): the segment fits kind K as Action.

ground(move_block, move(A, block, B))  :- actor(A), after(at(A, block, B)), not before(at(A, block, B)).
ground(grasp, grasp(A, block, B))      :- actor(A), before(at(A, block, B)), not before(closed_gripper(A)),
                                          after(closed_gripper(A)).
ground(grasp, grasp(A, block, B))      :- actor(A), before(at(A, block, B)), not before(closed_gripper(A)), last.
ground(lift, lift(A, block, B))        :- actor(A), before(at(A, block, B)), before(on(B, X, Y)),
                                          not after(on(B, X, Y)), not last.
ground(move_over, move(A, over, C))    :- actor(A), after(over(A, block, C)), not before(over(A, block, C)).
ground(move_spot, move(A, spot, S))    :- actor(A), after(over(A, spot, S)), not before(over(A, spot, S)).
ground(place, place(A, block, B))      :- actor(A), before(at(A, block, B)), after(on(B, X, Y)),
                                          not before(on(B, X, Y)).
ground(release, release(A))            :- actor(A), before(closed_gripper(A)), not after(closed_gripper(A)),
                                          not last.
ground(release, release(A))            :- actor(A), before(closed_gripper(A)), last.
