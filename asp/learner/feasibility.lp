% Hypothesis search under the planner's semantics: preconditions and constraints together
% (facts added by workbench.learner.feasibility, equivalent pairs and examples merged).
%
% rule(R,K,L)    candidate R of kind K (pre: precondition, con: constraint) has length L
% hit(R,P)       candidate R's body holds at pair class P (ground actions in instances, hit by the
%                same candidates): a precondition derives the action there, a constraint blocks it
% inst(K,E)      instance K is an answer set of B ∪ C of (merged) example E
% dead(K)        instance K matches an exclusion already
% incl(K,P)      instance K needs the actions of class P feasible (an inclusion)
% excl(K,P)      instance K needs the actions of class P not feasible (matching an exclusion)
% poss(K,P)      instance K needs the actions of class P derived (a possible example: the simulator
%                saw them succeed; a constraint may still forbid them)
% example(E,S)   merged example E has sign S (pos/neg); member(E,I): task example I is one of them
% penalty(E,P)   E may be left uncovered at penalty P (the sum of its members'); mandatory(E)
% max_length(N)  bound on the hypothesis length (#max_penalty)

{ sel(R) : rule(R,_,_) }.
:- max_length(N), #sum { L,R : sel(R), rule(R,_,L) } > N.

derived(P) :- sel(R), rule(R,pre,_), hit(R,P).
blocked(P) :- sel(R), rule(R,con,_), hit(R,P).
feasible(P) :- derived(P), not blocked(P).

bad(K) :- dead(K).
bad(K) :- incl(K,P), not feasible(P).
bad(K) :- excl(K,P), feasible(P).
bad(K) :- poss(K,P), not derived(P).
sat(K) :- inst(K,_), not bad(K).

covered(E) :- example(E,pos), inst(K,E), sat(K).
covered(E) :- example(E,neg), not sat(K) : inst(K,E).

:- mandatory(E), not covered(E).

% Γ: rule lengths plus penalties of uncovered examples. (No index tie-break: the core-guided
% optimisation that makes this search fast cannot prove a second level cheaply; among optimal
% hypotheses clingo's first proven one is returned, deterministic for the same task.)
#minimize { L,r(R) : sel(R), rule(R,_,L) }.
#minimize { P,e(E) : penalty(E,P), not covered(E) }.

covered_member(E,I) :- covered(E), member(E,I).
#show sel/1.
#show covered_member/2.
