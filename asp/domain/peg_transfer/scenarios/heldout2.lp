% Scenario heldout2 (number 5): initial state as fluent facts. Held out: no test, no simulated
% training execution and no offline run uses it (tests/domain/test_heldout.py).

title("Held-out scenario 2: all four rings on grey pegs of the far side (four transfers).").
number(5).

reachable(psm1,peg,red).
reachable(psm1,peg,blue).
reachable(psm1,peg,white1).
reachable(psm1,peg,white4).
reachable(psm2,peg,green).
reachable(psm2,peg,yellow).
reachable(psm2,peg,white2).
reachable(psm2,peg,white3).
placed(ring,red,peg,white2).
reachable(psm2,ring,red).
placed(ring,blue,peg,white3).
reachable(psm2,ring,blue).
placed(ring,green,peg,white1).
reachable(psm1,ring,green).
placed(ring,yellow,peg,white4).
reachable(psm1,ring,yellow).
