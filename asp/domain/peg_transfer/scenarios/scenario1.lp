% Scenario scenario1 (number 1): initial state as fluent facts.

title("Refinement scenario 1: rings to place without transfer (each ring on a grey peg on the side of its own peg).").
number(1).

reachable(psm1,peg,red).
reachable(psm1,peg,blue).
reachable(psm1,peg,white1).
reachable(psm1,peg,white4).
reachable(psm2,peg,green).
reachable(psm2,peg,yellow).
reachable(psm2,peg,white2).
reachable(psm2,peg,white3).
placed(ring,red,peg,white1).
reachable(psm1,ring,red).
placed(ring,green,peg,white3).
reachable(psm2,ring,green).
