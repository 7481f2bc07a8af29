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
#modeh(terminated_on(var(block),table,var(spot))).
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
#modeb(1, lift(var(arm),block,var(block)), (positive)).
#maxv(4).
#max_penalty(40).
#pos(ex4@100, {}, {terminated_on(blue,table,left)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green). lift(arm1,block,red).}).
#pos(ex10@100, {}, {terminated_on(blue,table,left), terminated_on(red,table,middle)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle). lift(arm1,block,green).}).
#pos(ex16@100, {terminated_on(blue,table,left)}, {terminated_on(red,table,middle)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle). lift(arm1,block,blue).}).
#pos(ex23@100, {}, {terminated_on(blue,table,left)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green). lift(arm1,block,red).}).
#pos(ex29@100, {}, {terminated_on(blue,table,left), terminated_on(red,table,middle)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle). lift(arm1,block,green).}).
#pos(ex35@100, {terminated_on(blue,table,left)}, {terminated_on(red,table,middle)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle). lift(arm1,block,blue).}).
#pos(ex42@100, {}, {terminated_on(blue,table,left)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green). lift(arm1,block,red).}).
#pos(ex48@100, {}, {terminated_on(blue,table,left), terminated_on(red,table,middle)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle). lift(arm1,block,green).}).
#pos(ex54@100, {terminated_on(blue,table,left)}, {terminated_on(red,table,middle)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle). lift(arm1,block,blue).}).
#pos(ex60@100, {terminated_on(green,table,middle)}, {terminated_on(blue,table,right), terminated_on(red,table,left)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,table,left). lift(arm1,block,green).}).
#pos(ex66@100, {terminated_on(red,table,left)}, {terminated_on(blue,table,right)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left). lift(arm1,block,red).}).
#pos(ex72@100, {terminated_on(green,table,middle)}, {terminated_on(blue,table,right), terminated_on(red,table,left)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,table,left). lift(arm1,block,green).}).
#pos(ex78@100, {terminated_on(red,table,left)}, {terminated_on(blue,table,right)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left). lift(arm1,block,red).}).
#pos(ex84@100, {terminated_on(green,table,middle)}, {terminated_on(blue,table,right), terminated_on(red,table,left)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,table,left). lift(arm1,block,green).}).
#pos(ex90@100, {terminated_on(red,table,left)}, {terminated_on(blue,table,right)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left). lift(arm1,block,red).}).
#pos(ex96@100, {}, {terminated_on(green,table,middle), terminated_on(yellow,table,left)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,block,green). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). lift(arm1,block,blue).}).
#pos(ex102@100, {}, {terminated_on(blue,table,right), terminated_on(green,table,middle), terminated_on(yellow,table,left)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). lift(arm1,block,red).}).
#pos(ex108@100, {terminated_on(blue,table,right)}, {terminated_on(green,table,middle), terminated_on(yellow,table,left)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left). lift(arm1,block,blue).}).
#pos(ex114@100, {}, {terminated_on(green,table,middle), terminated_on(yellow,table,left)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,block,green). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). lift(arm1,block,blue).}).
#pos(ex120@100, {}, {terminated_on(blue,table,right), terminated_on(green,table,middle), terminated_on(yellow,table,left)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). lift(arm1,block,red).}).
#pos(ex126@100, {terminated_on(blue,table,right)}, {terminated_on(green,table,middle), terminated_on(yellow,table,left)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left). lift(arm1,block,blue).}).
#pos(ex132@100, {}, {terminated_on(green,table,middle), terminated_on(yellow,table,left)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,block,green). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). lift(arm1,block,blue).}).
#pos(ex138@100, {}, {terminated_on(blue,table,right), terminated_on(green,table,middle), terminated_on(yellow,table,left)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). lift(arm1,block,red).}).
#pos(ex144@100, {terminated_on(blue,table,right)}, {terminated_on(green,table,middle), terminated_on(yellow,table,left)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left). lift(arm1,block,blue).}).
