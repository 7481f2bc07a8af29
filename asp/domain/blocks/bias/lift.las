% Head of the precondition task of lift (blocks); the body language is body.las,
% the concepts it may use are definitions.lp (both read with this file by wb offline).
#modeh(lift(var(arm),block,var(block))).
