# *Rendezvous 2* over robots.bgm: the leader alone; it spawns a bigActor at every node
# linked to its host, which brings that robot to the leader's place.
system rendezvous2;
model "../../tests/corpus/bars-scala/robots.bgm";
rules bars;

bigactor leader hosted_at r0 {
  observe(PARENT(HOST));
  ready(place);
  observe(LINKED_TO(HOST));
  ready(linked);
  for robot in nodes(linked) {
    spawn at robot {
      control(MOVE_HOST_TO(first(nodes(place))));
    }
  }
}
