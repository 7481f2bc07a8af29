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
#modeh(initiated_at(var(arm),block,var(block))).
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
#modeb(1, move(var(arm),block,var(block)), (positive)).
#maxv(4).
#max_penalty(40).
#pos(ex2@100, {initiated_at(arm1,block,red)}, {initiated_at(arm1,block,blue), initiated_at(arm1,block,green), initiated_at(arm1,block,yellow)}, {goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green). move(arm1,block,red).}).
#pos(ex8@100, {initiated_at(arm1,block,green)}, {initiated_at(arm1,block,blue), initiated_at(arm1,block,red), initiated_at(arm1,block,yellow)}, {goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle). move(arm1,block,green).}).
#pos(ex14@100, {initiated_at(arm1,block,blue)}, {initiated_at(arm1,block,green), initiated_at(arm1,block,red), initiated_at(arm1,block,yellow)}, {goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle). move(arm1,block,blue).}).
#pos(ex21@100, {initiated_at(arm1,block,red)}, {initiated_at(arm1,block,blue), initiated_at(arm1,block,green), initiated_at(arm1,block,yellow)}, {goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green). move(arm1,block,red).}).
#pos(ex27@100, {initiated_at(arm1,block,green)}, {initiated_at(arm1,block,blue), initiated_at(arm1,block,red), initiated_at(arm1,block,yellow)}, {goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle). move(arm1,block,green).}).
#pos(ex33@100, {initiated_at(arm1,block,blue)}, {initiated_at(arm1,block,green), initiated_at(arm1,block,red), initiated_at(arm1,block,yellow)}, {goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle). move(arm1,block,blue).}).
#pos(ex40@100, {initiated_at(arm1,block,red)}, {initiated_at(arm1,block,blue), initiated_at(arm1,block,green), initiated_at(arm1,block,yellow)}, {goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green). move(arm1,block,red).}).
#pos(ex46@100, {initiated_at(arm1,block,green)}, {initiated_at(arm1,block,blue), initiated_at(arm1,block,red), initiated_at(arm1,block,yellow)}, {goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle). move(arm1,block,green).}).
#pos(ex52@100, {initiated_at(arm1,block,blue)}, {initiated_at(arm1,block,green), initiated_at(arm1,block,red), initiated_at(arm1,block,yellow)}, {goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle). move(arm1,block,blue).}).
#pos(ex58@100, {initiated_at(arm1,block,green)}, {initiated_at(arm1,block,blue), initiated_at(arm1,block,red), initiated_at(arm1,block,yellow)}, {goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,table,left). move(arm1,block,green).}).
#pos(ex64@100, {initiated_at(arm1,block,red)}, {initiated_at(arm1,block,blue), initiated_at(arm1,block,green), initiated_at(arm1,block,yellow)}, {goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left). move(arm1,block,red).}).
#pos(ex70@100, {initiated_at(arm1,block,green)}, {initiated_at(arm1,block,blue), initiated_at(arm1,block,red), initiated_at(arm1,block,yellow)}, {goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,table,left). move(arm1,block,green).}).
#pos(ex76@100, {initiated_at(arm1,block,red)}, {initiated_at(arm1,block,blue), initiated_at(arm1,block,green), initiated_at(arm1,block,yellow)}, {goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left). move(arm1,block,red).}).
#pos(ex82@100, {initiated_at(arm1,block,green)}, {initiated_at(arm1,block,blue), initiated_at(arm1,block,red), initiated_at(arm1,block,yellow)}, {goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,table,left). move(arm1,block,green).}).
#pos(ex88@100, {initiated_at(arm1,block,red)}, {initiated_at(arm1,block,blue), initiated_at(arm1,block,green), initiated_at(arm1,block,yellow)}, {goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left). move(arm1,block,red).}).
#pos(ex94@100, {initiated_at(arm1,block,blue)}, {initiated_at(arm1,block,green), initiated_at(arm1,block,red), initiated_at(arm1,block,yellow)}, {goal_on(blue,yellow). goal_on(red,green). on(blue,block,green). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). move(arm1,block,blue).}).
#pos(ex100@100, {initiated_at(arm1,block,red)}, {initiated_at(arm1,block,blue), initiated_at(arm1,block,green), initiated_at(arm1,block,yellow)}, {goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). move(arm1,block,red).}).
#pos(ex106@100, {initiated_at(arm1,block,blue)}, {initiated_at(arm1,block,green), initiated_at(arm1,block,red), initiated_at(arm1,block,yellow)}, {goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left). move(arm1,block,blue).}).
#pos(ex112@100, {initiated_at(arm1,block,blue)}, {initiated_at(arm1,block,green), initiated_at(arm1,block,red), initiated_at(arm1,block,yellow)}, {goal_on(blue,yellow). goal_on(red,green). on(blue,block,green). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). move(arm1,block,blue).}).
#pos(ex118@100, {initiated_at(arm1,block,red)}, {initiated_at(arm1,block,blue), initiated_at(arm1,block,green), initiated_at(arm1,block,yellow)}, {goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). move(arm1,block,red).}).
#pos(ex124@100, {initiated_at(arm1,block,blue)}, {initiated_at(arm1,block,green), initiated_at(arm1,block,red), initiated_at(arm1,block,yellow)}, {goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left). move(arm1,block,blue).}).
#pos(ex130@100, {initiated_at(arm1,block,blue)}, {initiated_at(arm1,block,green), initiated_at(arm1,block,red), initiated_at(arm1,block,yellow)}, {goal_on(blue,yellow). goal_on(red,green). on(blue,block,green). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). move(arm1,block,blue).}).
#pos(ex136@100, {initiated_at(arm1,block,red)}, {initiated_at(arm1,block,blue), initiated_at(arm1,block,green), initiated_at(arm1,block,yellow)}, {goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). move(arm1,block,red).}).
#pos(ex142@100, {initiated_at(arm1,block,blue)}, {initiated_at(arm1,block,green), initiated_at(arm1,block,red), initiated_at(arm1,block,yellow)}, {goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left). move(arm1,block,blue).}).
