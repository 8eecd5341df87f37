# Three bots in one room, each able to pack the one box there: the areas of influence
# (Def 3.5) of every two of them share the box.
system three_bots;
model {
  %active Room : 0; %active Bot : 0; %active Box : 0;
  %rule PACK HOST.$0 | Box -> HOST.($0 | Box);
  nil;
}
bigraph { r0:Room.(b0:Bot | b1:Bot | b2:Bot | Box) }
locality HOST, CHILDREN(PARENT(HOST));

bigactor a hosted_at b0 { control(PACK); }
bigactor b hosted_at b1 { control(PACK); }
bigactor c hosted_at b2 { control(PACK); }
