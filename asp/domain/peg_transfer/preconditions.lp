% Ground-truth action preconditions X (paper, section 2.3), over ONE state.
% A rule `ACTION :- BODY.` says the action may be executed in a state where BODY holds; the planner
% and the evaluator make it a choice (aggregate preconditions, eq. agg_trans).  Use together with
% constraints.lp; ext_preconditions.lp is the same knowledge with the constraints folded in.

% Move to a ring on the arm's side that is not yet at the tip.
move(A, ring, C)   :- reachable(A, ring, C), not at(A, ring, C).

% Grasp the ring at the tip with an open gripper.
grasp(A, ring, C)  :- at(A, ring, C), not closed_gripper(A).

% Open a closed gripper.
release(A)         :- closed_gripper(A).

% Lift a held ring off the peg it sits on.
extract(A, ring, C) :- at(A, ring, C), closed_gripper(A), placed(ring, C, peg, P).

% Carry a held ring to the peg of its colour ...
move(A, peg, C)    :- at(A, ring, C), closed_gripper(A), reachable(A, peg, C), not at(A, peg, C).
% ... or to a grey peg, when the peg of its colour is taken.
move(A, peg, G)    :- at(A, ring, C), closed_gripper(A), reachable(A, peg, G), grey(G),
                      placed(ring, D, peg, C), not at(A, peg, G).

% Bring a held ring to the centre for handover when its peg is on the other side.
move(A, center, C) :- at(A, ring, C), closed_gripper(A), ring_color(C), not reachable(A, peg, C),
                      not at(A, center).
