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
#modeh(move(var(arm),over,var(block))).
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
#maxv(3).
#max_penalty(40).
#pos(ex2@100, {}, {move(_,over,_)}, {goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green).}).
#pos(ex8@100, {}, {move(_,over,_)}, {goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle).}).
#pos(ex11@98, {move(arm1,over,red)}, {move(arm1,over,blue), move(arm1,over,green), move(arm1,over,yellow)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(red,table,middle).}).
#pos(ex14@100, {}, {move(_,over,_)}, {goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle).}).
#pos(ex17@98, {move(arm1,over,green)}, {move(arm1,over,blue), move(arm1,over,red), move(arm1,over,yellow)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(green,block,red). on(red,table,middle).}).
#pos(ex21@100, {}, {move(_,over,_)}, {goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green).}).
#pos(ex27@100, {}, {move(_,over,_)}, {goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle).}).
#pos(ex30@98, {move(arm1,over,red)}, {move(arm1,over,blue), move(arm1,over,green), move(arm1,over,yellow)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(red,table,middle).}).
#pos(ex33@100, {}, {move(_,over,_)}, {goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle).}).
#pos(ex36@98, {move(arm1,over,green)}, {move(arm1,over,blue), move(arm1,over,red), move(arm1,over,yellow)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(green,block,red). on(red,table,middle).}).
#pos(ex40@100, {}, {move(_,over,_)}, {goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green).}).
#pos(ex46@100, {}, {move(_,over,_)}, {goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle).}).
#pos(ex49@98, {move(arm1,over,red)}, {move(arm1,over,blue), move(arm1,over,green), move(arm1,over,yellow)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(red,table,middle).}).
#pos(ex52@100, {}, {move(_,over,_)}, {goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle).}).
#pos(ex55@98, {move(arm1,over,green)}, {move(arm1,over,blue), move(arm1,over,red), move(arm1,over,yellow)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(green,block,red). on(red,table,middle).}).
#pos(ex58@100, {}, {move(_,over,_)}, {goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,table,left).}).
#pos(ex61@98, {move(arm1,over,blue)}, {move(arm1,over,green), move(arm1,over,red), move(arm1,over,yellow)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(red,table,left).}).
#pos(ex64@100, {}, {move(_,over,_)}, {goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left).}).
#pos(ex67@98, {move(arm1,over,green)}, {move(arm1,over,blue), move(arm1,over,red), move(arm1,over,yellow)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue).}).
#pos(ex70@100, {}, {move(_,over,_)}, {goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,table,left).}).
#pos(ex73@98, {move(arm1,over,blue)}, {move(arm1,over,green), move(arm1,over,red), move(arm1,over,yellow)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(red,table,left).}).
#pos(ex76@100, {}, {move(_,over,_)}, {goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left).}).
#pos(ex79@98, {move(arm1,over,green)}, {move(arm1,over,blue), move(arm1,over,red), move(arm1,over,yellow)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue).}).
#pos(ex82@100, {}, {move(_,over,_)}, {goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,table,left).}).
#pos(ex85@98, {move(arm1,over,blue)}, {move(arm1,over,green), move(arm1,over,red), move(arm1,over,yellow)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(red,table,left).}).
#pos(ex88@100, {}, {move(_,over,_)}, {goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left).}).
#pos(ex91@98, {move(arm1,over,green)}, {move(arm1,over,blue), move(arm1,over,red), move(arm1,over,yellow)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue).}).
#pos(ex94@100, {}, {move(_,over,_)}, {goal_on(blue,yellow). goal_on(red,green). on(blue,block,green). on(green,table,middle). on(red,block,yellow). on(yellow,table,left).}).
#pos(ex100@100, {}, {move(_,over,_)}, {goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left).}).
#pos(ex103@98, {move(arm1,over,green)}, {move(arm1,over,blue), move(arm1,over,red), move(arm1,over,yellow)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(yellow,table,left).}).
#pos(ex106@100, {}, {move(_,over,_)}, {goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left).}).
#pos(ex109@98, {move(arm1,over,yellow)}, {move(arm1,over,blue), move(arm1,over,green), move(arm1,over,red)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(green,table,middle). on(red,block,green). on(yellow,table,left).}).
#pos(ex112@100, {}, {move(_,over,_)}, {goal_on(blue,yellow). goal_on(red,green). on(blue,block,green). on(green,table,middle). on(red,block,yellow). on(yellow,table,left).}).
#pos(ex118@100, {}, {move(_,over,_)}, {goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left).}).
#pos(ex121@98, {move(arm1,over,green)}, {move(arm1,over,blue), move(arm1,over,red), move(arm1,over,yellow)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(yellow,table,left).}).
#pos(ex124@100, {}, {move(_,over,_)}, {goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left).}).
#pos(ex127@98, {move(arm1,over,yellow)}, {move(arm1,over,blue), move(arm1,over,green), move(arm1,over,red)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(green,table,middle). on(red,block,green). on(yellow,table,left).}).
#pos(ex130@100, {}, {move(_,over,_)}, {goal_on(blue,yellow). goal_on(red,green). on(blue,block,green). on(green,table,middle). on(red,block,yellow). on(yellow,table,left).}).
#pos(ex136@100, {}, {move(_,over,_)}, {goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left).}).
#pos(ex139@98, {move(arm1,over,green)}, {move(arm1,over,blue), move(arm1,over,red), move(arm1,over,yellow)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(yellow,table,left).}).
#pos(ex142@100, {}, {move(_,over,_)}, {goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left).}).
#pos(ex145@98, {move(arm1,over,yellow)}, {move(arm1,over,blue), move(arm1,over,green), move(arm1,over,red)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(green,table,middle). on(red,block,green). on(yellow,table,left).}).
