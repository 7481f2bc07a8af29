% The language of the reference grasp task (../shared/data/ilasp_reference/grasp.las) as mode
% declarations: the reference space uses these seven atom shapes, each at most once per rule,
% positive or negated, with at most 4 variables of the types robot and color.
#modeh(action0(var(robot))).
#modeb(1, closed_gripper(var(robot))).
#modeb(1, at(var(robot), center)).
#modeb(1, at(var(robot), ring, var(color))).
#modeb(1, at(var(robot), peg, var(color))).
#modeb(1, reachable(var(robot), ring, var(color))).
#modeb(1, reachable(var(robot), peg, var(color))).
#modeb(1, placed(ring, var(color), peg, var(color))).
#maxv(4).
