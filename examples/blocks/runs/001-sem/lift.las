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
#modeh(lift(var(arm),block,var(block))).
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
#pos(ex1@94, {}, {lift(_,block,_)}, {closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green).}).
#pos(ex3@100, {}, {lift(_,block,_)}, {at(arm1,block,red). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green).}).
#pos(ex4@100, {lift(arm1,block,red)}, {lift(arm1,block,blue), lift(arm1,block,green), lift(arm1,block,yellow)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green).}).
#pos(ex6@100, {}, {lift(_,block,_)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). over(arm1,spot,middle).}).
#pos(ex7@97, {}, {lift(_,block,_)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle).}).
#pos(ex9@100, {}, {lift(_,block,_)}, {at(arm1,block,green). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle).}).
#pos(ex10@100, {lift(arm1,block,green)}, {lift(arm1,block,blue), lift(arm1,block,red), lift(arm1,block,yellow)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle).}).
#pos(ex12@100, {}, {lift(_,block,_)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(red,table,middle). over(arm1,block,red).}).
#pos(ex13@97, {}, {lift(_,block,_)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle).}).
#pos(ex15@100, {}, {lift(_,block,_)}, {at(arm1,block,blue). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle).}).
#pos(ex16@100, {lift(arm1,block,blue)}, {lift(arm1,block,green), lift(arm1,block,red), lift(arm1,block,yellow)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle).}).
#pos(ex18@100, {}, {lift(_,block,_)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(green,block,red). on(red,table,middle). over(arm1,block,green).}).
#pos(ex19@94, {}, {lift(_,block,_)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,block,green). on(green,block,red). on(red,table,middle).}).
#pos(ex20@94, {}, {lift(_,block,_)}, {closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green).}).
#pos(ex22@100, {}, {lift(_,block,_)}, {at(arm1,block,red). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green).}).
#pos(ex23@100, {lift(arm1,block,red)}, {lift(arm1,block,blue), lift(arm1,block,green), lift(arm1,block,yellow)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green).}).
#pos(ex25@100, {}, {lift(_,block,_)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). over(arm1,spot,middle).}).
#pos(ex26@97, {}, {lift(_,block,_)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle).}).
#pos(ex28@100, {}, {lift(_,block,_)}, {at(arm1,block,green). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle).}).
#pos(ex29@100, {lift(arm1,block,green)}, {lift(arm1,block,blue), lift(arm1,block,red), lift(arm1,block,yellow)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle).}).
#pos(ex31@100, {}, {lift(_,block,_)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(red,table,middle). over(arm1,block,red).}).
#pos(ex32@97, {}, {lift(_,block,_)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle).}).
#pos(ex34@100, {}, {lift(_,block,_)}, {at(arm1,block,blue). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle).}).
#pos(ex35@100, {lift(arm1,block,blue)}, {lift(arm1,block,green), lift(arm1,block,red), lift(arm1,block,yellow)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle).}).
#pos(ex37@100, {}, {lift(_,block,_)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(green,block,red). on(red,table,middle). over(arm1,block,green).}).
#pos(ex38@94, {}, {lift(_,block,_)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,block,green). on(green,block,red). on(red,table,middle).}).
#pos(ex39@94, {}, {lift(_,block,_)}, {closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green).}).
#pos(ex41@100, {}, {lift(_,block,_)}, {at(arm1,block,red). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green).}).
#pos(ex42@100, {lift(arm1,block,red)}, {lift(arm1,block,blue), lift(arm1,block,green), lift(arm1,block,yellow)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,block,green).}).
#pos(ex44@100, {}, {lift(_,block,_)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). over(arm1,spot,middle).}).
#pos(ex45@97, {}, {lift(_,block,_)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle).}).
#pos(ex47@100, {}, {lift(_,block,_)}, {at(arm1,block,green). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle).}).
#pos(ex48@100, {lift(arm1,block,green)}, {lift(arm1,block,blue), lift(arm1,block,red), lift(arm1,block,yellow)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,blue). on(red,table,middle).}).
#pos(ex50@100, {}, {lift(_,block,_)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(red,table,middle). over(arm1,block,red).}).
#pos(ex51@97, {}, {lift(_,block,_)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle).}).
#pos(ex53@100, {}, {lift(_,block,_)}, {at(arm1,block,blue). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle).}).
#pos(ex54@100, {lift(arm1,block,blue)}, {lift(arm1,block,green), lift(arm1,block,red), lift(arm1,block,yellow)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,table,left). on(green,block,red). on(red,table,middle).}).
#pos(ex56@100, {}, {lift(_,block,_)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(green,block,red). on(red,table,middle). over(arm1,block,green).}).
#pos(ex57@94, {}, {lift(_,block,_)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,green). goal_on(green,red). on(blue,block,green). on(green,block,red). on(red,table,middle).}).
#pos(ex59@100, {}, {lift(_,block,_)}, {at(arm1,block,green). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,table,left).}).
#pos(ex60@100, {lift(arm1,block,green)}, {lift(arm1,block,blue), lift(arm1,block,red), lift(arm1,block,yellow)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,table,left).}).
#pos(ex62@100, {}, {lift(_,block,_)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(red,table,left). over(arm1,block,blue).}).
#pos(ex63@97, {}, {lift(_,block,_)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left).}).
#pos(ex65@100, {}, {lift(_,block,_)}, {at(arm1,block,red). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left).}).
#pos(ex66@100, {lift(arm1,block,red)}, {lift(arm1,block,blue), lift(arm1,block,green), lift(arm1,block,yellow)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left).}).
#pos(ex68@100, {}, {lift(_,block,_)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). over(arm1,block,green).}).
#pos(ex69@94, {}, {lift(_,block,_)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,block,green).}).
#pos(ex71@100, {}, {lift(_,block,_)}, {at(arm1,block,green). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,table,left).}).
#pos(ex72@100, {lift(arm1,block,green)}, {lift(arm1,block,blue), lift(arm1,block,red), lift(arm1,block,yellow)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,table,left).}).
#pos(ex74@100, {}, {lift(_,block,_)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(red,table,left). over(arm1,block,blue).}).
#pos(ex75@97, {}, {lift(_,block,_)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left).}).
#pos(ex77@100, {}, {lift(_,block,_)}, {at(arm1,block,red). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left).}).
#pos(ex78@100, {lift(arm1,block,red)}, {lift(arm1,block,blue), lift(arm1,block,green), lift(arm1,block,yellow)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left).}).
#pos(ex80@100, {}, {lift(_,block,_)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). over(arm1,block,green).}).
#pos(ex81@94, {}, {lift(_,block,_)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,block,green).}).
#pos(ex83@100, {}, {lift(_,block,_)}, {at(arm1,block,green). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,table,left).}).
#pos(ex84@100, {lift(arm1,block,green)}, {lift(arm1,block,blue), lift(arm1,block,red), lift(arm1,block,yellow)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,table,left).}).
#pos(ex86@100, {}, {lift(_,block,_)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(red,table,left). over(arm1,block,blue).}).
#pos(ex87@97, {}, {lift(_,block,_)}, {at(arm1,block,green). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left).}).
#pos(ex89@100, {}, {lift(_,block,_)}, {at(arm1,block,red). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left).}).
#pos(ex90@100, {lift(arm1,block,red)}, {lift(arm1,block,blue), lift(arm1,block,green), lift(arm1,block,yellow)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,table,left).}).
#pos(ex92@100, {}, {lift(_,block,_)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). over(arm1,block,green).}).
#pos(ex93@94, {}, {lift(_,block,_)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(green,blue). goal_on(red,green). on(blue,table,right). on(green,block,blue). on(red,block,green).}).
#pos(ex95@100, {}, {lift(_,block,_)}, {at(arm1,block,blue). goal_on(blue,yellow). goal_on(red,green). on(blue,block,green). on(green,table,middle). on(red,block,yellow). on(yellow,table,left).}).
#pos(ex96@100, {lift(arm1,block,blue)}, {lift(arm1,block,green), lift(arm1,block,red), lift(arm1,block,yellow)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,block,green). on(green,table,middle). on(red,block,yellow). on(yellow,table,left).}).
#pos(ex98@100, {}, {lift(_,block,_)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). over(arm1,spot,right).}).
#pos(ex99@97, {}, {lift(_,block,_)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left).}).
#pos(ex101@100, {}, {lift(_,block,_)}, {at(arm1,block,red). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left).}).
#pos(ex102@100, {lift(arm1,block,red)}, {lift(arm1,block,blue), lift(arm1,block,green), lift(arm1,block,yellow)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left).}).
#pos(ex104@100, {}, {lift(_,block,_)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(yellow,table,left). over(arm1,block,green).}).
#pos(ex105@97, {}, {lift(_,block,_)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left).}).
#pos(ex107@100, {}, {lift(_,block,_)}, {at(arm1,block,blue). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left).}).
#pos(ex108@100, {lift(arm1,block,blue)}, {lift(arm1,block,green), lift(arm1,block,red), lift(arm1,block,yellow)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left).}).
#pos(ex110@100, {}, {lift(_,block,_)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(green,table,middle). on(red,block,green). on(yellow,table,left). over(arm1,block,yellow).}).
#pos(ex111@94, {}, {lift(_,block,_)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,block,yellow). on(green,table,middle). on(red,block,green). on(yellow,table,left).}).
#pos(ex113@100, {}, {lift(_,block,_)}, {at(arm1,block,blue). goal_on(blue,yellow). goal_on(red,green). on(blue,block,green). on(green,table,middle). on(red,block,yellow). on(yellow,table,left).}).
#pos(ex114@100, {lift(arm1,block,blue)}, {lift(arm1,block,green), lift(arm1,block,red), lift(arm1,block,yellow)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,block,green). on(green,table,middle). on(red,block,yellow). on(yellow,table,left).}).
#pos(ex116@100, {}, {lift(_,block,_)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). over(arm1,spot,right).}).
#pos(ex117@97, {}, {lift(_,block,_)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left).}).
#pos(ex119@100, {}, {lift(_,block,_)}, {at(arm1,block,red). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left).}).
#pos(ex120@100, {lift(arm1,block,red)}, {lift(arm1,block,blue), lift(arm1,block,green), lift(arm1,block,yellow)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left).}).
#pos(ex122@100, {}, {lift(_,block,_)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(yellow,table,left). over(arm1,block,green).}).
#pos(ex123@97, {}, {lift(_,block,_)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left).}).
#pos(ex125@100, {}, {lift(_,block,_)}, {at(arm1,block,blue). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left).}).
#pos(ex126@100, {lift(arm1,block,blue)}, {lift(arm1,block,green), lift(arm1,block,red), lift(arm1,block,yellow)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left).}).
#pos(ex128@100, {}, {lift(_,block,_)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(green,table,middle). on(red,block,green). on(yellow,table,left). over(arm1,block,yellow).}).
#pos(ex129@94, {}, {lift(_,block,_)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,block,yellow). on(green,table,middle). on(red,block,green). on(yellow,table,left).}).
#pos(ex131@100, {}, {lift(_,block,_)}, {at(arm1,block,blue). goal_on(blue,yellow). goal_on(red,green). on(blue,block,green). on(green,table,middle). on(red,block,yellow). on(yellow,table,left).}).
#pos(ex132@100, {lift(arm1,block,blue)}, {lift(arm1,block,green), lift(arm1,block,red), lift(arm1,block,yellow)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,block,green). on(green,table,middle). on(red,block,yellow). on(yellow,table,left).}).
#pos(ex134@100, {}, {lift(_,block,_)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(green,table,middle). on(red,block,yellow). on(yellow,table,left). over(arm1,spot,right).}).
#pos(ex135@97, {}, {lift(_,block,_)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left).}).
#pos(ex137@100, {}, {lift(_,block,_)}, {at(arm1,block,red). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left).}).
#pos(ex138@100, {lift(arm1,block,red)}, {lift(arm1,block,blue), lift(arm1,block,green), lift(arm1,block,yellow)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,yellow). on(yellow,table,left).}).
#pos(ex140@100, {}, {lift(_,block,_)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(yellow,table,left). over(arm1,block,green).}).
#pos(ex141@97, {}, {lift(_,block,_)}, {at(arm1,block,red). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left).}).
#pos(ex143@100, {}, {lift(_,block,_)}, {at(arm1,block,blue). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left).}).
#pos(ex144@100, {lift(arm1,block,blue)}, {lift(arm1,block,green), lift(arm1,block,red), lift(arm1,block,yellow)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,table,right). on(green,table,middle). on(red,block,green). on(yellow,table,left).}).
#pos(ex146@100, {}, {lift(_,block,_)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(green,table,middle). on(red,block,green). on(yellow,table,left). over(arm1,block,yellow).}).
#pos(ex147@94, {}, {lift(_,block,_)}, {at(arm1,block,blue). closed_gripper(arm1). goal_on(blue,yellow). goal_on(red,green). on(blue,block,yellow). on(green,table,middle). on(red,block,green). on(yellow,table,left).}).
