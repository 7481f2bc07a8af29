% Head of the precondition task of extract (peg transfer); the body language is body.las,
% the concepts it may use are definitions.lp (both read with this file by wb offline).
#modeh(extract(var(arm),ring,var(color))).
