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
#modeh(initiated_closed_gripper(var(arm))).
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
#modeb(1, grasp(var(arm),block,var(block)), (positive)).
#maxv(4).
#max_penalty(40).
#pos(ex3@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,red). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green). grasp(arm1,block,red).}).
#pos(ex9@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,green). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle). grasp(arm1,block,green).}).
#pos(ex15@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,blue). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle). grasp(arm1,block,blue).}).
#pos(ex22@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,red). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green). grasp(arm1,block,red).}).
#pos(ex28@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,green). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle). grasp(arm1,block,green).}).
#pos(ex34@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,blue). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle). grasp(arm1,block,blue).}).
#pos(ex41@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,red). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green). grasp(arm1,block,red).}).
#pos(ex47@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,green). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle). grasp(arm1,block,green).}).
#pos(ex53@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,blue). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle). grasp(arm1,block,blue).}).
#pos(ex59@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,green). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,table,left). grasp(arm1,block,green).}).
#pos(ex65@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,red). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left). grasp(arm1,block,red).}).
#pos(ex71@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,green). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,table,left). grasp(arm1,block,green).}).
#pos(ex77@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,red). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left). grasp(arm1,block,red).}).
#pos(ex83@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,green). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,table,left). grasp(arm1,block,green).}).
#pos(ex89@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,red). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left). grasp(arm1,block,red).}).
#pos(ex95@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,blue). goal_on(blue,yellow). goal_on(red,green). on(blue,block,green). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). grasp(arm1,block,blue).}).
#pos(ex101@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,red). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). grasp(arm1,block,red).}).
#pos(ex107@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,blue). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left). grasp(arm1,block,blue).}).
#pos(ex113@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,blue). goal_on(blue,yellow). goal_on(red,green). on(blue,block,green). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). grasp(arm1,block,blue).}).
#pos(ex119@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,red). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). grasp(arm1,block,red).}).
#pos(ex125@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,blue). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left). grasp(arm1,block,blue).}).
#pos(ex131@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,blue). goal_on(blue,yellow). goal_on(red,green). on(blue,block,green). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). grasp(arm1,block,blue).}).
#pos(ex137@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,red). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). grasp(arm1,block,red).}).
#pos(ex143@100, {initiated_closed_gripper(arm1)}, {}, {at(arm1,block,blue). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left). grasp(arm1,block,blue).}).
