% Head of the precondition task of move_block (blocks); the body language is body.las,
% the concepts it may use are definitions.lp (both read with this file by wb offline).
#modeh(move(var(arm),block,var(block))).
