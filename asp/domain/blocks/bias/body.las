% Body language of every blocks precondition task, read together with <kind>.las.
% Every space rule h :- b. is a candidate precondition and, read as :- h, b., a candidate
% constraint (the planner's semantics, docs/learner.md).
#modeb(1, arm(var(arm))).
#modeb(1, spot(var(spot))).
#modeb(1, at(var(arm),block,var(block))).
#modeb(1, over(var(arm),block,var(block))).
#modeb(1, over(var(arm),spot,var(spot))).
#modeb(1, closed_gripper(var(arm))).
#modeb(1, on(var(block),block,var(block))).
#modeb(1, on(var(block),table,var(spot))).
% The concepts of definitions.lp.
#modeb(1, supported(var(block))).
#modeb(1, covered(var(block))).
#modeb(1, clear(var(block))).
#modeb(1, occupied(var(spot))).
#modeb(1, holding(var(arm),var(block))).
#modeb(1, carrying(var(arm))).
#maxv(3).
#max_penalty(40).
