% Scenario heldout3 (number 6): initial state as fluent facts. Held out: no test, no simulated
% training execution and no offline run uses it (tests/domain/test_heldout.py).

title("Held-out scenario 3: a transfer onto an occupied peg (blue sits on the red peg, red waits on the far side).").
number(6).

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
placed(ring,red,peg,white2).
reachable(psm2,ring,red).
placed(ring,green,peg,yellow).
reachable(psm2,ring,green).
