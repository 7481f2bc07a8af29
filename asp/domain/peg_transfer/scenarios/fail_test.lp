% Scenario fail_test: initial state as fluent facts.

title("Recorded execution 'fail_test': red ring on a grey peg on its own side, blue ring off-peg on the opposite side (needs a handover); both grippers start closed.").

closed_gripper(psm1). closed_gripper(psm2).
reachable(psm1,peg,red).
reachable(psm1,peg,blue).
reachable(psm1,peg,white1).
reachable(psm1,peg,white4).
reachable(psm2,peg,green).
reachable(psm2,peg,yellow).
reachable(psm2,peg,white2).
reachable(psm2,peg,white3).
placed(ring,red,peg,white4).
reachable(psm1,ring,red).
reachable(psm2,ring,blue).
