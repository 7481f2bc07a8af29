% Head of the precondition task of grasp (blocks); the body language is body.las,
% the concepts it may use are definitions.lp (both read with this file by wb offline).
#modeh(grasp(var(arm),block,var(block))).
