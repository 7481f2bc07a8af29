% Learned task knowledge: preconditions, constraints and effects (wb offline).
% created: 2026-12-20T19:19:26Z by asp-task-workbench 0.1.0
% domain: peg_transfer (asp/domain/peg_transfer)
% data: ../shared/data/dvrk_peg_transfer/traces/blue_red, ../shared/data/dvrk_peg_transfer/traces/fail_test, ../shared/data/dvrk_peg_transfer/traces/full
% phi: sem (accuracy 0.899 after matching clusters to kinds)
% engine: builtin
% bias: asp/domain/peg_transfer/bias/release.las, asp/domain/peg_transfer/bias/grasp.las, asp/domain/peg_transfer/bias/move_ring.las, asp/domain/peg_transfer/bias/move_peg.las, asp/domain/peg_transfer/bias/extract.las, asp/domain/peg_transfer/bias/move_center.las
% examples: other-label examples from the same group (motions: move_center, move_peg, move_ring); noise filter: fitting
% task release: optimal, cost 104 (length 13, penalty 91), 0.67 s, 41 examples, examples/refinement/runs/002-sem/release.las
% task grasp: optimal, cost 3 (length 3, penalty 0), 0.82 s, 41 examples, examples/refinement/runs/002-sem/grasp.las
% task move_ring: optimal, cost 389 (length 11, penalty 378), 0.70 s, 22 examples, examples/refinement/runs/002-sem/move_ring.las
% task move_peg: optimal, cost 94 (length 3, penalty 91), 0.51 s, 23 examples, examples/refinement/runs/002-sem/move_peg.las
% task extract: optimal, cost 10 (length 10, penalty 0), 0.95 s, 41 examples, examples/refinement/runs/002-sem/extract.las
% task move_center: optimal, cost 6 (length 6, penalty 0), 0.53 s, 23 examples, examples/refinement/runs/002-sem/move_center.las
% sha256 of the rules below: 2c9ff8aa9c8adaab8b380933e727008c40317a11cf78c98889dff311607e289b

% definitions (background of the bias: concepts over one state)
occupied(P) :- placed(ring,C,peg,P).
on_peg(C) :- placed(ring,C,peg,P).
over_peg(A) :- at(A,peg,P).
other_closed(A) :- other(A,B), closed_gripper(B).
other_holds(A,C) :- other(A,B), at(B,ring,C), closed_gripper(B).
% precondition of release: optimal, cost 104
release(V1) :- closed_gripper(V1).
:- release(V1), at(V1,center), not other_closed(V1).
:- release(V1), at(V1,ring,V2), on_peg(V2), not over_peg(V1).
:- release(V1), reachable(V1,ring,V2), reachable(V1,peg,V2), other_closed(V1).
% precondition of grasp: optimal, cost 3
grasp(V1,ring,V2) :- at(V1,ring,V2), not closed_gripper(V1).
% precondition of move_ring: optimal, cost 389
move(V1,ring,V2) :- reachable(V1,ring,V2), on_peg(V2), not occupied(V2).
move(V1,ring,V2) :- reachable(V3,ring,V2), over_peg(V1), not on_peg(V2).
:- move(V1,ring,V2), reachable(V1,ring,V2), other_closed(V3).
% precondition of move_peg: optimal, cost 94
move(V1,peg,V2) :- at(V1,ring,V2), reachable(V1,peg,V2).
% precondition of extract: optimal, cost 10
extract(V1,ring,V2) :- closed_gripper(V1), on_peg(V2), other_holds(V3,V2).
:- extract(V1,ring,V2), over_peg(V1), other_holds(V3,V2).
:- extract(V1,ring,V2), other_holds(V1,V2), not at(V1,center).
% precondition of move_center: optimal, cost 6
move(V1,center,V2) :- reachable(V1,ring,V2), other_holds(V3,V2), not over_peg(V3).
:- move(V1,center,V2), reachable(V1,peg,V2).
% effects (learned per action and fluent, workbench/pipeline/effect_tasks.py)
terminated(at(V1,ring,V2)) :- reachable(V1,peg,V2), release(V1).  % release, share 0.38 of its transitions, 7 examples, cost 3
initiated(placed(ring,V1,peg,V2)) :- at(V3,peg,V2), other_holds(V4,V1), release(V3).  % release, share 0.27 of its transitions, 5 examples, cost 4
terminated(closed_gripper(V1)) :- release(V1).  % release, share 0.91 of its transitions, 17 examples, cost 2
initiated(closed_gripper(V1)) :- grasp(V1,ring,V2).  % grasp, share 0.93 of its transitions, 15 examples, cost 2
initiated(at(V1,ring,V2)) :- move(V1,ring,V2).  % move_ring, share 0.95 of its transitions, 10 examples, cost 2
terminated(at(V1,peg,V2)) :- reachable(V3,peg,V2), move(V1,ring,V4).  % move_ring, share 0.57 of its transitions, 6 examples, cost 3
initiated(at(V1,center)) :- closed_gripper(V1), move(V2,ring,V3).  % move_ring, share 0.09 of its transitions, 1 example, cost 3
terminated(at(V1,center)) :- move(V1,ring,V2).  % move_ring, share 0.09 of its transitions, 1 example, cost 2
terminated(placed(ring,V1,peg,V2)) :- on_peg(V3), placed(ring,V2,peg,V1), move(V4,ring,V3).  % move_ring, share 0.38 of its transitions, 4 examples, cost 99
initiated(reachable(V1,ring,V2)) :- move(V1,ring,V2).  % move_ring, share 0.19 of its transitions, 2 examples, cost 6
initiated(reachable(V1,ring,V2)) :- placed(ring,V3,peg,V2), move(V1,ring,V4), not on_peg(V4).  % move_ring, share 0.19 of its transitions, 2 examples, cost 6
terminated(reachable(V1,ring,V2)) :- other(V3,V1), move(V3,ring,V2).  % move_ring, share 0.09 of its transitions, 1 example, cost 3
terminated(at(V1,ring,V2)) :- other(V3,V1), move(V3,peg,V2).  % move_peg, share 0.42 of its transitions, 4 examples, cost 3
initiated(at(V1,peg,V2)) :- move(V1,peg,V2).  % move_peg, share 0.94 of its transitions, 9 examples, cost 2
initiated(placed(ring,V1,peg,V2)) :- placed(ring,V3,peg,V1), move(V4,peg,V2), not occupied(V3).  % move_peg, share 0.20 of its transitions, 2 examples, cost 96
terminated(placed(ring,V1,peg,V2)) :- placed(ring,V2,peg,V1), move(V3,peg,V4).  % move_peg, share 0.31 of its transitions, 3 examples, cost 3
terminated(reachable(V1,ring,V2)) :- placed(ring,V3,peg,V4), move(V1,peg,V2).  % move_peg, share 0.74 of its transitions, 7 examples, cost 11
terminated(reachable(V1,ring,V2)) :- other(V3,V4), move(V1,peg,V2), not at(V4,ring,V2).  % move_peg, share 0.74 of its transitions, 7 examples, cost 11
terminated(reachable(V1,ring,V2)) :- placed(ring,V3,peg,V2), move(V1,peg,V4), not grey(V4).  % move_peg, share 0.74 of its transitions, 7 examples, cost 11
initiated(placed(ring,V1,peg,V2)) :- placed(ring,V3,peg,V1), extract(V4,ring,V2), not at(V4,ring,V3).  % extract, share 0.10 of its transitions, 1 example, cost 4
terminated(placed(ring,V1,peg,V2)) :- placed(ring,V3,peg,V2), extract(V4,ring,V1).  % extract, share 0.91 of its transitions, 9 examples, cost 3
terminated(closed_gripper(V1)) :- extract(V1,ring,V2), not reachable(V1,ring,V2).  % extract, share 0.10 of its transitions, 1 example, cost 3
initiated(at(V1,ring,V2)) :- other(V3,V1), move(V4,center,V2).  % move_center, share 0.93 of its transitions, 3 examples, cost 3
initiated(at(V1,center)) :- move(V1,center,V2).  % move_center, share 0.93 of its transitions, 3 examples, cost 2
terminated(at(V1,center)) :- other(V2,V1), move(V3,center,V4).  % move_center, share 0.62 of its transitions, 2 examples, cost 3
initiated(reachable(V1,ring,V2)) :- other(V3,V1), move(V3,center,V2).  % move_center, share 0.93 of its transitions, 3 examples, cost 3
terminated(reachable(V1,ring,V2)) :- move(V1,center,V2).  % move_center, share 0.93 of its transitions, 3 examples, cost 2
