% Scenario blue_red: initial state as fluent facts.

title("Recorded execution 'blue_red': blue and red rings on one side, each on the other's peg, so one peg must be freed on a grey peg first; both grippers start closed.").

closed_gripper(psm1). closed_gripper(psm2).
reachable(psm1,peg,red).
reachable(psm1,peg,blue).
reachable(psm1,peg,white1).
reachable(psm1,peg,white4).
reachable(psm2,peg,green).
reachable(psm2,peg,yellow).
reachable(psm2,peg,white2).
reachable(psm2,peg,white3).
placed(ring,blue,peg,red).
reachable(psm1,ring,blue).
placed(ring,red,peg,blue).
reachable(psm1,ring,red).
