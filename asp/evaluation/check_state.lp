% Checking one given state against the legal states of the domain's valid_state.lp (workbench.states).
% valid_state.lp is loaded rewritten on its AST: each condition (an integrity constraint, or the
% upper bound of a choice; the lower bounds only make the generator give every agent and object a
% role) no longer removes a candidate but derives violated(L), L its line there, and each of its
% #show statements derives derived(F) instead: what it shows is the candidate's state.
% Its size externals stay false: any number of objects.
% The best candidate explains the given fluents first, then breaks as few conditions as possible;
% a legal state has a candidate with no violation, no unexplained and no missing fluent.

% given(F): the fluents of the state to check (facts added by workbench.states).
unexplained(F) :- given(F), not derived(F).   % no arrangement of the scene gives F
missing(F)     :- derived(F), not given(F).   % the arrangement needs F too

#minimize { 1@2, F : unexplained(F); 1@2, F : missing(F) }.
#minimize { 1@1, L : violated(L) }.

#show.
#show unexplained/1.
#show missing/1.
#show violated/1.
