% With valid_state.lp: legal states in which a task can start, for simulated executions
% (workbench/pipeline/simulated.py): both grippers open, no tip at a ring, a peg or the centre.
:- closed_gripper(A).
:- at(A, ring, C).
:- at(A, peg, P).
:- at(A, center).
