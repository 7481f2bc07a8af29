% Learned task knowledge: preconditions, constraints and effects (wb offline).
% created: 2026-12-20T16:55:52Z by asp-task-workbench 0.1.0
% domain: blocks (asp/domain/blocks)
% data: asp/domain/blocks/recordings/traces/reverse_001, asp/domain/blocks/recordings/traces/reverse_002, asp/domain/blocks/recordings/traces/reverse_003, asp/domain/blocks/recordings/traces/tower_001, asp/domain/blocks/recordings/traces/tower_002, asp/domain/blocks/recordings/traces/tower_003, asp/domain/blocks/recordings/traces/two_towers_001, asp/domain/blocks/recordings/traces/two_towers_002, asp/domain/blocks/recordings/traces/two_towers_003
% phi: sem (accuracy 0.918 after matching clusters to kinds)
% engine: builtin
% bias: asp/domain/blocks/bias/move_block.las, asp/domain/blocks/bias/grasp.las, asp/domain/blocks/bias/lift.las, asp/domain/blocks/bias/move_over.las, asp/domain/blocks/bias/move_spot.las, asp/domain/blocks/bias/place.las, asp/domain/blocks/bias/release.las
% examples: other-label examples from the same group (motions: move_block, move_over)
% task move_block: optimal, cost 1507 (length 7, penalty 1500), 0.27 s, 42 examples, examples/blocks/runs/001-sem/move_block.las
% task grasp: optimal, cost 3 (length 3, penalty 0), 0.45 s, 99 examples, examples/blocks/runs/001-sem/grasp.las
% task lift: optimal, cost 1785 (length 3, penalty 1782), 0.60 s, 99 examples, examples/blocks/runs/001-sem/lift.las
% task move_over: optimal, cost 1179 (length 3, penalty 1176), 0.45 s, 42 examples, examples/blocks/runs/001-sem/move_over.las
% task move_spot: optimal, cost 0 (length 0, penalty 0), 0.21 s, 93 examples, examples/blocks/runs/001-sem/move_spot.las
% task place: optimal, cost 3 (length 3, penalty 0), 0.63 s, 99 examples, examples/blocks/runs/001-sem/place.las
% task release: optimal, cost 1777 (length 13, penalty 1764), 0.59 s, 99 examples, examples/blocks/runs/001-sem/release.las
% sha256 of the rules below: 33413c392bcbe69348abb3d62e7adc03d71cae78ce4036d36a3092f585a5a54a

% definitions (background of the bias: concepts over one state)
supported(B) :- on(B,X,Y).
covered(C) :- on(B,block,C).
clear(C) :- supported(C), not covered(C).
occupied(S) :- on(B,table,S).
holding(A,B) :- at(A,block,B), closed_gripper(A).
carrying(A) :- over(A,block,C).
carrying(A) :- over(A,spot,S).
% precondition of move_block: optimal, cost 1507
move(V1,block,V2) :- arm(V1), clear(V2), not closed_gripper(V1).
:- move(V1,block,V2), arm(V1), on(V2,table,V3).
% precondition of grasp: optimal, cost 3
grasp(V1,block,V2) :- at(V1,block,V2), not holding(V1,V2).
% precondition of lift: optimal, cost 1785
lift(V1,block,V2) :- on(V2,table,V3), holding(V1,V2).
% precondition of move_over: optimal, cost 1179
move(V1,over,V2) :- clear(V2), holding(V1,V3).
% precondition of move_spot: optimal, cost 0
% precondition of place: optimal, cost 3
place(V1,block,V2) :- over(V1,block,V3), holding(V1,V2).
% precondition of release: optimal, cost 1777
release(V1) :- closed_gripper(V1), on(V2,block,V3), not clear(V2).
release(V1) :- closed_gripper(V1), on(V2,table,V3), not covered(V2).
:- release(V1), carrying(V1).
:- release(V1), on(V2,table,V3), holding(V1,V2).
% effects (learned per action and fluent, workbench/pipeline/effect_tasks.py)
initiated(at(V1,block,V2)) :- move(V1,block,V2).  % move_block, share 1.00 of its transitions, 24 examples, cost 2
initiated(closed_gripper(V1)) :- grasp(V1,block,V2).  % grasp, share 1.00 of its transitions, 24 examples, cost 2
terminated(on(V1,block,V2)) :- covered(V2), lift(V3,block,V1).  % lift, share 0.50 of its transitions, 12 examples, cost 3
terminated(on(V1,table,V2)) :- occupied(V2), lift(V3,block,V1).  % lift, share 0.50 of its transitions, 12 examples, cost 3
initiated(over(V1,block,V2)) :- move(V1,over,V2).  % move_over, share 0.98 of its transitions, 18 examples, cost 2
terminated(over(V1,block,V2)) :- clear(V2), place(V1,block,V3).  % place, share 1.00 of its transitions, 18 examples, cost 3
initiated(on(V1,block,V2)) :- over(V3,block,V2), place(V4,block,V1).  % place, share 1.00 of its transitions, 18 examples, cost 3
terminated(at(V1,block,V2)) :- holding(V3,V2), release(V1).  % release, share 0.81 of its transitions, 15 examples, cost 3
terminated(closed_gripper(V1)) :- release(V1).  % release, share 0.97 of its transitions, 18 examples, cost 2
