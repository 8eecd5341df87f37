# Two bots in two rooms, each packing its own box: their areas of influence share no
# node, but the two bots share two links, v and w (Def 3.14 asks for disjoint links too).
system two_links;
model {
  %active Room : 0; %active Bot : 2; %active Box : 0;
  %rule PACK HOST.$0 | Box -> HOST.($0 | Box);
  nil;
}
bigraph { r0:Room.(b0:Bot[w,v] | Box) | r1:Room.(b1:Bot[w,v] | Box) }
locality HOST, CHILDREN(PARENT(HOST));

bigactor a hosted_at b0 { control(PACK); }
bigactor b hosted_at b1 { control(PACK); }
