# a asks for a node X in the room, then for a node Y, and both requests may be pending at
# once: served in order, X is #0 and Y #1; the other way round, Y is #0.  a waits until
# it sees both, deletes X, waits until X is gone, then asks to send itself 0.  The room
# ends the same either way, Y beside bag0, up to the names of anonymous nodes, and so
# does what a last saw — but Y is #1 on one path and #0 on the other.
system anon_ids;
model {
  %active Room : 0; %active Bag : 0; %active X : 0; %active Y : 0;
  %rule MKX(r) r.$0 -> r.($0 | X);
  %rule MKY(r) r.$0 -> r.($0 | Y);
  %rule DELX X -> nil;
  nil;
}
bigraph { room:Room.bag0:Bag }
locality HOST, PARENT(HOST), CHILDREN(PARENT(HOST));

bigactor a hosted_at bag0 {
  observe(PARENT(HOST));
  ready(o);
  control(MKX(room));
  observe(PARENT(HOST));
  ready(o);
  control(MKY(room));
  observe(CHILDREN(PARENT(HOST)));
  ready(o);
  while empty(nodes(o, X)) || empty(nodes(o, Y)) {
    observe(CHILDREN(PARENT(HOST)));
    ready(o);
  }
  control(DELX);
  observe(CHILDREN(PARENT(HOST)));
  ready(o);
  while !empty(nodes(o, X)) {
    observe(CHILDREN(PARENT(HOST)));
    ready(o);
  }
  o = 0;
  send(self, 0);
  ready(z);
}
