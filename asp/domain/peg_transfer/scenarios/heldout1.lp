% Scenario heldout1 (number 4): initial state as fluent facts. Held out: no test, no simulated
% training execution and no offline run uses it (tests/domain/test_heldout.py).

title("Held-out scenario 1: three rings, two of them to transfer (red and yellow on the far side, blue on its own side).").
number(4).

reachable(psm1,peg,red).
reachable(psm1,peg,blue).
reachable(psm1,peg,white1).
reachable(psm1,peg,white4).
reachable(psm2,peg,green).
reachable(psm2,peg,yellow).
reachable(psm2,peg,white2).
reachable(psm2,peg,white3).
placed(ring,red,peg,white3).
reachable(psm2,ring,red).
placed(ring,yellow,peg,white4).
reachable(psm1,ring,yellow).
placed(ring,blue,peg,white1).
reachable(psm1,ring,blue).
