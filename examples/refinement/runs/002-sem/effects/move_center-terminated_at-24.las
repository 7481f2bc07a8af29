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
#modeh(terminated_at(var(arm),center)).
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
#modeb(1, move(var(arm),center,var(color)), (positive)).
#maxv(4).
#max_penalty(40).
#pos(ex22@92, {}, {}, {at(psm2,ring,blue). closed_gripper(psm2). placed(ring,red,peg,white4). reachable(psm1,peg,blue). reachable(psm1,peg,red). reachable(psm1,peg,white1). reachable(psm1,peg,white4). reachable(psm1,ring,red). reachable(psm2,peg,green). reachable(psm2,peg,white2). reachable(psm2,peg,white3). reachable(psm2,peg,yellow). reachable(psm2,ring,blue). move(psm2,center,blue).}).
#pos(ex49@95, {terminated_at(psm1,center)}, {}, {at(psm1,center). at(psm2,ring,blue). closed_gripper(psm2). placed(ring,green,peg,white4). placed(ring,red,peg,white2). reachable(psm1,peg,blue). reachable(psm1,peg,red). reachable(psm1,peg,white1). reachable(psm1,peg,white4). reachable(psm1,ring,green). reachable(psm2,peg,green). reachable(psm2,peg,white2). reachable(psm2,peg,white3). reachable(psm2,peg,yellow). reachable(psm2,ring,blue). reachable(psm2,ring,red). move(psm2,center,blue).}).
#pos(ex65@92, {terminated_at(psm2,center)}, {}, {at(psm1,ring,green). at(psm2,center). closed_gripper(psm1). reachable(psm1,peg,blue). reachable(psm1,peg,red). reachable(psm1,peg,white1). reachable(psm1,peg,white4). reachable(psm1,ring,green). reachable(psm2,peg,green). reachable(psm2,peg,white2). reachable(psm2,peg,white3). reachable(psm2,peg,yellow). move(psm1,center,green).}).
