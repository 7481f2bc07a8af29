% Scenario full: initial state as fluent facts.

title("Nominal FLS start (recorded execution 'full'): all four rings on grey pegs on the side opposite their pegs, so every ring needs a handover; both grippers start closed.").

closed_gripper(psm1). closed_gripper(psm2).
reachable(psm1,peg,red).
reachable(psm1,peg,blue).
reachable(psm1,peg,white1).
reachable(psm1,peg,white4).
reachable(psm2,peg,green).
reachable(psm2,peg,yellow).
reachable(psm2,peg,white2).
reachable(psm2,peg,white3).
placed(ring,yellow,peg,white1).
reachable(psm1,ring,yellow).
placed(ring,red,peg,white2).
reachable(psm2,ring,red).
placed(ring,blue,peg,white3).
reachable(psm2,ring,blue).
placed(ring,green,peg,white4).
reachable(psm1,ring,green).
