# PAIR puts a token into a bag beside it, wherever it is.  The grabber's bag b2 shares a
# link with u1 in the other room, and its locality lets it move what it is linked to: so
# PAIR can be served in r1 (needing b1 and u1) or beside b2 (needing u2 only).  The
# grabber sees its bag alone, so under `feedback = whole` (Def 3.12 (3)) neither
# occurrence is within what it saw, and the report names what the smaller one lacks.
system pair_rooms;
model {
  %active Room : 0; %active Bag : 1; %active Token : 1;
  %rule PAIR Bag[x].$0 | Token[y] -> Bag[x].($0 | Token[y]);
  nil;
}
bigraph { r1:Room.(b1:Bag[-] | u1:Token[l]) | r2:Room.(b2:Bag[l] | u2:Token[-]) }
locality HOST, CHILDREN(PARENT(HOST)), LINKED_TO(HOST);

bigactor grabber hosted_at b2 {
  observe(HOST);
  ready(obs);
  control(PAIR);
}
