% A_sem's per-arm binary features of a segment (domain.toml [identification] features, in that order).
% Input as segments.lp: before(F) at the segment's start, after(F) at the next segment's start.
% start(A,K): feature K holds for arm A at the start; finish(A,K): at the next segment's start.

start(A,closed)    :- arm(A), before(closed_gripper(A)).
start(A,at_block)  :- arm(A), before(at(A,block,_)).
start(A,standing)  :- arm(A), before(at(A,block,B)), before(on(B,_,_)).
start(A,over_block) :- arm(A), before(over(A,block,_)).
start(A,over_spot) :- arm(A), before(over(A,spot,_)).

finish(A,closed)    :- arm(A), after(closed_gripper(A)).
finish(A,at_block)  :- arm(A), after(at(A,block,_)).
% "standing" follows the block the arm was at when the segment started (it may let go of it).
finish(A,standing)  :- arm(A), before(at(A,block,B)), after(on(B,_,_)).
finish(A,over_block) :- arm(A), after(over(A,block,_)).
finish(A,over_spot) :- arm(A), after(over(A,spot,_)).
