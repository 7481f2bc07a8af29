% Scenario scenario3 (number 3): initial state as fluent facts.

title("Refinement scenario 3: occupied pegs (green and yellow rings each on the other's peg).").
number(3).

reachable(psm1,peg,red).
reachable(psm1,peg,blue).
reachable(psm1,peg,white1).
reachable(psm1,peg,white4).
reachable(psm2,peg,green).
reachable(psm2,peg,yellow).
reachable(psm2,peg,white2).
reachable(psm2,peg,white3).
placed(ring,green,peg,yellow).
reachable(psm2,ring,green).
placed(ring,yellow,peg,green).
reachable(psm2,ring,yellow).
