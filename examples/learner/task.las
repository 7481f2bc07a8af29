% A tiny grasping task in the style of the paper's: when may a robot grasp the ring?
% ex4 is a noisy example (penalty 2): the optimal hypothesis gives it up. See README.md.
#modeh(action(var(robot))).
#modeb(1, at(var(robot), ring, var(color))).
#modeb(1, closed_gripper(var(robot))).
#modeb(1, reachable(var(robot), ring, var(color))).
#maxv(3).

#pos(ex1, {action(psm1)}, {action(psm2)}, {at(psm1,ring,red). reachable(psm1,ring,red). reachable(psm2,ring,blue).}).
#pos(ex2, {}, {action(_)}, {at(psm1,ring,red). closed_gripper(psm1). reachable(psm1,ring,red).}).
#pos(ex3, {action(psm2)}, {action(psm1)}, {at(psm2,ring,blue). reachable(psm2,ring,blue). reachable(psm1,ring,red).}).
#pos(ex4@2, {}, {action(_)}, {at(psm2,ring,blue). reachable(psm2,ring,blue).}).
