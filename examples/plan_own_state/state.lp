% An initial state of your own: the blue ring lies on the board on psm2's side, the red ring sits
% on grey peg white1 on psm1's side. Peg reachability is fixed by the board layout.
reachable(psm1,peg,red). reachable(psm1,peg,blue). reachable(psm1,peg,white1). reachable(psm1,peg,white4).
reachable(psm2,peg,green). reachable(psm2,peg,yellow). reachable(psm2,peg,white2). reachable(psm2,peg,white3).

reachable(psm2,ring,blue).
placed(ring,red,peg,white1).
reachable(psm1,ring,red).
