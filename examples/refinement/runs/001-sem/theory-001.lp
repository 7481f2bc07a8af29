% Learned task knowledge: preconditions, constraints and effects (wb offline).
% created: 2026-12-20T13:39:16Z by asp-task-workbench 0.1.0
% domain: peg_transfer (asp/domain/peg_transfer)
% data: ../shared/data/dvrk_peg_transfer/traces/blue_red, ../shared/data/dvrk_peg_transfer/traces/fail_test, ../shared/data/dvrk_peg_transfer/traces/full
% phi: sem (accuracy 0.899 after matching clusters to kinds)
% engine: builtin
% bias: asp/domain/peg_transfer/bias/release.las, asp/domain/peg_transfer/bias/grasp.las, asp/domain/peg_transfer/bias/move_ring.las, asp/domain/peg_transfer/bias/move_peg.las, asp/domain/peg_transfer/bias/extract.las, asp/domain/peg_transfer/bias/move_center.las
% examples: other-label examples from the same group (motions: move_center, move_peg, move_ring)
% task release: optimal, cost 7 (length 7, penalty 0), 1.25 s, 22 examples, examples/refinement/runs/001-sem/release.las
% task grasp: optimal, cost 3 (length 3, penalty 0), 1.57 s, 22 examples, examples/refinement/runs/001-sem/grasp.las
% task move_ring: optimal, cost 296 (length 10, penalty 286), 1.66 s, 15 examples, examples/refinement/runs/001-sem/move_ring.las
% task move_peg: optimal, cost 3 (length 3, penalty 0), 2.14 s, 16 examples, examples/refinement/runs/001-sem/move_peg.las
% task extract: optimal, cost 6 (length 6, penalty 0), 2.62 s, 22 examples, examples/refinement/runs/001-sem/extract.las
% task move_center: optimal, cost 4 (length 4, penalty 0), 1.89 s, 16 examples, examples/refinement/runs/001-sem/move_center.las
% sha256 of the rules below: ef1cce42b9182f05b94679bf3b455f231dd6e6dceea1d9290cf8f9f0d0894c06

% definitions (background of the bias: concepts over one state)
occupied(P) :- placed(ring,C,peg,P).
on_peg(C) :- placed(ring,C,peg,P).
over_peg(A) :- at(A,peg,P).
other_closed(A) :- other(A,B), closed_gripper(B).
other_holds(A,C) :- other(A,B), at(B,ring,C), closed_gripper(B).
% precondition of release: optimal, cost 7
release(V1) :- over_peg(V1), not other_closed(V1).
release(V1) :- closed_gripper(V1), other_holds(V1,V2), not reachable(V1,peg,V2).
% precondition of grasp: optimal, cost 3
grasp(V1,ring,V2) :- at(V1,ring,V2), not closed_gripper(V1).
% precondition of move_ring: optimal, cost 296
move(V1,ring,V2) :- reachable(V1,ring,V2), not occupied(V2).
:- move(V1,ring,V2), reachable(V1,ring,V2), other_closed(V3).
:- move(V1,ring,V2), reachable(V1,ring,V2), not on_peg(V2), not over_peg(V1).
% precondition of move_peg: optimal, cost 3
move(V1,peg,V2) :- at(V1,ring,V2), reachable(V1,peg,V2).
% precondition of extract: optimal, cost 6
extract(V1,ring,V2) :- reachable(V1,ring,V2), other_holds(V3,V2), not over_peg(V1).
:- extract(V1,ring,V2), other_holds(V1,V2).
% precondition of move_center: optimal, cost 4
move(V1,center,V2) :- reachable(V1,ring,V2), other_holds(V3,V2), not reachable(V1,peg,V2).
% effects (learned per action and fluent, workbench/pipeline/effect_tasks.py)
terminated(at(V1,ring,V2)) :- reachable(V1,peg,V2), release(V1).  % release, share 0.69 of its transitions, 6 examples, cost 3
initiated(placed(ring,V1,peg,V2)) :- at(V3,peg,V2), other_holds(V4,V1), release(V3).  % release, share 0.58 of its transitions, 5 examples, cost 4
terminated(closed_gripper(V1)) :- release(V1).  % release, share 0.92 of its transitions, 8 examples, cost 2
initiated(closed_gripper(V1)) :- grasp(V1,ring,V2).  % grasp, share 0.93 of its transitions, 7 examples, cost 2
initiated(at(V1,ring,V2)) :- move(V1,ring,V2).  % move_ring, share 0.96 of its transitions, 8 examples, cost 2
terminated(at(V1,peg,V2)) :- placed(ring,V3,peg,V2), move(V1,ring,V4).  % move_ring, share 0.60 of its transitions, 5 examples, cost 3
terminated(placed(ring,V1,peg,V2)) :- on_peg(V3), placed(ring,V2,peg,V1), move(V4,ring,V3).  % move_ring, share 0.36 of its transitions, 3 examples, cost 99
initiated(reachable(V1,ring,V2)) :- placed(ring,V3,peg,V2), move(V1,ring,V4), not on_peg(V4).  % move_ring, share 0.12 of its transitions, 1 example, cost 4
terminated(at(V1,ring,V2)) :- other(V3,V1), move(V3,peg,V2).  % move_peg, share 0.48 of its transitions, 3 examples, cost 3
initiated(at(V1,peg,V2)) :- move(V1,peg,V2).  % move_peg, share 0.95 of its transitions, 6 examples, cost 2
terminated(placed(ring,V1,peg,V2)) :- placed(ring,V2,peg,V1), move(V3,peg,V4).  % move_peg, share 0.16 of its transitions, 1 example, cost 3
terminated(reachable(V1,ring,V2)) :- move(V1,peg,V2).  % move_peg, share 0.95 of its transitions, 6 examples, cost 5
terminated(reachable(V1,ring,V2)) :- placed(ring,V3,peg,V2), move(V1,peg,V4).  % move_peg, share 0.95 of its transitions, 6 examples, cost 5
terminated(placed(ring,V1,peg,V2)) :- placed(ring,V3,peg,V2), extract(V4,ring,V1).  % extract, share 0.92 of its transitions, 7 examples, cost 3
initiated(at(V1,ring,V2)) :- other(V3,V1), move(V4,center,V2).  % move_center, share 0.95 of its transitions, 1 example, cost 3
initiated(at(V1,center)) :- move(V1,center,V2).  % move_center, share 0.95 of its transitions, 1 example, cost 2
terminated(at(V1,center)) :- other(V2,V1), move(V3,center,V4).  % move_center, share 0.95 of its transitions, 1 example, cost 3
initiated(reachable(V1,ring,V2)) :- other(V3,V1), move(V3,center,V2).  % move_center, share 0.95 of its transitions, 1 example, cost 3
terminated(reachable(V1,ring,V2)) :- move(V1,center,V2).  % move_center, share 0.95 of its transitions, 1 example, cost 2
