% Body language of every peg-transfer precondition task, read together with <kind>.las.
% Every space rule h :- b. is a candidate precondition and, read as :- h, b., a candidate
% constraint (the planner's semantics, docs/learner.md). One type for ring colours and pegs: a peg
% is named by a colour (or white1..white4), and rules relate a ring to the peg of its colour.
#modeb(1, at(var(arm),ring,var(color))).
#modeb(1, at(var(arm),peg,var(color))).
#modeb(1, at(var(arm),center)).
#modeb(1, closed_gripper(var(arm))).
#modeb(1, reachable(var(arm),ring,var(color))).
#modeb(1, reachable(var(arm),peg,var(color))).
#modeb(1, grey(var(color))).
% The concepts of definitions.lp.
#modeb(1, occupied(var(color))).
#modeb(1, on_peg(var(color))).
#modeb(1, over_peg(var(arm))).
#modeb(1, other_closed(var(arm))).
#modeb(1, other_holds(var(arm),var(color))).
#maxv(3).
% Preconditions and constraints of one action together (the ground truth's move_peg needs 21).
#max_penalty(40).
