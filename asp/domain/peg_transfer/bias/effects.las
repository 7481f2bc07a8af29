% Heads of the effect tasks (wb offline): initiated_F / terminated_F stand for initiated(F) /
% terminated(F), one task per action kind and head (workbench/pipeline/effect_tasks.py). The body
% language is body.las plus the declarations below and the action itself (required, positive).
#modeh(initiated_at(var(arm),ring,var(color))).
#modeh(terminated_at(var(arm),ring,var(color))).
#modeh(initiated_at(var(arm),peg,var(color))).
#modeh(terminated_at(var(arm),peg,var(color))).
#modeh(initiated_at(var(arm),center)).
#modeh(terminated_at(var(arm),center)).
#modeh(initiated_placed(ring,var(color),peg,var(color))).
#modeh(terminated_placed(ring,var(color),peg,var(color))).
#modeh(initiated_closed_gripper(var(arm))).
#modeh(terminated_closed_gripper(var(arm))).
#modeh(initiated_reachable(var(arm),ring,var(color))).
#modeh(terminated_reachable(var(arm),ring,var(color))).
#modeh(initiated_reachable(var(arm),peg,var(color))).
#modeh(terminated_reachable(var(arm),peg,var(color))).
#modeb(1, other(var(arm),var(arm)), (positive)).
#modeb(1, placed(ring,var(color),peg,var(color))).
