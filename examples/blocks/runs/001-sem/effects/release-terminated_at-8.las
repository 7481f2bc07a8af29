arm(arm1). block(blue). block(green). block(red). block(yellow). spot(left). spot(middle). spot(right).
% Concepts over one state that learned rules may use (also negated): background of every
% precondition task, and copied into every learned theory. The domain's static facts (arm/1,
% block/1, spot/1) are added to the tasks by wb offline from the signature.

% Block B stands on a block or on the table (it is not lifted).
supported(B)  :- on(B, X, Y).
% Some block stands on block C.
covered(C)    :- on(B, block, C).
% Block C stands somewhere and nothing stands on it.
clear(C)      :- supported(C), not covered(C).
% Some block stands on table spot S.
occupied(S)   :- on(B, table, S).
% Arm A holds block B (at it, gripper closed).
holding(A, B) :- at(A, block, B), closed_gripper(A).
% Arm A carries its block over something.
carrying(A)   :- over(A, block, C).
carrying(A)   :- over(A, spot, S).
#modeh(terminated_at(var(arm),block,var(block))).
#modeb(1, arm(var(arm))).
#modeb(1, spot(var(spot))).
#modeb(1, at(var(arm),block,var(block))).
#modeb(1, over(var(arm),block,var(block))).
#modeb(1, over(var(arm),spot,var(spot))).
#modeb(1, closed_gripper(var(arm))).
#modeb(1, on(var(block),block,var(block))).
#modeb(1, on(var(block),table,var(spot))).
#modeb(1, supported(var(block))).
#modeb(1, covered(var(block))).
#modeb(1, clear(var(block))).
#modeb(1, occupied(var(spot))).
#modeb(1, holding(var(arm),var(block))).
#modeb(1, carrying(var(arm))).
#modeb(1, release(var(arm)), (positive)).
#maxv(4).
#max_penalty(40).
#pos(ex1@94, {}, {}, {closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green). release(arm1).}).
#pos(ex7@97, {terminated_at(arm1,block,red)}, {}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle). release(arm1).}).
#pos(ex13@97, {terminated_at(arm1,block,green)}, {}, {at(arm1,block,green). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle). release(arm1).}).
#pos(ex20@94, {}, {}, {closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green). release(arm1).}).
#pos(ex26@97, {terminated_at(arm1,block,red)}, {}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle). release(arm1).}).
#pos(ex32@97, {terminated_at(arm1,block,green)}, {}, {at(arm1,block,green). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle). release(arm1).}).
#pos(ex39@94, {}, {}, {closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green). release(arm1).}).
#pos(ex45@97, {terminated_at(arm1,block,red)}, {}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle). release(arm1).}).
#pos(ex51@97, {terminated_at(arm1,block,green)}, {}, {at(arm1,block,green). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle). release(arm1).}).
#pos(ex63@97, {terminated_at(arm1,block,green)}, {}, {at(arm1,block,green). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left). release(arm1).}).
#pos(ex75@97, {terminated_at(arm1,block,green)}, {}, {at(arm1,block,green). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left). release(arm1).}).
#pos(ex87@97, {terminated_at(arm1,block,green)}, {}, {at(arm1,block,green). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left). release(arm1).}).
#pos(ex99@97, {terminated_at(arm1,block,blue)}, {}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). release(arm1).}).
#pos(ex105@97, {terminated_at(arm1,block,red)}, {}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left). release(arm1).}).
#pos(ex117@97, {terminated_at(arm1,block,blue)}, {}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). release(arm1).}).
#pos(ex123@97, {terminated_at(arm1,block,red)}, {}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left). release(arm1).}).
#pos(ex135@97, {terminated_at(arm1,block,blue)}, {}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). release(arm1).}).
#pos(ex141@97, {terminated_at(arm1,block,red)}, {}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left). release(arm1).}).
