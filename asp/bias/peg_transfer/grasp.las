% Language bias of the precondition of grasp (peg transfer), read by `wb offline`.
% One type for ring colours and pegs: a peg is named by a colour (or white1..white4), and the
% preconditions relate a ring to the peg of its colour (at(A,ring,C), reachable(A,peg,C)).
#modeh(grasp(var(arm),ring,var(color))).
#modeb(1, at(var(arm),ring,var(color))).
#modeb(1, at(var(arm),peg,var(color))).
#modeb(1, at(var(arm),center)).
#modeb(1, closed_gripper(var(arm))).
#modeb(1, placed(ring,var(color),peg,var(color))).
#modeb(1, reachable(var(arm),ring,var(color))).
#modeb(1, reachable(var(arm),peg,var(color))).
#maxv(4).
