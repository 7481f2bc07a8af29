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
#modeh(initiated_over(var(arm),block,var(block))).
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
#modeb(1, move(var(arm),over,var(block)), (positive)).
#maxv(4).
#max_penalty(40).
#pos(ex11@98, {initiated_over(arm1,block,red)}, {initiated_over(arm1,block,blue), initiated_over(arm1,block,green), initiated_over(arm1,block,yellow)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(red,table,middle). move(arm1,over,red).}).
#pos(ex17@98, {initiated_over(arm1,block,green)}, {initiated_over(arm1,block,blue), initiated_over(arm1,block,red), initiated_over(arm1,block,yellow)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(green,block,red). on(red,table,middle). move(arm1,over,green).}).
#pos(ex30@98, {initiated_over(arm1,block,red)}, {initiated_over(arm1,block,blue), initiated_over(arm1,block,green), initiated_over(arm1,block,yellow)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(red,table,middle). move(arm1,over,red).}).
#pos(ex36@98, {initiated_over(arm1,block,green)}, {initiated_over(arm1,block,blue), initiated_over(arm1,block,red), initiated_over(arm1,block,yellow)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(green,block,red). on(red,table,middle). move(arm1,over,green).}).
#pos(ex49@98, {initiated_over(arm1,block,red)}, {initiated_over(arm1,block,blue), initiated_over(arm1,block,green), initiated_over(arm1,block,yellow)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(red,table,middle). move(arm1,over,red).}).
#pos(ex55@98, {initiated_over(arm1,block,green)}, {initiated_over(arm1,block,blue), initiated_over(arm1,block,red), initiated_over(arm1,block,yellow)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(green,block,red). on(red,table,middle). move(arm1,over,green).}).
#pos(ex61@98, {initiated_over(arm1,block,blue)}, {initiated_over(arm1,block,green), initiated_over(arm1,block,red), initiated_over(arm1,block,yellow)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(red,table,left). move(arm1,over,blue).}).
#pos(ex67@98, {initiated_over(arm1,block,green)}, {initiated_over(arm1,block,blue), initiated_over(arm1,block,red), initiated_over(arm1,block,yellow)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). move(arm1,over,green).}).
#pos(ex73@98, {initiated_over(arm1,block,blue)}, {initiated_over(arm1,block,green), initiated_over(arm1,block,red), initiated_over(arm1,block,yellow)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(red,table,left). move(arm1,over,blue).}).
#pos(ex79@98, {initiated_over(arm1,block,green)}, {initiated_over(arm1,block,blue), initiated_over(arm1,block,red), initiated_over(arm1,block,yellow)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). move(arm1,over,green).}).
#pos(ex85@98, {initiated_over(arm1,block,blue)}, {initiated_over(arm1,block,green), initiated_over(arm1,block,red), initiated_over(arm1,block,yellow)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(red,table,left). move(arm1,over,blue).}).
#pos(ex91@98, {initiated_over(arm1,block,green)}, {initiated_over(arm1,block,blue), initiated_over(arm1,block,red), initiated_over(arm1,block,yellow)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). move(arm1,over,green).}).
#pos(ex103@98, {initiated_over(arm1,block,green)}, {initiated_over(arm1,block,blue), initiated_over(arm1,block,red), initiated_over(arm1,block,yellow)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(yellow,table,left). move(arm1,over,green).}).
#pos(ex109@98, {initiated_over(arm1,block,yellow)}, {initiated_over(arm1,block,blue), initiated_over(arm1,block,green), initiated_over(arm1,block,red)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(green,table,middle). on(red,block,green). on(yellow,table,left). move(arm1,over,yellow).}).
#pos(ex121@98, {initiated_over(arm1,block,green)}, {initiated_over(arm1,block,blue), initiated_over(arm1,block,red), initiated_over(arm1,block,yellow)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(yellow,table,left). move(arm1,over,green).}).
#pos(ex127@98, {initiated_over(arm1,block,yellow)}, {initiated_over(arm1,block,blue), initiated_over(arm1,block,green), initiated_over(arm1,block,red)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(green,table,middle). on(red,block,green). on(yellow,table,left). move(arm1,over,yellow).}).
#pos(ex139@98, {initiated_over(arm1,block,green)}, {initiated_over(arm1,block,blue), initiated_over(arm1,block,red), initiated_over(arm1,block,yellow)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(yellow,table,left). move(arm1,over,green).}).
#pos(ex145@98, {initiated_over(arm1,block,yellow)}, {initiated_over(arm1,block,blue), initiated_over(arm1,block,green), initiated_over(arm1,block,red)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(green,table,middle). on(red,block,green). on(yellow,table,left). move(arm1,over,yellow).}).
