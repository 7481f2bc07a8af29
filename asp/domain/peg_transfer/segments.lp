% How a recorded segment's change grounds each action kind of peg transfer (docs/domains.md).
% Input per segment: actor(A) for each arm the kinematics names, before(F) for the fluents at its
% start, after(F) for those at the next segment's start, and last when there is none (no after/1).
% ground(K, Action): the segment fits kind K with the ground action Action.

% release: the jaws open (closed_gripper(A) terminated); last segment: the gripper is closed.
ground(release, release(A)) :- actor(A), before(closed_gripper(A)), not after(closed_gripper(A)), not last.
ground(release, release(A)) :- actor(A), before(closed_gripper(A)), last.

% grasp: the jaws close (last segment: they are open) at a ring the arm is at, at the start or else at the end.
closing(A) :- actor(A), not before(closed_gripper(A)), after(closed_gripper(A)).
closing(A) :- actor(A), not before(closed_gripper(A)), last.
at_a_ring(A) :- actor(A), before(at(A,ring,_)).
ground(grasp, grasp(A,ring,C)) :- closing(A), before(at(A,ring,C)).
ground(grasp, grasp(A,ring,C)) :- closing(A), not at_a_ring(A), after(at(A,ring,C)).

% move_ring: the tip reaches a ring (at(A,ring,C) initiated).
ground(move_ring, move(A,ring,C)) :- actor(A), after(at(A,ring,C)), not before(at(A,ring,C)).

% move_peg: the tip reaches a peg (at(A,peg,P) initiated).
ground(move_peg, move(A,peg,P)) :- actor(A), after(at(A,peg,P)), not before(at(A,peg,P)).

% extract: the ring the arm is at stops being on a peg (placed(ring,C,peg,P) terminated).
ground(extract, extract(A,ring,C)) :- actor(A), before(at(A,ring,C)), before(placed(ring,C,peg,P)),
                                      not after(placed(ring,C,peg,P)), not last.

% move_center: the tip reaches the centre (at(A,center) initiated) with the ring it is at.
ground(move_center, move(A,center,C)) :- actor(A), after(at(A,center)), not before(at(A,center)),
                                         before(at(A,ring,C)).
