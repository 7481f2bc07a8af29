% Hypothesis search over collapsed coverage signatures (facts added by workbench.learner.search).
%
% rule(R,L)       space rule R (a representative of its signature) has length L
% inst(K,E)       instance K is an answer set of B ∪ C of example E
% dead(K)         instance K matches an exclusion already: no hypothesis satisfies it
% need(K,I)       inclusion I of instance K is not in the answer set of B ∪ C
% viol(R,K)       choosing R makes instance K fail (an excluded head, or a constraint firing)
% supply(R,K,I)   choosing R adds an atom matching inclusion I of instance K (not excluded)
% example(E,S)    example E has sign S (pos/neg)
% penalty(E,P)    example E may be left uncovered at penalty P
% mandatory(E)    example E must be covered
% max_length(N)   bound on the hypothesis length (#max_penalty)

{ sel(R) : rule(R,_) }.
:- max_length(N), #sum { L,R : sel(R), rule(R,L) } > N.

bad(K) :- dead(K).
bad(K) :- sel(R), viol(R,K).
got(K,I) :- sel(R), supply(R,K,I).
sat(K) :- inst(K,_), not bad(K), got(K,I) : need(K,I).

covered(E) :- example(E,pos), inst(K,E), sat(K).
covered(E) :- example(E,neg), not sat(K) : inst(K,E).

:- mandatory(E), not covered(E).

% Γ: rule lengths plus penalties of uncovered examples. Among optimal hypotheses, the largest sum
% of space indices: a deterministic tie-break that reproduces ILASP 4's choice on the reference
% tasks (extract has three optimal rules, indices 99, 284 and 838; ILASP returns 838).
#minimize { L@2,r(R) : sel(R), rule(R,L) }.
#minimize { P@2,e(E) : penalty(E,P), not covered(E) }.
#maximize { R@1,r(R) : sel(R) }.

#show sel/1.
#show covered/1.
