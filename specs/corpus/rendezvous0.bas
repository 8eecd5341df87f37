# *Rendezvous 0* over robots.bgm: r0's bigActor reads its parent (l0) and tells the
# others, which each move their robot there.
system rendezvous0;
model "../../tests/corpus/bars-scala/robots.bgm";
rules bars;

bigactor leader hosted_at r0 {
  observe(PARENT(HOST));
  ready(place);
  send(b1, place);
  send(b2, place);
  send(b3, place);
  send(b4, place);
}

bigactor b1 hosted_at r1 { ready(place); control(MOVE_HOST_TO(first(nodes(place)))); }
bigactor b2 hosted_at r2 { ready(place); control(MOVE_HOST_TO(first(nodes(place)))); }
bigactor b3 hosted_at r3 { ready(place); control(MOVE_HOST_TO(first(nodes(place)))); }
bigactor b4 hosted_at r4 { ready(place); control(MOVE_HOST_TO(first(nodes(place)))); }
