% Heads of the effect tasks (wb offline): initiated_F / terminated_F stand for initiated(F) /
% terminated(F), one task per action kind and head (workbench/pipeline/effect_tasks.py). The body
% language is body.las plus the declarations below and the action itself (required, positive).
% goal_on/2 is the task, which no action changes: it has no effect heads.
#modeh(initiated_at(var(arm),block,var(block))).
#modeh(terminated_at(var(arm),block,var(block))).
#modeh(initiated_over(var(arm),block,var(block))).
#modeh(terminated_over(var(arm),block,var(block))).
#modeh(initiated_over(var(arm),spot,var(spot))).
#modeh(terminated_over(var(arm),spot,var(spot))).
#modeh(initiated_closed_gripper(var(arm))).
#modeh(terminated_closed_gripper(var(arm))).
#modeh(initiated_on(var(block),block,var(block))).
#modeh(terminated_on(var(block),block,var(block))).
#modeh(initiated_on(var(block),table,var(spot))).
#modeh(terminated_on(var(block),table,var(spot))).
