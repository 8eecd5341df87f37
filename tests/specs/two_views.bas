# a sees the room's contents in one of two ways, by which of b's messages it reads
# first: CHILDREN(PARENT(HOST)) shows bag0 and t0 in one region, LINKED_TO(PARENT(HOST))
# the same two nodes in two.  Then it forgets what it read and asks to send itself 0:
# both paths end in the same configuration, a's last observation the same nodes, seen in
# the same bigraph, but not the same observation (Def 3.12 (3) reads B_obs itself).
system two_views;
model {
  %active Room : 2; %active Bag : 1; %active Token : 1;
  nil;
}
bigraph { room:Room[x,y].(bag0:Bag[x] | t0:Token[y]) }

bigactor a hosted_at bag0 {
  ready(m);
  ready(n);
  if m == 1 {
    observe(CHILDREN(PARENT(HOST)));
  } else {
    observe(LINKED_TO(PARENT(HOST)));
  }
  ready(o);
  o = 0; m = 0; n = 0;
  send(self, 0);
  ready(z);
}

# b, who sends a 1 then a 2, is added by tests/test_feedback_cases.py (SENDER)
