% A_sem's per-arm binary features of a segment (domain.toml [identification] features, in that order).
% Input as segments.lp: before(F) at the segment's start, after(F) at the next segment's start.
% start(A,K): feature K holds for arm A at the start; finish(A,K): at the next segment's start.

start(A,closed)    :- arm(A), before(closed_gripper(A)).
start(A,holding)   :- arm(A), before(at(A,ring,_)).
start(A,at_peg)    :- arm(A), before(at(A,peg,_)).
start(A,at_center) :- arm(A), before(at(A,center)).
start(A,on_peg)    :- arm(A), before(at(A,ring,C)), before(placed(ring,C,peg,_)).

finish(A,closed)    :- arm(A), after(closed_gripper(A)).
finish(A,holding)   :- arm(A), after(at(A,ring,_)).
finish(A,at_peg)    :- arm(A), after(at(A,peg,_)).
finish(A,at_center) :- arm(A), after(at(A,center)).
% "on a peg" follows the ring the arm was at when the segment started (it may let go of it).
finish(A,on_peg)    :- arm(A), before(at(A,ring,C)), after(placed(ring,C,peg,_)).
