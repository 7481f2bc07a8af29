% Scenario scenario2 (number 2): initial state as fluent facts.

title("Refinement scenario 2: transfer required (each ring on a grey peg on the side opposite its own peg).").
number(2).

reachable(psm1,peg,red).
reachable(psm1,peg,blue).
reachable(psm1,peg,white1).
reachable(psm1,peg,white4).
reachable(psm2,peg,green).
reachable(psm2,peg,yellow).
reachable(psm2,peg,white2).
reachable(psm2,peg,white3).
placed(ring,blue,peg,white2).
reachable(psm2,ring,blue).
placed(ring,yellow,peg,white4).
reachable(psm1,ring,yellow).
