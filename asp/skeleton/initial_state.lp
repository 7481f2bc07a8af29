% With valid_state.lp: states a task can start in: the hand at no switch.
:- at(A, switch, S).
