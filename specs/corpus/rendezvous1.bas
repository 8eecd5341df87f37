# *Rendezvous 1* over robots.bgm: as Rendezvous 0, but the leader finds the others with
# HOSTED_AT(LINKED_TO(HOST)) instead of knowing their names.
system rendezvous1;
model "../../tests/corpus/bars-scala/robots.bgm";
rules bars;

bigactor leader hosted_at r0 {
  observe(PARENT(HOST));
  ready(place);
  observe(HOSTED_AT(LINKED_TO(HOST)));
  ready(others);
  for b in others {
    send(b, place);
  }
}

bigactor b1 hosted_at r1 { ready(place); control(MOVE_HOST_TO(first(nodes(place)))); }
bigactor b2 hosted_at r2 { ready(place); control(MOVE_HOST_TO(first(nodes(place)))); }
bigactor b3 hosted_at r3 { ready(place); control(MOVE_HOST_TO(first(nodes(place)))); }
bigactor b4 hosted_at r4 { ready(place); control(MOVE_HOST_TO(first(nodes(place)))); }
