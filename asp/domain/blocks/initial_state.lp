% With valid_state.lp: legal states in which a task can start, for simulated executions: the
% gripper open, the tip at no block, and some block not yet where the task wants it.
:- closed_gripper(A).
:- at(A, block, B).
pending(B, C) :- goal_on(B, C), not on(B, block, C).
:- not pending(_, _).
