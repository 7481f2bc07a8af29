arm(psm1). arm(psm2). grey(white1). grey(white2). grey(white3). grey(white4). object(peg). object(ring). other(psm1,psm2). other(psm2,psm1). peg_color(blue). peg_color(green). peg_color(red). peg_color(white1). peg_color(white2). peg_color(white3). peg_color(white4). peg_color(yellow). ring_color(blue). ring_color(green). ring_color(red). ring_color(yellow).
% Concepts over one state that learned rules may use (also negated): background of every
% precondition task, and copied into every learned theory. The domain's static facts (other/2,
% grey/1, ...) are added to the tasks by wb offline from the signature.

% Some ring sits on peg P.
occupied(P)      :- placed(ring, C, peg, P).
% Ring C sits on some peg.
on_peg(C)        :- placed(ring, C, peg, P).
% Arm A is over some peg.
over_peg(A)      :- at(A, peg, P).
% The other arm's gripper is closed.
other_closed(A)  :- other(A, B), closed_gripper(B).
% The other arm holds ring C (at it, gripper closed).
other_holds(A, C) :- other(A, B), at(B, ring, C), closed_gripper(B).
#modeh(terminated_placed(ring,var(color),peg,var(color))).
#modeb(1, at(var(arm),ring,var(color))).
#modeb(1, at(var(arm),peg,var(color))).
#modeb(1, at(var(arm),center)).
#modeb(1, closed_gripper(var(arm))).
#modeb(1, reachable(var(arm),ring,var(color))).
#modeb(1, reachable(var(arm),peg,var(color))).
#modeb(1, grey(var(color))).
#modeb(1, occupied(var(color))).
#modeb(1, on_peg(var(color))).
#modeb(1, over_peg(var(arm))).
#modeb(1, other_closed(var(arm))).
#modeb(1, other_holds(var(arm),var(color))).
#modeb(1, other(var(arm),var(arm)), (positive)).
#modeb(1, placed(ring,var(color),peg,var(color))).
#modeb(1, move(var(arm),peg,var(color)), (positive)).
#maxv(4).
#max_penalty(40).
#pos(ex6@91, {terminated_placed(ring,red,peg,red)}, {terminated_placed(ring,blue,peg,red)}, {at(psm1,ring,red). closed_gripper(psm1). placed(ring,blue,peg,red). placed(ring,red,peg,red). reachable(psm1,peg,blue). reachable(psm1,peg,red). reachable(psm1,peg,white1). reachable(psm1,peg,white4). reachable(psm1,ring,blue). reachable(psm1,ring,red). reachable(psm2,peg,green). reachable(psm2,peg,white2). reachable(psm2,peg,white3). reachable(psm2,peg,yellow). move(psm1,peg,white4).}).
#pos(ex11@95, {}, {terminated_placed(ring,red,peg,white4)}, {at(psm1,ring,blue). closed_gripper(psm1). placed(ring,red,peg,white4). reachable(psm1,peg,blue). reachable(psm1,peg,red). reachable(psm1,peg,white1). reachable(psm1,peg,white4). reachable(psm1,ring,blue). reachable(psm1,ring,red). reachable(psm2,peg,green). reachable(psm2,peg,white2). reachable(psm2,peg,white3). reachable(psm2,peg,yellow). move(psm1,peg,blue).}).
#pos(ex16@95, {}, {}, {at(psm1,ring,red). closed_gripper(psm1). reachable(psm1,peg,blue). reachable(psm1,peg,red). reachable(psm1,peg,white1). reachable(psm1,peg,white4). reachable(psm1,ring,red). reachable(psm2,peg,green). reachable(psm2,peg,white2). reachable(psm2,peg,white3). reachable(psm2,peg,yellow). move(psm1,peg,red).}).
#pos(ex30@95, {}, {}, {at(psm1,ring,red). at(psm2,center). closed_gripper(psm1). reachable(psm1,peg,blue). reachable(psm1,peg,red). reachable(psm1,peg,white1). reachable(psm1,peg,white4). reachable(psm1,ring,blue). reachable(psm1,ring,red). reachable(psm2,peg,green). reachable(psm2,peg,white2). reachable(psm2,peg,white3). reachable(psm2,peg,yellow). move(psm1,peg,red).}).
#pos(ex34@92, {terminated_placed(ring,red,peg,red)}, {}, {at(psm1,ring,blue). at(psm2,center). closed_gripper(psm1). placed(ring,red,peg,red). reachable(psm1,peg,blue). reachable(psm1,peg,red). reachable(psm1,peg,white1). reachable(psm1,peg,white4). reachable(psm1,ring,blue). reachable(psm1,ring,red). reachable(psm2,peg,green). reachable(psm2,peg,white2). reachable(psm2,peg,white3). reachable(psm2,peg,yellow). move(psm1,peg,blue).}).
#pos(ex44@95, {}, {terminated_placed(ring,blue,peg,white3), terminated_placed(ring,green,peg,white4), terminated_placed(ring,red,peg,white2)}, {at(psm1,center). at(psm1,ring,yellow). at(psm2,ring,yellow). closed_gripper(psm2). placed(ring,blue,peg,white3). placed(ring,green,peg,white4). placed(ring,red,peg,white2). reachable(psm1,peg,blue). reachable(psm1,peg,red). reachable(psm1,peg,white1). reachable(psm1,peg,white4). reachable(psm1,ring,green). reachable(psm2,peg,green). reachable(psm2,peg,white2). reachable(psm2,peg,white3). reachable(psm2,peg,yellow). reachable(psm2,ring,blue). reachable(psm2,ring,red). reachable(psm2,ring,yellow). move(psm2,peg,yellow).}).
#pos(ex52@95, {}, {terminated_placed(ring,green,peg,white4), terminated_placed(ring,red,peg,white2)}, {at(psm1,ring,blue). at(psm2,center). at(psm2,ring,blue). closed_gripper(psm1). placed(ring,green,peg,white4). placed(ring,red,peg,white2). reachable(psm1,peg,blue). reachable(psm1,peg,red). reachable(psm1,peg,white1). reachable(psm1,peg,white4). reachable(psm1,ring,blue). reachable(psm1,ring,green). reachable(psm2,peg,green). reachable(psm2,peg,white2). reachable(psm2,peg,white3). reachable(psm2,peg,yellow). reachable(psm2,ring,red). move(psm1,peg,blue).}).
#pos(ex60@95, {terminated_placed(ring,blue,peg,blue)}, {terminated_placed(ring,green,peg,white4)}, {at(psm1,ring,red). at(psm2,center). at(psm2,ring,red). closed_gripper(psm1). placed(ring,blue,peg,blue). placed(ring,green,peg,white4). reachable(psm1,peg,blue). reachable(psm1,peg,red). reachable(psm1,peg,white1). reachable(psm1,peg,white4). reachable(psm1,ring,blue). reachable(psm1,ring,green). reachable(psm1,ring,red). reachable(psm2,peg,green). reachable(psm2,peg,white2). reachable(psm2,peg,white3). reachable(psm2,peg,yellow). move(psm1,peg,red).}).
#pos(ex68@92, {}, {}, {at(psm1,center). at(psm1,ring,green). at(psm2,ring,green). closed_gripper(psm2). reachable(psm1,peg,blue). reachable(psm1,peg,red). reachable(psm1,peg,white1). reachable(psm1,peg,white4). reachable(psm2,peg,green). reachable(psm2,peg,white2). reachable(psm2,peg,white3). reachable(psm2,peg,yellow). reachable(psm2,ring,green). move(psm2,peg,green).}).
